"""Stage `asr_study`: which recogniser a robot should run, measured on the spoken sample.

Each variant of `asr_study.variants` (settings over the composed `asr`: arena bias, diverse beam search,
temperature sampling) transcribes the same synthesised commands of the spoken sample, and both planners
plan its hypotheses: the rule parser and the LLM with the spoken points' adaptation. Per variant and split
it reports WER, oracle WER, distinct hypotheses, the entity error rates (voiceplan.asr.arena_words),
seconds of recognition per command, both planners' SR and SR-or-empty, and SR per second of recognition,
the measure the issue asks the default to be chosen by (docs/speech.md reads the table).

Timings are the run's own, so they go to MLflow (`<variant>.<split>.seconds_per_command`,
`<planner>_sr_per_second`), not into the committed outputs, which repeat byte for byte. Everything else is deterministic (float32 recognition: docs/speech.md). The WAVs
live in a temporary folder: only the committed reports are outputs, so a fresh clone, whose inputs rebuild
byte for byte, finds the stage up to date instead of spending 40 minutes on it.
"""
from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from voiceplan.config import plain
from voiceplan.datasets.splits import dataset_path, load_examples, split_arena
from voiceplan.evaluation.run import evaluate_planner
from voiceplan.io import write_json, write_text
from voiceplan.runner.stage import StageError
from voiceplan.tracking.mlflow_run import tracked_run

def _planner(cfg: DictConfig, name: str, split: str) -> Any:
    from voiceplan.pipeline.evaluate import adaptation_config, build_planner
    from voiceplan.planners.registry import planner_entry

    point_cfg = OmegaConf.merge(cfg, {"eval": {"planner": name, "adaptation": str(cfg.asr_study.adaptation)}})
    try:
        adapted = planner_entry(name).adapted
    except ValueError as exc:
        raise StageError(f"asr_study.planners: {exc}") from None
    adaptation = adaptation_config(point_cfg) if adapted else OmegaConf.create({"name": "none"})
    return build_planner(point_cfg, split, adaptation)


def _cell(value: Any, digits: int) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def _table(rows: list[dict[str, Any]], planners: list[str]) -> str:
    head = ("| variant | split | WER | oracle WER | distinct | entity err. (1st) | entity err. (all) | "
            + " | ".join(f"{p} SR | {p} SR-or-empty" for p in planners) + " |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in rows:
        lines.append(
            f"| {r['variant']} | {r['split']} | {r['wer']:.3f} | {r['oracle_wer']:.3f} | {r['distinct_hypotheses']:.2f} "
            f"| {_cell(r['entity_error_first'], 3)} | {_cell(r['entity_error_all'], 3)} | "
            + " | ".join(f"{r[p + '_sr']:.2f} | {r[p + '_sr_or_empty']:.2f}" for p in planners) + " |")
    return "\n".join(lines) + "\n"


def run(cfg: DictConfig) -> dict[str, Any]:
    from voiceplan.asr.settings import recognizer as make_recognizer
    from voiceplan.asr.speech import SpeechError, espeak_available
    from voiceplan.asr.spoken import transcribe_sample

    study = cfg.asr_study
    if not espeak_available():
        raise StageError("espeak-ng is not installed: `make setup` installs it on Debian as root, "
                         "else install it with your package manager (e.g. apt-get install espeak-ng)")
    params = {"seed": cfg.seed, "asr": plain(cfg.asr), "asr_study": plain(study)}
    rows: list[dict[str, Any]] = []
    with tracked_run("asr_study", params, cfg) as run_log, \
            tempfile.TemporaryDirectory(prefix="voiceplan-asr-study-") as workdir:
        for split in cfg.noise.spoken.splits:
            examples = load_examples(dataset_path(cfg, split))
            arena = split_arena(cfg, split)
            planners = {str(name): _planner(cfg, str(name), split) for name in study.planners}
            for variant, overrides in study.variants.items():
                settings = {**plain(cfg.asr), **(plain(overrides) or {})}
                try:
                    recognizer = make_recognizer(settings, num_hypotheses=int(cfg.noise.n_hypotheses))
                except (SpeechError, ValueError) as exc:
                    raise StageError(f"asr_study.variants.{variant}: {exc}") from None
                spoken, asr = transcribe_sample(examples, int(study.sample_size), int(cfg.seed),
                                                Path(workdir) / split, recognizer, arena=arena)
                row: dict[str, Any] = {"variant": str(variant), "split": str(split), "n": asr["n"]}
                for key in ("wer", "oracle_wer", "distinct_hypotheses", "entity_error_first", "entity_error_all",
                            "entities"):
                    row[key] = asr[key]
                seconds = asr["seconds_per_command"]   # this run's, so MLflow's only: the outputs repeat byte for byte
                for name, planner in planners.items():
                    _, metrics = evaluate_planner(planner, spoken, desc=f"{variant} {split} {name}")
                    overall = metrics["overall"]
                    row[f"{name}_sr"] = round(float(overall["sr"]), 4)
                    row[f"{name}_sr_or_empty"] = round(float(overall["sr_or_empty"]), 4)
                rows.append(row)
                timing = {"seconds_per_command": seconds,
                          **{f"{p}_sr_per_second": row[f"{p}_sr"] / max(seconds, 0.01) for p in planners}}
                run_log.metrics_from({**{k: v for k, v in row.items() if isinstance(v, (int, float))}, **timing},
                                     f"{variant}.{split}.")
        out = Path(cfg.paths.reports) / "metrics" / "asr_study.json"
        write_json(out, {"rows": rows, "sample_size": int(study.sample_size),
                         "adaptation": str(study.adaptation)})
        table = Path(cfg.paths.reports) / "tables" / "asr_study.md"
        write_text(table, "Recogniser variants on the spoken sample (stage asr_study); seconds per command "
                          "and SR per second are in the run's MLflow metrics and docs/speech.md.\n\n"
                          + _table(rows, [str(p) for p in study.planners]))
        run_log.artifact(out)
        run_log.artifact(table)
    return {"rows": rows}
