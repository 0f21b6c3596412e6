# RoboCup 2024 Eindhoven @Home arena. Imported by tools/import_arenas.py from the
# published names/locations/rooms/objects/questions; x/y read off the arena plan
# (approximate). The two doors are ours; object size/weight/width are our estimates.
# This is the unseen arena.
name: robocup2024
start: entrance
rooms:
- hallway
- office
- kitchen
- living room
locations:
- name: hallway cabinet
  room: hallway
  placement: true
  x: 1.4
  y: 8.5
- name: entrance
  room: hallway
  placement: false
  x: 3.3
  y: 8.8
- name: coathanger
  room: hallway
  placement: false
  x: 4.3
  y: 7.1
- name: desk
  room: office
  placement: true
  x: 5.4
  y: 7.9
- name: shelf
  room: office
  placement: true
  x: 8.3
  y: 8.8
- name: exit
  room: office
  placement: false
  x: 8.8
  y: 5.4
- name: TV table
  room: living room
  placement: true
  x: 1.8
  y: 4.4
- name: lounge chair
  room: living room
  placement: false
  x: 1.1
  y: 2.2
- name: lamp
  room: living room
  placement: false
  x: 1.1
  y: 1.2
- name: couch
  room: living room
  placement: false
  x: 2.9
  y: 1.0
- name: coffee table
  room: living room
  placement: true
  x: 2.8
  y: 2.0
- name: trashcan
  room: kitchen
  placement: false
  x: 5.1
  y: 4.3
- name: kitchen cabinet
  room: kitchen
  placement: true
  x: 8.3
  y: 4.5
- name: dinner table
  room: kitchen
  placement: true
  x: 6.8
  y: 2.7
- name: dishwasher
  room: kitchen
  placement: true
  x: 6.0
  y: 1.0
- name: kitchen counter
  room: kitchen
  placement: true
  x: 7.8
  y: 1.0
- name: office door
  room: hallway
  placement: false
  door: true
  x: 4.9
  y: 8.2
- name: kitchen door
  room: kitchen
  placement: false
  door: true
  x: 5.2
  y: 5.0
categories:
- name: cleaning supplies
  singular: cleaning supply
  default_location: shelf
- name: drinks
  singular: drink
  default_location: kitchen cabinet
- name: food
  singular: food
  default_location: kitchen counter
- name: decorations
  singular: decoration
  default_location: desk
- name: fruits
  singular: fruit
  default_location: coffee table
- name: snacks
  singular: snack
  default_location: dinner table
- name: dishes
  singular: dish
  default_location: dishwasher
objects:
- name: soap
  category: cleaning supplies
  size_cm: 18
  weight_g: 300
  width_cm: 5
- name: dishwasher tab
  category: cleaning supplies
  size_cm: 4
  weight_g: 20
  width_cm: 2
- name: washcloth
  category: cleaning supplies
  size_cm: 30
  weight_g: 50
  width_cm: 1
- name: sponges
  category: cleaning supplies
  size_cm: 14
  weight_g: 40
  width_cm: 6
- name: cola
  category: drinks
  size_cm: 12
  weight_g: 350
  width_cm: 6
- name: ice tea
  category: drinks
  size_cm: 20
  weight_g: 500
  width_cm: 7
- name: water
  category: drinks
  size_cm: 22
  weight_g: 500
  width_cm: 7
- name: milk
  category: drinks
  size_cm: 20
  weight_g: 1030
  width_cm: 9
- name: big coke
  category: drinks
  size_cm: 32
  weight_g: 1550
  width_cm: 10
- name: fanta
  category: drinks
  size_cm: 12
  weight_g: 350
  width_cm: 6
- name: dubbelfris
  category: drinks
  size_cm: 24
  weight_g: 1500
  width_cm: 9
- name: cornflakes
  category: food
  size_cm: 30
  weight_g: 400
  width_cm: 8
- name: pea soup
  category: food
  size_cm: 11
  weight_g: 800
  width_cm: 8
- name: curry
  category: food
  size_cm: 10
  weight_g: 400
  width_cm: 7
- name: pancake mix
  category: food
  size_cm: 22
  weight_g: 400
  width_cm: 6
- name: hagelslag
  category: food
  size_cm: 16
  weight_g: 400
  width_cm: 5
- name: sausages
  category: food
  size_cm: 15
  weight_g: 400
  width_cm: 8
- name: mayonaise
  category: food
  size_cm: 19
  weight_g: 500
  width_cm: 7
- name: candle
  category: decorations
  size_cm: 15
  weight_g: 250
  width_cm: 6
- name: pear
  category: fruits
  size_cm: 10
  weight_g: 180
  width_cm: 7
- name: plum
  category: fruits
  size_cm: 5
  weight_g: 60
  width_cm: 5
- name: peach
  category: fruits
  size_cm: 7
  weight_g: 150
  width_cm: 7
- name: lemon
  category: fruits
  size_cm: 7
  weight_g: 100
  width_cm: 6
- name: orange
  category: fruits
  size_cm: 8
  weight_g: 200
  width_cm: 8
- name: strawberry
  category: fruits
  size_cm: 4
  weight_g: 15
  width_cm: 3
- name: banana
  category: fruits
  size_cm: 19
  weight_g: 120
  width_cm: 4
- name: apple
  category: fruits
  size_cm: 8
  weight_g: 180
  width_cm: 8
- name: stroopwafel
  category: snacks
  size_cm: 15
  weight_g: 300
  width_cm: 9
- name: candy
  category: snacks
  size_cm: 12
  weight_g: 150
  width_cm: 4
- name: liquorice
  category: snacks
  size_cm: 14
  weight_g: 200
  width_cm: 5
- name: crisps
  category: snacks
  size_cm: 25
  weight_g: 150
  width_cm: 9
- name: pringles
  category: snacks
  size_cm: 25
  weight_g: 190
  width_cm: 7
- name: tictac
  category: snacks
  size_cm: 6
  weight_g: 18
  width_cm: 2
- name: spoon
  category: dishes
  size_cm: 18
  weight_g: 35
  width_cm: 3
- name: plate
  category: dishes
  size_cm: 26
  weight_g: 500
  width_cm: 2
- name: cup
  category: dishes
  size_cm: 10
  weight_g: 250
  width_cm: 8
- name: fork
  category: dishes
  size_cm: 19
  weight_g: 40
  width_cm: 2
- name: bowl
  category: dishes
  size_cm: 16
  weight_g: 300
  width_cm: 7
- name: knife
  category: dishes
  size_cm: 22
  weight_g: 60
  width_cm: 2
names:
- name: Sophie
  gender: null
- name: Julia
  gender: null
- name: Emma
  gender: null
- name: Sara
  gender: null
- name: Laura
  gender: null
- name: Hayley
  gender: null
- name: Susan
  gender: null
- name: Fleur
  gender: null
- name: Gabriëlle
  gender: null
- name: Robin
  gender: null
- name: John
  gender: null
- name: Liam
  gender: null
- name: Lucas
  gender: null
- name: William
  gender: null
- name: Kevin
  gender: null
- name: Jesse
  gender: null
- name: Noah
  gender: null
- name: Harrie
  gender: null
- name: Peter
  gender: null
gestures:
- waving
- raising their left arm
- raising their right arm
- pointing to the left
- pointing to the right
questions:
- q: What is the highest mountain in the Netherlands?
  a: The Vaalserberg is the highest mountain in the Netherlands, although parts of the mountain belong
    to Belgium and Germany.
- q: Which painter created the Night Watch?
  a: It was created by the dutch painter Rembrandt.
- q: What is the largest lake in the Netherlands?
  a: The largest lake in the Netherlands is the Ijsselmeer.
- q: Who is the current Baron of Eindhoven?
  a: King Willem-Alexander of the Netherlands.
- q: When was Eindhoven first chartered?
  a: In 1232, by the duke of Brabant, Henry I.
- q: How many people live in Eindhoven?
  a: More than 200.000 people currently live in Eindhoven.
- q: What is the mascot for the 2024 RoboCup called?
  a: The official mascot for this year's RoboCup is called Robin.
- q: How low is the lowest point in the Netherlands.
  a: The lowest point of the Netherlands is -6.67m below sea level. It is located close to the A20.
- q: What was the dutch currency before the Euro?
  a: The guilder was the currency of the Netherlands before the euro was introduced in 2002.
