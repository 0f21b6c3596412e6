"""Stage `inject_noise`: eval copies at every WER level, and the noisy training set (the training splits, their
catastrophic copies and the operator paraphrases of `noise.augment_splits`)."""
from __future__ import annotations

from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from voiceplan.asr.noise import NoiseModel
from voiceplan.asr.wer import noise_summary
from voiceplan.io import write_json, write_jsonl
from voiceplan.datasets.splits import dataset_path, load_examples, noisy_path
from voiceplan.tracking.mlflow_run import tracked_run


def run(cfg: DictConfig) -> dict[str, Any]:
    spec = cfg.noise
    # the word bound `voiceplan noise` applies too (conf/limits): a dataset's over-long word is an error naming it
    model = NoiseModel(seed=int(cfg.seed), n_hypotheses=int(spec.n_hypotheses),
                       max_word_chars=int(cfg.limits.max_word_chars),
                       **OmegaConf.to_container(spec.model, resolve=True))
    metrics: dict[str, Any] = {}
    with tracked_run("inject_noise", {"seed": cfg.seed, "noise": OmegaConf.to_container(spec, resolve=True)},
                     cfg) as run_log:
        for split in spec.eval_splits:
            clean = load_examples(dataset_path(cfg, split))
            metrics[split] = {}
            for level in spec.wer_levels:
                noisy = model.noisy_copy(clean, float(level), int(cfg.seed))
                write_jsonl(noisy_path(cfg, split, float(level)), (e.to_record() for e in noisy))
                summary = noise_summary(noisy)
                metrics[split][f"{float(level):.1f}"] = {k: summary[k] for k in ("wer_target", "wer_realised", "wer_first", "n")}
        train = [e for split in spec.train_splits for e in load_examples(dataset_path(cfg, split))]
        noisy_train = model.noisy_copy(train, float(spec.train_wer), int(cfg.seed))
        catastrophic = model.catastrophic_examples(train, int(spec.catastrophic_train), int(cfg.seed))
        # the paraphrases (issue 10: commands as people say them) get the same ASR noise; they come last, so
        # the generated examples and the catastrophic ones are what they were without them
        paraphrases = [e for split in spec.get("augment_splits") or []
                       for e in load_examples(dataset_path(cfg, split))]
        noisy_paraphrases = model.noisy_copy(paraphrases, float(spec.train_wer), int(cfg.seed))
        write_jsonl(Path(spec.out_dir) / "train.jsonl",
                    (e.to_record() for e in [*noisy_train, *catastrophic, *noisy_paraphrases]))
        summary = noise_summary(noisy_train)
        metrics["train"] = {"wer_target": summary["wer_target"], "wer_realised": summary["wer_realised"],
                            "wer_first": summary["wer_first"], "n": len(noisy_train),
                            "catastrophic": len(catastrophic), "paraphrases": len(noisy_paraphrases)}
        out = Path(cfg.paths.reports) / "metrics" / "noise.json"
        write_json(out, metrics)
        run_log.metrics_from(metrics)
        run_log.artifact(out)
    return metrics
