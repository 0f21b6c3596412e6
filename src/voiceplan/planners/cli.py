"""`voiceplan plan`: plan one command, a JSONL file of commands, or a spoken command (WAV)."""
from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from voiceplan.arenas.model import load_arena
from voiceplan.arenas.semantic_map import arena_semantic_map
from voiceplan.planners.base import PLANNERS, get_planner
from voiceplan.planners.batch import plan_file


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("plan", help="turn a command (text, JSONL file or WAV) into a plan",
                       description="Plan a command. ENV is an arena name under conf/env/ or a path to an arena YAML.")
    p.add_argument("command", nargs="?", help="the command text (omit with --input or --audio)")
    p.add_argument("--env", required=True, help="arena: a name under conf/env/ (e.g. robocup2024) or a YAML path")
    p.add_argument("--planner", default="rule", choices=sorted(PLANNERS), help="which planner (default: rule)")
    p.add_argument("--input", help="JSONL: {id, command} or {id, hypotheses} per line (optional 'map')")
    p.add_argument("--output", help="JSONL to write: {id, actions, reason?} per line")
    p.add_argument("--audio", help="a WAV file: transcribed to four hypotheses first")
    p.add_argument("--asr-model", default="tiny.en", help="recognizer for --audio (tiny.en, base, or a path)")
    llm = p.add_argument_group("--planner llm (defaults: the pipeline's prepared model and trained adapter)")
    llm.add_argument("--model", help="a prepared model folder (default: models/<model.name>, stage prepare_model)")
    llm.add_argument("--adapter", help="a LoRA adapter folder (default: the trained one when the adaptation uses LoRA)")
    llm.add_argument("--adaptation", choices=("none", "gcd", "lora", "lora_gcd"),
                     help="LoRA and/or grammar-constrained decoding (default: the pipeline's, lora_gcd)")
    p.set_defaults(func=run)


def make_planner(args: argparse.Namespace, arena: Any) -> Any:
    """The planner the arguments ask for; LLM options only mean something to --planner llm."""
    llm_options = {k: getattr(args, k) for k in ("model", "adapter", "adaptation") if getattr(args, k, None)}
    if args.planner != "llm":
        if llm_options:
            raise ValueError(f"--{next(iter(llm_options))} only applies to --planner llm")
        return get_planner(args.planner, arena)
    from voiceplan.llm.models import ModelUnavailable

    try:
        return get_planner("llm", arena, **llm_options)
    except ModelUnavailable as exc:
        raise PlannerUnavailable(str(exc)) from None


class PlannerUnavailable(ValueError):
    """The LLM planner's model or adapter is missing (the message names the stage that makes it)."""


def run(args: argparse.Namespace) -> int:
    arena = load_arena(args.env)
    planner = make_planner(args, arena)
    if args.input:
        if not args.output:
            raise ValueError("--input needs --output")
        n = plan_file(planner, args.input, args.output)
        print(f"{n} plans written to {args.output}", file=sys.stderr)
        return 0
    if args.audio:
        from voiceplan.asr.recognize import Recognizer

        hypotheses = Recognizer(model=args.asr_model).transcribe(args.audio)
    elif args.command is not None:
        hypotheses = [args.command]
    else:
        raise ValueError("give a command, --input FILE or --audio FILE.wav")
    result = planner.plan(hypotheses, arena_semantic_map(arena))
    out = {"actions": [a.to_dict() for a in result.actions]}
    if not result.actions or result.reason:
        out["reason"] = result.reason or "no plan"
    print(json.dumps(out, indent=2, ensure_ascii=False))
    return 0
