"""The MLflow UI in a real headless browser: serve a store, open a page, check what it shows, screenshot it.

Used by the UI test (a temp store) and by `make screenshot`, which regenerates reports/figures/mlflow_ui.png
(the README's picture of the evaluation runs table) from the project's store. The browser is Debian's
`chromium` driven by playwright (`executable_path`): playwright's own browser download needs a CDN.
"""
from __future__ import annotations

import argparse
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path

from voiceplan.tracking.mlflow_run import EVALUATION, experiment_name, tracking_uri

CHROMIUM_NAMES = ("chromium", "chromium-browser", "google-chrome")


def find_browser() -> str | None:
    """Path of an installed chromium, or None."""
    for name in CHROMIUM_NAMES:
        if shutil.which(name):
            return shutil.which(name)
    return None


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


@contextmanager
def mlflow_server(uri: str, port: int | None = None, timeout_s: float = 40.0) -> Iterator[str]:
    """`mlflow server` on a loopback port against `uri`; yields its base URL and stops it afterwards."""
    port = port or free_port()
    with serving([sys.executable, "-m", "mlflow", "server", "--backend-store-uri", uri, "--host", "127.0.0.1",
                  "--port", str(port), "--workers", "1"], port, timeout_s) as base:
        yield base


@contextmanager
def serving(command: Sequence[str], port: int, timeout_s: float = 40.0,
            env: Mapping[str, str] | None = None) -> Iterator[str]:
    """Run `command`, an MLflow server on the loopback `port`; yields its base URL once it answers /health
    (a RuntimeError with its stderr if it exits first or is silent past `timeout_s`), stops it afterwards."""
    proc = subprocess.Popen(list(command), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            env=None if env is None else dict(env))
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + timeout_s
        while True:
            if proc.poll() is not None:
                raise RuntimeError(f"mlflow server exited: {proc.stderr.read()[-2000:]}")
            try:
                with urllib.request.urlopen(f"{base}/health", timeout=2) as reply:
                    if reply.status == 200:
                        break
            except OSError:
                pass
            if time.monotonic() > deadline:
                raise RuntimeError(f"mlflow server did not answer on {base} within {timeout_s:.0f} s")
            time.sleep(0.5)
        yield base
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()


@contextmanager
def browser_page(executable: str, width: int = 1500, height: int = 900) -> Iterator["playwright.sync_api.Page"]:
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=executable, headless=True,
                                     args=["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"])
        try:
            yield browser.new_page(viewport={"width": width, "height": height})
        finally:
            browser.close()


def show(page: "playwright.sync_api.Page", url: str, expect: Sequence[str], timeout_ms: int = 15000) -> str:
    """Open `url` and wait until every text in `expect` is on the page; returns the page's text."""
    page.goto(url)
    for text in expect:
        page.get_by_text(text, exact=False).first.wait_for(timeout=timeout_ms)
    return page.inner_text("body")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description="screenshot of the evaluation runs table (make screenshot)")
    parser.add_argument("output", type=Path)
    args = parser.parse_args(argv)
    browser = find_browser()
    if browser is None:
        sys.exit("error: no chromium found (make system-deps installs Debian's chromium)")
    import mlflow

    uri = tracking_uri()
    mlflow.set_tracking_uri(uri)
    exp = mlflow.get_experiment_by_name(experiment_name(EVALUATION))
    if exp is None:
        sys.exit(f"error: no experiment {experiment_name(EVALUATION)} in {uri}: run `make repro` first")
    top = [r for r in mlflow.search_runs([exp.experiment_id], output_format="list", max_results=50)
           if "mlflow.parentRunId" not in r.data.tags]
    expect = [top[0].info.run_name] if top else [experiment_name(EVALUATION)]
    with mlflow_server(uri) as base, browser_page(browser) as page:
        show(page, f"{base}/#/experiments/{exp.experiment_id}/runs", expect, timeout_ms=60000)
        close = page.get_by_role("button", name="Close")  # MLflow 3's assistant panel hides the table
        if close.count():
            close.first.click()
        expander = page.locator("[role=gridcell] button")  # open the newest sweep: its points
        if expander.count():
            expander.first.click()
        page.wait_for_timeout(1500)
        args.output.parent.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(args.output))
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
