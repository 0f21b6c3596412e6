"""A server that hangs in every way the load test must survive: it says where it listens as `voiceplan serve`
does and answers /health, then never answers a plan, and ignores SIGTERM (only SIGKILL stops it)."""
import signal
import sys
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer


class Hung(BaseHTTPRequestHandler):
    def do_GET(self) -> None:
        self.send_response(200)
        self.send_header("content-type", "application/json")
        self.end_headers()
        self.wfile.write(b'{"ok": true, "planner": "hung"}')

    def do_POST(self) -> None:
        threading.Event().wait()   # forever

    def log_message(self, *args) -> None:
        pass


signal.signal(signal.SIGTERM, signal.SIG_IGN)
server = ThreadingHTTPServer(("127.0.0.1", 0), Hung)
server.daemon_threads = True
print(f"hung server on http://127.0.0.1:{server.server_address[1]} (only SIGKILL stops it)", file=sys.stderr, flush=True)
server.serve_forever()
