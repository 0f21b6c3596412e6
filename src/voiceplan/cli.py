"""`voiceplan` console script.

Each concern contributes its own subcommands through a `register(subparsers)` function in its
`cli` module, so this file stays a thin dispatcher and no package imports another's CLI.

Errors the user can cause (a missing or unreadable file, a directory where a file belongs, malformed
YAML or JSON, a value out of range) end here as one line `voiceplan COMMAND: error: ...` and exit
status 2, never a traceback. Commands that read many lines report bad lines per line instead and
exit 1 (see each command's --help).
"""
from __future__ import annotations

import argparse
import importlib
import logging
import sys

# (module, what it adds) — a module that fails to import is reported, not fatal for the others.
SUBCOMMAND_MODULES: tuple[str, ...] = (
    "voiceplan.planners.cli",      # plan
    "voiceplan.evaluation.cli",           # simulate
    "voiceplan.asr.noise_cli",     # noise
    "voiceplan.asr.speech_cli",    # transcribe, speak
    "voiceplan.serve.cli",         # serve
    "voiceplan.augment.cli",       # augment-arenas
)


class UserError(Exception):
    """An error caused by the user's input: printed as one line, exit code 2, no traceback."""


def _yaml_error() -> type[Exception]:
    import yaml

    return yaml.YAMLError


def describe_error(exc: BaseException) -> str:
    """One line for the user: what went wrong and with which file, without Python internals."""
    if isinstance(exc, OSError) and exc.strerror:
        where = f": {exc.filename}" if exc.filename else ""
        return f"{exc.strerror}{where}"
    if isinstance(exc, RecursionError):
        return "input nested too deeply"
    text = " ".join(str(exc).split()) or type(exc).__name__
    return text if len(text) <= 500 else text[:500] + " ... (truncated)"


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="voiceplan",
        description="Turn robot voice-command transcripts into executable action plans, and evaluate them.",
    )
    parser.add_argument("-v", "--verbose", action="store_true", help="log more detail")
    sub = parser.add_subparsers(dest="subcommand", metavar="COMMAND")
    for name in SUBCOMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name and name.startswith(exc.name):
                continue  # that concern is not installed in this build
            raise
        module.register(sub)
    return parser


INTERRUPTED = 130  # 128 + SIGINT, what a shell reports for a command Ctrl-C ended


def main(argv: list[str] | None = None) -> int:
    """Every `voiceplan` command runs through here: the one place that turns what ends a command early into
    the documented exit status with one line on stderr. A user error, a closed or full stdout (`>&-`,
    `>/dev/full`, a reader that went away) is exit 2; Ctrl-C (SIGINT) is 130 and SIGTERM 143, both leaving
    the previous output as it was (atomic writes); a closed or full stderr never fails a command
    (io.standard_streams)."""
    from voiceplan.io import discard_stdout, standard_streams

    with standard_streams():
        code = _main(argv)
        if code != INTERRUPTED:
            try:
                sys.stdout.flush()  # what print() buffered: a full or closed stdout fails here, not at exit
            except (OSError, ValueError) as exc:
                discard_stdout()
                if code != 2:  # else the error that stopped the command is already said
                    print(f"voiceplan: error: cannot write standard output: {describe_error(exc)}",
                          file=sys.stderr)
                code = 2
        return code


def _main(argv: list[str] | None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except KeyboardInterrupt:
        return INTERRUPTED
    logging.basicConfig(level=logging.INFO if args.verbose else logging.WARNING, format="%(message)s")
    if not getattr(args, "func", None):
        parser.print_help()
        return 0
    from voiceplan.io import discard_stdout, terminate_as_exit

    try:
        with terminate_as_exit():  # a `timeout` kill still removes the half-written output's temp file
            return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print(f"voiceplan {args.subcommand}: interrupted", file=sys.stderr)
        return INTERRUPTED
    except (UserError, OSError, ValueError, OverflowError, RecursionError, _yaml_error()) as exc:
        if isinstance(exc, BrokenPipeError):
            discard_stdout()
        print(f"voiceplan {args.subcommand}: error: {describe_error(exc)}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
