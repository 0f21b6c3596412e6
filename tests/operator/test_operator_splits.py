"""The operator splits as the make_operator stage writes them (profile smoke, built in a temp folder)."""
from __future__ import annotations

from pathlib import Path

from voiceplan.operator.paraphrase import normalise_command
from voiceplan.datasets.splits import dataset_path, load_examples

from operator_smoke import build, with_alfred

EVAL = ("operator_gpsr2018", "operator_robocup2024")


def test_operator_ground_truth_simulates(operator_data):
    from voiceplan.pipeline.check_ground_truth import check_split

    for split in (*EVAL, "operator_train"):
        examples = load_examples(dataset_path(operator_data, split))
        assert examples, split
        result = check_split(examples)
        assert result["sr"] == 1.0, result["failures"][:3]


def test_operator_keeps_the_source_ground_truth(operator_data):
    sources = {e.id: e for s in ("gpsr_train", "egpsr_train") for e in load_examples(dataset_path(operator_data, s))}
    for example in load_examples(dataset_path(operator_data, "operator_train")):
        source = sources[example.paraphrase["of"]]
        assert example.plan == source.plan and example.goals == source.goals and example.world == source.world
        assert example.command != source.command and example.paraphrase["templates"] == "train"


def test_no_eval_command_is_in_a_training_split(operator_data):
    training = set()
    for split in ("gpsr_train", "egpsr_train", "operator_train", "alfred_train"):
        if split == "alfred_train" and not with_alfred():
            continue  # ALFRED's tree is absent here: its free-form instructions are not compared
        training |= {normalise_command(e.command) for e in load_examples(dataset_path(operator_data, split))}
    for split in EVAL:
        leaked = [e.command for e in load_examples(dataset_path(operator_data, split))
                  if normalise_command(e.command) in training]
        assert not leaked, f"{split}: {leaked[:3]}"


def test_a_leaking_rendering_is_drawn_again():
    import random

    from voiceplan.arenas.model import load_arena
    from voiceplan.operator.paraphrase import paraphrase
    from voiceplan.operator.build import resay
    from voiceplan.operator.paraphrase import load_templates
    from voiceplan.pipeline.generate_commands import generate_examples

    arena = load_arena("gpsr2018")
    sources, _ = generate_examples("gpsr", arena, 9, 5, "leak_test", 0.0)
    first, _ = resay(sources, load_templates("eval"), arena, "leak", 0)
    forbidden = {normalise_command(e.command) for e in first}
    again, report = resay(sources, load_templates("eval"), arena, "leak", 0, forbidden=forbidden)
    assert report["redrawn"] >= len(first) - report["dropped"].get("same as a training or earlier command", 0)
    assert not {normalise_command(e.command) for e in again} & forbidden
    assert paraphrase(sources[0], load_templates("eval"), arena, random.Random(0)) is not None


def test_every_source_task_type_is_covered(operator_data):
    from voiceplan.commands.registry import task_kinds

    gpsr2018 = {(e.source, e.task_type) for e in load_examples(dataset_path(operator_data, "operator_gpsr2018"))}
    assert gpsr2018 == {(f, k) for f in ("gpsr", "egpsr", "gpsr2024") for k in task_kinds(f)}
    robocup = {(e.source, e.task_type) for e in load_examples(dataset_path(operator_data, "operator_robocup2024"))}
    assert robocup == {("gpsr2024", k) for k in task_kinds("gpsr2024")}


def test_same_seed_gives_byte_identical_files(operator_data, tmp_path):
    again = build(tmp_path)
    for split in (*EVAL, "operator_train"):
        a = Path(dataset_path(operator_data, split)).read_bytes()
        b = Path(dataset_path(again, split)).read_bytes()
        assert a == b, split


def test_eval_splits_use_every_phenomenon(operator_data):
    import json

    report = json.loads((Path(operator_data.paths.reports) / "datasets" / "operator.json").read_text())
    used = {p for split in EVAL for p in report[split]["phenomena"]}
    assert used >= {"question", "statement", "imperative", "wrapper", "prefix", "filler", "restart", "loose",
                    "drop_article"}


def test_missing_inputs_are_a_clear_stage_error(tmp_path):
    import pytest

    from omegaconf import OmegaConf

    from operator_smoke import smoke_cfg
    from voiceplan.pipeline import evaluate, make_operator
    from voiceplan.runner.stage import StageError

    cfg = smoke_cfg(tmp_path)
    with pytest.raises(StageError, match="No such file"):
        make_operator.run(cfg)
    point = OmegaConf.merge(cfg, {"eval": {"planner": "rule", "split": EVAL[0], "wer": None}})
    with pytest.raises(StageError, match=f"no dataset .*{EVAL[0]}.jsonl .*make_operator"):
        evaluate.run(point)
