"""The `evaluate` stage, the one code that plans and scores: one evaluation point per run (clean, operator,
WER level or spoken; rule parser or LLM), swept by Hydra's launchers and by dvc.yaml's matrices."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

LEVELS = (0.0, 0.1)


@pytest.fixture(scope="module")
def tiny_data(tmp_path_factory, root):
    """gpsr2024_seen (smoke size) and its noisy copies at LEVELS, made by the project's own generators."""
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra
    from omegaconf import OmegaConf

    from voiceplan.asr.noise import NoiseModel
    from voiceplan.io import write_jsonl
    from voiceplan.pipeline import generate_commands
    from voiceplan.datasets.splits import dataset_path, load_examples, noisy_path

    base = tmp_path_factory.mktemp("evaldata")
    GlobalHydra.instance().clear()
    with initialize_config_dir(str(root / "conf"), version_base=None):
        cfg = compose("config", overrides=["profile=smoke", f"paths.data={base}", f"paths.reports={base}/reports",
                                           f"tracking.uri=sqlite:///{base}/generate.db"])
    GlobalHydra.instance().clear()
    generate_commands.run(cfg)
    clean = load_examples(dataset_path(cfg, "gpsr2024_seen"))
    model = NoiseModel(seed=0, n_hypotheses=4, **OmegaConf.to_container(cfg.noise.model, resolve=True))
    for level in LEVELS:
        write_jsonl(noisy_path(cfg, "gpsr2024_seen", level), (e.to_record() for e in model.noisy_copy(clean, level, 0)))
    return base


def _points(uri: str):
    import mlflow

    mlflow.set_tracking_uri(uri)
    exp = mlflow.get_experiment_by_name("voiceplan/evaluation")
    return mlflow.search_runs([exp.experiment_id], output_format="list")


@pytest.mark.parametrize("launcher", ["submitit_local", "joblib"])
def test_hydra_multirun_logs_nested_points(tiny_data, root, tmp_path, launcher):
    uri = f"sqlite:///{tmp_path / 'mlflow.db'}"
    args = [sys.executable, "stages/evaluate.py", "-m", f"hydra/launcher={launcher}",
            "eval.wer=" + ",".join(str(level) for level in LEVELS), "eval.split=gpsr2024_seen", "eval.planner=rule",
            "profile=smoke", f"paths.data={tiny_data}", f"paths.reports={tmp_path}/reports",
            f"eval.plans_dir={tmp_path}/plans", f"tracking.uri={uri}", f"hydra.sweep.dir={tmp_path}/multirun"]
    if launcher == "submitit_local":
        args.append("hydra.launcher.timeout_min=2")
    env = {**os.environ, "PYTHONPATH": str(root / "src")}
    env.pop("MLFLOW_TRACKING_URI", None)
    out = subprocess.run(args, cwd=root, env=env, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-3000:]
    runs = _points(uri)
    parents = [r for r in runs if r.data.tags.get("sweep") == "hydra"]
    assert len(parents) == 1
    assert parents[0].data.tags["launcher"] == {"submitit_local": "LocalLauncher", "joblib": "JoblibLauncher"}[launcher]
    points = sorted((r for r in runs if r.data.tags.get("mlflow.parentRunId") == parents[0].info.run_id),
                    key=lambda r: float(r.data.params["wer"]))
    assert [float(p.data.params["wer"]) for p in points] == list(LEVELS)
    for point in points:
        assert point.info.status == "FINISHED"
        assert point.data.params["planner"] == "rule" and point.data.params["split"] == "gpsr2024_seen"
        assert int(point.data.params["sample_size"]) == 15
        assert 0.0 <= point.data.metrics["sr"] <= 1.0 and point.data.metrics["n"] == 15
    assert points[0].data.metrics["sr"] == 1.0  # the rule parser plans every clean generated command
    for level in LEVELS:
        saved = json.loads((tmp_path / "reports" / "metrics" / "eval" / "rule-none"
                            / f"gpsr2024_seen-wer_{level:.1f}.json").read_text())
        assert saved["wer"] == level and saved["sample_size"] == 15
        assert (tmp_path / "plans" / "rule-none" / f"gpsr2024_seen-wer_{level:.1f}.jsonl").exists()


def _listed(root: Path) -> set[str]:
    return set(subprocess.run([sys.executable, "-m", "dvc", "stage", "list", "--name-only"], cwd=root,
                              capture_output=True, text=True, check=True).stdout.split())


def _matrix(listed: set[str], stage: str) -> set[str]:
    return {name for name in listed if name.startswith(f"{stage}@")}


def test_the_rule_matrices_expand_over_their_params(root):
    """The rule parser's points: the WER sweep, the clean splits, the operator splits and the spoken sample;
    no stage but these matrices' script plans (the old evaluate_baseline and plan_eval are gone)."""
    params = yaml.safe_load((root / "params.yaml").read_text())
    listed = _listed(root)
    ev, noise = params["eval"], params["noise"]
    assert _matrix(listed, "evaluate_rule_wer") == {f"evaluate_rule_wer@{split}-{level}"
                                                    for split in noise["eval_splits"] for level in noise["wer_levels"]}
    assert _matrix(listed, "evaluate_rule_clean") == {f"evaluate_rule_clean@{s}" for s in ev["splits"]}
    assert _matrix(listed, "evaluate_rule_operator") == {f"evaluate_rule_operator@{s}" for s in ev["operator_splits"]}
    assert _matrix(listed, "evaluate_rule_spoken") == {f"evaluate_rule_spoken@{s}" for s in noise["spoken"]["splits"]}
    assert not listed & {"evaluate_baseline", "plan_eval"}
    stages = yaml.safe_load((root / "dvc.yaml").read_text())["stages"]
    planning = {name for name, stage in stages.items() if "stages/evaluate.py" not in stage["cmd"]
                and any(d.startswith("src/voiceplan/planners") for d in stage["deps"])}
    # train's dev evaluation and asr_study's recogniser variants plan through voiceplan.evaluation.run
    assert planning <= {"train", "asr_study"}


def test_the_llm_matrices_expand_over_their_params(root):
    params = yaml.safe_load((root / "params.yaml").read_text())
    listed = _listed(root)
    ev, noise = params["eval"], params["noise"]
    assert {f"evaluate_llm_untrained@{a}-{s}" for a in ev["untrained_adaptations"] for s in noise["eval_splits"]} \
        == {n for n in listed if n.startswith("evaluate_llm_untrained@")}
    assert {f"evaluate_llm_wer@{a}-{s}-{w}" for a in ev["trained_adaptations"] for s in noise["eval_splits"]
            for w in noise["wer_levels"]} == {n for n in listed if n.startswith("evaluate_llm_wer@")}
    assert {f"evaluate_llm_spoken@{a}-{s}" for a in ev["spoken_adaptations"] for s in noise["spoken"]["splits"]} \
        == {n for n in listed if n.startswith("evaluate_llm_spoken@")}
    assert _matrix(listed, "evaluate_llm_clean") == {f"evaluate_llm_clean@{s}" for s in ev["splits"]}
    assert _matrix(listed, "evaluate_llm_operator") == {f"evaluate_llm_operator@{s}"
                                                            for s in ev["operator_splits"]}


def test_a_spoken_point_is_its_own_file_and_the_report_reads_it(tiny_data, root, tmp_path):
    """`eval.spoken=true` scores the spoken sample (what stage `spoken` writes) as `<split>-spoken`."""
    from voiceplan.datasets.splits import load_examples
    from voiceplan.io import write_jsonl
    from voiceplan.reporting.measured import Measured

    clean = load_examples(tiny_data / "commands" / "gpsr2024_seen.jsonl")[:4]
    spoken = [e.model_copy(update={"hypotheses": [e.command] * 4}) for e in clean]
    write_jsonl(tmp_path / "data" / "spoken" / "gpsr2024_seen.jsonl", (e.to_record() for e in spoken))
    uri = f"sqlite:///{tmp_path / 'mlflow.db'}"
    env = {**os.environ, "PYTHONPATH": str(root / "src")}
    env.pop("MLFLOW_TRACKING_URI", None)
    out = subprocess.run([sys.executable, "stages/evaluate.py", "eval.planner=rule", "eval.split=gpsr2024_seen",
                          "eval.spoken=true", "eval.wer=null", "profile=smoke", f"paths.data={tiny_data}",
                          f"noise.spoken.out_dir={tmp_path}/data/spoken", f"paths.reports={tmp_path}/reports",
                          f"eval.plans_dir={tmp_path}/plans", f"tracking.uri={uri}"],
                         cwd=root, env=env, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-3000:]
    saved = json.loads((tmp_path / "reports/metrics/eval/rule-none/gpsr2024_seen-spoken.json").read_text())
    assert saved["wer"] == "spoken" and saved["n"] == 4 and saved["sr"] == 1.0
    measured = Measured.load(tmp_path / "reports" / "metrics")
    assert measured.spoken("rule", "none", "gpsr2024_seen")["n"] == 4
    assert measured.levels("rule", "none", "gpsr2024_seen") == []   # not mistaken for a WER level


def _point_cfg(root: Path, data: Path, tmp_path: Path, overrides: list[str]):
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    GlobalHydra.instance().clear()
    with initialize_config_dir(str(root / "conf"), version_base=None):
        cfg = compose("config", overrides=["profile=smoke", f"paths.data={data}", f"paths.reports={tmp_path}/reports",
                                           f"eval.plans_dir={tmp_path}/plans",
                                           f"tracking.uri=sqlite:///{tmp_path}/mlflow.db", *overrides])
    GlobalHydra.instance().clear()
    return cfg


def _operator_split(tiny_data: Path, tmp_path: Path) -> Path:
    """A small operator split beside the smoke data: generated commands of two families, one file."""
    import shutil

    from voiceplan.datasets.splits import load_examples
    from voiceplan.io import write_jsonl

    data = tmp_path / "data"
    shutil.copytree(tiny_data / "commands", data / "commands")
    clean = load_examples(tiny_data / "commands" / "gpsr2024_seen.jsonl")[:6]
    mixed = [e.model_copy(update={"split": "operator_gpsr2018", "source": "egpsr" if i % 2 else e.source})
             for i, e in enumerate(clean)]
    write_jsonl(data / "operator" / "operator_gpsr2018.jsonl", (e.to_record() for e in mixed))
    return data


def test_an_operator_point_is_a_clean_point_with_family_task_types(tiny_data, root, tmp_path):
    """What evaluate_rule_operator planned by itself: the split's file, task types named family/task, by source."""
    from voiceplan.pipeline import evaluate

    data = _operator_split(tiny_data, tmp_path)
    cfg = _point_cfg(root, data, tmp_path, ["eval.planner=rule", "eval.split=operator_gpsr2018", "eval.wer=null"])
    result = evaluate.run(cfg)
    saved = json.loads((tmp_path / "reports/metrics/eval/rule-none/operator_gpsr2018-clean.json").read_text())
    assert saved == result and saved["wer"] == "clean" and saved["n"] == saved["sample_size"] == 6
    assert all(task.split("/")[0] in ("gpsr2024", "egpsr") for task in saved["by_task_type"])
    assert set(saved["by_source"]) == {"gpsr2024", "egpsr"}
    assert sum(m["n"] for m in saved["by_source"].values()) == 6


@pytest.fixture(scope="module")
def tiny_random_checkpoint(tmp_path_factory) -> Path:
    """The tiny random Llama (conf/model/tiny_random), built as stage prepare_model builds it."""
    from omegaconf import OmegaConf

    from voiceplan.llm.models import build_checkpoint

    model = OmegaConf.to_container(OmegaConf.load(Path(__file__).parents[2] / "conf/model/tiny_random.yaml"),
                                   resolve=True)
    checkpoint = tmp_path_factory.mktemp("models") / model["name"]
    build_checkpoint(model, str(checkpoint))
    return checkpoint


def test_an_llm_clean_point_scores_what_plan_eval_scored(tiny_data, root, tmp_path, tiny_random_checkpoint):
    """The LLM's clean point (formerly stage plan_eval) plans the same seeded sample with the same planner
    and scores it the same: the metrics equal planning them directly (tiny random model, GCD)."""
    from voiceplan.datasets.splits import dataset_path, load_examples, sample_examples
    from voiceplan.evaluation.run import evaluate_planner
    from voiceplan.pipeline import evaluate
    from voiceplan.datasets.splits import split_arena
    from voiceplan.planners.registry import get_planner
    from voiceplan.reporting.reported import summary

    cfg = _point_cfg(root, tiny_data, tmp_path, ["model=tiny_random", f"model.checkpoint={tiny_random_checkpoint}",
                                                 "adaptation=gcd", "eval.planner=llm", "eval.adaptation=gcd",
                                                 "eval.split=gpsr2024_seen", "eval.wer=null", "decoding.dtype=fp32"])
    result = evaluate.run(cfg)
    sample = sample_examples(load_examples(dataset_path(cfg, "gpsr2024_seen")), 3, int(cfg.seed), "gpsr2024_seen")
    planner = get_planner("llm", split_arena(cfg, "gpsr2024_seen"), cfg=cfg)
    _, direct = evaluate_planner(planner, sample, progress=False)
    assert result["n"] == 3 == int(cfg.eval.llm_sample.clean.gpsr2024_seen)
    assert summary(result) == summary(direct["overall"])
    assert (result["planner"], result["adaptation"], result["wer"], result["model"]) == \
        ("llm", "gcd", "clean", "tiny-random-llama")
    assert result["compute_dtype"] == "float32"
