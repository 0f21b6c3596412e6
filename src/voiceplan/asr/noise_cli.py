"""`voiceplan noise`: print simulated ASR hypotheses of a command, numbered as in the planner's prompt."""
from __future__ import annotations

import argparse
import random

from voiceplan.asr.noise import NoiseModel
from voiceplan.limits import default_limits, positive_int


def _wer(value: str) -> float:
    try:
        wer = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {value!r}") from None
    # above 1 the simulation would have to invent ever more insertions (1e4 ran for minutes): refused
    if not 0 <= wer <= 1:
        raise argparse.ArgumentTypeError(f"WER must be between 0 and 1, got {value}")
    return wer


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "noise", help="simulate ASR errors on a command",
        description="Print N diverse ASR hypotheses of a command (likeliest first) at a word error rate, "
                    "or, with --catastrophic, those of a failed recognition (garbled or cut off).")
    p.add_argument("text", nargs="+", help="the command (quote it, or give its words)")
    p.add_argument("--wer", type=_wer, default=0.1, help="target word error rate over the hypotheses (default 0.1)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    limits = default_limits()
    p.add_argument("-n", "--n-hypotheses", type=positive_int, default=4, help="number of hypotheses (default 4)")
    p.add_argument("--max-words", type=positive_int, default=limits.max_words,
                   help=f"longest command accepted, in words (default {limits.max_words}, conf/limits)")
    p.add_argument("--max-hypotheses", type=positive_int, default=limits.max_hypotheses,
                   help=f"most hypotheses accepted for -n (default {limits.max_hypotheses}, conf/limits)")
    p.add_argument("--catastrophic", action="store_true", help="simulate a failed recognition instead")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    text = " ".join(args.text).strip()
    if not text:
        raise ValueError('empty command: give the text to corrupt, e.g. voiceplan noise "bring me a drink"')
    if len(text.split()) > args.max_words:
        raise ValueError(f"the command has {len(text.split())} words, over the limit of {args.max_words} "
                         "(--max-words)")
    if args.n_hypotheses > args.max_hypotheses:
        raise ValueError(f"-n {args.n_hypotheses} is over the limit of {args.max_hypotheses} (--max-hypotheses)")
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        raise ValueError("the command is not valid UTF-8 text") from None
    # the word bound of conf/limits that stage inject_noise applies too (NoiseModel checks it before any work)
    model = NoiseModel(seed=args.seed, n_hypotheses=args.n_hypotheses, max_word_chars=default_limits().max_word_chars)
    # A ValueError (e.g. a command of punctuation only) is printed by voiceplan.cli as one line, exit 2.
    if args.catastrophic:
        hyps = model.catastrophic(text, random.Random(args.seed))
    else:
        hyps = model.hypotheses(text, args.wer, args.n_hypotheses, args.seed)
    for i, hyp in enumerate(hyps):
        print(f"{i}. {hyp}")
    return 0
