"""voiceplan.paths: one way to find the checkout, its conf/ and its tracking store."""
from __future__ import annotations

from pathlib import Path

import pytest

from voiceplan.paths import conf_dir, project_root, tracking_root


def checkout(tmp_path: Path) -> Path:
    (tmp_path / "conf").mkdir()
    (tmp_path / "dvc.yaml").write_text("stages: {}\n", encoding="utf-8")
    (tmp_path / "deep" / "er").mkdir(parents=True)
    return tmp_path.resolve()


def test_root_is_the_checkout_above_the_cwd(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    root = checkout(tmp_path)
    monkeypatch.chdir(root / "deep" / "er")
    monkeypatch.delenv("DVC_ROOT", raising=False)
    monkeypatch.delenv("VOICEPLAN_CONF", raising=False)
    assert project_root() == root and conf_dir() == root / "conf" and tracking_root() == root


def test_overrides(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    root = checkout(tmp_path)
    monkeypatch.chdir(root)
    monkeypatch.setenv("DVC_ROOT", "/somewhere/else")  # a queued experiment's parent repository
    monkeypatch.setenv("VOICEPLAN_CONF", str(root / "other"))
    assert tracking_root() == Path("/somewhere/else") and project_root() == root
    assert conf_dir() == root / "other"


def test_outside_a_checkout_conf_is_this_installs(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, root) -> None:
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("VOICEPLAN_CONF", raising=False)
    assert project_root() == tmp_path.resolve()  # no checkout above: the cwd
    assert conf_dir() == root / "conf"
