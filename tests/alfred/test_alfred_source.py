"""Locating ALFRED: explicit root, $ALFRED_ROOT, download + unpack (served locally), and the errors."""
import functools
import http.server
import socket
import threading
from pathlib import Path

import py7zr
import pytest

from voiceplan.alfred.source import AlfredSourceError, check_root, locate_alfred, locate_layouts

SPLITS = ("train", "valid_seen", "valid_unseen")


def _tree(base: Path) -> Path:
    for split in SPLITS:
        trial = base / split / "pick_and_place_simple-Apple-None-Fridge-1" / "trial_T1"
        trial.mkdir(parents=True)
        (trial / "traj_data.json").write_text("{}", encoding="utf-8")
    return base


def _closed_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_missing_root_names_what_to_do(tmp_path):
    with pytest.raises(AlfredSourceError) as err:
        check_root(tmp_path / "nowhere")
    assert "ALFRED_ROOT" in str(err.value) and "json_2.1.0" in str(err.value)


def test_root_without_splits_is_rejected(tmp_path):
    (tmp_path / "train").mkdir()
    with pytest.raises(AlfredSourceError, match="missing valid_seen, valid_unseen"):
        check_root(tmp_path)


def test_explicit_root_and_env_var(tmp_path, monkeypatch):
    tree = _tree(tmp_path / "json_2.1.0")
    monkeypatch.delenv("ALFRED_ROOT", raising=False)
    assert locate_alfred(tree) == tree
    monkeypatch.setenv("ALFRED_ROOT", str(tree))
    assert locate_alfred(raw_dir=tmp_path / "unused") == tree
    monkeypatch.setenv("ALFRED_ROOT", str(tmp_path / "bad"))
    with pytest.raises(AlfredSourceError):
        locate_alfred()


def test_no_network_gives_clear_error_and_no_partial_file(tmp_path, monkeypatch):
    monkeypatch.delenv("ALFRED_ROOT", raising=False)
    url = f"http://127.0.0.1:{_closed_port()}/json_2.1.0.7z"
    raw = tmp_path / "raw"
    with pytest.raises(AlfredSourceError) as err:
        locate_alfred(raw_dir=raw, url=url, timeout=5)
    message = str(err.value)
    assert "ALFRED_ROOT" in message and url in message and str(raw) in message
    assert not any(raw.rglob("*.part")) and not (raw / "json_2.1.0").exists()


def test_download_and_unpack_from_a_local_server(tmp_path, monkeypatch):
    monkeypatch.delenv("ALFRED_ROOT", raising=False)
    served = tmp_path / "served"
    served.mkdir()
    src = _tree(tmp_path / "src" / "json_2.1.0")
    with py7zr.SevenZipFile(served / "json_2.1.0.7z", "w") as z:
        z.writeall(src, arcname="json_2.1.0")
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(served))
    handler.log_message = lambda *a, **k: None
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        raw = tmp_path / "raw"
        url = f"http://127.0.0.1:{server.server_address[1]}/json_2.1.0.7z"
        tree = locate_alfred(raw_dir=raw, url=url, timeout=10)
    finally:
        server.shutdown()
        thread.join()
    assert tree == raw / "json_2.1.0"
    assert all((tree / s).is_dir() for s in SPLITS)
    assert sorted(p.name for p in raw.iterdir()) == ["json_2.1.0"], "archive and temp folders removed"
    assert locate_alfred(raw_dir=raw, url=url, download_missing=False) == tree  # found again, no download


def test_corrupt_archive_is_a_clear_error(tmp_path, monkeypatch):
    monkeypatch.delenv("ALFRED_ROOT", raising=False)
    raw = tmp_path / "raw"
    raw.mkdir()
    (raw / "json_2.1.0.7z").write_bytes(b"not a 7z archive")
    with pytest.raises(AlfredSourceError, match="delete it to download it again"):
        locate_alfred(raw_dir=raw, url="http://127.0.0.1:9/json_2.1.0.7z")
    assert sorted(p.name for p in raw.iterdir()) == ["json_2.1.0.7z"], "no half-unpacked tree"


def test_layouts_from_argument_env_or_none(tmp_path, monkeypatch):
    monkeypatch.delenv("ALFRED_LAYOUTS", raising=False)
    assert locate_layouts() is None
    (tmp_path / "FloorPlan1-openable.json").write_text("{}", encoding="utf-8")
    assert locate_layouts(tmp_path) == tmp_path
    monkeypatch.setenv("ALFRED_LAYOUTS", str(tmp_path))
    assert locate_layouts() == tmp_path
    with pytest.raises(AlfredSourceError, match="FloorPlan"):
        locate_layouts(tmp_path / "empty")
