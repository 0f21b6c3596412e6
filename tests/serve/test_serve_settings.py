"""conf/serve typed once, the CLI's options over it, and which hosts the service listens on without asking."""
from __future__ import annotations

import pytest

from voiceplan.serve.cli import check_host
from voiceplan.serve.settings import serve_settings


def test_conf_serve_is_read_and_options_given_override_it() -> None:
    settings = serve_settings()
    assert settings.host == "127.0.0.1" and settings.max_batch >= 1
    changed = settings.replace(port=0, max_batch=None, batch_window_ms=2.5)
    assert (changed.port, changed.max_batch, changed.batch_window_ms) == (0, settings.max_batch, 2.5)
    with pytest.raises(ValueError, match="max_batch"):
        settings.replace(max_batch=0)


@pytest.mark.parametrize("host", ["127.0.0.1", "127.0.0.2", "::1", "localhost"])
def test_loopback_needs_nothing(host: str) -> None:
    check_host(host, allow_remote=False)


@pytest.mark.parametrize("host", ["0.0.0.0", "::", "192.168.1.10", "robot.local"])
def test_any_other_host_needs_allow_remote(host: str) -> None:
    with pytest.raises(ValueError, match="--allow-remote"):
        check_host(host, allow_remote=False)
    check_host(host, allow_remote=True)
