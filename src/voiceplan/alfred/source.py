"""Finding the ALFRED json_2.1.0 tree: a configured path, $ALFRED_ROOT, or the official archive.

Why three ways: CI and developers point at a local copy; a user's first `make repro` has none and
downloads the official json-only 7z archive into the raw data dir. Every failure says what to do next
instead of raising a bare network or file error.
"""
from __future__ import annotations

import os
import shutil
import tempfile
import urllib.error
import urllib.request
from pathlib import Path

from tqdm import tqdm

ALFRED_URL = "https://ai2-vision-alfred.s3-us-west-2.amazonaws.com/json_2.1.0.7z"
SPLITS: tuple[str, ...] = ("train", "valid_seen", "valid_unseen")
ROOT_ENV = "ALFRED_ROOT"
LAYOUTS_ENV = "ALFRED_LAYOUTS"
TREE = "json_2.1.0"
CHUNK = 1 << 20


class AlfredSourceError(RuntimeError):
    """The ALFRED data cannot be found or fetched; the message says how to provide it."""


def _how_to(raw_dir: Path | None, url: str) -> str:
    target = raw_dir if raw_dir is not None else Path("<raw dir>")
    return (f"set {ROOT_ENV} to a {TREE} folder (holding {', '.join(SPLITS)}), or download {url} yourself "
            f"and unpack it into {target} (giving {target / TREE})")


def check_root(root: str | os.PathLike[str]) -> Path:
    """`root` if it is a json_2.1.0 tree (has train/, valid_seen/, valid_unseen/), else AlfredSourceError."""
    path = Path(root).expanduser()
    if not path.is_dir():
        raise AlfredSourceError(f"ALFRED root {path} does not exist or is not a folder; {_how_to(None, ALFRED_URL)}")
    missing = [s for s in SPLITS if not (path / s).is_dir()]
    if missing:
        raise AlfredSourceError(
            f"ALFRED root {path} is not a {TREE} tree: missing {', '.join(missing)}; {_how_to(None, ALFRED_URL)}")
    return path


def _find_tree(base: Path) -> Path | None:
    for candidate in (base / TREE, base):
        if candidate.is_dir() and all((candidate / s).is_dir() for s in SPLITS):
            return candidate
    return None


def download(url: str, dest: Path, timeout: float = 60.0) -> Path:
    """Stream `url` to `dest` with a progress bar; written to `dest.part` and renamed when complete."""
    dest.parent.mkdir(parents=True, exist_ok=True)
    part = dest.with_name(dest.name + ".part")
    try:
        with urllib.request.urlopen(url, timeout=timeout) as response, open(part, "wb") as fh:
            total = int(response.headers.get("Content-Length") or 0) or None
            with tqdm(total=total, unit="B", unit_scale=True, unit_divisor=1024, desc=f"download {dest.name}") as bar:
                while chunk := response.read(CHUNK):
                    fh.write(chunk)
                    bar.update(len(chunk))
        if total is not None and part.stat().st_size != total:
            raise AlfredSourceError(f"download of {url} stopped at {part.stat().st_size} of {total} bytes")
        os.replace(part, dest)
    except (urllib.error.URLError, OSError, ValueError) as exc:
        raise AlfredSourceError(f"cannot download {url} ({exc}); {_how_to(dest.parent, url)}") from exc
    finally:
        part.unlink(missing_ok=True)
    return dest


def unpack(archive: Path, raw_dir: Path) -> Path:
    """Extract the 7z into a temporary folder inside `raw_dir`, then move the json_2.1.0 tree into place
    in one rename, so an interrupted extraction never looks like a complete tree."""
    import py7zr

    raw_dir.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix=".alfred-unpack-", dir=raw_dir) as tmp:
        try:
            with py7zr.SevenZipFile(archive, mode="r") as z:
                z.extractall(path=tmp)
        except (py7zr.exceptions.ArchiveError, py7zr.exceptions.PasswordRequired,
                py7zr.exceptions.AbsolutePathError, OSError, EOFError) as exc:
            raise AlfredSourceError(f"cannot unpack {archive} ({exc}): delete it to download it again, or "
                                    f"{_how_to(raw_dir, ALFRED_URL)}") from exc
        tree = _find_tree(Path(tmp))
        if tree is None:
            raise AlfredSourceError(f"{archive} holds no {TREE} tree with {', '.join(SPLITS)}")
        target = raw_dir / TREE
        if target.exists():
            shutil.rmtree(target)
        os.replace(tree, target)
    return target


def locate_alfred(root: str | os.PathLike[str] | None = None, raw_dir: str | os.PathLike[str] | None = None,
                  url: str = ALFRED_URL, download_missing: bool = True, timeout: float = 60.0) -> Path:
    """The json_2.1.0 folder: `root` when given, else $ALFRED_ROOT, else `raw_dir/json_2.1.0` (downloaded
    and unpacked there first when missing and `download_missing`)."""
    if root is not None:
        return check_root(root)
    if os.environ.get(ROOT_ENV):
        return check_root(os.environ[ROOT_ENV])
    if raw_dir is None:
        raise AlfredSourceError(f"no ALFRED data configured; {_how_to(None, url)}")
    raw = Path(raw_dir)
    found = _find_tree(raw)
    if found is not None:
        return found
    if not download_missing:
        raise AlfredSourceError(f"no {TREE} tree in {raw}; {_how_to(raw, url)}")
    archive = raw / Path(url.split("?")[0]).name
    if not archive.is_file():
        download(url, archive, timeout=timeout)
    tree = unpack(archive, raw)
    archive.unlink(missing_ok=True)
    return tree


def locate_layouts(layouts_dir: str | os.PathLike[str] | None = None) -> Path | None:
    """ALFRED's gen/layouts folder: `layouts_dir` when given, else $ALFRED_LAYOUTS, else None (receptacles
    then come from the trajectories alone)."""
    value = layouts_dir if layouts_dir is not None else os.environ.get(LAYOUTS_ENV) or None
    if value is None:
        return None
    path = Path(value).expanduser()
    if not path.is_dir() or not any(path.glob("FloorPlan*-openable.json")):
        raise AlfredSourceError(f"ALFRED layouts folder {path} has no FloorPlan*-openable.json files; point "
                                f"data.alfred.layouts (or ${LAYOUTS_ENV}) at ALFRED's gen/layouts, or set it to null")
    return path
