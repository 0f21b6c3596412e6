"""params.yaml is what DVC would compose from conf/: a stale copy would silently change experiments."""
from hydra import compose, initialize_config_dir
from hydra.core.global_hydra import GlobalHydra
import pytest

from voiceplan.runner.params import compose_params


def test_committed_params_match_conf(root):
    committed = (root / "params.yaml").read_text(encoding="utf-8")
    assert compose_params() == committed, "params.yaml is stale: run `make params` and commit it"


@pytest.mark.parametrize("profile", ["smoke", "quick", "cpu_full", "full", "paper"])
def test_every_profile_composes(root, profile):
    GlobalHydra.instance().clear()
    with initialize_config_dir(str(root / "conf"), version_base=None):
        cfg = compose("config", overrides=[f"profile={profile}"])
    assert cfg.profile.name == profile
    assert cfg.data.commands.splits.gpsr_train.size == cfg.profile.sizes.gpsr_train
    assert cfg.arenas.seen.name == "gpsr2018" and cfg.arenas.unseen.name == "robocup2024"
    GlobalHydra.instance().clear()


def test_cpu_full_shares_quick_data_and_prompt(root):
    """cpu_full is quick with a longer training budget: the same data (so its data stages come from the DVC
    cache), the same prompt, its own checkpoints (never resuming quick's run)."""
    GlobalHydra.instance().clear()
    with initialize_config_dir(str(root / "conf"), version_base=None):
        quick = compose("config", overrides=["profile=quick"])
        full = compose("config", overrides=["profile=cpu_full"])
    GlobalHydra.instance().clear()
    for group in ("data", "noise", "prompt", "splits", "model"):
        assert full[group] == quick[group], group
    assert full.train.budget_minutes > 4 * quick.train.budget_minutes and full.train.clean_copies
    assert full.train.learning_rate == quick.train.learning_rate
    assert full.train.work_dir != quick.train.work_dir


def test_dvc_stage_params_exist_in_params(root):
    import yaml

    params = yaml.safe_load((root / "params.yaml").read_text())
    stages = yaml.safe_load((root / "dvc.yaml").read_text())["stages"]
    for name, stage in stages.items():
        for key in stage.get("params", []):
            node = params
            for part in key.split("."):
                assert part in node, f"stage {name} tracks missing param {key}"
                node = node[part]


def test_profile_full_evaluates_at_full_size(root):
    """Profile full (the recipe of the default adapter, issue 19) scores it on samples that can tell: every clean
    command of gpsr2024 and ALFRED's validation splits, at least 100 per split at every WER level and for every
    adaptation, every operator command and 100 spoken commands; its WER sweep is the default adaptation's."""
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra
    from omegaconf import OmegaConf

    GlobalHydra.instance().clear()
    with initialize_config_dir(str(root / "conf"), version_base=None):
        params = OmegaConf.to_container(compose("config", overrides=["profile=full"]), resolve=True)
    GlobalHydra.instance().clear()
    assert params["profile"]["name"] == "full" and params["train"]["budget_minutes"] is None
    evaluation, sizes = params["eval"], params["profile"]["sizes"]
    assert params["adaptation"]["name"] in evaluation["trained_adaptations"]     # Fig. 4's sweep is the default's
    assert evaluation["llm_sample"]["wer"] >= 100 and evaluation["llm_sample"]["operator"] is None
    for split in ("gpsr2024_seen", "gpsr2024_unseen", "alfred_valid_seen", "alfred_valid_unseen"):
        assert evaluation["llm_sample"]["clean"][split] is None, split       # null: all
    assert all(n is None or n >= 100 for n in evaluation["llm_sample"]["clean"].values())
    assert sizes["spoken_per_split"] >= 100
    rows = set(params["report"]["adaptations"])
    measured = (set(evaluation["untrained_adaptations"]) | set(evaluation["trained_adaptations"])
                | set(evaluation["ablation_adaptations"]))
    assert rows == measured, "every Fig. 5 row is measured by a matrix, and every measured adaptation drawn"


def test_default_profile_is_the_shipped_adapters(root):
    """`make repro` runs params.yaml: the default is profile full (issue 19), which trains by epochs with early
    stopping, not by a wall clock, and whose adapter directory git tracks (the .gitignore exception), so a fresh
    clone evaluates the shipped adapter instead of retraining."""
    import subprocess

    import yaml

    params = yaml.safe_load((root / "params.yaml").read_text())
    assert params["profile"]["name"] == "full"
    assert params["train"]["budget_minutes"] is None and params["train"]["patience"] > 0
    adapter = params["train"]["out_dir"]
    ignored = subprocess.run(["git", "check-ignore", "-q", f"{adapter}/adapter_model.safetensors"], cwd=root)
    assert ignored.returncode == 1, f"{adapter} must not be git-ignored: the adapter ships in git"
