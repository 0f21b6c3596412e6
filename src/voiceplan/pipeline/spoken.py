"""Stage `spoken`: real speech in front of the planner, on a sample of each eval split."""
from __future__ import annotations

from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from voiceplan.io import write_json, write_jsonl
from voiceplan.datasets.splits import dataset_path, load_examples, split_arena
from voiceplan.runner.stage import StageError
from voiceplan.tracking.mlflow_run import tracked_run


def run(cfg: DictConfig) -> dict[str, Any]:
    from voiceplan.asr.backend import cpu_description, recogniser_environment
    from voiceplan.asr.settings import recognizer as make_recognizer
    from voiceplan.asr.speech import SpeechError, espeak_available
    from voiceplan.asr.spoken import transcribe_sample
    from voiceplan.config import plain

    spec, asr = cfg.noise.spoken, cfg.asr
    if not espeak_available():
        raise StageError("espeak-ng is not installed: `make setup` installs it on Debian as root, "
                         "else install it with your package manager (e.g. apt-get install espeak-ng)")
    metrics: dict[str, Any] = {}
    params = {"seed": cfg.seed, "noise.spoken": OmegaConf.to_container(spec, resolve=True),
              "asr": OmegaConf.to_container(asr, resolve=True), **cpu_description()}
    with tracked_run("spoken", params, cfg) as run_log:
        try:
            recognizer = make_recognizer(plain(asr), num_hypotheses=int(cfg.noise.n_hypotheses))
        except (SpeechError, ValueError) as exc:
            raise StageError(f"asr: {exc}") from None
        metrics["recogniser"] = recogniser_environment(recognizer.backend, recognizer.compute_type,
                                                       recognizer.cpu_threads)
        for split in spec.splits:
            examples = load_examples(dataset_path(cfg, split))
            spoken, split_metrics = transcribe_sample(examples, int(spec.sample_size), int(cfg.seed),
                                                      Path(spec.workdir) / split, recognizer,
                                                      snr_db=spec.snr_db, noise=spec.noise_kind,
                                                      arena=split_arena(cfg, split))
            write_jsonl(Path(spec.out_dir) / f"{split}.jsonl", (e.to_record() for e in spoken))
            # timings vary run to run: MLflow gets them, the committed metrics file only what is reproducible
            run_log.metrics_from({k: v for k, v in split_metrics.items() if "seconds" in k}, f"{split}.")
            metrics[split] = {k: v for k, v in split_metrics.items() if "seconds" not in k}
        out = Path(cfg.paths.reports) / "metrics" / "asr.json"
        write_json(out, metrics)
        run_log.metrics_from(metrics)
        run_log.artifact(out)
    return metrics
