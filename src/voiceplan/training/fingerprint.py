"""What makes two training runs the same run: their settings, their data and their code.

The work directory of a run (`train.work_dir`) and a committed resume pack carry a stamp of all three
(`fingerprint.json`). A checkpoint is resumed, and a finished run republished, only under the same stamp:
- other *settings or data*: another run; its leftovers are removed and training starts afresh;
- other *code*: the stage refuses with one line naming the files that changed, since resuming would mix two
  programs' weights and republishing would put an adapter the current code did not make beside it in
  dvc.lock. Someone who knows the change does not alter training (a refactor, a comment) says so with
  `python -m voiceplan.training.accept <work dir or pack> --reason ...`; the acceptance (from, to, the
  changed files, the reason, the date) is kept in the stamp and in the run's training.json.

The code is the import closure of the training entry point (voiceplan.training.run: data, prompt, model,
loss, batching, the dev planning and scoring that pick the kept checkpoint), read from the source by
voiceplan.runner.closure (the reader the dvc.yaml deps test uses too) and hashed here (`code_digests`,
`combined_digest`); the stage's output writing, MLflow logging and figures are not in it.

Settings that change only where or how fast a run goes are left out of the stamp, so a run resumes on
another machine, with another thread count or a larger dev-decoding batch.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from voiceplan.runner.closure import closure_files, package_dir

FINGERPRINT_FILE = "fingerprint.json"
TRAINING_ENTRY = "voiceplan.training.run"

# settings that change only where or how fast a run goes, never the weights or the dev metric it stops on
SPEED_ONLY_TRAIN = ("work_dir", "out_dir", "budget_minutes", "threads", "save_total_limit", "save_every",
                    "resume_root")
SPEED_ONLY_DECODING = ("threads", "batch_size", "prefix_cache", "fast_forward", "draft_tokens", "draft_plan",
                       "draft_plan_tokens")
UNREAD_PROMPT = ("max_hypothesis_chars",)   # replaced by limits.max_chars, which refuses instead of cutting


def training_settings(train: Mapping[str, Any], model: Mapping[str, Any], prompt: Mapping[str, Any],
                      decoding: Mapping[str, Any], *, seed: int, gcd: bool, data_digest: str) -> dict[str, Any]:
    """Everything besides code that shapes the run (plain data)."""
    return {"train": {k: v for k, v in train.items() if k not in SPEED_ONLY_TRAIN}, "model": dict(model),
            "prompt": {k: v for k, v in prompt.items() if k not in UNREAD_PROMPT}, "seed": int(seed),
            "gcd": bool(gcd), "decoding": {k: v for k, v in decoding.items() if k not in SPEED_ONLY_DECODING},
            "data": data_digest}


def settings_digest(settings: Mapping[str, Any]) -> str:
    """A stable hash of the settings (JSON, keys sorted)."""
    return hashlib.sha256(json.dumps(settings, sort_keys=True, default=str).encode()).hexdigest()[:16]


def code_digests(files: Iterable[Path], root: Path | None = None) -> dict[str, str]:
    """sha256 of each file, keyed by its path relative to the package's parent (`voiceplan/training/loss.py`)."""
    root = root or package_dir().parent
    return {p.relative_to(root).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(files)}


def combined_digest(digests: Mapping[str, str]) -> str:
    """One short hash of a {path: sha256} map (order-free)."""
    text = "".join(f"{path}\0{digest}\n" for path, digest in sorted(digests.items()))
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def training_code(root: Path | None = None) -> dict[str, str]:
    """{file: sha256} of the code that trains (the closure of TRAINING_ENTRY); `root`: the folder holding the
    `voiceplan` package (default: the running one)."""
    return code_digests(closure_files([TRAINING_ENTRY], root=root), root=root)


@dataclasses.dataclass
class Stamp:
    """A run's identity as written to `fingerprint.json`."""

    settings: str
    code: str | None                  # None: a stamp written before code was fingerprinted
    files: dict[str, str] = dataclasses.field(default_factory=dict)
    accepted: list[dict[str, Any]] = dataclasses.field(default_factory=list)

    @classmethod
    def current(cls, settings: Mapping[str, Any], root: Path | None = None) -> "Stamp":
        files = training_code(root)
        return cls(settings=settings_digest(settings), code=combined_digest(files), files=files)

    @classmethod
    def read(cls, folder: str | Path) -> "Stamp | None":
        """The stamp in `folder`, None when there is none (or it is unreadable)."""
        try:
            data = json.loads((Path(folder) / FINGERPRINT_FILE).read_text(encoding="utf-8"))
            return cls(settings=str(data["fingerprint"]), code=data.get("code"), files=dict(data.get("files", {})),
                       accepted=list(data.get("accepted", [])))
        except (OSError, ValueError, KeyError, TypeError):
            return None

    def write(self, folder: str | Path) -> None:
        from voiceplan.io import write_json

        write_json(Path(folder) / FINGERPRINT_FILE, {"fingerprint": self.settings, "code": self.code,
                                                     "files": self.files, "accepted": self.accepted})

    def changed_files(self, other: "Stamp") -> list[str]:
        """Files whose content differs between the two stamps' code (added and removed ones included)."""
        return sorted(p for p in set(self.files) | set(other.files) if self.files.get(p) != other.files.get(p))


class CodeChanged(RuntimeError):
    """Checkpoints made by other training code: neither resumed nor republished (see the module doc)."""

    def __init__(self, folder: Path, found: Stamp, current: Stamp) -> None:
        changed = found.changed_files(current) if found.code else []
        what = (f"{len(changed)} changed file(s): {', '.join(changed[:6])}{' ...' if len(changed) > 6 else ''}"
                if changed else "its stamp predates code fingerprints")
        super().__init__(
            f"{folder} holds a training run made by other code than this checkout's ({what}); it is neither "
            f"resumed nor republished. Start afresh: rm -rf {folder}. Or, if the change does not alter training "
            f"(a refactor, a comment): python -m voiceplan.training.accept {folder} --reason '...'")
        self.changed = changed


def accept(folder: str | Path, reason: str, date: str, root: Path | None = None) -> Stamp:
    """Re-stamp `folder` (a work dir or a resume pack) with the current code, recording the acceptance."""
    folder = Path(folder)
    found = Stamp.read(folder)
    if found is None:
        raise FileNotFoundError(f"no {FINGERPRINT_FILE} in {folder}")
    files = training_code(root)
    current = Stamp(settings=found.settings, code=combined_digest(files), files=files, accepted=found.accepted)
    if found.code == current.code:
        return found
    entry = {"from": found.code, "to": current.code, "reason": reason, "date": date,
             "changed": found.changed_files(current) if found.code else "unknown (stamped before code was)"}
    stamp = dataclasses.replace(current, accepted=[*found.accepted, entry])
    stamp.write(folder)
    return stamp


def open_work_dir(work_dir: str | Path, stamp: Stamp) -> Path:
    """The work directory for the run `stamp`: another run's leftovers (other settings or data) are removed;
    checkpoints of the same run made by other code raise CodeChanged (see the module doc)."""
    import shutil

    work_dir = Path(work_dir)
    if work_dir.exists():
        found = Stamp.read(work_dir)
        if found is None or found.settings != stamp.settings:
            shutil.rmtree(work_dir)
        elif found.code != stamp.code:
            raise CodeChanged(work_dir, found, stamp)
    work_dir.mkdir(parents=True, exist_ok=True)
    if Stamp.read(work_dir) is None:
        stamp.write(work_dir)
    return work_dir
