#!/usr/bin/env bash
# Does this checkout's code train exactly as the code of REV does?  tools/same_training.sh REV
#
# The evidence to give before `python -m voiceplan.training.accept` or `dvc commit train` (docs/training.md):
# the stage `train` runs in both trees on the same data with the tiny random model, bf16 where the CPU has it,
# the shared prefix and retrieved examples on (profile smoke + adaptation lora_fewshot_gcd), 8 steps with two dev
# evaluations; then the metrics, the curve, the per-evaluation losses and the adapter's bytes are compared.
# Needs data/noisy/train.jsonl (dvc repro inject_noise). A few minutes on 2 cores.
set -euo pipefail
REV=${1:?usage: tools/same_training.sh REV}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
WORK=$(mktemp -d /tmp/same-training.XXXXXX)
trap 'git -C "$ROOT" worktree remove --force "$WORK/tree" >/dev/null 2>&1 || true' EXIT
export MLFLOW_TRACKING_URI="sqlite:///$WORK/mlflow.db" HF_HUB_OFFLINE=1
PY="$ROOT/.venv/bin/python"
git -C "$ROOT" worktree add --detach "$WORK/tree" "$REV" >/dev/null
DATA="$ROOT/data/noisy/train.jsonl"
[ -f "$DATA" ] || { echo "error: no $DATA (run: dvc repro inject_noise)" >&2; exit 2; }
(cd "$ROOT" && "$PY" stages/prepare_model.py profile=smoke model.checkpoint="$WORK/tiny" > "$WORK/prepare.log" 2>&1)
ARGS=(profile=smoke adaptation=lora_fewshot_gcd "train.data=$DATA" "model.checkpoint=$WORK/tiny" train.max_steps=8
      train.eval_every=4 train.patience=5 train.limit=64 train.dev.per_split=1 train.batch_size=4)
for side in old new; do
  if [ $side = old ]; then tree="$WORK/tree"; else tree="$ROOT"; fi
  out="$WORK/$side"
  (cd "$tree" && PYTHONPATH="$tree/src" "$PY" stages/train.py "${ARGS[@]}" "train.work_dir=$out/work" \
     "train.out_dir=$out/out" "paths.reports=$out/reports" > "$WORK/$side.log" 2>&1) \
    || { echo "error: training with the $side code failed, see $WORK/$side.log" >&2; exit 1; }
done
"$PY" - "$WORK" <<'PY'
import hashlib, json, sys
from pathlib import Path
work = Path(sys.argv[1])
read = lambda side, rel: json.loads((work / side / rel).read_text())
stamp_keys = {"fingerprint", "code", "code_accepted"}      # they name the code, so they differ by design
metrics = [k for k in set(read("old", "reports/metrics/train.json")) | set(read("new", "reports/metrics/train.json"))
           if k not in stamp_keys and read("old", "reports/metrics/train.json").get(k) != read("new", "reports/metrics/train.json").get(k)]
curve = read("old", "reports/plots/train_curve.json") == read("new", "reports/plots/train_curve.json")
weights = [hashlib.sha256((work / s / "out/adapter_model.safetensors").read_bytes()).hexdigest() for s in ("old", "new")]
same = not metrics and curve and weights[0] == weights[1]
print(f"metrics that differ: {sorted(metrics) or 'none'}; curve equal: {curve}; adapter bytes equal: {weights[0] == weights[1]}")
print("SAME TRAINING" if same else "TRAINING DIFFERS")
sys.exit(0 if same else 1)
PY
