"""Simulator throughput benchmark (`make bench`): how many ground-truth plans per second are scored.

Without a dataset it synthesises GPSR-like examples in an arena (bring, place, find and greet, count and
tell, guide, describe, superlatives), one world per example by default (the worst case for the compiled-
world cache), so the number does not depend on other packages' generators.
"""
from __future__ import annotations

import random
import time
from collections.abc import Sequence
from typing import Any

from voiceplan.arenas.model import Arena, load_arena
from voiceplan.datasets.example import Example
from voiceplan.plans.schema import actions
from voiceplan.sim.executor import Executor
from voiceplan.sim.metrics import score
from voiceplan.world import goals as g
from voiceplan.world.state import Location, Person, WorldObject, WorldState

POSES = ("sitting", "standing", "lying")
COLORS = ("blue", "red", "white", "black", "yellow")
GARMENTS = ("t shirt", "shirt", "sweater", "jacket")


def synth_world(arena: Arena, rng: random.Random, n_people: int = 3) -> WorldState:
    """A world in `arena`: every arena object once on a random placement, a few people at random places."""
    placements = [loc.name for loc in arena.placements]
    locations = [Location(name=loc.name, room=loc.room, placement=loc.placement, x=loc.x, y=loc.y, door=loc.door,
                          openable=loc.door, is_open=True) for loc in arena.locations]
    objects = [WorldObject(id=f"{o.name.replace(' ', '_')}_1", name=o.name, category=o.category,
                           location=rng.choice(placements), size_cm=o.size_cm, weight_g=o.weight_g,
                           width_cm=o.width_cm, color=rng.choice(COLORS)) for o in arena.objects]
    by_name = {n.name: n for n in arena.names}  # distinct names, so a name denotes one person
    names = [by_name[k] for k in rng.sample(sorted(by_name), n_people)]
    spots = [loc.name for loc in arena.locations if not loc.door and loc.name != arena.start]
    people = [Person(id=f"p{i}", name=n.name, gender=n.gender, location=rng.choice(spots), pose=rng.choice(POSES),
                     gesture=rng.choice(arena.gestures), color=rng.choice(COLORS), garment=rng.choice(GARMENTS))
              for i, n in enumerate(names)]
    return WorldState(arena=arena.name, rooms=list(arena.rooms), locations=locations, objects=objects,
                      people=people, robot_location=arena.start, operator_location=arena.start)


def _room(world: WorldState, place: str) -> str:
    return world.room_of(place) or place


def synth_example(world: WorldState, rng: random.Random, i: int) -> Example:
    """One command's ground-truth plan and goals in `world`, from a handful of GPSR task shapes."""
    obj = rng.choice(world.objects)
    person = rng.choice(world.people)
    dest = rng.choice([loc.name for loc in world.locations if loc.placement and loc.name != obj.location])
    kind = rng.randrange(7)
    if kind == 0:
        task, plan = "bring_me", actions(
            {"action": "move_to", "destination": obj.location}, {"action": "pick", "object": obj.name},
            {"action": "move_to", "destination": "operator"}, {"action": "give", "person": "operator"})
        goals = [g.Holding(person="operator", object=obj.id)]
    elif kind == 1:
        task, plan = "take_to", actions(
            {"action": "move_to", "destination": obj.location},
            {"action": "find_object", "object": obj.name, "output": "obj"}, {"action": "pick", "object": "obj"},
            {"action": "move_to", "destination": dest}, {"action": "place", "destination": dest})
        goals = [g.ObjectAt(object=obj.id, location=dest)]
    elif kind == 2:
        task, plan = "greet", actions(
            {"action": "move_to", "destination": _room(world, person.location)},
            {"action": "find_person", "person": person.name, "output": "p"},
            {"action": "say", "person": "p", "text": "hello"})
        goals = [g.FoundPerson(person=person.id), g.Told(person=person.id, text="Hello!")]
    elif kind == 3:
        task, plan = "count_objects", actions(
            {"action": "move_to", "destination": obj.location},
            {"action": "count", "object": obj.category, "output": "n"},
            {"action": "move_to", "destination": "operator"},
            {"action": "say", "text": f"there are {{n}} {obj.category}"})
        goals = [g.Told(person="operator", about={"count": obj.category, "info": None, "in": obj.location})]
    elif kind == 4:
        task, plan = "guide", actions(
            {"action": "move_to", "destination": _room(world, person.location)},
            {"action": "find_person", "person": "person", "person_info": person.pose, "output": "p"},
            {"action": "guide", "person": "p", "destination": dest})
        goals = [g.Guided(person=person.id, location=dest), g.PersonAt(person=person.id, location=dest)]
        here = [p for p in world.people if _room(world, p.location) == _room(world, person.location)
                and p.pose == person.pose]
        goals = goals if here[0].id == person.id else [g.Guided(person=here[0].id, location=dest)]
    elif kind == 5:
        task, plan = "describe_person", actions(
            {"action": "move_to", "destination": person.location},
            {"action": "find_person", "person": person.name, "output": "p"},
            {"action": "describe", "person": "p", "person_info": "pose", "output": "d"},
            {"action": "move_to", "destination": "operator"}, {"action": "say", "text": "{d}"})
        goals = [g.Told(person="operator", about={"attribute": "pose", "person": person.id})]
    else:
        heaviest = max((o for o in world.objects if o.location == obj.location), key=lambda o: o.weight_g)
        task, plan = "heaviest_object", actions(
            {"action": "move_to", "destination": obj.location},
            {"action": "find_object", "object": "object", "object_info": "heaviest", "output": "h"},
            {"action": "move_to", "destination": "operator"}, {"action": "say", "text": "it is the {h}"})
        goals = [g.Told(person="operator", about={"object": heaviest.id})]
    return Example(id=f"bench-{i:05d}", source="gpsr", split="bench", task_type=task, command=task, frame={},
                   plan=plan, goals=goals, world=world, map={})


def synth_examples(n: int, seed: int = 0, arena: str | Arena = "gpsr2018",
                   n_worlds: int | None = None) -> list[Example]:
    """`n` synthetic examples over `n_worlds` distinct worlds (default: one world each)."""
    rng = random.Random(seed)
    arena = arena if isinstance(arena, Arena) else load_arena(arena)
    worlds = [synth_world(arena, rng) for _ in range(n_worlds or n)]
    return [synth_example(worlds[i % len(worlds)], rng, i) for i in range(n)]


def bench_simulator(n_plans: int = 7000, examples: Sequence[Example] | None = None, seed: int = 0,
                    n_worlds: int | None = None) -> dict[str, Any]:
    """Score `n_plans` ground-truth plans (from `examples`, else synthesised); returns throughput numbers.

    The timed loop includes compiling each distinct world (cache misses) and checking every goal.
    """
    if examples is None:
        examples = synth_examples(n_plans, seed=seed, n_worlds=n_worlds)
    examples = list(examples)[:n_plans]
    executor = Executor()
    start = time.perf_counter()
    scores = [score(ex.plan, ex, executor) for ex in examples]
    seconds = time.perf_counter() - start
    n_actions = sum(len(ex.plan.actions) for ex in examples)
    return {
        "plans": len(examples),
        "actions": n_actions,
        "distinct_worlds": executor.cache.misses,
        "seconds": round(seconds, 3),
        "plans_per_s": round(len(examples) / seconds, 1) if seconds else None,
        "firings_per_s": round(executor.firings / seconds, 1) if seconds else None,
        "sr": round(sum(s.sr for s in scores) / len(scores), 4) if scores else None,
        "failures": [s.reason for s in scores if s.sr < 1][:5],
    }


if __name__ == "__main__":
    import json

    print(json.dumps(bench_simulator(), indent=2))
