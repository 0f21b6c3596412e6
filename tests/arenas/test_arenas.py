import random

import pytest

from voiceplan.arenas.model import load_arena
from voiceplan.arenas.semantic_map import semantic_map
from voiceplan.commands.builder import WorldBuilder


@pytest.mark.parametrize("name", ["gpsr2018", "robocup2024"])
def test_arena_is_consistent(name):
    arena = load_arena(name)
    rooms = set(arena.rooms)
    assert arena.start in {loc.name for loc in arena.locations}
    assert all(loc.room in rooms for loc in arena.locations)
    for cat in arena.categories:
        if cat.default_location:
            assert arena.location(cat.default_location).placement
    assert {o.category for o in arena.objects} <= {c.name for c in arena.categories}
    assert arena.names and arena.questions and arena.gestures


def test_unknown_arena_names_the_known_ones():
    with pytest.raises(FileNotFoundError, match="gpsr2018"):
        load_arena("nowhere")


def test_semantic_map_follows_fig2():
    arena = load_arena("robocup2024")
    builder = WorldBuilder(arena, random.Random(0))
    builder.add_object("cola", location="kitchen cabinet")
    world = builder.build()
    smap = semantic_map(world)
    kitchen = next(r for r in smap["rooms"] if r["name"] == "kitchen")
    cabinet = next(s for s in kitchen["contains_surfaces"] if s["name"] == "kitchen cabinet")
    assert cabinet["contains_objects"] == ["cola"]
    # straight-line distance from the entrance (3.3, 8.8) to the cabinet (8.3, 4.5)
    assert cabinet["distance"] == pytest.approx(6.595, abs=1e-3)
    assert any(loc["name"] == "trashcan" for loc in kitchen["contains_locations"])


def test_map_may_omit_objects_but_world_keeps_them():
    arena = load_arena("gpsr2018")
    builder = WorldBuilder(arena, random.Random(1))
    for _ in range(40):
        builder.add_object()
    world = builder.build()
    smap = semantic_map(world, omit_share=0.5, rng=random.Random(3))
    shown = sum(len(s["contains_objects"]) for r in smap["rooms"] for s in r["contains_surfaces"])
    assert 0 < shown < len(world.objects) == 40
