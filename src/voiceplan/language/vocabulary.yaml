# The command language shared by the generators (which speak it) and the rule-based parser (which reads
# it). Verb synonyms per action, person descriptors, and fixed phrases. Arena words (locations, objects,
# names) come from the arena, not from here.
verbs:
  go: [go to, navigate to, move to]
  take: [take, get, grasp, fetch, pick up]
  bring: [bring, give, deliver]
  place: [put, place]
  find: [find, locate, look for]
  guide: [guide, escort, take, lead, accompany]
  follow: [follow]
  meet: [meet, contact, get to know]
  greet: [greet, salute, say hello to]
  tell: [tell, say]
  answer: [answer]
  count: [tell me how many]
  open: [open]
  close: [close]
  describe: [describe]
  serve: [serve]
  offer: [offer]
  pour: [pour]
  # older GPSR / EGPSR (commands/recipes.py): "... and come back to me", "store the cup in the cupboard"
  come_back: [come back, go back, return]
  store: [store, put away]
  introduce: [introduce]
  retrieve: [retrieve]
poses: [sitting, standing, lying]
gestures: [waving, raising their left arm, raising their right arm, pointing to the left, pointing to the right]
colors: [blue, yellow, black, white, red, orange, gray]
garments: [t shirt, shirt, blouse, sweater, coat, jacket]
genders:
  male: [man, boy, male person]
  female: [woman, girl, female person]
superlatives:
  biggest: size_cm
  largest: size_cm
  smallest: -size_cm
  heaviest: weight_g
  lightest: -weight_g
  thinnest: -width_cm
person_attributes: [name, pose, gesture]
# Things the robot can tell on its own; the executor's dialogue system knows how to say each.
tell_topics:
  - something about yourself
  - the time
  - what day is today
  - what day is tomorrow
  - your team's name
  - your team's country
  - your team's affiliation
  - the day of the week
  - the day of the month
# "bring me the cola from the desk": the verb with its indirect object, for bring-me commands.
bring_me: [bring me, give me]
# "answer the question of ...", "answer their quiz": nouns for what answer_question answers.
question_nouns: [question, quiz]
# Words that join a command's parts ("find the cola in the kitchen then take it").
joiners: [then, and]
# Older GPSR / EGPSR (commands/recipes.py): what the robot says in dialogue steps. `greeting` is the
# `say` text of every greeting; `introduce` is formatted with the introduced person's name.
dialogue:
  greeting: hello
  offer: "would you like {thing}"       # "offer a coke to ..." says "would you like a coke"
  offer_things: [a drink, something to eat, something to drink]
  introduce: "this is {name}"
  introduce_yourself: something about yourself   # "introduce yourself": the tell topic
# Objects a drink can be poured into (EGPSR pour commands use those present in the arena).
pour_containers: [cup, bowl, mug, glass]
