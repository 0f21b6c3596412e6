"""The service's settings: conf/serve/<name>.yaml, typed once, with the CLI's options over them."""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

from voiceplan.config import conf_group

GROUP = "serve"   # conf/serve/<name>.yaml


@dataclass(frozen=True)
class ServeSettings:
    """See conf/serve/default.yaml for each value's meaning and why it is what it is (no defaults here: the
    values live in conf/ only)."""

    host: str
    port: int
    planner: str
    asr: str
    max_batch: int
    batch_window_ms: float
    max_body_bytes: int
    max_audio_bytes: int
    shutdown_timeout_s: float

    def __post_init__(self) -> None:
        if self.max_batch < 1 or self.max_body_bytes < 1 or self.max_audio_bytes < 1:
            raise ValueError("conf/serve: max_batch, max_body_bytes and max_audio_bytes must be at least 1")
        if self.batch_window_ms < 0 or self.shutdown_timeout_s < 0 or not 0 <= self.port <= 65535:
            raise ValueError("conf/serve: batch_window_ms and shutdown_timeout_s must be at least 0, port 0-65535")

    def replace(self, **changes: Any) -> ServeSettings:
        """These settings with the values in `changes` that are not None (the CLI's options given)."""
        return dataclasses.replace(self, **{k: v for k, v in changes.items() if v is not None})


def serve_settings(name: str = "default") -> ServeSettings:
    """conf/serve/`name`.yaml; a key ServeSettings does not know is a ValueError naming the file."""
    try:
        return ServeSettings(**conf_group(GROUP, name))
    except TypeError as exc:
        raise ValueError(f"conf/{GROUP}/{name}.yaml: {exc}") from None
