"""Matplotlib figures written atomically as PNG (they render offline, unlike dvc's HTML plots)."""
from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

from voiceplan.io import atomic_path


def bar_chart(values: Mapping[str, float], path: str | Path, title: str, xlabel: str) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = list(values)[::-1]
    fig, ax = plt.subplots(figsize=(7, 0.45 * len(labels) + 1.2))
    bars = ax.barh(labels, [values[k] for k in labels], color="#4c72b0")
    ax.bar_label(bars, padding=3)
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.margins(x=0.12)
    fig.tight_layout()
    target = Path(path)
    with atomic_path(target) as tmp:
        # metadata without a timestamp keeps the PNG byte-identical across reruns
        fig.savefig(tmp, format="png", dpi=110, metadata={"Software": None})
    plt.close(fig)
    return target
