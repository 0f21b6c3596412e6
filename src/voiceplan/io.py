"""Atomic file output: a file appears at its final name complete, or not at all; never half-written.

Every output goes to a hidden temporary file beside the target (`.<name>.vp<pid>.<random>.tmp`) and is
renamed over the target in one step. Run by hand, a killed stage therefore leaves the previous outputs.
Under DVC it does not: `dvc repro` deletes a stage's outputs before running it (no stage sets
`persist: true`, see dvc.yaml), so a kill leaves them missing; `dvc status` reports that, and `dvc repro`
restores them from the run cache or reruns the stage deterministically. A kill can leave the hidden temp
file behind (SIGKILL runs no cleanup); `remove_stale_temps` deletes those whose writer is gone, and the
stage runner calls it when a stage starts, so `dvc checkout` does not stop on an unknown file. SIGTERM
(`timeout`, `kill`) does run the cleanup inside `terminate_as_exit`, which the `voiceplan` CLI enters, and a
command cleans its own output's stale temp files before writing it (`remove_stale_temps_of`).

Targets are resolved first: a symlink is written through (its target is replaced), a directory or a
non-regular file (device, FIFO) is refused with a clear error, and `-` means standard output. One
exception: a symlink to a read-only file is replaced itself, as before: that is how DVC links outputs to
its cache (cache.type symlink; DVC keeps cache files read-only), and writing through would corrupt the cache.
"""
from __future__ import annotations

import errno
import glob
import io
import json
import os
import re
import stat
import sys
import tempfile
import time
from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any, TextIO

STDIO = "-"
# what tempfile.mkstemp in atomic_path makes: .<name>.vp<pid>.<8 random chars>.tmp (older: no vp<pid>)
_TEMP = re.compile(r"^\.(?P<name>.+?)\.(?:vp(?P<pid>\d+)\.)?[a-z0-9_]{8}\.tmp$")
STALE_TEMP_AGE_S = 24 * 3600  # a temp file this old is stale even if its pid was reused


class OutputError(ValueError):
    """An output path that cannot be written as asked (a directory, a device, ...): the user's to fix."""


def output_target(path: str | os.PathLike[str]) -> Path:
    """The regular file that writing to `path` replaces: symlinks resolved; directories and devices refused."""
    try:
        mode = os.stat(path).st_mode  # through symlinks: /dev/stdout may lead to a pipe with no usable path
    except FileNotFoundError:
        return Path(os.path.realpath(path))  # a new file (or a dangling link's target)
    except NotADirectoryError:
        raise OutputError(f"cannot write {os.fspath(path)}: a parent of it is a regular file, not a folder") from None
    if stat.S_ISDIR(mode):
        raise OutputError(f"cannot write {os.fspath(path)}: it is a directory")
    if not stat.S_ISREG(mode):
        raise OutputError(f"cannot write {os.fspath(path)}: not a regular file (use - for standard output)")
    if os.path.islink(path) and not mode & 0o222:  # e.g. a DVC cache link: replace the link, not the cache
        return Path(os.path.realpath(Path(path).parent)) / Path(path).name
    return Path(os.path.realpath(path))


@contextmanager
def atomic_path(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary path beside `path`'s target; on success it replaces the target in one rename."""
    target = output_target(path)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
    except (FileExistsError, NotADirectoryError):
        raise OutputError(f"cannot write {os.fspath(path)}: a parent of it is a regular file, not a folder") from None
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.vp{os.getpid()}.", suffix=".tmp", dir=target.parent)
    os.close(fd)
    tmp_path = Path(tmp)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp_path, 0o666 & ~umask)  # mkstemp makes 0600; outputs get the usual permissions
    try:
        yield tmp_path
        os.replace(tmp_path, target)
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


def pid_alive(pid: int) -> bool:
    """Whether process `pid` exists on this host (a process we may not signal still exists)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _stale(candidate: Path, now: float) -> bool:
    """Whether `candidate` is a temp file `atomic_path` left behind: its writer's pid is gone (or it has none:
    written before pids were recorded), or it is older than a day; a live writer's file is not stale."""
    match = _TEMP.match(candidate.name)
    if not match or not candidate.is_file():
        return False
    pid = match.group("pid")
    try:
        old = now - candidate.stat().st_mtime > STALE_TEMP_AGE_S
    except FileNotFoundError:
        return False
    return pid is None or old or (int(pid) != os.getpid() and not pid_alive(int(pid)))


def remove_stale_temps(*folders: str | os.PathLike[str]) -> list[Path]:
    """Delete the hidden temp files `atomic_path` left under `folders` when its process was killed.

    A temp file is stale when the pid in its name is gone (or it has none: written before pids were
    recorded) or it is older than a day; files of a live writer are kept. Returns what was removed.
    """
    removed: list[Path] = []
    now = time.time()
    for folder in map(Path, folders):
        if not folder.is_dir():
            continue
        for candidate in folder.rglob(".*.tmp"):
            if _stale(candidate, now):
                candidate.unlink(missing_ok=True)
                removed.append(candidate)
    return removed


def remove_stale_temps_of(path: str | os.PathLike[str]) -> list[Path]:
    """Delete the stale temp files of one output (`.<name>.vp<pid>.*.tmp` beside its target), as a command
    about to write it again does: SIGKILL (`timeout -s KILL`) runs no cleanup. Only this output's, so a
    command writing into a big shared folder does not walk it."""
    if os.fspath(path) == STDIO:
        return []
    target = output_target(path)
    if not target.parent.is_dir():
        return []
    now = time.time()
    removed = [c for c in target.parent.glob(f".{glob.escape(target.name)}.*.tmp") if _stale(c, now)]
    for candidate in removed:
        candidate.unlink(missing_ok=True)
    return removed


@contextmanager
def terminate_as_exit() -> Iterator[None]:
    """While inside, SIGTERM (what `timeout` and `kill` send) raises SystemExit(143) instead of ending the
    process at once, so `atomic_path` removes its temp file and the old output stays as it was. Outside the
    main thread (where signals cannot be set) it does nothing; the previous handler is restored after."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def _exit(signum: int, frame: Any) -> None:
        raise SystemExit(128 + signum)

    previous = signal.signal(signal.SIGTERM, _exit)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


class ClosedStream(io.TextIOBase):
    """Stands in for a standard stream the process was started without (`>&-`, `<&-`): Python sets it to None,
    and print() to None silently prints nothing, so a command would exit 0 having said nothing. Reading or
    writing it is an OSError that says which stream is closed (an error line, exit 2)."""

    def __init__(self, name: str) -> None:
        super().__init__()
        self.stream_name = name

    def _closed(self, *args: Any) -> Any:
        raise OSError(errno.EBADF, f"standard {self.stream_name} is closed")

    write = read = readline = _closed

    @property
    def buffer(self) -> ClosedStream:  # sys.stdin.buffer.read() fails the same way
        return self

    def flush(self) -> None:
        return None


class QuietStream(io.TextIOBase):
    """Standard error for messages that must never fail a command: a progress bar or a note written to a
    closed or full stderr (`2>&-`, `2>/dev/full`) is dropped, not raised, so the output is still written
    and the exit status still says how it went."""

    def __init__(self, stream: TextIO | None) -> None:
        super().__init__()
        self.stream = stream

    def write(self, text: str) -> int:
        try:
            if self.stream is not None:
                self.stream.write(text)
        except (OSError, ValueError):
            self.stream = None
        return len(text)

    def flush(self) -> None:
        try:
            if self.stream is not None:
                self.stream.flush()
        except (OSError, ValueError):
            self.stream = None

    def isatty(self) -> bool:
        try:
            return self.stream is not None and self.stream.isatty()
        except (OSError, ValueError):
            return False

    @property
    def encoding(self) -> str:  # type: ignore[override]
        return getattr(self.stream, "encoding", None) or "utf-8"


@contextmanager
def standard_streams() -> Iterator[None]:
    """While inside: a closed stdin or stdout is a ClosedStream (its use an OSError naming it), stderr is a
    QuietStream. The streams are put back after, so in-process callers (tests) see their own again."""
    saved = sys.stdin, sys.stdout, sys.stderr
    sys.stdin = sys.stdin if sys.stdin is not None else ClosedStream("input")  # type: ignore[assignment]
    sys.stdout = sys.stdout if sys.stdout is not None else ClosedStream("output")  # type: ignore[assignment]
    sys.stderr = QuietStream(sys.stderr)
    try:
        yield
    finally:
        sys.stdin, sys.stdout, sys.stderr = saved


def discard_stdout() -> None:
    """After stdout failed (a closed pipe, a full disk): point its descriptor at /dev/null, so the interpreter's
    last flush of what is still buffered does not fail again at exit ("Exception ignored ... BrokenPipeError")."""
    try:
        fd = sys.__stdout__.fileno() if sys.__stdout__ is not None else None
    except (OSError, ValueError, AttributeError):
        return
    if fd is None:
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, fd)
    finally:
        os.close(devnull)


@contextmanager
def signals_call(handler: Callable[[int, Any], None], signals: Iterable[int]) -> Iterator[None]:
    """Within the block each of `signals` calls `handler(signum, frame)`; the previous handlers are restored
    after. Outside the main thread (where signals cannot be set) nothing changes."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {sig: signal.signal(sig, handler) for sig in signals}
    try:
        yield
    finally:
        for sig, old in previous.items():
            signal.signal(sig, old)


@contextmanager
def open_output(path: str | os.PathLike[str]) -> Iterator[TextIO]:
    """A text stream to `path`, written atomically; `-` is standard output (written as it goes; a closed one
    is an OutputError before anything is written)."""
    if os.fspath(path) == STDIO:
        if isinstance(sys.stdout, ClosedStream):
            raise OutputError("cannot write -: standard output is closed")
        yield sys.stdout
        sys.stdout.flush()
        return
    with atomic_path(path) as tmp, tmp.open("w", encoding="utf-8") as fh:
        yield fh


def read_bytes(path: str | os.PathLike[str]) -> bytes:
    """The bytes of an input file; `-` is standard input. A directory is a clear error."""
    if os.fspath(path) == STDIO:
        if sys.stdin is None or isinstance(sys.stdin, ClosedStream):
            raise OSError(errno.EBADF, "standard input is closed")
        return sys.stdin.buffer.read()
    if Path(path).is_dir():
        raise IsADirectoryError(errno.EISDIR, "is a directory, not a file", os.fspath(path))
    with open(path, "rb") as fh:
        return fh.read()


def is_blank(line: bytes | str) -> bool:
    """Whether an input line holds nothing but JSON whitespace (space, tab, CR; lines are split on LF), the one
    rule for the lines every JSONL reader skips. Any other character, a form feed or a vertical tab included
    (Python's strip() takes them for whitespace), makes a line that is answered: as unreadable if need be."""
    return not line.strip(b" \t\r" if isinstance(line, bytes) else " \t\r")


def _refuse_constant(name: str) -> Any:
    raise ValueError(f"{name} is not standard JSON (RFC 8259)")


def _finite_float(text: str) -> float:
    value = float(text)
    if value in (float("inf"), float("-inf")):
        raise ValueError(f"number {text[:40]} is too large for standard JSON")
    return value


def bounded_int(text: str) -> int:
    """json's `parse_int` that says in plain words why an integer literal is too long to read: Python converts
    at most `sys.get_int_max_str_digits()` digits (4300) and its own error names interpreter settings."""
    limit = getattr(sys, "get_int_max_str_digits", lambda: 0)()
    digits = len(text) - text.startswith("-")
    if limit and digits > limit:
        raise ValueError(f"a number of {digits} digits, too long to read (at most {limit})")
    return int(text)


def loads_strict(text: str) -> Any:
    """json.loads that accepts only RFC 8259 JSON: no NaN/Infinity, no number that overflows to infinity, no
    integer too long to convert (a ValueError that says so)."""
    return json.loads(text, parse_constant=_refuse_constant, parse_float=_finite_float, parse_int=bounded_int)


def dumps_strict(data: Any) -> str:
    """One line of RFC 8259 JSON (ValueError on NaN/infinity) that encodes as UTF-8 (UnicodeEncodeError on
    a lone surrogate), so what we write any standard parser reads."""
    text = json.dumps(data, ensure_ascii=False, allow_nan=False)
    text.encode("utf-8")
    return text


@contextmanager
def atomic_dir(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary folder beside `path`; on success it replaces `path` (a folder) by renames, so a
    reader sees the old folder or the new one, never a half-written one (e.g. a model checkpoint)."""
    import shutil

    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent))
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o777 & ~umask)  # mkdtemp makes 0700
    old = target.parent / f".{target.name}.old"
    try:
        yield tmp
        if old.exists():
            shutil.rmtree(old)
        if target.exists():
            os.replace(target, old)
        os.replace(tmp, target)
        shutil.rmtree(old, ignore_errors=True)
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)


def write_text(path: str | os.PathLike[str], text: str) -> None:
    with open_output(path) as fh:
        fh.write(text)


def write_json(path: str | os.PathLike[str], data: Any) -> None:
    write_text(path, json.dumps(data, indent=2, ensure_ascii=False) + "\n")


def write_jsonl(path: str | os.PathLike[str], records: Iterable[Any]) -> int:
    """Write one JSON document per line; returns the number of lines written."""
    n = 0
    with open_output(path) as fh:
        for rec in records:
            if hasattr(rec, "model_dump"):
                rec = rec.model_dump(mode="json", exclude_none=True)
            fh.write(json.dumps(rec, ensure_ascii=False) + "\n")
            n += 1
    return n


def read_jsonl(path: str | os.PathLike[str]) -> list[dict[str, Any]]:
    with open(path, encoding="utf-8") as fh:
        return [json.loads(line) for line in fh if line.strip()]


def read_json(path: str | os.PathLike[str]) -> Any:
    with open(path, encoding="utf-8") as fh:
        return json.load(fh)
