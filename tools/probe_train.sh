#!/usr/bin/env bash
# One equal-budget training probe (docs/training.md, "Probes for a cheaper retrain"):  tools/probe_train.sh NAME [overrides]
#
# Runs stage train's code (python stages/train.py) on profile PROBE_PROFILE (default: general, issue 37's recipe:
# stage training_data's file and its fixed dev slice, 8 commands a training split) plus the Hydra OVERRIDES, with
# every output under $PROBE_ROOT/NAME (default /tmp/voiceplan-probes): checkpoints, the kept adapter, reports and
# an MLflow store of its own, so a probe never touches the shipped adapter, the committed reports or mlflow.db.
# The probe's knobs (the same for every probe, so they compare): the profile's training file and dev slice, a
# wall-clock budget of PROBE_MINUTES (evaluations included) and one dev evaluation, at the budget's last step. Prints the probe's line for docs/training.md.
# Time it on a quiet machine: two jobs on two cores halve each other (SIGSTOP a long run while a probe runs).
set -euo pipefail
NAME=${1:?usage: tools/probe_train.sh NAME [hydra overrides...]}
shift
ROOT=$(cd "$(dirname "$0")/.." && pwd)
OUT=${PROBE_ROOT:-/tmp/voiceplan-probes}/$NAME
mkdir -p "$OUT"
export MLFLOW_TRACKING_URI="sqlite:///$OUT/mlflow.db" HF_HUB_OFFLINE=1
cd "$ROOT"
"$ROOT/.venv/bin/python" stages/train.py "profile=${PROBE_PROFILE:-general}" \
  "train.budget_minutes=${PROBE_MINUTES:-12}" train.eval_every=100000 \
  train.save_every=null train.patience=1 "train.work_dir=$OUT/work" "train.out_dir=$OUT/out" \
  "paths.reports=$OUT/reports" "$@" > "$OUT/train.log" 2>&1 || { echo "probe $NAME failed: $OUT/train.log" >&2; exit 1; }
"$ROOT/.venv/bin/python" - "$NAME" "$OUT" "$*" <<'PY'
import json, sys
from pathlib import Path
name, out, overrides = sys.argv[1], Path(sys.argv[2]), sys.argv[3]
r = json.loads((out / "out" / "training.json").read_text())
line = {"probe": name, "overrides": overrides, "steps": r["steps"], "examples_seen": r["examples_seen"],
        "seconds": r["seconds"], "seconds_per_step": round(r["seconds"] / max(r["steps"], 1), 1),
        "dev_examples": r["dev_examples"], "dev_action_success": r["best_dev_action_success"],
        "dev_sr": r["best_dev_sr"], "dropped_too_long": r["dropped_too_long"], "train_examples": r["train_examples"]}
(out / "probe.json").write_text(json.dumps(line, indent=1) + "\n")
print(json.dumps(line))
PY
