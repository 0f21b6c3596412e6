"""`voiceplan serve`: the planner as an HTTP service on localhost (README, "The planner as a service").

The planner is built as `voiceplan plan` builds it for one command (voiceplan.planners.cli.make_planner: the same
options, the LLM on the robot's decoding, conf/decoding/robot.yaml, which only changes how a lone request
decodes), loaded before the port opens, so a missing model is one line and exit 2, and a client never meets a
service that is still loading. uvicorn serves it; SIGTERM or SIGINT stops it cleanly: no new connections,
the requests in flight answered (conf/serve shutdown_timeout_s), the planner's thread stopped, exit 0.
"""
from __future__ import annotations

import argparse
import ipaddress
import signal
import socket
import sys
from typing import Any

from voiceplan.io import signals_call
from voiceplan.limits import positive_int

EPILOG = """\
endpoints: GET /health; POST /plan with {"command": "..."} or {"hypotheses": [...]}, optional "id" and "map"
(default: the arena's semantic map), answered like one line of `voiceplan plan --input`; POST /plan/audio with
a WAV (the raw body, ?id=..., or a multipart form with the file and optional fields id and map).
exit status: 0 stopped by SIGTERM/SIGINT; 2 an error before serving (bad arguments, a missing model, the port
in use)."""


def register(sub: argparse._SubParsersAction) -> None:
    from voiceplan.planners.cli import add_planner_options
    from voiceplan.serve.settings import serve_settings

    settings = serve_settings()
    p = sub.add_parser("serve", help="serve the planner over HTTP on localhost",
                       description="Load a planner once and answer planning requests over HTTP. ENV is an arena "
                                   "name under conf/env/ or a path to an arena YAML. Defaults: conf/serve/default.yaml.",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--env", required=True, help="arena: a name under conf/env/ (e.g. robocup2024) or a YAML path")
    p.add_argument("--host", default=settings.host, help=f"address to listen on (default {settings.host})")
    p.add_argument("--allow-remote", action="store_true",
                   help="allow a --host other than loopback: the service has no authentication, so anyone who "
                        "reaches it can have the robot's planner plan")
    p.add_argument("--port", type=_port, default=settings.port, help=f"port (default {settings.port}; 0: any free one)")
    p.add_argument("--max-batch", type=positive_int, help=f"most requests in one batch (default {settings.max_batch})")
    p.add_argument("--batch-window-ms", type=_non_negative,
                   help=f"how long a batch waits for more requests (default {settings.batch_window_ms:g} ms)")
    add_planner_options(p, planner=settings.planner)
    p.set_defaults(func=run, asr=settings.asr)


def _port(text: str) -> int:
    value = int(text)
    if not 0 <= value <= 65535:
        raise argparse.ArgumentTypeError(f"{text} is not a port (0-65535)")
    return value


def _non_negative(text: str) -> float:
    value = float(text)
    if not value >= 0:   # NaN too
        raise argparse.ArgumentTypeError(f"{text} is not a number of milliseconds (0 or more)")
    return value


def check_host(host: str, allow_remote: bool) -> None:
    """Loopback only unless asked: the service plans for whoever reaches it, with no authentication, and on a
    robot that should be the robot's own processes."""
    if allow_remote or host == "localhost":
        return
    try:
        loopback = ipaddress.ip_address(host).is_loopback
    except ValueError:
        loopback = False
    if not loopback:
        raise ValueError(f"--host {host} is not a loopback address: the service has no authentication, so it "
                         "listens on 127.0.0.1 unless --allow-remote says otherwise")


def bind(host: str, port: int) -> socket.socket:
    """A listening socket, bound before the server starts, so the port in use is one line and exit 2, and port
    0 gives a free port to report."""
    family, kind, proto, _, address = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)[0]
    sock = socket.socket(family, kind, proto)
    try:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        sock.bind(address)
        sock.listen(128)
    except OSError:
        sock.close()
        raise
    return sock


def _stop_asked(signum: int, frame: Any) -> None:
    """The handler uvicorn finds and re-raises the signal to after its graceful shutdown: the stop was asked for
    and is done, so it ends nothing (else SIGTERM's default would turn a clean stop into exit 143)."""


def run(args: argparse.Namespace) -> int:
    import uvicorn

    from voiceplan.arenas.model import load_arena
    from voiceplan.arenas.semantic_map import arena_semantic_map
    from voiceplan.asr.settings import asr_settings, recognizer
    from voiceplan.planners.cli import limits_of, make_planner
    from voiceplan.serve.app import build_app
    from voiceplan.serve.settings import serve_settings

    settings = serve_settings().replace(host=args.host, port=args.port, planner=args.planner, asr=args.asr,
                                        max_batch=args.max_batch, batch_window_ms=args.batch_window_ms)
    check_host(settings.host, args.allow_remote)
    args.limits = limits = limits_of(args)
    arena = load_arena(args.env)
    asr = asr_settings(settings.asr)   # an unknown --asr is an error now, not at the first upload
    args.input = None                  # make_planner: the robot's decoding (a lone request's speed settings)
    planner = make_planner(args, arena)
    app = build_app(planner, arena_name=str(args.env), semantic_map=arena_semantic_map(arena), limits=limits,
                    settings=settings, recognizer=lambda: recognizer(asr, model=args.asr_model), arena=arena)
    sock = bind(settings.host, settings.port)
    host, port = sock.getsockname()[:2]
    where = f"[{host}]" if ":" in host else host
    print(f"voiceplan serve: the {planner.name} planner on http://{where}:{port} (SIGTERM or Ctrl-C stops it)",
          file=sys.stderr, flush=True)
    config = uvicorn.Config(app, log_level="warning", timeout_graceful_shutdown=settings.shutdown_timeout_s)
    with signals_call(_stop_asked, (signal.SIGINT, signal.SIGTERM)):
        uvicorn.Server(config).run(sockets=[sock])
    print("voiceplan serve: stopped", file=sys.stderr, flush=True)
    return 0
