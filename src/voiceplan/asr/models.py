"""Where Whisper weights come from, and proof that they are the ones we pinned.

The hub is unreachable on many machines, so the packaged models ("tiny.en", "base") are CTranslate2
conversions carried by third-party PyPI wheels (models.yaml). Because anyone can upload a wheel, every
file is checked against a recorded sha256 before use. "base" is split over two wheels: its model.bin
is assembled once into a cache directory (atomically, hash checked before it becomes visible).

Resolution order for a model argument: an existing local CTranslate2 directory -> a packaged name ->
a Hugging Face hub id (or faster-whisper size name) fetched by faster-whisper.
"""
from __future__ import annotations

import hashlib
import importlib.metadata
import os
import shutil
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any, Literal

import yaml

from voiceplan.asr.speech import SpeechError, first_line
from voiceplan.io import atomic_path

CACHE_ENV = "VOICEPLAN_CACHE"
_CHUNK = 1 << 20


class ModelError(SpeechError):
    """A Whisper model cannot be found, fetched or trusted (one-line message)."""


@dataclass(frozen=True)
class ResolvedModel:
    """A CTranslate2 Whisper model directory ready for faster-whisper, and how it was found."""

    name: str
    path: Path
    source: Literal["path", "packaged", "hub"]


@lru_cache(maxsize=1)
def packaged_models() -> dict[str, dict[str, Any]]:
    """The registry in models.yaml: model name -> pinned wheels, files, sha256."""
    with resources.files("voiceplan.asr").joinpath("models.yaml").open(encoding="utf-8") as fh:
        return yaml.safe_load(fh)


def default_cache_dir() -> Path:
    """$VOICEPLAN_CACHE, else $XDG_CACHE_HOME/voiceplan, else ~/.cache/voiceplan."""
    if os.environ.get(CACHE_ENV):
        return Path(os.environ[CACHE_ENV]).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base).expanduser() / "voiceplan"


def sha256_of(paths: list[Path]) -> str:
    """sha256 of the concatenation of `paths` (so split files hash like the file they make up)."""
    digest = hashlib.sha256()
    for path in paths:
        with open(path, "rb") as fh:
            while chunk := fh.read(_CHUNK):
                digest.update(chunk)
    return digest.hexdigest()


_VERIFIED: set[tuple[tuple[tuple[str, int, int], ...], str]] = set()


def verify_sha256(paths: list[Path], expected: str, what: str) -> None:
    """Raise ModelError unless the concatenated `paths` hash to `expected`.

    A success is remembered for the process, keyed by the files' paths, sizes and mtimes, so loading
    several recognisers does not rehash the same hundred megabytes.
    """
    key = (tuple((str(p.resolve()), p.stat().st_size, p.stat().st_mtime_ns) for p in paths), expected)
    if key in _VERIFIED:
        return
    actual = sha256_of(paths)
    if actual != expected:
        raise ModelError(
            f"sha256 mismatch for {what}: expected {expected[:16]}…, got {actual[:16]}… "
            f"(the installed wheel is not the pinned upload; reinstall it or remove the file)"
        )
    _VERIFIED.add(key)


def _wheel_file(name: str, spec: dict[str, Any], distribution: str, rel_path: str) -> Path:
    pinned = str(spec["packages"][distribution])
    install = f"pip install --no-deps {distribution}=={pinned}"
    try:
        dist = importlib.metadata.distribution(distribution)
    except importlib.metadata.PackageNotFoundError:
        raise ModelError(f"Whisper {name!r} needs the wheel {distribution}=={pinned}: {install}") from None
    if dist.version != pinned:
        raise ModelError(f"Whisper {name!r} is pinned to {distribution}=={pinned}, found {dist.version}: {install}")
    path = Path(str(dist.locate_file(rel_path)))
    if not path.is_file():
        raise ModelError(f"{distribution}=={pinned} is installed but lacks {rel_path}: {install} --force-reinstall")
    return path


def _sources(name: str, spec: dict[str, Any]) -> dict[str, list[Path]]:
    return {
        fname: [_wheel_file(name, spec, part["distribution"], part["path"]) for part in entry["parts"]]
        for fname, entry in spec["files"].items()
    }


def packaged_model_dir(name: str, cache_dir: str | os.PathLike[str] | None = None) -> Path:
    """Directory of the packaged model `name`, every file verified against models.yaml.

    When each file is a single wheel file and all sit in one wheel directory under their own names,
    that directory is used in place. Otherwise (base: model.bin in two parts) the model is assembled
    into `cache_dir` (default: default_cache_dir())/whisper-<name> once; model.bin is written last, via a temporary file that only
    replaces the target after its hash checked out, so a present model.bin means a complete directory.
    """
    registry = packaged_models()
    if name not in registry:
        raise ModelError(f"unknown packaged Whisper model {name!r} (known: {', '.join(registry)})")
    spec = registry[name]
    sources = _sources(name, spec)
    dirs = {paths[0].parent for paths in sources.values()}
    in_place = all(len(p) == 1 and p[0].name == f for f, p in sources.items()) and len(dirs) == 1
    if in_place:
        for fname, paths in sources.items():
            verify_sha256(paths, spec["files"][fname]["sha256"], f"{name}/{fname}")
        return dirs.pop()

    target = (Path(cache_dir).expanduser() if cache_dir else default_cache_dir()) / f"whisper-{name}"
    order = sorted(sources, key=lambda f: f == "model.bin")  # model.bin last: it marks completeness
    for fname in order:
        expected = spec["files"][fname]["sha256"]
        dest = target / fname
        if dest.is_file():
            try:
                verify_sha256([dest], expected, f"cached {dest}")
                continue
            except ModelError:
                pass  # a stale or damaged cache file: rebuild it from the wheels
        verify_sha256(sources[fname], expected, f"{name}/{fname} from its wheel parts")
        with atomic_path(dest) as tmp:
            with open(tmp, "wb") as out:
                for part in sources[fname]:
                    with open(part, "rb") as src:
                        shutil.copyfileobj(src, out, _CHUNK)
            verify_sha256([tmp], expected, f"assembled {dest}")
            os.chmod(tmp, 0o644)  # a cache others may read, not a private temp file
    return target


def _looks_like_path(model: str) -> bool:
    return model.startswith(("/", "./", "../", "~", ".")) or Path(model).expanduser().exists()


def resolve_model(model: str | os.PathLike[str], cache_dir: str | os.PathLike[str] | None = None) -> ResolvedModel:
    """Turn a model argument into a local CTranslate2 directory (see module docstring for the order)."""
    text = os.fspath(model)
    if not text.strip():
        raise ModelError("no Whisper model given")
    local = Path(text).expanduser()
    if local.is_dir():
        if not (local / "model.bin").is_file():
            raise ModelError(f"{local} is not a CTranslate2 Whisper model directory (no model.bin)")
        return ResolvedModel(name=local.name, path=local, source="path")
    if text in packaged_models():
        return ResolvedModel(name=text, path=packaged_model_dir(text, cache_dir), source="packaged")
    if _looks_like_path(text):
        raise ModelError(f"no Whisper model directory at {local}")
    return ResolvedModel(name=text, path=_download(text), source="hub")


def _download(model_id: str) -> Path:
    from faster_whisper.utils import download_model

    known = ", ".join(packaged_models())
    try:
        return Path(download_model(model_id))
    except Exception as exc:  # hub client errors are many types; all mean "not available here"
        raise ModelError(
            f"Whisper model {model_id!r} is not a local directory, not a packaged model ({known}), "
            f"and could not be fetched from the Hugging Face hub: {first_line(exc)}"
        ) from None
