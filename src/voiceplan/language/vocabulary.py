"""Loads the words of the command language (vocabulary.yaml): one source for the generators and the parser."""
from __future__ import annotations

from functools import lru_cache
from importlib import resources
from typing import Any

import yaml


@lru_cache(maxsize=1)
def vocabulary() -> dict[str, Any]:
    with resources.files("voiceplan.language").joinpath("vocabulary.yaml").open(encoding="utf-8") as fh:
        return yaml.safe_load(fh)
