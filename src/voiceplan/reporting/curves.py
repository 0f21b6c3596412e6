"""Metric-versus-WER curves (the paper's Fig. 4) as PNG."""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

from voiceplan.metric_table import SPELLED
from voiceplan.reporting.figures import save_png


def wer_curves(rows: Sequence[Mapping[str, float | str]], path: str | Path, title: str,
               metrics: Sequence[str] = ("sr", "ec", "empty", "sr_or_empty"), note: str | None = None) -> Path:
    """One panel per split; `rows` hold `split`, `wer` and the metrics."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    splits = list(dict.fromkeys(str(r["split"]) for r in rows))
    fig, axes = plt.subplots(1, len(splits), figsize=(5 * len(splits), 3.6), squeeze=False, sharey=True)
    for ax, split in zip(axes[0], splits):
        mine = sorted((r for r in rows if r["split"] == split), key=lambda r: float(r["wer"]))
        wers = [float(r["wer"]) for r in mine]
        for metric in metrics:
            ax.plot(wers, [float(r[metric]) for r in mine], marker="o", label=SPELLED.get(metric, metric))
        ax.set_title(split)
        ax.set_xlabel("word error rate")
        ax.set_ylim(-0.02, 1.02)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("rate")
    axes[0][-1].legend(loc="best", fontsize=8)
    fig.suptitle(title)
    if note:
        fig.text(0.5, 0.005, note, ha="center", va="bottom", fontsize=8, style="italic")
        fig.subplots_adjust(bottom=0.2)
    return save_png(fig, path)
