"""Composes conf/ into params.yaml exactly as `dvc exp run` does with hydra.enabled."""
from __future__ import annotations

import tempfile
from pathlib import Path

from voiceplan.paths import project_root


def compose_params(output: Path | None = None, overrides: list[str] | None = None) -> str:
    """Compose conf/config.yaml (with `overrides`) through DVC's own Hydra composer; return the YAML.

    Using dvc.utils.hydra.compose_and_dump keeps our `make params` byte-identical to what
    `dvc exp run` writes, so the committed params.yaml can be checked for staleness.
    """
    from dvc.utils.hydra import compose_and_dump
    from hydra.core.global_hydra import GlobalHydra

    root = project_root()
    with tempfile.TemporaryDirectory() as tmp:
        target = Path(tmp) / "params.yaml"
        GlobalHydra.instance().clear()
        compose_and_dump(target, str(root / "conf"), None, "config", str(root / ".dvc" / "plugins"),
                         overrides or [])
        text = target.read_text(encoding="utf-8")
    if output is not None:
        from voiceplan.io import write_text

        write_text(output, text)
    return text


if __name__ == "__main__":
    import sys

    print(compose_params(project_root() / "params.yaml", sys.argv[1:]) and "params.yaml composed")
