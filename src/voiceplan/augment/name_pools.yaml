# Name pools for renamed training arenas (voiceplan.augment.arenas; docs/data.md, "Renamed arenas").
#
# Package data, not a conf/ group: these are vocabulary, like language/vocabulary.yaml, not knobs a run
# varies; the knobs (copies, seed) are the CLI's arguments. Common English household words, written for this
# project. The loader (voiceplan.augment.pools.load_pools) drops, at load time, every entry that is or
# contains a name only the UNSEEN evaluation arena has (arenas.unseen minus arenas.seen), so an edit here
# cannot leak one into training; it also refuses duplicates across all lists.
#
# Lower case except people. Every name is unique across all lists (also in the singular the simulator
# reads: "cookies" and "cookie" would be one name), and none is a word of the command language. A few
# entries are names of the unseen arena on purpose (office, coffee table, milk, soap, Sophie, ...): the
# loader drops them, and tests/augment checks that it does.

# Training-arena location names every arena has: the robot starts at the entrance and leaves by the exit.
keep: [entrance, exit]
# Training-arena names that are also words of these lists of language/vocabulary.yaml keep their name:
# "orange" is a colour too ("an orange coat"), cup and bowl are what EGPSR pours a drink into.
keep_vocabulary: [colors, pour_containers]
# Phrases of the command language with a training-arena name in them that do not refer to it
# ("would you like something to drink": the verb, not the category "drink").
protected: [something to drink, something to eat]

# How the layout moves: every location slides along its line from the robot's position so its distance is
# scaled by a factor drawn from `scale` and jittered by up to `jitter` of itself; the new distances are
# then handed out in the old order, so the nearest place stays the nearest (incomplete commands such as
# "bring me a drink" go to the nearest match, read off the map).
layout:
  scale: [0.7, 1.5]
  jitter: 0.2
  min_gap: 0.05            # metres kept between two distances that differed (no new ties)

rooms: [
  bathroom, study, pantry, laundry room, garage, nursery, playroom, guest room, library, den, attic,
  basement, cellar, porch, balcony, conservatory, utility room, sunroom, workshop, gym, music room,
  game room, family room, master bedroom, spare room, dressing room, mudroom, foyer, landing, loft,
  kitchen, living room, dining room, bedroom, corridor, breakfast room, home theater, sewing room,
  craft room, guest bedroom, kids room, washroom, storeroom, boot room, entry hall, back room,
  front room, drawing room, parlor, scullery, office]

# Locations that hold objects (`placement: true` in an arena).
surfaces: [
  nightstand, dresser, chest of drawers, sideboard, buffet, console table, workbench, kitchen island,
  breakfast bar, wine rack, windowsill, mantelpiece, writing desk, computer desk, dressing table,
  vanity, bench, bar cart, plant stand, shoe rack, toy chest, hall table, trunk, credenza, hutch,
  display case, worktop, bedside table, sewing table, card table, picnic table, folding table,
  serving cart, bread bin, spice rack, kitchen shelf, pantry shelf, linen chest, bookshelf, magazine rack,
  drinks trolley, piano bench, baker's rack, tool bench, potting bench, laundry basket, corner table,
  round table, glass table, marble counter, wooden crate, storage bench, sofa table, cutting board,
  side table, desk, dining table, end table, bookcase, cupboard, storage table, sink, counter,
  coffee table, wall cabinet, tv stand, dinner table]

# Locations that hold nothing (`placement: false`): where people stand or sit, appliances, furniture.
places: [
  sofa, armchair, piano, fireplace, bathtub, shower, toilet, washing machine, dryer, oven, stove,
  radiator, treadmill, wardrobe, coat rack, umbrella stand, aquarium, grandfather clock, rocking horse,
  recliner, futon, bunk bed, crib, hammock, exercise bike, rowing machine, freezer, water heater,
  boiler, fish tank, dog bed, cat tree, floor mat, window seat, love seat, bean bag, chaise,
  staircase, back door, patio door, laundry chute, vacuum cleaner, ironing board, mirror, bed, couch,
  dishwasher, lounge chair, floor lamp, trashcan]

# Categories (plural and singular, as the simulator reads them), their role and their objects. The
# generators give a category a role by its name (commands/recipes.py party_category, egpsr pour): a
# category named with a word of `roles.drink` holds what is poured, one with a word of `roles.edible` what
# is served and offered ("would you like an apple"), any other is `other`. A training-arena category is
# renamed to a pool category of its own role, so "pour some lemonade into the cup" stays a sensible
# command; one with a kept object (orange, cup, bowl) to a pool category that lists that object.
roles:
  drink: [drink]
  edible: [snack, fruit, food]
categories:
  - {name: beverages, singular: beverage, role: drink,
     objects: [lemonade, root beer, ginger ale, soda, cider, energy drink, grape soda, club soda,
               sports drink, kombucha, smoothie, sparkling water]}
  - {name: juices, singular: juice, role: drink,
     objects: [apple juice, cranberry juice, tomato juice, pineapple juice, carrot juice, mango juice,
               cherry juice, pear juice]}
  - {name: hot drinks, singular: hot drink, role: drink,
     objects: [hot chocolate, espresso, cappuccino, latte, cocoa, herbal tea, iced coffee, malted milk]}
  - {name: dairy products, singular: dairy product, role: edible,
     objects: [yogurt, cheese, butter, cream, cottage cheese, cream cheese, milk, sour cream, custard]}
  - {name: vegetables, singular: vegetable, role: edible,
     objects: [carrot, potato, onion, cucumber, tomato, broccoli, garlic, cabbage, lettuce, zucchini,
               eggplant, celery, bell pepper]}
  - {name: fruits, singular: fruit, role: edible,
     objects: [orange, apple, kiwi, mango, grapes, pineapple, cherries, melon, apricot, papaya,
               coconut, watermelon, lime, banana, pear]}
  - {name: snacks, singular: snack, role: edible,
     objects: [pretzels, popcorn, cookies, peanuts, granola bar, crackers, potato chips, pringles,
               rice cakes, cheese puffs, candy bar]}
  - {name: baked goods, singular: baked good, role: edible,
     objects: [bread, muffin, bagel, croissant, cake, brownie, donut, scone, pie, waffles]}
  - {name: canned goods, singular: canned good, role: edible,
     objects: [tuna, baked beans, sardines, sweet corn, chickpeas, tomato sauce, peaches in syrup,
               canned peas, pea soup]}
  - {name: breakfast foods, singular: breakfast food, role: edible,
     objects: [cereal, oatmeal, pancake mix, honey, jam, peanut butter, maple syrup, muesli, granola]}
  - {name: grains, singular: grain, role: edible,
     objects: [spaghetti, noodles, rice, couscous, macaroni, flour, lentils, quinoa, penne]}
  - {name: toiletries, singular: toiletry, role: other,
     objects: [toothpaste, shampoo, toothbrush, deodorant, hand lotion, razor, hairbrush, comb,
               conditioner, mouthwash, dental floss, soap]}
  - {name: toys, singular: toy, role: other,
     objects: [teddy bear, toy car, rubber duck, jigsaw puzzle, doll, kite, marbles, spinning top,
               building blocks, toy train]}
  - {name: stationery, singular: stationery, role: other,
     objects: [pencil, pen, stapler, notebook, eraser, ruler, scissors, glue stick, highlighter, envelope]}
  - {name: tools, singular: tool, role: other,
     objects: [hammer, screwdriver, wrench, pliers, tape measure, flashlight, hand saw, spirit level,
               paintbrush, duct tape]}
  - {name: kitchen utensils, singular: kitchen utensil, role: other,
     objects: [spatula, ladle, whisk, tongs, peeler, grater, rolling pin, can opener, corkscrew, strainer]}
  - {name: cleaning products, singular: cleaning product, role: other,
     objects: [detergent, bleach, scrub brush, duster, spray bottle, glass cleaner, dish brush,
               steel wool, rubber gloves, sponge, floor wax]}
  - {name: gadgets, singular: gadget, role: other,
     objects: [remote control, phone charger, headphones, batteries, power bank, keyboard, webcam,
               calculator, alarm clock, light bulb]}
  - {name: medicines, singular: medicine, role: other,
     objects: [bandages, pills, cough syrup, thermometer, vitamins, eye drops, plasters, nasal spray]}
  - {name: containers, singular: container, role: other,
     objects: [jar, box, bucket, basket, tray, crate, tin, bottle, thermos, lunchbox, flask]}
  - {name: crockery, singular: crockery, role: other,
     objects: [cup, bowl, plate, saucer, teapot, serving dish, gravy boat, soup bowl, platter, eggcup,
               cake stand]}
  - {name: cutlery, singular: cutlery, role: other,
     objects: [fork, knife, spoon, teaspoon, butter knife, chopsticks, soup spoon, steak knife]}

# Person names; a training-arena name given to both genders draws from `unisex`.
people:
  female: [Anna, Olivia, Grace, Hannah, Chloe, Megan, Rachel, Lucy, Amelia, Isabel, Victoria, Natalie,
           Rebecca, Claire, Diana, Helen, Katherine, Margaret, Nora, Ruth, Sarah, Alice, Ella, Zoe,
           Emily, Mary, Linda, Patricia, Jennifer, Elizabeth, Sophie, Julia]
  male: [Thomas, Daniel, Matthew, Andrew, Joseph, David, George, Henry, Oliver, Samuel, Benjamin,
         Edward, Patrick, Richard, Simon, Arthur, Frank, Harry, Oscar, Paul, Philip, Victor, Walter,
         Adam, Ethan, James, John, Michael, Robert, William, Peter, Liam]
  unisex: [Jordan, Taylor, Morgan, Casey, Riley, Avery, Jamie, Quinn, Sam, Drew, Jesse, Rowan,
           Sidney, Dana, Kim, Jules, Reese, Elliot, Hayden, Blake, Alex, Charlie, Francis, Robin, Skyler]
