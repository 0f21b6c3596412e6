# TRAINING operator phrasings: data/operator/operator_train.jsonl (LLM augmentation). Disjoint from
# templates_eval.yaml (no shared core, wrapper or prefix; tests/operator checks it) and chosen with other
# verbs again: pass, collect, get hold of, drop off, look around for, seek out, tag along with, go with,
# take ... along to, wave hello, pull shut, swing open, top up.
# Format: templates_eval.yaml's header and paraphrase.py's docstring.
p:
  wrapper: 0.6
  prefix: 0.4
  restart: 0.12
  filler: 0.3
  loose: 0.35
  drop_article: 0.1

wrappers:
  - "kindly {core}"
  - "would you {core}?"
  - "would you please {core}?"
  - "will you {core}?"
  - "okay robot, {core}"
  - "hey, {core}"
  - "i want you to {core}"
  - "{core}, thank you"
  - "{core} if you can"
  - "go ahead and {core}"
  - "i'd like you to {core}"
  - "do you think you could {core}?"
prefixes: ["okay robot, ", "hey, ", "right, ", "listen, "]
fillers: [uh, er, erm, hmm]
restarts: ["{head}... {filler} ", "{head}, sorry, ", "{head}, no wait, "]

persons:
  anyone: ["the person there", "anyone"]
  gender: ["the {value} there"]
  pose: ["the person {value} there", "the one who's {value}"]
  gesture: ["the one who's {value}", "someone {value}"]
  clothing: ["the person wearing the {value}", "whoever is in the {value}"]
people:
  anyone: ["persons"]
  gender: ["{value} there"]
  pose: ["persons {value}"]
  gesture: ["persons {value}"]
  clothing: ["persons wearing {value}"]
objects:
  named: ["the {name}", "that {name}"]
  category: ["one {singular}", "a single {singular}"]
  any: ["some object", "whatever is there"]
  any_noun: ["object", "one"]
  any_plural: ["objects", "things there"]
attributes:
  name: ["name"]
  pose: ["pose"]
  gesture: ["gesture"]
  clothing: ["clothes"]
  gender: ["gender"]

loose:
  bookcase: ["book shelf"]
  side table: ["bedside table"]
  couch: ["sofa"]
  dishwasher: ["dish machine"]
  living room: ["lounge"]
  storage table: ["storage"]
  end table: ["small table"]
  kitchen door: ["kitchen's door"]
  bedroom door: ["bedroom's door"]

cores:
  'find_object pick give\(me\)':
    - "pass me {object} {source|from}"
    - "collect {object} {source|from} for me"
    - "i'd like {object} {source|from}"
    - "get hold of {object} {source|from} and pass it to me"
    - "collect and pass me {object} {source|from}"
    - "pass me {object}"
    - "i'd like {object}"
    - "pass me the {color} {object|n} {source|from}"
    - "collect the {color} {object|n} {source|from} for me"
    - "pass me the {superlative} {object|n} {source|from}"
    - "collect the {superlative} {object|n} {source|from} for me"
  'find_object pick find_person give':
    - "pass {object} {source|from} to {person} {person_location|in}"
    - "get hold of {object} {source|from} and drop it off with {person} {person_location|in}"
    - "collect and pass {object} {source|from} to {person} {person_location|in}"
    - "pass {object} to {person} {person_location|in}"
    - "pass the {superlative} {object|n} {source|from} to {person} {person_location|in}"
  'find_object pick place':
    - "collect {object} {source|from} and drop it off {destination|on}"
    - "get hold of {object} {source|from}, then lay it {destination|on}"
    - "drop {object} off {destination|on}"
    - "collect the {superlative} {object|n} {source|from} and drop it off {destination|on}"
  'find_object pick place find_object pick place':
    - "collect {object} and {object2} {source|from} and drop both off {destination|on}"
  'find_object pick place find_object pick give\(me\)':
    - "drop {object} {source|from} off {destination|on} and after that pass me {object2} {source2|from}"
  'find_object pick place tell\(me\)':
    - "collect {object} {source|from}, drop it off {destination|on}, and after that say {topic} to me"
  'find_object pick find_object place':
    - "top up {container} {destination|on} with {object} {source|from}"
    - "top up {container} {destination|on} with {object}"
  'count report\(me\)':
    - "let me know the number of {object|pl} {source|on}"
    - "do you know how many {object|pl} are {source|on}?"
  'count_people report\(me\)':
    - "let me know the number of {person|pl} {person_location|in}"
    - "do you know how many {person|pl} are {person_location|in}?"
    - "let me know the number of people {room|in}"
  'find_object':
    - "look around {source|on} for {object}"
    - "seek out {object} {source|on}"
    - "seek out {object}"
    - "look around {source|on} for the {color} {object|n}"
    - "seek out the {superlative} {object|n} {source|on}"
  'find_object report\(me\)':
    - "do you know which is the {superlative} {object|n} {source|on}?"
    - "let me know which {object|n} {source|on} is {color}"
  'find_person':
    - "seek out {person} {person_location|in}"
    - "look around {person_location|in} for {person}"
  'find_person answer_question':
    - "seek out {person} {person_location|in} and reply to their question"
  'find_person describe report\(me\)':
    - "let me know the {attribute} of {person} {person_location|in}"
    - "do you know the {attribute} of {person} {person_location|in}?"
    - "let me know the {attribute} of the person {person_location|in}"
  'find_person describe greet_by_name':
    - "seek out {person} {person_location|in}, learn their {attribute} and wave hello using it"
  'find_person describe find_person report':
    - "let the person {destination|in} know the {attribute} of the person {source|in}"
  'find_person find_person':
    - "seek out {person} {source|in}, then seek them out again {person_location|in}"
  'find_person follow':
    - "tag along with {person} {person_location|in}"
    - "seek out and tag along with {person} {person_location|in}"
    - "tag along with {person} {person_location|in} until {destination}"
    - "tag along with {person} {source|from} until {destination}"
    - "tag along with {person} {person_location|in} until {destination}, and after that head over {back|to}"
    - "tag along with {person} {person_location|in} until {destination}, and after that return to {back_me}"
  'find_person guide':
    - "take {person} {person_location|in} along {destination|to}"
    - "go with {person} {person_location|in} and take them {destination|to}"
    - "take {person} {source|in} along {destination|to}"
  'find_person guide find_person introduce':
    - "take {person} {person_location|in} along {person_location2|to} and let them meet {person2}"
  'find_person greet':
    - "wave hello to {person} {person_location|in}"
  'find_person greet answer_question':
    - "wave hello to {person} {person_location|in} and reply to their question"
  'find_person greet follow':
    - "wave hello to {person} {person_location|in}, then tag along with them"
    - "wave hello to {person} {person_location|in}, then tag along with them until {destination}"
  'find_person greet guide':
    - "wave hello to {person} {person_location|in}, then take them along {destination|to}"
  'find_person greet tell':
    - "wave hello to {person} {person_location|in} and say {topic} to them"
  'find_person tell':
    - "say {topic} to {person} {person_location|in}"
    - "seek out {person} {person_location|in} and tell them about yourself"
  'find_person tell answer_question':
    - "seek out {person} {person_location|in}, tell them about yourself and reply to their question"
  'find_person tell follow':
    - "seek out {person} {person_location|in}, tell them about yourself, then tag along with them"
    - "tell {person} {person_location|in} about yourself, then tag along with them until {destination}"
  'find_person tell guide':
    - "tell {person} {person_location|in} about yourself, then take them along {destination|to}"
  'find_person tell tell':
    - "tell {person} {person_location|in} about yourself and after that say {topic} to them"
  'tell\(me\) find_person':
    - "say {topic} to me, and after that seek out {person} {person_location|in}"
  'find_person offer':
    - "see if {person} {person_location|in} wants {thing}"
    - "see if everyone {room|in} wants {thing}"
  '(find_person offer ?)+':
    - "see if everyone {room|in} wants {thing}"
  'close':
    - "pull {door} shut"
    - "pull {door} shut, then return to {back_me}"
  'open':
    - "swing {door} open"
    - "swing {door} open and after that head {room|to}"
  'open find_object pick give\(me\)':
    - "swing {door} open, and after that pass me {object} {source|from}"
  'follow\(me\)':
    - "go with me {destination|to}"
    - "tag along with me {destination|to}"
