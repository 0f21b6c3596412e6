"""The learning curve of a fine-tuning run: dev action success (and SR) and training loss against steps."""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from voiceplan.reporting.figures import save_png


def train_curve(curve: Sequence[Mapping[str, Any]], losses: Sequence[Mapping[str, Any]], path: str | Path,
                title: str, note: str | None = None) -> Path:
    """Two panels sharing the step axis: dev metrics per evaluation (best marked), loss per logged step."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 5.2), sharex=True)
    steps = [int(e["step"]) for e in curve]
    for key, label in (("dev_action_success", "dev action success"), ("dev_sr", "dev SR")):
        if curve and key in curve[0]:
            top.plot(steps, [float(e[key]) for e in curve], marker="o", label=label)
    best = [e for e in curve if e.get("best")]
    if best:
        top.scatter([int(best[-1]["step"])], [float(best[-1]["dev_action_success"])], s=120, facecolors="none",
                    edgecolors="black", zorder=3, label="kept adapter")
    top.set_ylim(-0.02, 1.02)
    top.set_ylabel("rate")
    top.grid(alpha=0.3)
    if curve:
        top.legend(loc="best", fontsize=8)
    if losses:
        bottom.plot([int(e["step"]) for e in losses], [float(e["loss"]) for e in losses], color="#c44e52", lw=1)
    bottom.set_ylabel("training loss")
    bottom.set_xlabel("optimizer step")
    bottom.grid(alpha=0.3)
    if not curve and not losses:
        top.text(0.5, 0.5, "no training", ha="center", va="center", transform=top.transAxes)
    fig.suptitle(title)
    if note:
        fig.text(0.5, 0.005, note, ha="center", va="bottom", fontsize=8, style="italic")
        fig.subplots_adjust(bottom=0.15)
    return save_png(fig, path)
