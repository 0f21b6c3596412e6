"""`voiceplan noise`: print simulated ASR hypotheses of a command, numbered as in the planner's prompt."""
from __future__ import annotations

import argparse
import random

from voiceplan.asr.noise import NoiseModel


def _wer(value: str) -> float:
    try:
        wer = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {value!r}") from None
    if not wer >= 0 or wer == float("inf"):
        raise argparse.ArgumentTypeError(f"WER must be a number >= 0, got {value}")
    return wer


def _count(value: str) -> int:
    try:
        n = int(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {value!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError("the number of hypotheses must be >= 1")
    return n


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "noise", help="simulate ASR errors on a command",
        description="Print N diverse ASR hypotheses of a command (likeliest first) at a word error rate, "
                    "or, with --catastrophic, those of a failed recognition (garbled or cut off).")
    p.add_argument("text", nargs="+", help="the command (quote it, or give its words)")
    p.add_argument("--wer", type=_wer, default=0.1, help="target word error rate over the hypotheses (default 0.1)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("-n", "--n-hypotheses", type=_count, default=4, help="number of hypotheses (default 4)")
    p.add_argument("--catastrophic", action="store_true", help="simulate a failed recognition instead")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    text = " ".join(args.text).strip()
    if not text:
        raise ValueError('empty command: give the text to corrupt, e.g. voiceplan noise "bring me a drink"')
    model = NoiseModel(seed=args.seed, n_hypotheses=args.n_hypotheses)
    # A ValueError (e.g. a command of punctuation only) is printed by voiceplan.cli as one line, exit 2.
    if args.catastrophic:
        hyps = model.catastrophic(text, random.Random(args.seed))
    else:
        hyps = model.hypotheses(text, args.wer, args.n_hypotheses, args.seed)
    for i, hyp in enumerate(hyps):
        print(f"{i}. {hyp}")
    return 0
