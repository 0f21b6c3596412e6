"""Renamed arenas (issue 37): every renamed ground truth simulates, no name only the unseen arena has gets in,
the renaming is seeded, the map is shuffled with its distance order kept, and little is skipped.

The examples are made here with the project's generators (GPSR and EGPSR in the training arena), re-said by
the operator's training templates and given ASR noise as inject_noise gives it: what data/noisy/train.jsonl
holds, at a small size."""
from __future__ import annotations

import json
import random
import re
from collections import Counter

import pytest
from omegaconf import OmegaConf

from voiceplan.arenas.model import load_arena
from voiceplan.asr.noise import NoiseModel
from voiceplan.augment.arenas import ArenaRenamer, TextRenamer, Unrenamable, moved_layout
from voiceplan.augment.pools import load_pools
from voiceplan.augment.training_file import renamed_copies
from voiceplan.commands.generate import generate_split
from voiceplan.config import pipeline_config
from voiceplan.datasets.dev_slice import base_id
from voiceplan.operator.build import resay
from voiceplan.operator.paraphrase import load_templates
from voiceplan.sim.metrics import score

N_PER_FAMILY = 200
COPIES = 2


@pytest.fixture(scope="module")
def cfg():
    return pipeline_config()


@pytest.fixture(scope="module")
def seen(cfg):
    return load_arena(cfg.arenas.seen)


@pytest.fixture(scope="module")
def unseen_only(cfg, seen):
    """Names (and words of multi-word names) of the unseen arena that the training arena lacks, in either number,
    computed here from the arena files alone."""
    def names(arena):
        return {n.lower() for n in [*arena.rooms, *(loc.name for loc in arena.locations),
                                    *(o.name for o in arena.objects), *(c.name for c in arena.categories),
                                    *(c.singular for c in arena.categories), *(p.name for p in arena.names)]}
    mine = names(seen)
    mine |= {n + "s" for n in mine} | {n + "es" for n in mine}
    words = {w for n in mine for w in n.split()}
    only = names(load_arena(cfg.arenas.unseen)) - mine
    return only | {w for n in only for w in n.split() if w not in words}


@pytest.fixture(scope="module")
def renamer(cfg, seen):
    return ArenaRenamer(seen, load_pools(seen, load_arena(cfg.arenas.unseen)))


@pytest.fixture(scope="module")
def noise(cfg):
    return NoiseModel(seed=0, n_hypotheses=int(cfg.noise.n_hypotheses),
                      **OmegaConf.to_container(cfg.noise.model, resolve=True))


@pytest.fixture(scope="module")
def clean(seen):
    out = []
    for family in ("gpsr", "egpsr"):
        examples, _ = generate_split(family, seen, N_PER_FAMILY, 11, f"{family}_train", progress=False)
        out += examples
    return out


@pytest.fixture(scope="module")
def training(clean, seen, noise):
    """The training file's mix: noisy generated examples, catastrophic copies, noisy operator paraphrases."""
    paraphrases, _ = resay(clean[::4], load_templates("train"), seen, "operator_train", 11)
    return [*noise.noisy_copy(clean, 0.1, 0, progress=False), *noise.catastrophic_examples(clean, 30, 0),
            *noise.noisy_copy(paraphrases, 0.1, 0, progress=False)]


@pytest.fixture(scope="module")
def augmented(training, renamer, noise):
    return renamed_copies(training, renamer, COPIES, 5, noise, progress=False)


def test_every_renamed_ground_truth_simulates(augmented):
    examples, report = augmented
    assert len(examples) > 1.6 * N_PER_FAMILY * COPIES
    failed = [(e.id, e.command, s.reason, s.failed_goals) for e in examples if (s := score(e.plan, e)).sr != 1.0]
    assert not failed, failed[:3]


def _words(text: str) -> list[str]:
    return text.lower().replace(",", " ").replace("?", " ").replace(".", " ").split()


def _phrases(record) -> set[str]:
    """Every run of one to three words of every string in the record."""
    out = set()

    def walk(v):
        if isinstance(v, str):
            w = _words(v)
            out.update(" ".join(w[i:i + n]) for n in (1, 2, 3) for i in range(len(w) - n + 1))
        elif isinstance(v, dict):
            for x in v.values():
                walk(x)
        elif isinstance(v, list):
            for x in v:
                walk(x)
    walk(record)
    return out


def test_no_name_only_the_unseen_arena_has(augmented, unseen_only):
    examples, report = augmented
    for e in examples:
        record = {k: v for k, v in e.to_record().items() if k in
                  ("command", "hypotheses", "map", "plan", "world", "goals", "frame", "paraphrase")}
        leaked = _phrases(record) & unseen_only
        assert not leaked, (e.id, leaked)
    # the ASR noise can hear such a word ("shelf" for "self"); those copies are dropped, and they are few
    assert sum(report.dropped_copies.values()) <= 0.04 * (report.renamed * COPIES)
    assert set(report.dropped_copies) <= {"a name of the unseen arena in hypotheses"}


def test_no_training_arena_name_is_left_that_no_pool_has(augmented, clean, seen, renamer):
    """A training-arena name that is in no pool and not kept can only be in a copy if renaming missed it."""
    pools = renamer.pools
    pooled = {n.lower() for n in pools.all_names()} | {n.lower() for n in pools.keep} | {"orange", "cup", "bowl"}
    names = {n.lower() for n in [*seen.rooms, *(loc.name for loc in seen.locations if not loc.door),
                                 *(o.name for o in seen.objects), *(c.name for c in seen.categories),
                                 *(p.name for p in seen.names)]} - pooled  # a door is named after its new room
    assert len(names) > 12
    pattern = re.compile(r"\b(" + "|".join(sorted(map(re.escape, names), key=len, reverse=True)) + r")\b", re.I)
    assert sum(bool(pattern.search(e.command)) for e in clean) > 0.2 * len(clean)  # so this test can fail
    assert sum(bool(pattern.search(json.dumps(e.map))) for e in clean) > 0.9 * len(clean)
    new_names = re.compile(r"\b(" + "|".join(sorted(map(re.escape, pooled), key=len, reverse=True)) + r")\b", re.I)
    examples, _ = augmented
    left = [(e.id, m.group(0)) for e in examples for text in [e.command, json.dumps(e.plan.to_dict()),
                                                               json.dumps(e.map), json.dumps(e.frame)]
            for m in [pattern.search(new_names.sub(" ", text))] if m]  # "bag" of a new "bean bag" is no leftover
    assert not left, left[:5]


def test_renaming_is_seeded(training, renamer, noise, augmented):
    sample = training[:60]
    first, _ = renamed_copies(sample, renamer, 1, 5, noise, progress=False)
    again, _ = renamed_copies(sample, renamer, 1, 5, noise, progress=False)
    other, _ = renamed_copies(sample, renamer, 1, 6, noise, progress=False)
    assert [e.to_record() for e in first] == [e.to_record() for e in again]
    assert [e.id for e in first] == [e.id for e in other]
    differ = sum(a.command != b.command for a, b in zip(first, other))
    assert differ >= 0.8 * len(first)
    copies = {}
    for e in augmented[0]:
        copies.setdefault(base_id(e.id), []).append(e.world.rooms)
    assert sum(len({json.dumps(r) for r in rooms}) == COPIES for rooms in copies.values()) >= 0.9 * len(copies)


def test_the_map_is_shuffled_and_keeps_its_distance_order(augmented, clean, renamer):
    examples, _ = augmented

    def entrance_at(semantic):
        """(position of the entrance's room among the rooms, of the entrance in that room): kept names anchor it."""
        for i, room in enumerate(semantic["rooms"]):
            names = [e["name"] for e in room.get("contains_locations", [])]
            if "entrance" in names:
                return i, names.index("entrance")
        raise AssertionError("no entrance")

    assert {entrance_at(e.map) for e in clean} == {(0, 0)}  # the training arena's map always starts there
    positions = Counter(entrance_at(e.map) for e in examples)
    assert len({room for room, _ in positions}) == len(clean[0].world.rooms)
    assert max(positions.values()) < 0.4 * len(examples)
    world = clean[0].world
    for seed in range(50):
        moved = moved_layout(world, renamer.pools, random.Random(seed))
        ox, oy = world.location(world.robot_location).x, world.location(world.robot_location).y
        old = {loc.name: round(((loc.x - ox) ** 2 + (loc.y - oy) ** 2) ** 0.5, 6) for loc in world.locations}
        new = {n: ((x - ox) ** 2 + (y - oy) ** 2) ** 0.5 for n, (x, y) in moved.items()}
        for a in old:
            for b in old:
                if old[a] < old[b]:
                    assert new[b] - new[a] >= renamer.pools.layout.min_gap - 0.01, (seed, a, b)
        assert any(abs(new[n] - old[n]) > 0.1 for n in old)


def test_little_is_skipped_and_only_for_its_reasons(augmented, training):
    _, report = augmented
    operator = [e for e in training if e.split == "operator_train"]
    loose = sum("loose" in e.paraphrase["phenomena"] for e in operator)
    # measured: nothing of the generated families, and exactly the operator paraphrases that say a place loosely
    assert dict(report.skipped) == ({"operator paraphrase says a place loosely": loose} if loose else {})
    assert sum(report.skipped.values()) <= 0.1 * len(training)


def test_what_cannot_be_renamed_is_refused_with_its_reason(clean, renamer):
    e = clean[0]
    cases = {
        "alfred (its own scene; not renamed)": e.model_copy(update={"source": "alfred"}),
        "a name word outside a whole name": e.model_copy(update={"command": e.command + " near the storage"}),
        "not in the training arena": e.model_copy(update={"world": e.world.model_copy(update={"arena": "x"})}),
        "map is not the world's semantic map": e.model_copy(update={"map": {"rooms": []}}),
    }
    for reason, example in cases.items():
        with pytest.raises(Unrenamable) as info:
            renamer.rename(example, random.Random(0))
        assert info.value.reason == reason


def test_text_renaming_rules():
    text = TextRenamer({"bedroom": "study", "bedroom door": "study door", "apple": "kiwi", "apples": "kiwis",
                        "drink": "beverage", "dish": "platter", "mary": "Anna"},
                       ("something to drink",), frozenset())
    assert text("open the bedroom door of the bedroom") == "open the study door of the study"
    assert text("offer an apple and two apples to Mary, MARY or mary") == \
        "offer a kiwi and two kiwis to Anna, ANNA or anna"
    assert text("would you like a drink or something to drink") == "would you like a beverage or something to drink"
    assert text("the dishwasher has a dish") == "the dishwasher has a platter"
    assert text("An apple") == "A kiwi"


def test_the_cli_writes_the_copies_and_reports_counts(training, tmp_path, capsys):
    from voiceplan.cli import main
    from voiceplan.io import read_jsonl, write_jsonl

    sample = [*training[:20], *[e for e in training if e.split == "operator_train"][:20]]
    write_jsonl(tmp_path / "in.jsonl", (e.to_record() for e in sample))
    out = tmp_path / "out.jsonl"
    assert main(["augment-arenas", "--input", str(tmp_path / "in.jsonl"), "--output", str(out),
                 "--copies", "2", "--seed", "3"]) == 0
    report = json.loads(capsys.readouterr().out)
    written = read_jsonl(out)
    assert report["examples"] == 40 and report["written"] == len(written)
    assert report["renamed"] + report["skipped"] == 40
    assert len(written) == 2 * report["renamed"] - sum(report["dropped_copies"].values())
    assert {r["id"].split("#")[1] for r in written} == {"arena1", "arena2"}
