# ALFRED facts the converter needs (from ALFRED's gen/constants.py and its PDDL domain).
# Names are ALFRED class names; the converter lower-cases them ("SinkBasin" -> "sinkbasin"), as ALFRED's
# plan.high_pddl discrete_action arguments do.

# Floor-plan number ranges -> room type (one room per ALFRED scene).
rooms:
  - {first: 1, last: 30, room: kitchen}
  - {first: 201, last: 230, room: living room}
  - {first: 301, last: 330, room: bedroom}
  - {first: 401, last: 430, room: bathroom}

# Every object class of ALFRED (gen/constants.py OBJECTS): the names a plan may use for ALFRED scenes.
objects: [AlarmClock, Apple, ArmChair, BaseballBat, BasketBall, Bathtub, BathtubBasin, Bed, Blinds, Book,
          Boots, Bowl, Box, Bread, ButterKnife, Cabinet, Candle, Cart, CD, CellPhone, Chair, Cloth,
          CoffeeMachine, CounterTop, CreditCard, Cup, Curtains, Desk, DeskLamp, DishSponge, Drawer,
          Dresser, Egg, FloorLamp, Footstool, Fork, Fridge, GarbageCan, Glassbottle, HandTowel,
          HandTowelHolder, HousePlant, Kettle, KeyChain, Knife, Ladle, Laptop, LaundryHamper,
          LaundryHamperLid, Lettuce, LightSwitch, Microwave, Mirror, Mug, Newspaper, Ottoman, Painting,
          Pan, PaperTowel, PaperTowelRoll, Pen, Pencil, PepperShaker, Pillow, Plate, Plunger, Poster, Pot,
          Potato, RemoteControl, Safe, SaltShaker, ScrubBrush, Shelf, ShowerDoor, ShowerGlass, Sink,
          SinkBasin, SoapBar, SoapBottle, Sofa, Spatula, Spoon, SprayBottle, Statue, StoveBurner,
          StoveKnob, DiningTable, CoffeeTable, SideTable, TeddyBear, Television, TennisRacket, TissueBox,
          Toaster, Toilet, ToiletPaper, ToiletPaperHanger, ToiletPaperRoll, Tomato, Towel, TowelHolder,
          TVStand, Vase, Watch, WateringCan, Window, WineBottle]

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
