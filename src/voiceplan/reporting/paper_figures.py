"""The paper's three result figures drawn from our metrics files: Fig. 3 (seen vs unseen), Fig. 4 (metrics
against WER), Fig. 5 (adaptation ablation). Each function returns the PNG and the rows it drew (the same
data goes to reports/plots/ for `dvc plots`). Sample sizes and the model are written on every figure, every
rate carries its 95 % Wilson interval as an error bar (and as `<metric>_ci95` in the plot data), and a planner
with no results yet is left out and the figure says so. In Fig. 4 the metrics of one planner get their own
marker and a small horizontal offset, so lines that coincide (SR and "SR or empty" where no plan is empty)
stay visible.
"""
from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from voiceplan.metric_table import LABELS
from voiceplan.reporting.figures import save_png
from voiceplan.reporting.intervals import wilson
from voiceplan.reporting.measured import Measured

PLANNER_LABELS = {"llm": "LLM planner", "rule": "rule-based baseline"}
NOT_YET = "LLM results not yet produced (stages evaluate_llm_untrained / evaluate_llm_*)"
MARKERS = ("o", "s", "^", "D", "v")
CI_NOTE = "Error bars: 95 % Wilson intervals."


def with_ci(row: dict[str, Any], metrics: Sequence[str]) -> dict[str, Any]:
    """The row plus `<metric>_ci95` = [low, high] for each metric, on the row's n."""
    for metric in metrics:
        interval = wilson(float(row[metric]), int(row["n"]))
        row[f"{metric}_ci95"] = [round(interval.low, 4), round(interval.high, 4)]
    return row


def yerr(rows: Sequence[dict[str, Any]], metric: str) -> list[list[float]]:
    """matplotlib's asymmetric error bars (below, above) from the rows' intervals."""
    return [[max(0.0, r[metric] - r[f"{metric}_ci95"][0]) for r in rows],
            [max(0.0, r[f"{metric}_ci95"][1] - r[metric]) for r in rows]]


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _footer(fig: Any, text: str) -> None:
    fig.text(0.5, 0.01, text, ha="center", va="bottom", fontsize=7.5, style="italic")


def generalization(measured: Measured, groups: Sequence[Sequence[str]], path: str | Path, model: str,
                   profile: str) -> tuple[Path, list[dict[str, Any]]]:
    """Fig. 3: SR, GC and EC on seen vs unseen splits, LLM (trained, GCD) beside the rule-based baseline."""
    plt = _pyplot()
    planners = [p for p in ("llm", "rule") if any(measured.clean(p, s) for g in groups for s in g)]
    splits = [s for g in groups for s in g if any(measured.clean(p, s) for p in planners)]
    rows = [with_ci({"planner": p, "split": s, "label": f"{p} {s}",
                     **{m: float(measured.clean(p, s)[m]) for m in ("sr", "gc", "ec")},
                     "n": int(measured.clean(p, s)["n"])}, ("sr", "gc", "ec"))
            for p in planners for s in splits if measured.clean(p, s)]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2), sharey=True)
    width = 0.8 / max(1, len(planners))
    for ax, metric in zip(axes, ("sr", "gc", "ec")):
        for i, planner in enumerate(planners):
            mine = {r["split"]: r for r in rows if r["planner"] == planner}
            xs = [j + (i - (len(planners) - 1) / 2) * width for j in range(len(splits))]
            present = [r for s in splits for r in [mine.get(s)]]
            bars = ax.bar(xs, [r[metric] if r else 0.0 for r in present], width, label=PLANNER_LABELS[planner])
            shown = [(x, r) for x, r in zip(xs, present) if r]
            ax.errorbar([x for x, _ in shown], [r[metric] for _, r in shown], yerr=yerr([r for _, r in shown], metric),
                        fmt="none", ecolor="0.25", elinewidth=0.8, capsize=2)
            ax.bar_label(bars, fmt="%.2f", fontsize=7, padding=1)
        ax.set_xticks(range(len(splits)))
        sizes = {s: "/".join(str(r["n"]) for r in rows if r["split"] == s) for s in splits}
        ax.set_xticklabels([f"{s}\n(n={sizes[s]})" for s in splits], fontsize=7.5, rotation=15)
        ax.set_title(LABELS[metric])
        ax.set_ylim(0, 1.1)
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_ylabel("rate")
    axes[-1].legend(fontsize=8, loc="upper right")
    fig.suptitle(f"Seen vs unseen environments (Fig. 3) - model {model}, profile {profile}")
    _footer(fig, f"n = examples per split (LLM/rule). {CI_NOTE} " + ("" if "llm" in planners else NOT_YET))
    return save_png(fig, path), rows


def wer_sweep(measured: Measured, splits: Sequence[str], path: str | Path, adaptation: str, model: str,
              profile: str, metrics: Sequence[str] = ("sr", "ec", "empty", "sr_or_empty")) -> tuple[Path, list[dict[str, Any]]]:
    """Fig. 4: metrics against simulated WER per split (LLM solid, rule dashed), plus the spoken sample."""
    plt = _pyplot()
    series = [("llm", adaptation), ("rule", "none")]
    rows = []
    for planner, adapt in series:
        for split in splits:
            for wer in measured.levels(planner, adapt, split):
                point = measured.point(planner, adapt, split, wer)
                rows.append(with_ci({"planner": planner, "adaptation": adapt, "split": split, "wer": wer,
                                     "n": int(point["n"]), **{m: float(point[m]) for m in metrics}}, metrics))
    fig, axes = plt.subplots(1, len(splits), figsize=(5.5 * len(splits), 4), squeeze=False, sharey=True)
    colors = dict(zip(metrics, ("C0", "C1", "C2", "C3")))
    for ax, split in zip(axes[0], splits):
        for planner, _ in series:
            mine = [r for r in rows if r["planner"] == planner and r["split"] == split]
            for k, metric in enumerate(metrics):
                if mine:
                    shift = (k - (len(metrics) - 1) / 2) * 0.01      # coinciding lines stay apart
                    ax.errorbar([r["wer"] + shift for r in mine], [r[metric] for r in mine], yerr=yerr(mine, metric),
                                color=colors[metric], linestyle="-" if planner == "llm" else "--",
                                marker=MARKERS[k % len(MARKERS)], markersize=4, capsize=2, elinewidth=0.7,
                                linewidth=1.2, label=f"{LABELS[metric]} ({planner})")
        asr = measured.asr.get(split)
        for planner, adapt in series:
            spoken = measured.spoken(planner, adapt, split)
            if spoken and asr:     # the spoken sample sits at the recogniser's measured WER
                ax.plot([asr["wer_first"]], [spoken["sr"]], marker="*" if planner == "llm" else "X", markersize=11,
                        color="k" if planner == "llm" else "0.45", linestyle="none",
                        label=f"SR, spoken sample ({planner}, n={spoken['n']})")
                rows.append(with_ci({"planner": planner, "adaptation": adapt, "split": split,
                                     "wer": float(asr["wer_first"]), "spoken": True, "n": int(spoken["n"]),
                                     **{m: float(spoken[m]) for m in metrics}}, metrics))
        sizes = sorted({r["n"] for r in rows if r["split"] == split and not r.get("spoken")})
        ax.set_title(f"{split} (n={'/'.join(map(str, sizes))} per level)", fontsize=9)
        ax.set_xlabel("word error rate")
        ax.set_ylim(-0.02, 1.05)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("rate")
    axes[0][-1].legend(fontsize=7, loc="center left", bbox_to_anchor=(1.02, 0.5))
    fig.suptitle(f"Metrics under simulated ASR errors (Fig. 4) - LLM {model} ({adaptation}), profile {profile}")
    has_llm = any(r["planner"] == "llm" for r in rows)
    _footer(fig, "solid: LLM planner, dashed: rule-based baseline; each metric its marker, shifted slightly "
                 f"along WER. {CI_NOTE} " + ("" if has_llm else NOT_YET))
    return save_png(fig, path), rows


def ablation(measured: Measured, adaptations: Sequence[str], splits: Sequence[str], path: str | Path, model: str,
             profile: str, metrics: Sequence[str] = ("sr", "ec", "invalid")) -> tuple[Path, list[dict[str, Any]]]:
    """Fig. 5: SR, EC and invalid-plan rate per adaptation on the clean (WER 0) eval splits, averaged over
    splits; the rule-based baseline is the reference bar."""
    plt = _pyplot()
    rows = []
    for planner, adapt in [("llm", a) for a in adaptations] + [("rule", "none")]:
        points = [measured.point(planner, adapt, s, 0.0) for s in splits]
        if points and all(points):
            rows.append(with_ci({"planner": planner, "adaptation": adapt if planner == "llm" else "rule-based",
                                 "n": sum(int(p["n"]) for p in points),
                                 **{m: sum(float(p[m]) for p in points) / len(points) for m in metrics}}, metrics))
    fig, ax = plt.subplots(figsize=(max(6, 1.4 * len(rows) + 3), 4))
    width = 0.8 / len(metrics)
    for i, metric in enumerate(metrics):
        xs = [j + (i - (len(metrics) - 1) / 2) * width for j in range(len(rows))]
        bars = ax.bar(xs, [r[metric] for r in rows], width, label=LABELS[metric])
        ax.errorbar(xs, [r[metric] for r in rows], yerr=yerr(rows, metric), fmt="none", ecolor="0.25",
                    elinewidth=0.8, capsize=2)
        ax.bar_label(bars, fmt="%.2f", fontsize=7, padding=1)
    ax.set_xticks(range(len(rows)))
    ax.set_xticklabels([f"{r['adaptation']}\n(n={r['n']})" for r in rows], fontsize=8)
    ax.set_ylim(0, 1.1)
    ax.set_ylabel("rate")
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"Adaptation ablation (Fig. 5) - model {model}, profile {profile}\n"
                 f"clean commands of {', '.join(splits)}", fontsize=10)
    _footer(fig, CI_NOTE + ("" if any(r["planner"] == "llm" for r in rows) else " " + NOT_YET))
    return save_png(fig, path), rows
