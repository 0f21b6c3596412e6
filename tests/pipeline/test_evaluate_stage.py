"""The `evaluate` stage: one evaluation point per run, swept by Hydra's launchers and by dvc.yaml's matrix."""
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


def test_dvc_matrix_has_one_stage_per_point(root):
    """dvc.yaml's evaluate matrix expands over params.yaml's noise.eval_splits x noise.wer_levels."""
    params = yaml.safe_load((root / "params.yaml").read_text())
    listed = subprocess.run([sys.executable, "-m", "dvc", "stage", "list", "--name-only"], cwd=root,
                            capture_output=True, text=True, check=True).stdout.split()
    expected = {f"evaluate@rule-none-{split}-{level}" for split in params["noise"]["eval_splits"]
                for level in params["noise"]["wer_levels"]}
    assert expected == {name for name in listed if name.startswith("evaluate@")}


def test_the_llm_matrices_expand_over_their_params(root):
    params = yaml.safe_load((root / "params.yaml").read_text())
    listed = set(subprocess.run([sys.executable, "-m", "dvc", "stage", "list", "--name-only"], cwd=root,
                                capture_output=True, text=True, check=True).stdout.split())
    ev, noise = params["eval"], params["noise"]
    assert {f"evaluate_untrained@{a}-{s}" for a in ev["untrained_adaptations"] for s in noise["eval_splits"]} \
        == {n for n in listed if n.startswith("evaluate_untrained@")}
    assert {f"evaluate_trained@{a}-{s}-{w}" for a in ev["trained_adaptations"] for s in noise["eval_splits"]
            for w in noise["wer_levels"]} == {n for n in listed if n.startswith("evaluate_trained@")}
    assert {f"evaluate_spoken@{a}-{s}" for a in ev["spoken_adaptations"] for s in noise["spoken"]["splits"]} \
        == {n for n in listed if n.startswith("evaluate_spoken@")}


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
    assert not measured.points          # not mistaken for a WER level
