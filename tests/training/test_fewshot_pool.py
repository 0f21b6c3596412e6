"""The few-shot pool is the training set (never the dev slice, a catastrophic copy or an eval split), and the
pipeline and CLI factories build the retrieving planner from the `fewshot` adaptations."""
from __future__ import annotations

import re

import pytest
from jsonschema import Draft202012Validator

from voiceplan.io import write_jsonl
from voiceplan.llm.fewshot import training_shots
from voiceplan.training.data import CATASTROPHIC_SUFFIX, load_training_data

_SPACE = re.compile(r"\s+")


@pytest.fixture(scope="module")
def train_file(noisy_train, tmp_path_factory):
    path = tmp_path_factory.mktemp("noisy") / "train.jsonl"
    write_jsonl(path, (e.to_record() for e in noisy_train))
    return path


def norm(text: str) -> str:
    return _SPACE.sub(" ", text).strip().casefold()


def test_pool_is_the_training_set_without_dev_or_catastrophic_copies(train_file, noisy_train):
    shots = training_shots(train_file, dev_per_split=3, seed=0)
    data = load_training_data(train_file, dev_per_split=3, seed=0)
    trained = {norm(e.command) for e in data.train if not e.id.endswith(CATASTROPHIC_SUFFIX)}
    assert {norm(s.command) for s in shots} == trained and shots
    dev_commands = {norm(e.command) for e in data.dev}
    assert not {norm(s.command) for s in shots} & (dev_commands - trained)
    assert all(not s.plan.is_empty for s in shots)
    assert {e.split for e in noisy_train} == {"gpsr_train", "egpsr_train"}     # nothing else to draw from
    with pytest.raises(FileNotFoundError, match="inject_noise"):
        training_shots(train_file.parent / "missing.jsonl", dev_per_split=3, seed=0)


def _cfg(root, adaptation: str, train_file):
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    GlobalHydra.instance().clear()
    with initialize_config_dir(str(root / "conf"), version_base=None):
        cfg = compose("config", overrides=["profile=smoke", "model=tiny_random", f"adaptation={adaptation}",
                                           f"train.data={train_file}", "train.dev.per_split=3",
                                           "decoding.max_new_tokens=24"])
    GlobalHydra.instance().clear()
    return cfg


def test_pipeline_builds_a_retrieving_planner_for_fewshot_gcd(root, train_file, tiny, noisy_train):
    from voiceplan.llm.grammar import plan_schema
    from voiceplan.arenas.model import load_arena
    from voiceplan.planners.llm.spec import LLMPlannerSpec

    def llm_planner(cfg, key, loaded):   # as every evaluation point builds it, on an already loaded model
        return LLMPlannerSpec.from_cfg(cfg).build(load_arena(cfg.arenas[key]), loaded)

    cfg = _cfg(root, "fewshot_gcd", train_file)
    planner = llm_planner(cfg, "seen", tiny)
    assert planner.gcd and planner.shots == 3 and planner.retriever is not None
    assert {s.command for s in planner.retriever.shots} == \
        {s.command for s in training_shots(train_file, dev_per_split=3, seed=int(cfg.train.dev.seed))}
    example = noisy_train[0]
    results = planner.plan_batch([(example.hypotheses, example.map), (["¿¿ 🤖"], example.map)])
    validator = Draft202012Validator(plan_schema(planner.arena))
    for result in results:
        assert validator.is_valid({"actions": [a.to_dict() for a in result.actions]}) if result.actions \
            else result.reason
    assert llm_planner(_cfg(root, "gcd", train_file), "seen", tiny).retriever is None
    with pytest.raises(FileNotFoundError, match="inject_noise"):
        llm_planner(_cfg(root, "fewshot", train_file.parent / "missing.jsonl"), "seen", tiny)


def test_cli_factory_builds_the_retriever_too(root, train_file, tiny_model_cfg):
    from voiceplan.arenas.model import load_arena
    from voiceplan.planners.llm.factory import llm_planner

    cfg = _cfg(root, "lora_gcd", train_file)       # the CLI names its own
    planner = llm_planner(load_arena("gpsr2018"), model=tiny_model_cfg["checkpoint"], adaptation="fewshot", cfg=cfg)
    assert not planner.gcd and planner.shots == 3 and len(planner.retriever) > 0
    assert [s.command for s in planner.examples_for(["go to the kitchen"])] == \
        [s.command for s in planner.retriever.nearest("go to the kitchen", 3)]
    assert planner.plan(["go to the kitchen"], None).invalid        # untrained, unconstrained: no plan parses
