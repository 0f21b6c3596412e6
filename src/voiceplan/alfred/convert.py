"""Convert one ALFRED split into voiceplan examples (plan, goals, world state, semantic map).

Why the shape: the pipeline needs, per split, the examples plus an account of what was left out and why
(slicing tasks, plans the executor cannot replay), so the dataset report can state its own coverage.
Output is a pure function of the input files and the arguments: same input, same seed -> same bytes.
"""
from __future__ import annotations

import random
from collections import Counter
from collections.abc import Callable
from pathlib import Path
from typing import Any, Literal

from tqdm import tqdm

from voiceplan.alfred.layouts import load_layout
from voiceplan.alfred.scene import Unconvertible, build_scene
from voiceplan.alfred.source import SPLITS, check_root
from voiceplan.alfred.trajectory import Trajectory, TrajectoryError, load_trajectory, trajectory_paths
from voiceplan.arenas.semantic_map import semantic_map
from voiceplan.datasets.example import Example

Annotations = Literal["first", "all"]
SLICES = "slices"
EMPTY_INSTRUCTION = "empty_instruction"


def dataset_split(split: str) -> str:
    """voiceplan split name of an ALFRED split: `valid_seen` -> `alfred_valid_seen`."""
    return f"alfred_{split}"


def example_id(traj: Trajectory, ann_idx: int) -> str:
    return f"alfred/{traj.key}/{ann_idx}"


def frame_of(traj: Trajectory) -> dict[str, Any]:
    """The semantic frame: the task type and ALFRED's non-empty PDDL parameters."""
    return {"task": traj.task_type, **{k: v for k, v in sorted(traj.pddl_params.items()) if v not in ("", None, False)}}


def _spread(paths: list[Path], limit: int | None) -> list[Path]:
    """`limit` trajectories evenly spread over the sorted list (so every task type is represented)."""
    if limit is None or limit >= len(paths):
        return paths
    if limit <= 0:
        return []
    return [paths[(i * len(paths)) // limit] for i in range(limit)]


def convert_trajectory(traj: Trajectory, layouts_dir: str | Path | None = None,
                       annotations: Annotations = "first", map_omit_share: float = 0.0,
                       seed: int = 0) -> list[Example]:
    """Examples of one trajectory (one per annotation with "all"); raises Unconvertible with the drop
    reason."""
    if traj.slices:
        raise Unconvertible(SLICES)
    scene = build_scene(traj, load_layout(layouts_dir, traj.floor_plan))
    indices = range(len(traj.instructions)) if annotations == "all" else range(min(1, len(traj.instructions)))
    examples = []
    for ann_idx in indices:
        command = traj.instructions[ann_idx]
        if not command:
            continue
        eid = example_id(traj, ann_idx)
        examples.append(Example(
            id=eid, source="alfred", split=dataset_split(traj.split), task_type=traj.task_type,
            command=command, frame=frame_of(traj), plan=scene.plan, goals=scene.goals, world=scene.world,
            map=semantic_map(scene.world, map_omit_share, random.Random(f"{seed}/{eid}"))))
    if not examples:
        raise Unconvertible(EMPTY_INSTRUCTION)
    return examples


def convert_split(
    root: str | Path,
    split: str,
    layouts_dir: str | Path | None = None,
    annotations: Annotations = "first",
    map_omit_share: float = 0.0,
    seed: int = 0,
    limit: int | None = None,
    check: Callable[[Example], str | None] | None = None,
    progress: bool = True,
) -> tuple[list[Example], dict[str, Any]]:
    """All examples of one ALFRED split and a report {"trajectories", "kept", "kept_trajectories",
    "dropped": {reason: n}}; `kept` counts examples, `dropped` trajectories.

    `limit` converts only that many trajectories, evenly spread over the sorted split; `check` (e.g. the
    simulator's ground-truth check) returns a drop reason for an example or None to keep it.
    """
    if split not in SPLITS:
        raise ValueError(f"unknown ALFRED split {split!r}; expected one of {', '.join(SPLITS)}")
    if annotations not in ("first", "all"):
        raise ValueError(f"annotations must be 'first' or 'all', not {annotations!r}")
    if not 0.0 <= map_omit_share <= 1.0:
        raise ValueError(f"map_omit_share must be in [0, 1], not {map_omit_share}")
    base = check_root(root)
    paths = _spread(trajectory_paths(base, split), limit)
    examples: list[Example] = []
    dropped: Counter[str] = Counter()
    kept_trajectories = 0
    for path in tqdm(paths, desc=f"alfred {split}", unit="traj", disable=not progress):
        try:
            converted = convert_trajectory(load_trajectory(path, split), layouts_dir, annotations,
                                           map_omit_share, seed)
        except (TrajectoryError, Unconvertible) as exc:
            dropped[exc.reason] += 1
            continue
        if check is not None:
            reasons = [r for r in map(check, converted) if r]
            if reasons:
                dropped[reasons[0]] += 1
                continue
        examples.extend(converted)
        kept_trajectories += 1
    report = {"split": dataset_split(split), "trajectories": len(paths), "kept": len(examples),
              "kept_trajectories": kept_trajectories, "dropped": dict(sorted(dropped.items()))}
    return examples, report
