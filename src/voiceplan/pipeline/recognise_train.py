"""Stage `recognise_train`: training commands spoken in several voices and rates, recognised as on the robot.

A seeded sample of `recognised.per_split` commands of each `recognised.splits` split goes through espeak-ng
(`recognised.voices` x `recognised.rates_wpm`) and the recogniser of conf/asr (biased to the split's arena,
as the robot's recogniser is). Output: `<out_dir>/<split>.jsonl`, what Whisper heard for each command
(id `<id>#spoken`, its source id, hypotheses and noise: voiceplan.asr.voiced; small, so committed in git), and `reports/metrics/recognised.json` (WER, entity error rates,
by voice and rate). The WAVs live in a temporary folder, timings go to MLflow only: the outputs repeat
byte for byte (float32 recognition, docs/speech.md), so a fresh clone finds the stage up to date.
"""
from __future__ import annotations

import random
import tempfile
from pathlib import Path
from typing import Any

from omegaconf import DictConfig

from voiceplan.config import plain
from voiceplan.datasets.splits import dataset_path, load_examples, split_arena
from voiceplan.io import write_json, write_jsonl
from voiceplan.runner.stage import StageError
from voiceplan.tracking.mlflow_run import tracked_run

TIMING_KEYS = ("seconds_per_command",)


def sample(examples: list, n: int, seed: int, split: str) -> list:
    """A seeded sample of `n` examples of `split` in file order (the draw depends on the seed and the split)."""
    if n < 1:
        raise StageError(f"recognised.per_split must be at least 1, got {n}")
    keep = set(random.Random(f"{seed}/recognise_train/{split}").sample(range(len(examples)), min(n, len(examples))))
    return [e for i, e in enumerate(examples) if i in keep]


def _reproducible(metrics: dict[str, Any]) -> dict[str, Any]:
    """`metrics` without the run's timings (they go to MLflow)."""
    out = {k: v for k, v in metrics.items() if k not in TIMING_KEYS}
    if "by_voice" in out:
        out["by_voice"] = {k: _reproducible(v) for k, v in out["by_voice"].items()}
    return out


def run(cfg: DictConfig) -> dict[str, Any]:
    from voiceplan.asr.backend import recogniser_environment
    from voiceplan.asr.settings import recognizer as make_recognizer
    from voiceplan.asr.speech import SpeechError, espeak_available
    from voiceplan.asr.voiced import transcribe_voiced

    spec = cfg.recognised
    if not espeak_available():
        raise StageError("espeak-ng is not installed: `make setup` installs it on Debian as root, "
                         "else install it with your package manager (e.g. apt-get install espeak-ng)")
    params = {"seed": cfg.seed, "recognised": plain(spec), "asr": plain(cfg.asr)}
    metrics: dict[str, Any] = {}
    with tracked_run("recognise_train", params, cfg) as run_log, \
            tempfile.TemporaryDirectory(prefix="voiceplan-recognise-train-") as workdir:
        try:
            recognizer = make_recognizer(plain(cfg.asr), num_hypotheses=int(cfg.noise.n_hypotheses))
        except (SpeechError, ValueError) as exc:
            raise StageError(f"asr: {exc}") from None
        metrics["recogniser"] = recogniser_environment(recognizer.backend, recognizer.compute_type,
                                                       recognizer.cpu_threads)
        for split in spec.splits:
            chosen = sample(load_examples(dataset_path(cfg, str(split))), int(spec.per_split), int(cfg.seed),
                            str(split))
            try:
                heard, split_metrics = transcribe_voiced(chosen, list(spec.voices), list(spec.rates_wpm),
                                                         int(cfg.seed), Path(workdir) / str(split), recognizer,
                                                         arena=split_arena(cfg, str(split)), desc=str(split))
            except (SpeechError, ValueError) as exc:
                raise StageError(f"recognise_train {split}: {exc}") from None
            write_jsonl(Path(spec.out_dir) / f"{split}.jsonl", heard)
            run_log.metrics_from({k: split_metrics[k] for k in TIMING_KEYS}, f"{split}.")
            metrics[str(split)] = _reproducible(split_metrics)
        out = Path(cfg.paths.reports) / "metrics" / "recognised.json"
        write_json(out, metrics)
        run_log.metrics_from({s: {k: v for k, v in m.items() if k != "by_voice"} for s, m in metrics.items()
                              if s != "recogniser"})
        run_log.artifact(out)
    return metrics
