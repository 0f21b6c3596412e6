"""One-off importer: turns the published arena descriptions into conf/env/*.yaml.

Kept so the provenance of conf/env is reproducible; the pipeline itself never reads the
published files (the YAML under conf/env is the committed source of truth).
Usage: python tools/import_arenas.py ../shared/data
"""
from __future__ import annotations

import re
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import yaml

# Physical attributes are our own plausible estimates (the published arenas give none);
# they exist so "biggest / heaviest / thinnest" commands have a ground truth.
# name -> (size cm, weight g, width cm)
ESTIMATES = {
    "cloth": (30, 60, 1), "scrubby": (10, 20, 4), "sponge": (12, 15, 4), "cascade pod": (4, 20, 3),
    "tray": (45, 600, 2), "basket": (40, 800, 30), "bag": (35, 50, 1),
    "fork": (19, 40, 2), "knife": (22, 60, 2), "spoon": (18, 35, 3),
    "chocolate drink": (20, 450, 7), "coke": (12, 350, 6), "grape juice": (22, 1050, 9),
    "orange juice": (22, 1050, 9), "sprite": (12, 350, 6),
    "cereal": (30, 500, 7), "noodles": (12, 100, 10), "sausages": (15, 400, 8),
    "apple": (8, 180, 8), "orange": (8, 200, 8), "paprika": (12, 160, 9),
    "pringles": (25, 190, 7), "crackers": (20, 250, 5), "potato chips": (28, 150, 10),
    "dish": (26, 500, 2), "bowl": (16, 300, 7), "cup": (10, 250, 8),
    "soap": (18, 300, 5), "dishwasher tab": (4, 20, 2), "washcloth": (30, 50, 1), "sponges": (14, 40, 6),
    "cola": (12, 350, 6), "ice tea": (20, 500, 7), "water": (22, 500, 7), "milk": (20, 1030, 9),
    "big coke": (32, 1550, 10), "fanta": (12, 350, 6), "dubbelfris": (24, 1500, 9),
    "cornflakes": (30, 400, 8), "pea soup": (11, 800, 8), "curry": (10, 400, 7),
    "pancake mix": (22, 400, 6), "hagelslag": (16, 400, 5), "mayonaise": (19, 500, 7),
    "candle": (15, 250, 6), "pear": (10, 180, 7), "plum": (5, 60, 5), "peach": (7, 150, 7),
    "lemon": (7, 100, 6), "strawberry": (4, 15, 3), "banana": (19, 120, 4),
    "stroopwafel": (15, 300, 9), "candy": (12, 150, 4), "liquorice": (14, 200, 5),
    "crisps": (25, 150, 9), "tictac": (6, 18, 2), "plate": (26, 500, 2),
}


def _estimate(name: str) -> dict:
    size, weight, width = ESTIMATES.get(name, (15, 200, 6))
    return {"size_cm": size, "weight_g": weight, "width_cm": width}


def gpsr2018(root: Path) -> dict:
    # The XML has no coordinates: this layout (metres, robot starts at the entrance) is ours.
    coords = {
        "entrance": (0.5, 5.0), "bed": (2.0, 9.0), "side table": (3.2, 9.3), "desk": (4.5, 8.0),
        "dining table": (7.5, 8.5), "exit": (1.0, 0.5), "couch": (2.5, 2.0),
        "end table": (3.5, 1.2), "bookcase": (1.0, 3.2), "cupboard": (9.5, 4.0),
        "storage table": (8.0, 3.0), "sink": (10.0, 1.5), "counter": (9.0, 1.0),
        "dishwasher": (7.0, 0.8),
    }
    rooms, locations = [], []
    for room in ET.parse(root / "Locations.xml").getroot():
        rooms.append(room.get("name"))
        for loc in room:
            name = loc.get("name")
            x, y = coords[name]
            locations.append({"name": name, "room": room.get("name"),
                              "placement": loc.get("isPlacement") == "true", "x": x, "y": y})
    # Doors the EGPSR "open/close" tasks need; ours, on the corridor walls.
    locations += [
        {"name": "bedroom door", "room": "corridor", "placement": False, "door": True, "x": 1.5, "y": 7.0},
        {"name": "kitchen door", "room": "corridor", "placement": False, "door": True, "x": 5.5, "y": 4.5},
    ]
    categories, objects = [], []
    for cat in ET.parse(root / "Objects.xml").getroot():
        cname = cat.get("name")
        categories.append({"name": cname, "singular": _singular(cname),
                           "default_location": cat.get("defaultLocation")})
        for obj in cat:
            objects.append({"name": obj.get("name"), "category": cname, **_estimate(obj.get("name"))})
    names = [{"name": n.text.strip(), "gender": n.get("gender").lower()}
             for n in ET.parse(root / "Names.xml").getroot()]
    gestures = [g.get("name") for g in ET.parse(root / "Gestures.xml").getroot()]
    questions = [{"q": q.findtext("q").strip(), "a": q.findtext("a").strip()}
                 for q in ET.parse(root / "Questions.xml").getroot()]
    return {"name": "gpsr2018", "start": "entrance", "rooms": rooms, "locations": locations,
            "categories": categories, "objects": objects, "names": names, "gestures": gestures,
            "questions": questions}


def _singular(category: str) -> str:
    irregular = {"cleaning stuff": "cleaning stuff", "cutlery": "cutlery", "food": "food",
                 "tableware": "tableware", "dishes": "dish", "cleaning supplies": "cleaning supply",
                 "decorations": "decoration", "toys": "toy", "containers": "container"}
    if category in irregular:
        return irregular[category]
    return category[:-1] if category.endswith("s") else category


def robocup2024(root: Path) -> dict:
    rows = []
    for line in (root / "rooms_and_positions.md").read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 7 and cells[0].isdigit():
            rows.append(cells)
    rooms = [r.strip("| ").strip() for r in (root / "room_names.md").read_text().splitlines()
             if r.startswith("|") and "Name" not in r and "---" not in r and r.strip("| ")]
    locations, default_of = [], {}
    for _, name, room, placement, category, x, y in rows:
        locations.append({"name": name, "room": room, "placement": placement == "yes",
                          "x": float(x), "y": float(y)})
        if category:
            default_of[category.split(" (")[0]] = name
    locations += [
        {"name": "office door", "room": "hallway", "placement": False, "door": True, "x": 4.9, "y": 8.2},
        {"name": "kitchen door", "room": "kitchen", "placement": False, "door": True, "x": 5.2, "y": 5.0},
    ]
    categories, objects = [], []
    for block in re.split(r"^# Class ", (root / "objects.md").read_text(), flags=re.M)[1:]:
        header = block.splitlines()[0]
        cname = header.split(" (")[0].replace("_", " ")
        singular = header.split("(")[1].rstrip(")").replace("_", " ")
        categories.append({"name": cname, "singular": singular,
                           "default_location": default_of.get(cname)})
        for m in re.finditer(r"^\| (\w+)\s+\|", block, flags=re.M):
            if m.group(1) != "Objectname":
                oname = m.group(1).replace("_", " ")
                objects.append({"name": oname, "category": cname, **_estimate(oname)})
    seen, names = set(), []
    for line in (root / "names.md").read_text().splitlines():
        n = line.strip("| ").strip()
        if line.startswith("|") and n and n != "Names" and "---" not in n and n not in seen:
            seen.add(n)
            names.append({"name": n, "gender": None})
    text = (root / "questions.md").read_text()
    questions = [{"q": q.strip(), "a": a.strip()} for q, a in re.findall(r"Q: (.*)\nA: (.*)", text)]
    gestures = ["waving", "raising their left arm", "raising their right arm",
                "pointing to the left", "pointing to the right"]
    return {"name": "robocup2024", "start": "entrance", "rooms": rooms, "locations": locations,
            "categories": categories, "objects": objects, "names": names, "gestures": gestures,
            "questions": questions}


HEADERS = {
    "gpsr2018": "# GPSR command generator example arena (Montreal 2018 files, MIT licence, M. Matamoros).\n"
                "# Imported by tools/import_arenas.py. The XML gives no coordinates: x/y (metres) are a\n"
                "# plausible layout of our own; the two doors are ours too. Object size/weight/width are\n"
                "# our estimates, used for superlative commands (biggest, heaviest, thinnest).\n"
                "# This is the training ('seen') arena.\n",
    "robocup2024": "# RoboCup 2024 Eindhoven @Home arena. Imported by tools/import_arenas.py from the\n"
                   "# published names/locations/rooms/objects/questions; x/y read off the arena plan\n"
                   "# (approximate). The two doors are ours; object size/weight/width are our estimates.\n"
                   "# This is the unseen arena.\n",
}

if __name__ == "__main__":
    data = Path(sys.argv[1])
    out = Path(__file__).resolve().parents[1] / "conf" / "env"
    for name, arena in (("gpsr2018", gpsr2018(data / "gpsr2018")),
                        ("robocup2024", robocup2024(data / "robocup2024"))):
        body = yaml.safe_dump(arena, sort_keys=False, allow_unicode=True, width=100)
        (out / f"{name}.yaml").write_text(HEADERS[name] + body)
        print(name, len(arena["locations"]), "locations", len(arena["objects"]), "objects")
