"""`python -m voiceplan.training.accept <work dir or resume pack> --reason TEXT`: vouch that a code change
does not alter training, so the run continues (voiceplan.training.fingerprint explains the stamp).

Why a command and not a flag: accepting is a claim about a specific change, made once by someone who read
it; it is recorded (from, to, the changed files, the reason, the date) in the stamp and in the run's
training.json, where a reader of the adapter's record sees it.
"""
from __future__ import annotations

import argparse
import datetime
import sys
from pathlib import Path

from voiceplan.training.fingerprint import Stamp, accept


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m voiceplan.training.accept", description=__doc__.split("\n")[0])
    parser.add_argument("folder", type=Path, help="a training work dir (train.work_dir) or a resume pack")
    parser.add_argument("--reason", required=True, help="why the changed code trains the same way")
    args = parser.parse_args(argv)
    before = Stamp.read(args.folder)
    if before is None:
        print(f"error: {args.folder} holds no training stamp (fingerprint.json)", file=sys.stderr)
        return 2
    if not args.reason.strip():
        print("error: --reason must say why the change does not alter training", file=sys.stderr)
        return 2
    after = accept(args.folder, args.reason.strip(), datetime.date.today().isoformat())
    if after.code == before.code:
        print(f"{args.folder}: already stamped with this code ({after.code}); nothing to accept")
    else:
        changed = after.accepted[-1]["changed"]
        listed = changed if isinstance(changed, str) else ", ".join(changed) or "none"
        print(f"{args.folder}: accepted code {after.code} (was {before.code}); changed: {listed}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
