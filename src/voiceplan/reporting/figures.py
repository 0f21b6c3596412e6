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
    return save_png(fig, path)


def save_png(fig: "matplotlib.figure.Figure", path: str | Path) -> Path:
    """Write `fig` atomically and close it; no timestamp metadata, so reruns give identical bytes."""
    import matplotlib.pyplot as plt

    fig.tight_layout(rect=(0, 0.05 if fig.texts else 0, 1, 1))
    target = Path(path)
    with atomic_path(target) as tmp:
        fig.savefig(tmp, format="png", dpi=110, metadata={"Software": None})
    plt.close(fig)
    return target
