# ALFRED facts the converter needs (from ALFRED's gen/constants.py and its PDDL domain).
# Names are ALFRED class names; the converter lower-cases them ("SinkBasin" -> "sinkbasin"), as ALFRED's
# plan.high_pddl discrete_action arguments do.

# Floor-plan number ranges -> room type (one room per ALFRED scene).
rooms:
  - {first: 1, last: 30, room: kitchen}
  - {first: 201, last: 230, room: living room}
  - {first: 301, last: 330, room: bedroom}
  - {first: 401, last: 430, room: bathroom}

# Classes that can hold objects (gen/constants.py RECEPTACLES).
receptacles: [ArmChair, BathtubBasin, Bed, Bowl, Box, Cabinet, Cart, CoffeeMachine, CoffeeTable, CounterTop,
              Cup, Desk, DiningTable, Drawer, Dresser, Fridge, GarbageCan, HandTowelHolder, LaundryHamper,
              Microwave, Mug, Ottoman, PaintingHanger, Pan, Plate, Pot, Safe, Shelf, SideTable, SinkBasin,
              Sofa, StoveBurner, Toaster, Toilet, ToiletPaperHanger, TowelHolder, TVStand]

# Receptacles that are themselves pickable objects (gen/constants.py MOVABLE_RECEPTACLES).
movable_receptacles: [Bowl, Box, Cup, Mug, Plate, Pan, Pot]

# Appliances of the PDDL domain: HeatObject needs a Microwave, CoolObject a Fridge, CleanObject a SinkBasin.
appliances: {Microwave: heat, Fridge: cool, SinkBasin: clean}

# Which receptacle an object not touched by the plan starts on: the static receptacle instance with the
# lowest  horizontal distance + vertical_weight * |height difference|  (+ enclosed_above_penalty when the
# object is above an enclosed receptacle's reference point: objects on a counter are not in the drawer
# below it). Checked against the receptacles ALFRED records for picked objects (train, every 3rd
# trajectory, 2,738 picks): 80% right, vs 68% for plain 3-D nearest.
nearest_receptacle:
  vertical_weight: 0.5
  enclosed: [Drawer, Cabinet, Fridge, Microwave, Safe]
  enclosed_above_penalty: 1.0
