"""Dataset records shared by every source (generated commands, ALFRED) and every consumer."""
from voiceplan.datasets.example import Example

__all__ = ["Example"]
