"""`voiceplan plan`: plan one command, a JSONL file of commands, or a spoken command (WAV)."""
from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from typing import Any

from voiceplan.arenas.model import load_arena
from voiceplan.config import conf_options
from voiceplan.arenas.semantic_map import arena_semantic_map
from voiceplan.io import STDIO, output_target, remove_stale_temps_of
from voiceplan.limits import Limits, default_limits, positive_int, truncate
from voiceplan.planners.base import PlanResult
from voiceplan.planners.registry import draft_planner, get_planner, planner_entry, planner_names
from voiceplan.planners.batch import read_lines, write_plans
from voiceplan.planners.request import refusal

EPILOG = """\
batch mode (--input FILE --output FILE; - is stdin/stdout): one output line per non-blank input line, in
order: {"id", "actions"} (with "note" when the planner remarks on its input), or {"id", "actions": [],
"reason"} when there is no plan: an empty command, a map not of the documented shape or over a limit of
conf/limits, or no reading. A line that cannot be read (not UTF-8, not standard JSON, no command) gets
{"id": its id or null, "actions": [], "reason": "input line N: ...", "line": N}; the other lines are still
planned. Every reason is cut to --max-reason-chars.
exit status: 0 every line planned or refused with a reason; 1 some input lines were unreadable;
2 an error (bad arguments, unreadable file, bad arena): nothing planned."""


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("plan", help="turn a command (text, JSONL file or WAV) into a plan",
                       description="Plan a command. ENV is an arena name under conf/env/ or a path to an arena YAML.",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("command", nargs="?", help="the command text (omit with --input or --audio)")
    p.add_argument("--env", required=True, help="arena: a name under conf/env/ (e.g. robocup2024) or a YAML path")
    p.add_argument("--input", help="JSONL: {id, command} or {id, hypotheses} per line (optional 'map')")
    p.add_argument("--output", help="JSONL to write: {id, actions, reason?} per line")
    p.add_argument("--audio", help="a WAV file: transcribed to four hypotheses first")
    add_planner_options(p)
    p.set_defaults(func=run)


def add_planner_options(p: argparse.ArgumentParser, planner: str = "rule") -> None:
    """The options that choose and bound the planner and the recogniser (`planner`: the default planner): the
    same for `plan` and `serve` (voiceplan.serve), so both read a command alike."""
    p.add_argument("--planner", default=planner, choices=planner_names(), help=f"which planner (default: {planner})")
    p.add_argument("--asr", default="tiny", metavar="NAME", help="recogniser settings for audio: conf/asr/NAME.yaml")
    p.add_argument("--asr-model", help="recogniser model for audio, overriding --asr's (tiny.en, base, or a path)")
    limits = default_limits()
    p.add_argument("--max-chars", type=positive_int, default=limits.max_chars,
                   help=f"longest command or hypothesis planned (default {limits.max_chars}, conf/limits)")
    p.add_argument("--max-hypotheses", type=positive_int, default=limits.max_hypotheses,
                   help=f"most hypotheses in one line (default {limits.max_hypotheses}, conf/limits)")
    p.add_argument("--max-reason-chars", type=positive_int, default=limits.max_reason_chars,
                   help=f"a reason longer than this is truncated (default {limits.max_reason_chars})")
    llm = p.add_argument_group("--planner llm or cascade (defaults: the pipeline's prepared model and trained adapter)")
    llm.add_argument("--model", help="a prepared model folder (default: models/<model.name>, stage prepare_model)")
    llm.add_argument("--adapter", help="a LoRA adapter folder (default: the trained one when the adaptation uses LoRA)")
    llm.add_argument("--adaptation", choices=conf_options("adaptation"),
                     help="LoRA, grammar-constrained decoding and/or retrieved examples (conf/adaptation; "
                          "default: the pipeline's, lora_gcd)")


def make_planner(args: argparse.Namespace, arena: Any) -> Any:
    """The planner the arguments ask for; LLM options only mean something to a planner with a model (its
    registry entry is `adapted`: llm, and the cascade's LLM part)."""
    llm_options = {k: getattr(args, k) for k in ("model", "adapter", "adaptation") if getattr(args, k, None)}
    limits = getattr(args, "limits", None)
    if not planner_entry(args.planner).adapted:
        if llm_options:
            with_model = " or ".join(n for n in planner_names() if planner_entry(n).adapted)
            raise ValueError(f"--{next(iter(llm_options))} only applies to --planner {with_model}")
        return get_planner(args.planner, arena, limits=limits)
    from voiceplan.llm.models import ModelUnavailable
    from voiceplan.config import option_values

    decoding = option_values("decoding", "robot") if args.input is None else {}   # one command: the robot's path
    drafter = draft_planner(decoding.pop("draft_plan", None), arena, limits)
    try:
        return get_planner(args.planner, arena, limits=limits, drafter=drafter, **llm_options, **decoding)
    except ModelUnavailable as exc:
        raise PlannerUnavailable(str(exc)) from None


class PlannerUnavailable(ValueError):
    """The LLM planner's model, tokenizer or adapter is missing or cannot be loaded (the message names the
    stage that makes it)."""


def _check_args(args: argparse.Namespace) -> None:
    """Arguments that contradict each other are an error, not silently ignored."""
    if args.input is not None:
        if args.command is not None or args.audio:
            raise ValueError("give a command, --input FILE or --audio FILE.wav, not several")
        if not args.output:
            raise ValueError("--input needs --output (- for standard output)")
    elif args.output:
        raise ValueError("--output is for batch mode: it needs --input")
    elif args.audio and args.command is not None:
        raise ValueError("give a command or --audio FILE.wav, not both")
    elif not args.audio and args.command is None:
        raise ValueError("give a command, --input FILE or --audio FILE.wav")


def _check_text(command: str) -> None:
    try:
        command.encode("utf-8")
    except UnicodeEncodeError:
        raise ValueError("the command is not valid UTF-8 text") from None


def limits_of(args: argparse.Namespace) -> Limits:
    """conf/limits with the CLI's options over it (the map limits have no option: conf/limits only)."""
    return dataclasses.replace(default_limits(), max_chars=args.max_chars, max_hypotheses=args.max_hypotheses,
                               max_reason_chars=args.max_reason_chars)


def run(args: argparse.Namespace) -> int:
    _check_args(args)
    args.limits = limits = limits_of(args)
    arena = load_arena(args.env)
    if args.input is not None:
        # the user's files first: a missing input or an unwritable output is an error before a model loads
        lines = read_lines(args.input)
        if args.output != STDIO:
            output_target(args.output)
            remove_stale_temps_of(args.output)
        planner = make_planner(args, arena)
        s = write_plans(planner, lines, args.output, progress=args.output != STDIO, limits=limits)
        where = "standard output" if args.output == STDIO else args.output
        print(f"{s.lines} lines to {where}: {s.planned} planned, {s.refused} refused, "
              f"{s.unreadable} unreadable", file=sys.stderr)
        return 1 if s.unreadable else 0
    if args.audio:
        with open(args.audio, "rb"):  # a missing WAV is an error before a model loads
            pass
    else:
        _check_text(args.command)
    planner = make_planner(args, arena)
    if args.audio:
        from voiceplan.asr.settings import asr_settings, recognizer

        hypotheses = recognizer(asr_settings(args.asr), model=args.asr_model).transcribe(args.audio, arena)
    else:
        hypotheses = [args.command]
    semantic_map = arena_semantic_map(arena)
    why = refusal(hypotheses, semantic_map, limits)  # refused like a batch line: an empty plan saying why
    result = PlanResult(reason=why) if why is not None else planner.plan(hypotheses, semantic_map)
    out: dict[str, Any] = {"actions": [a.to_dict() for a in result.actions]}
    if not result.actions:
        out["reason"] = truncate(result.reason or "no plan", limits.max_reason_chars)
    elif result.note:
        out["note"] = truncate(result.note, limits.max_reason_chars)
    print(json.dumps(out, indent=2, ensure_ascii=False))
    return 0
