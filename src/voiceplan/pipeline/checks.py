"""The executability check every dataset producer applies before keeping an example."""
from __future__ import annotations

from voiceplan.datasets.example import Example


def executable_check(example: Example) -> str | None:
    """Drop reason when the ground-truth plan does not reach SR = 1 in the simulator, else None."""
    from voiceplan.sim import score

    result = score(example.plan, example)
    return None if result.sr == 1 else f"ground truth fails in simulator ({result.reason})"
