"""The name pools and the leak rule: no name that only the unseen arena has can be drawn (issue 37)."""
from __future__ import annotations

import re

import pytest
import yaml

from voiceplan.arenas.model import load_arena
from voiceplan.augment.pools import UnseenNames, default_pools_path, fold, load_pools
from voiceplan.config import pipeline_config
from voiceplan.language.vocabulary import vocabulary
from voiceplan.sim.vocabulary import norm
from voiceplan.sim.vocabulary import vocabulary as sim_vocabulary


@pytest.fixture(scope="module")
def arenas():
    cfg = pipeline_config()
    return load_arena(cfg.arenas.seen), load_arena(cfg.arenas.unseen)


@pytest.fixture(scope="module")
def pools(arenas):
    return load_pools(*arenas)


def _names(arena) -> set[str]:
    """An arena's names, lower case, read from the arena itself (not through the code under test)."""
    return {n.lower() for n in [*arena.rooms, *(loc.name for loc in arena.locations), *(o.name for o in arena.objects),
                                *(c.name for c in arena.categories), *(c.singular for c in arena.categories),
                                *(p.name for p in arena.names)]}


def test_the_rule_on_the_two_arenas(arenas):
    rule = UnseenNames.of(*arenas)
    assert {"shelf", "cola", "sophie", "kitchen counter", "coffee table", "cleaning supply"} <= rule.names
    assert {"cabinet", "coffee", "lounge", "chair", "water"} <= rule.words
    for shared in ("kitchen", "sponge", "dish", "living room", "robin", "table", "counter"):
        assert shared not in rule.names and shared not in rule.words, shared
    assert rule.find("Put the Coffee Tables by the sponges, the KITCHEN and two peaches") == ["Coffee Tables", "peaches"]


def test_no_pool_name_is_unique_to_the_unseen_arena(arenas, pools):
    seen, unseen = (_names(a) for a in arenas)
    seen_words = {w for n in seen for w in n.split()}
    only = {n for n in unseen - seen if fold(n) not in {fold(s) for s in seen}}
    only_words = {w for n in only for w in n.split() if w not in seen_words}
    for name in pools.all_names():
        key = name.lower()
        assert key not in only, name
        assert not set(key.split()) & only_words, name
    # the file lists some on purpose: the loader is what removes them
    raw = default_pools_path().read_text(encoding="utf-8")
    for planted in ("coffee table", "floor lamp", "sparkling water", "office", "milk", "Sophie", "lounge chair"):
        assert re.search(rf"\b{planted}\b", raw), planted
        assert planted in pools.dropped and planted not in pools.all_names()


def test_the_rule_follows_the_arena_config(arenas, tmp_path):
    seen, unseen = arenas
    widened = unseen.model_copy(update={"rooms": [*unseen.rooms, "conservatory"]})
    assert "conservatory" in load_pools(seen, unseen).rooms
    assert "conservatory" not in load_pools(seen, widened).rooms


def test_a_name_listed_twice_is_refused(arenas, tmp_path):
    raw = yaml.safe_load(default_pools_path().read_text(encoding="utf-8"))
    raw["places"].append("Pretzel")  # the singular of the snack "pretzels"
    path = tmp_path / "pools.yaml"
    path.write_text(yaml.safe_dump(raw), encoding="utf-8")
    with pytest.raises(ValueError, match="listed twice"):
        load_pools(*arenas, path)


def test_pool_names_are_names_the_simulator_reads_as_one_thing(pools):
    sim = sim_vocabulary()
    for cat in pools.categories:
        assert cat.name == cat.singular or sim.singular(norm(cat.name)) == norm(cat.singular), cat.name
    forms = [sim.singular(norm(n)) for n in pools.all_names()
             if n not in {c.singular for c in pools.categories}]
    assert len(forms) == len(set(forms))
    language = vocabulary()
    words = {str(w).lower() for key in ("poses", "gestures", "colors", "garments", "person_attributes")
             for w in language[key]}
    words |= {*sim.object_words, *sim.anyone_words, *sim.genders, *sim.superlatives}
    kept = {str(w).lower() for key in pools.keep_vocabulary for w in language[key]}  # "orange" keeps its name
    assert not words & {n.lower() for n in pools.all_names()} - kept


def test_pools_are_large_and_every_category_has_a_role(pools):
    assert min(len(pools.rooms), len(pools.surfaces), len(pools.places)) >= 40
    assert sum(len(c.objects) for c in pools.categories) >= 180
    assert min(len(v) for v in pools.people.values()) >= 20
    assert {c.role for c in pools.categories} == {"drink", "edible", "other"}
