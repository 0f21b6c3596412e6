"""ALFRED -> voiceplan examples: locating the data, and converting trajectories into plans, goals and worlds."""
from voiceplan.alfred.convert import convert_split, convert_trajectory, dataset_split
from voiceplan.alfred.scene import Unconvertible, build_scene
from voiceplan.alfred.source import (
    ALFRED_URL,
    SPLITS,
    AlfredSourceError,
    check_root,
    locate_alfred,
    locate_layouts,
)

__all__ = [
    "ALFRED_URL", "SPLITS", "AlfredSourceError", "Unconvertible", "build_scene", "check_root",
    "convert_split", "convert_trajectory", "dataset_split", "locate_alfred", "locate_layouts",
]
