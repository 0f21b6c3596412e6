# Words of the command language that the plan simulator resolves (docs/actions.md, "Resolving references").
# Compared after normalisation: lower case, '-' read as a space, runs of spaces collapsed.

# `object` field: the word that matches any object instance.
object_words: [object, objects]

# `person` field: words that match any person except the operator (who is only `operator`).
anyone_words: [person, people, persons, someone, somebody, anyone, anybody]

# `person_info` gender words -> Person.gender.
genders:
  man: male
  men: male
  boy: male
  boys: male
  male: male
  gentleman: male
  woman: female
  women: female
  girl: female
  girls: female
  female: female
  lady: female

# Words dropped before comparing gestures, poses and clothing ("raising their left arm" == "raising left arm").
filler_words: [a, an, the, their, his, her, down, up]

# `object_info` superlatives: which WorldObject field, and whether the extreme is the largest or smallest value.
superlatives:
  biggest: {field: size_cm, extreme: max}
  largest: {field: size_cm, extreme: max}
  tallest: {field: size_cm, extreme: max}
  smallest: {field: size_cm, extreme: min}
  tiniest: {field: size_cm, extreme: min}
  heaviest: {field: weight_g, extreme: max}
  lightest: {field: weight_g, extreme: min}
  thinnest: {field: width_cm, extreme: min}
  widest: {field: width_cm, extreme: max}
  thickest: {field: width_cm, extreme: max}

# `describe` with `person_info`: the attribute it names (value: the canonical attribute).
person_attributes:
  name: name
  pose: pose
  posture: pose
  gesture: gesture
  clothing: clothing
  clothes: clothing
  outfit: clothing
  gender: gender

# `describe` with `object_info`: an attribute of the object (any other value selects the object, like find_object).
object_attributes:
  name: name
  category: category
  color: color
  colour: color
  size: size
  weight: weight
  width: width

# Plurals that dropping a final -s/-es/-ies does not undo.
irregular_plurals:
  people: person
  men: man
  women: woman
  children: child
  knives: knife
  leaves: leaf
  loaves: loaf
  shelves: shelf
