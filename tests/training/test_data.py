"""Training records and the early-stopping dev slice: held out by command, seeded, never an eval split."""
from __future__ import annotations

import json

from voiceplan.training.data import base_id, hypotheses_for, split_training_data, to_records


def test_dev_slice_is_disjoint_from_training_and_takes_every_copy(noisy_train):
    data = split_training_data(noisy_train, dev_per_split=3, seed=0)
    train_commands = {base_id(e.id) for e in data.train}
    dev_commands = {base_id(e.id) for e in data.dev}
    assert len(data.dev_ids) == 6 and dev_commands == set(data.dev_ids)      # 3 per training split
    assert not train_commands & dev_commands
    assert len(data.train) + len(data.dev) == len(noisy_train)
    # a catastrophic copy travels with its command: never one copy in training and another in dev
    for e in noisy_train:
        assert (base_id(e.id) in dev_commands) == (e in data.dev)
    assert {e.split for e in data.dev} == {"gpsr_train", "egpsr_train"}


def test_dev_slice_never_touches_an_eval_split(noisy_train, root):
    import yaml

    params = yaml.safe_load((root / "params.yaml").read_text())
    train_splits = set(params["noise"]["train_splits"]) | set(params["noise"]["augment_splits"])
    assert "operator_train" in train_splits and not train_splits & set(params["eval"]["operator_splits"])
    held_out = set(params["eval"]["splits"]) - train_splits
    assert held_out >= {"gpsr2024_seen", "gpsr2024_unseen", "alfred_valid_seen", "alfred_valid_unseen"}
    data = split_training_data(noisy_train, dev_per_split=3, seed=0)
    assert {e.split for e in data.dev} <= train_splits
    assert not {e.split for e in data.dev} & held_out


def test_dev_slice_is_seeded(noisy_train):
    a = split_training_data(noisy_train, dev_per_split=3, seed=0)
    b = split_training_data(list(reversed(noisy_train)), dev_per_split=3, seed=0)
    c = split_training_data(noisy_train, dev_per_split=3, seed=1)
    assert a.dev_ids == b.dev_ids            # the choice depends on the seed, not on file order
    assert a.dev_ids != c.dev_ids
    limited = split_training_data(noisy_train, dev_per_split=3, seed=0, limit=5)
    assert limited.dev_ids == a.dev_ids and len(limited.train) == 5


def test_clean_copies_add_one_hypothesis_records(noisy_train):
    data = split_training_data(noisy_train, dev_per_split=3, seed=0, clean_copies=True)
    clean = [e for e in data.train if e.id.endswith("#clean")]
    assert clean and all(hypotheses_for(e) == [e.command] for e in clean)
    assert not any(e.id.endswith("#catastrophic#clean") for e in clean)   # a garbled command has no clean copy


def test_records_are_the_inference_prompt_and_the_plan(noisy_train, tiny, prompt_cfg):
    from voiceplan.llm.prompt import render_prompt
    from voiceplan.plans.parse import parse_plan

    cfg = prompt_cfg
    examples = noisy_train[:3] + [e for e in noisy_train if e.id.endswith("#catastrophic")][:1]
    records = to_records(examples, tiny.tokenizer, cfg)
    for example, record in zip(examples, records):
        assert record["prompt"] == render_prompt(tiny.tokenizer, example.hypotheses, example.map, cfg)
        assert record["prompt"].endswith("<|im_start|>assistant\n")
        assert record["completion"].endswith("<|im_end|>")
        plan = parse_plan(json.loads(record["completion"].removesuffix("<|im_end|>")))
        assert plan == example.plan
    assert records[-1]["completion"] == '{"actions":[]}<|im_end|>'


def test_excluded_splits_leave_training_and_dev(noisy_train):
    data = split_training_data(noisy_train, dev_per_split=3, seed=0, exclude_splits=["egpsr_train"])
    assert {e.split for e in data.train} | {e.split for e in data.dev} == {"gpsr_train"}
    kept = [e for e in noisy_train if e.split == "gpsr_train"]
    assert len(data.train) + len(data.dev) == len(kept)

