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


def test_the_full_profiles_dev_slice_holds_every_training_split_and_catastrophic_examples(noisy_train, root):
    """issue 19: at least 100 dev commands, from every training split (ALFRED and the operator paraphrases
    included), with catastrophic copies, so early stopping watches a signal, not noise."""
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    GlobalHydra.instance().clear()
    with initialize_config_dir(config_dir=str(root / "conf"), version_base=None):
        cfg = compose("config", overrides=["profile=full"])
    GlobalHydra.instance().clear()
    splits = list(cfg.noise.train_splits) + list(cfg.noise.augment_splits)
    assert {"gpsr_train", "egpsr_train", "alfred_train", "operator_train"} <= set(splits)
    plain = [e for e in noisy_train if not e.id.endswith("#catastrophic")]
    garbled = next(e for e in noisy_train if e.id.endswith("#catastrophic"))
    examples = []
    for split in splits:                         # 60 commands a split, every third with a catastrophic copy
        for i in range(60):
            source = plain[i % len(plain)]
            examples.append(source.model_copy(update={"id": f"{split}-{i}", "split": split}))
            if i % 3 == 0:
                examples.append(garbled.model_copy(update={"id": f"{split}-{i}#catastrophic", "split": split}))
    data = split_training_data(examples, dev_per_split=int(cfg.train.dev.per_split), seed=int(cfg.train.dev.seed),
                               clean_copies=bool(cfg.train.clean_copies))
    assert data.summary["dev_commands"] >= 100
    assert set(data.summary["dev_by_split"]) == set(splits)
    assert data.summary["dev_catastrophic"] > 0


def test_a_file_with_copies_draws_commands_and_holds_out_all_their_copies(noisy_train):
    """The training file of stage training_data holds several copies of a command (`#arena1`, `#phrased`,
    `#spoken`, `#wer0.3`): the dev slice draws among commands, as with one copy each, and takes every copy."""
    plain = [e for e in noisy_train if "#" not in e.id]
    copies = [e.model_copy(update={"id": f"{e.id}{suffix}"}) for e in plain for suffix in ("#arena1", "#arena2#phrased")]
    one = split_training_data(plain, dev_per_split=2, seed=0)
    many = split_training_data([*plain, *copies], dev_per_split=2, seed=0)
    assert many.dev_ids == one.dev_ids and all("#" not in i for i in many.dev_ids)
    assert {base_id(e.id) for e in many.dev} == set(many.dev_ids)
    assert len(many.dev) == 3 * len(one.dev)
    assert not {base_id(e.id) for e in many.train} & set(many.dev_ids)
