"""`make repro`'s pipeline run on the smoke profile, in a throwaway copy of the checkout.

This is the same code path as `make repro` (`voiceplan.runner.parallel`: `dvc repro`, with the LLM's
evaluation points two at a time), only smaller: every stage, each matrix over one
split per arena (conf/profile/smoke.yaml). It also checks that the stage scripts are deterministic (a forced
rerun of each reproduces the same output hashes) and leave no Hydra output folders behind.
"""
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from repo_copy import copy_checkout

pytestmark = [pytest.mark.slow, pytest.mark.xdist_group("repro")]


def _run(args: list[str], cwd: Path, env: dict[str, str]) -> str:
    out = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True)
    assert out.returncode == 0, f"{' '.join(args)} failed:\n{out.stdout[-3000:]}\n{out.stderr[-3000:]}"
    return out.stdout


@pytest.fixture(scope="module")
def smoke_repo(tmp_path_factory, root):
    if not os.environ.get("ALFRED_ROOT"):
        pytest.skip("ALFRED_ROOT not set: the convert_alfred stage needs the json_2.1.0 tree")
    repo = tmp_path_factory.mktemp("smoke") / "repo"
    repo.mkdir()
    copy_checkout(root, repo)
    env = dict(os.environ)
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env['PATH']}"
    env["MLFLOW_TRACKING_URI"] = f"sqlite:///{repo / 'mlflow.db'}"
    env.pop("DVC_ROOT", None)
    _run([sys.executable, "-m", "voiceplan.runner.params", "profile=smoke"], repo, env)
    _run([sys.executable, "-m", "voiceplan.runner.parallel", "--jobs", "2"], repo, env)   # what `make repro` runs
    return repo, env


def test_smoke_repro_produces_every_split(smoke_repo):
    repo, _ = smoke_repo
    counts = yaml.safe_load((repo / "reports/metrics/datasets.json").read_text())
    sizes = yaml.safe_load((repo / "params.yaml").read_text())["profile"]["sizes"]
    for split in ("gpsr_train", "egpsr_train", "gpsr2024_seen", "gpsr2024_unseen"):
        assert counts[split] == sizes[split]
    for split in ("alfred_train", "alfred_valid_seen", "alfred_valid_unseen"):
        assert 0 < counts[split] <= sizes["alfred_max_per_split"]
    assert (repo / "reports/figures/datasets.png").stat().st_size > 0
    assert not (repo / "outputs").exists() and not (repo / ".hydra").exists()


# Every evaluate* matrix runs the one evaluation script (pipeline/evaluate.run) on other inputs: its forced
# rerun is one rule point and one LLM point, not all nine matrices (each point is a process of about 15 s).
EVALUATION_RERUN = ("evaluate_rule_wer", "evaluate_llm_wer")


def test_smoke_repro_is_deterministic(smoke_repo):
    """A forced rerun of every stage script once (one item of a matrix; for the evaluation script, one rule
    and one LLM point) reproduces the same output hashes. Not the whole forced repro: it took about 8 of the
    suite's 20 minutes on 2 cores."""
    repo, env = smoke_repo
    before = yaml.safe_load((repo / "dvc.lock").read_text())
    # the lock also keeps entries of matrix items the committed (quick) params had and smoke's do not
    current = set(_run(["dvc", "stage", "list", "--name-only"], repo, env).split())
    chosen: dict[str, str] = {}
    for name in before["stages"]:
        stage = name.split("@")[0]
        if name in current and (not stage.startswith("evaluate") or stage in EVALUATION_RERUN):
            chosen.setdefault(stage, name)
    assert set(EVALUATION_RERUN) <= set(chosen) and {"generate_commands", "train", "report"} <= set(chosen)
    _run(["dvc", "repro", "--force", "--single-item", *chosen.values()], repo, env)
    after = yaml.safe_load((repo / "dvc.lock").read_text())
    for name in chosen.values():
        assert before["stages"][name].get("outs") == after["stages"][name].get("outs"), f"stage {name} is not deterministic"


def test_smoke_runs_are_tracked(smoke_repo):
    import mlflow

    repo, env = smoke_repo
    client = mlflow.MlflowClient(tracking_uri=env["MLFLOW_TRACKING_URI"])
    exp = client.get_experiment_by_name("voiceplan/generate_commands")
    runs = client.search_runs([exp.experiment_id])
    assert runs and runs[0].data.tags["dvc_experiment"] == "workspace"
    assert "git_revision" in runs[0].data.tags
    assert runs[0].data.metrics["gpsr_train.kept"] > 0


def test_smoke_repro_makes_and_scores_the_operator_splits(smoke_repo):
    repo, _ = smoke_repo
    made = yaml.safe_load((repo / "reports/datasets/operator.json").read_text())
    truth = yaml.safe_load((repo / "reports/metrics/ground_truth.json").read_text())
    assert made["operator_gpsr2018"]["kept"] > 0 and made["operator_robocup2024"]["kept"] > 0
    for split in yaml.safe_load((repo / "params.yaml").read_text())["eval"]["operator_splits"]:
        scored = yaml.safe_load((repo / "reports/metrics/eval/rule-none" / f"{split}-clean.json").read_text())
        assert made[split]["kept"] > 0 and truth[split]["sr"] == 1.0
        assert scored["n"] == made[split]["kept"] and scored["split"] == split
    assert made["operator_train"]["kept"] > 0


def test_smoke_repro_prepares_trains_and_evaluates_the_llm(smoke_repo):
    import json

    repo, _ = smoke_repo
    params = yaml.safe_load((repo / "params.yaml").read_text())
    locked = yaml.safe_load((repo / "dvc.lock").read_text())["stages"]
    assert {"prepare_model", "train"} <= set(locked)
    train = json.loads((repo / "reports/metrics/train.json").read_text())
    assert train["trained"] and train["steps"] == params["train"]["max_steps"] and train["evaluations"] >= 1
    assert 0.0 <= train["best_dev_action_success"] <= 1.0
    adapter = repo / params["train"]["out_dir"]
    # the adapter as it ships (committed in git): peft's config, bf16 weights and the run's record, nothing else
    assert sorted(p.name for p in adapter.iterdir()) == ["adapter_config.json", "adapter_model.safetensors",
                                                          "training.json"]
    from safetensors.torch import load_file
    import torch

    weights = load_file(str(adapter / "adapter_model.safetensors"))
    assert weights and {t.dtype for t in weights.values()} == {torch.bfloat16}
    record = json.loads((adapter / "training.json").read_text())
    assert record["curve"] and record["adapter_dtype"] == "bfloat16"
    assert record["epochs"] == round(record["examples_seen"] / record["train_examples"], 4)
    assert len(record["train_data_sha256"]) == 64 and record["git_revision"] and record["machine"]["cpu_model"]
    assert (repo / "reports/figures/train_curve.png").stat().st_size > 0
    assert (repo / params["train"]["work_dir"]).is_dir()          # resumable state, outside the DVC outs
    sizes = params["profile"]["sizes"]["llm_eval"]
    name = f"llm-{params['adaptation']['name']}"    # the trained default's clean points (evaluate_llm_clean)
    for split in params["eval"]["splits"]:
        assert f"evaluate_llm_clean@{split}" in locked
        metrics = json.loads((repo / params["eval"]["out_dir"] / name / f"{split}-clean.json").read_text())
        assert metrics["n"] == sizes[split] and metrics["wer"] == "clean" and metrics["split"] == split
        assert {"sr", "gc", "ec", "action_success", "empty", "invalid", "sr_or_empty", "by_task_type"} <= set(metrics)
        plans = (repo / params["eval"]["plans_dir"] / name / f"{split}-clean.jsonl").read_text().splitlines()
        assert len(plans) == sizes[split]


def test_smoke_repro_runs_the_llm_matrices_and_the_operator_llm(smoke_repo):
    import json

    repo, _ = smoke_repo
    params = yaml.safe_load((repo / "params.yaml").read_text())
    locked = yaml.safe_load((repo / "dvc.lock").read_text())["stages"]
    evaluation = params["eval"]
    expected = [("evaluate_llm_untrained", a, s, 0.0) for a in evaluation["untrained_adaptations"]
                for s in params["noise"]["eval_splits"]]
    expected += [("evaluate_llm_wer", a, s, w) for a in evaluation["trained_adaptations"]
                 for s in params["noise"]["eval_splits"] for w in params["noise"]["wer_levels"]]
    expected += [("evaluate_llm_ablation", a, s, 0.0) for a in evaluation["ablation_adaptations"]
                 for s in params["noise"]["eval_splits"]]
    for stage, adaptation, split, wer in expected:
        assert f"{stage}@{adaptation}-{split}-{wer}" in locked or f"{stage}@{adaptation}-{split}" in locked
        point = json.loads((repo / evaluation["out_dir"] / f"llm-{adaptation}" / f"{split}-wer_{wer:.1f}.json")
                           .read_text())
        assert point["planner"] == "llm" and point["adaptation"] == adaptation
        assert point["n"] == params["profile"]["sizes"]["llm_point"]
    for split in params["eval"]["operator_splits"]:
        assert f"evaluate_llm_operator@{split}" in locked
        point = repo / evaluation["out_dir"] / f"llm-{params['adaptation']['name']}" / f"{split}-clean.json"
        scored = json.loads(point.read_text())
        assert scored["n"] == params["profile"]["sizes"]["llm_operator"]


TOY_PLANNER = '''"""A toy planner for the test of the recipe in docs/architecture.md: it says hello to every command."""
from typing import Any

from voiceplan.planners.base import PlanResult, plan_each
from voiceplan.plans.schema import Action


class HelloPlanner:
    name = "toy"

    def plan(self, hypotheses, semantic_map=None):
        return PlanResult(actions=[Action(action="say", text="hello")])

    def plan_batch(self, items):
        return plan_each(self, items)


def toy_planner(arena: Any, *, cfg: Any = None, limits: Any = None) -> HelloPlanner:
    return HelloPlanner()
'''

TOY_STAGE = """
  evaluate_toy_wer:
    matrix:
      split: ${noise.eval_splits}
    cmd: >-
      python stages/evaluate.py --from-params eval.planner=toy eval.split=${item.split} eval.wer=0.0
    deps:
      - stages/evaluate.py
      - conf/planner/toy.yaml
      - data/noisy/${item.split}/wer_0.0.jsonl
    params:
      - eval.out_dir
      - eval.plans_dir
      - eval.family_task_types
      - limits
    outs:
      - data/plans/toy-none/${item.split}-wer_0.0.jsonl
    metrics:
      - reports/metrics/eval/toy-none/${item.split}-wer_0.0.json:
          cache: false
"""


def test_a_new_planner_is_a_module_a_conf_entry_and_a_matrix(smoke_repo):
    """The recipe of docs/architecture.md ("A new planner"), followed in the smoke copy: a module with a
    factory, conf/planner/toy.yaml, a dvc.yaml matrix running stages/evaluate.py with eval.planner=toy, and
    `tools/dvc_deps.py --write` for its code deps. No other planner's point goes stale, and the new points
    are planned, scored and identified like every other (last in this module: it edits the copy)."""
    import json

    repo, env = smoke_repo
    (repo / "src/voiceplan/planners/toy.py").write_text(TOY_PLANNER, encoding="utf-8")
    (repo / "conf/planner/toy.yaml").write_text("factory: voiceplan.planners.toy:toy_planner\n", encoding="utf-8")
    dvc_yaml = repo / "dvc.yaml"
    text = dvc_yaml.read_text(encoding="utf-8")
    dvc_yaml.write_text(text.replace("\n  report:\n", TOY_STAGE + "\n  report:\n", 1), encoding="utf-8")
    _run([sys.executable, "tools/dvc_deps.py", "--write"], repo, env)
    deps = yaml.safe_load(dvc_yaml.read_text(encoding="utf-8"))["stages"]["evaluate_toy_wer"]["deps"]
    assert "src/voiceplan/planners/toy.py" in deps and not any("planners/rule" in d or "planners/llm" in d
                                                                 for d in deps)
    stale = json.loads(_run(["dvc", "status", "--json"], repo, env))
    assert stale and all(name.startswith("evaluate_toy_wer@") for name in stale), sorted(stale)
    # the copy's own code (the editable install points at the checkout the suite runs from)
    _run(["dvc", "repro", "evaluate_toy_wer"], repo, {**env, "PYTHONPATH": str(repo / "src")})
    params = yaml.safe_load((repo / "params.yaml").read_text())
    for split in params["noise"]["eval_splits"]:
        point = json.loads((repo / params["eval"]["out_dir"] / "toy-none" / f"{split}-wer_0.0.json").read_text())
        examples = (repo / f"data/noisy/{split}/wer_0.0.jsonl").read_text().splitlines()
        assert (point["planner"], point["model"], point["wer"], point["n"]) == ("toy", "none", 0.0, len(examples))
        assert point["sr"] < 1.0   # saying hello achieves no goal
    after = json.loads(_run(["dvc", "status", "--json"], repo, env))
    assert set(after) <= {"report"}, sorted(after)   # the report reads every point; nothing else changed
