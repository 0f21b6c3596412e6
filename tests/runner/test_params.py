"""params.yaml is what DVC would compose from conf/: a stale copy would silently change experiments."""
from hydra import compose, initialize_config_dir
from hydra.core.global_hydra import GlobalHydra
import pytest

from voiceplan.runner.params import compose_params


def test_committed_params_match_conf(root):
    committed = (root / "params.yaml").read_text(encoding="utf-8")
    assert compose_params() == committed, "params.yaml is stale: run `make params` and commit it"


@pytest.mark.parametrize("profile", ["smoke", "quick", "cpu_full", "paper"])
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
