"""`voiceplan plan`: plan one command, a JSONL file of commands, or a spoken command (WAV)."""
from __future__ import annotations

import argparse
import json
import sys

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
    p.add_argument("--asr", default="tiny", metavar="NAME", help="recogniser settings for --audio: conf/asr/NAME.yaml")
    p.add_argument("--asr-model", help="recogniser model for --audio, overriding --asr's (tiny.en, base, or a path)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    arena = load_arena(args.env)
    planner = get_planner(args.planner, arena)
    if args.input:
        if not args.output:
            raise ValueError("--input needs --output")
        n = plan_file(planner, args.input, args.output)
        print(f"{n} plans written to {args.output}", file=sys.stderr)
        return 0
    if args.audio:
        from voiceplan.asr.recognize import Recognizer
        from voiceplan.asr.settings import asr_settings

        asr = asr_settings(args.asr)
        hypotheses = Recognizer(model=args.asr_model or asr["model"], beam_size=int(asr["beam_size"]),
                                diverse=bool(asr["diverse"]), diversity_penalty=float(asr["diversity_penalty"]),
                                beams_per_group=int(asr["beams_per_group"])).transcribe(args.audio)
    elif args.command is not None:
        hypotheses = [args.command]
    else:
        raise ValueError("give a command, --input FILE or --audio FILE.wav")
    result = planner.plan(hypotheses, arena_semantic_map(arena))
    out = {"actions": [a.to_dict() for a in result.actions]}
    if not result.actions:
        out["reason"] = result.reason or "no plan"
    print(json.dumps(out, indent=2, ensure_ascii=False))
    return 0
