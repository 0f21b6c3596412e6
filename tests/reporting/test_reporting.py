"""voiceplan.reporting: markdown tables read the same everywhere, figures are PNGs with identical bytes
on every rerun (so DVC and git see no change when nothing changed)."""
from __future__ import annotations

from pathlib import Path

from voiceplan.reporting.curves import wer_curves
from voiceplan.reporting.figures import bar_chart
from voiceplan.reporting.tables import markdown_table, write_markdown

ROWS = [{"split": s, "wer": w, "sr": 1 - w, "ec": 1 - w / 2, "empty": w, "sr_or_empty": 1.0}
        for s in ("seen", "unseen") for w in (0.5, 0.0, 1.0)]


def test_markdown_table_formats_cells() -> None:
    table = markdown_table({"a": {"n": 3, "sr": 0.5, "gc": None}, "b": {"n": 1, "sr": 1.0}}, ["n", "sr", "gc"],
                           first="split")
    assert table == ("| split | n | sr | gc |\n|---|---|---|---|\n"
                     "| a | 3 | 0.500 |  |\n| b | 1 | 1.000 |  |\n")


def test_write_markdown_sections(tmp_path: Path) -> None:
    path = write_markdown(tmp_path / "t" / "x.md", "Title", [("One", "| a |\n"), ("Two", "| b |\n")])
    assert path.read_text(encoding="utf-8") == "# Title\n\n## One\n\n| a |\n\n## Two\n\n| b |\n"
    assert [p.name for p in path.parent.iterdir()] == ["x.md"]  # atomic: no temporary file left


def test_figures_are_deterministic_pngs(tmp_path: Path) -> None:
    for name, draw in {
        "bars": lambda p: bar_chart({"gpsr": 962, "alfred": 5642}, p, title="examples", xlabel="examples"),
        "curves": lambda p: wer_curves(ROWS, p, title="baseline", note="a note"),
    }.items():
        first, second = draw(tmp_path / f"{name}1.png"), draw(tmp_path / f"{name}2.png")
        assert first.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert first.read_bytes() == second.read_bytes(), name


def test_wer_curves_do_not_depend_on_row_order(tmp_path: Path) -> None:
    a = wer_curves(ROWS, tmp_path / "a.png", title="t")
    b = wer_curves(sorted(ROWS, key=lambda r: (r["split"], r["wer"])), tmp_path / "b.png", title="t")
    c = wer_curves(ROWS[:3], tmp_path / "c.png", title="t")
    assert a.read_bytes() == b.read_bytes() != c.read_bytes()
