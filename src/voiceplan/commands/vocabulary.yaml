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
