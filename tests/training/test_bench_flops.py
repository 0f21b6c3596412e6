"""The training benchmark's FLOP count (reports/bench/train.json, share of the GEMM rate): the shared prefix is
counted once per micro-batch, the LM head only on the positions projected, attention on the causal pairs."""
from __future__ import annotations

import pytest

pytest.importorskip("torch")


def test_step_flops_counts_what_is_computed():
    from voiceplan.bench.train import step_flops

    shape = {"linear_params": 1000, "hidden": 4, "layers": 2, "vocab": 10}
    whole = step_flops({"rows": 2, "width": 6, "prefix": 0, "head_tokens": 12}, shape)
    # 12 tokens through the linear layers (4 FLOPs a weight and token), the head on 12 positions, and
    # 2 rows x 6 x 6 / 2 causal pairs x 2 layers x hidden 4 x 8 FLOPs a pair
    assert whole == 4 * 1000 * 12 + 4 * 4 * 10 * 12 + 8 * 2 * 4 * (2 * 6 * 3)
    shared = step_flops({"rows": 2, "width": 6, "prefix": 4, "head_tokens": 3}, shape)
    # the prefix once (4 tokens) plus 2 own tokens a row; pairs: 4 x 4 / 2 + 2 x 2 x (4 + 1)
    assert shared == 4 * 1000 * 8 + 4 * 4 * 10 * 3 + 8 * 2 * 4 * (8 + 20)
    assert shared < whole
