# HELD-OUT operator phrasings: the operator_* evaluation splits only. Never train on these (the training set
# is templates_train.yaml; tests/operator checks the two share no core, wrapper or prefix).
# Format: paraphrase.py's docstring. Cores: key = a regular expression over the plan signature
# (frames.signature); a core's {slots} must be exactly the example's canonical slots. A core ending in "?"
# is a question, one starting "i " or "!" a statement (neither gets a wrapper); "!" is not spoken.
# Verbs here were chosen away from the generators' (language/vocabulary.yaml): grab, hand, carry, set, leave, search,
# track down, spot, show the way, walk, go after, keep up with, say hi, shut, get ... open, fill, present yourself.
# Since the official phrasings (issue 10), hand, carry, set, leave, spot and go after are also verb synonyms of
# the official GPSR/EGPSR generators (commands/official.yaml), so generated commands use them too; the cores'
# sentences, word orders, wrappers and the other verbs stay held out (no rule-grammar form was added for them).
p:
  wrapper: 0.6        # an imperative core gets a politeness wrapper
  prefix: 0.4         # a question or statement gets an address ("robot, ")
  restart: 0.12       # the speaker breaks off and starts again
  filler: 0.3         # one hesitation word somewhere
  loose: 0.35         # a place said loosely (loose: below), when it has a loose form
  drop_article: 0.1   # "grab the cola from kitchen"

wrappers:
  - "please {core}"
  - "could you {core}?"
  - "could you please {core}?"
  - "robot, {core}"
  - "robot, please {core}"
  - "i need you to {core}"
  - "{core}, please"
  - "{core}, thanks"
  - "hey robot, can you {core}?"
  - "do me a favour and {core}"
  - "when you get a chance, {core}"
prefixes: ["robot, ", "hey robot, ", "excuse me, ", "so, "]
fillers: [uh, um]
restarts: ["{head}, {filler}, ", "{head}, i mean, "]

persons:
  anyone: ["the person", "somebody"]
  gender: ["the {value}", "that {value}"]
  pose: ["someone who is {value}", "whoever is {value}"]
  gesture: ["the person who is {value}", "whoever is {value}", "the one {value}"]
  clothing: ["the person in the {value}", "the one with the {value}"]
people:           # plural, for counting
  anyone: ["people"]
  gender: ["{value}"]
  pose: ["people who are {value}"]
  gesture: ["people who are {value}"]
  clothing: ["people in {value}", "people who have {value} on"]
objects:
  named: ["the {name}"]
  category: ["a {singular}", "any {singular}"]   # a category in the singular
  any: ["something", "anything"]
  any_noun: ["thing", "item"]
  any_plural: ["things", "items"]
attributes:
  name: ["name"]
  pose: ["pose", "posture"]
  gesture: ["gesture"]
  clothing: ["outfit"]
  gender: ["gender"]

# places said loosely: compounds in two words, a place by its room
loose:
  bookcase: ["book case"]
  dishwasher: ["dish washer"]
  cupboard: ["cup board"]
  bedroom: ["bed room"]
  trashcan: ["trash can"]
  coathanger: ["coat hanger"]
  TV table: ["tv stand"]
  kitchen counter: ["counter in the kitchen"]
  kitchen cabinet: ["cabinet in the kitchen"]
  hallway cabinet: ["cabinet in the hallway"]
  kitchen door: ["door of the kitchen"]
  bedroom door: ["door of the bedroom"]
  office door: ["door of the office"]

cores:
  'find_object pick give\(me\)':
    - "grab {object} {source|from} and bring it over to me"
    - "i need {object} {source|from}"
    - "hand me {object} {source|from}"
    - "pick up and hand me {object} {source|from}"
    - "head over {source|to}, grab {object} and hand it to me"
    - "can i have {object} {source|from}?"
    - "i need {object}"
    - "hand me {object}"
    - "could i have {object}?"
    - "grab the {color} {object|n} {source|from} and hand it to me"
    - "i need the {color} {object|n} that is {source|on}"
    - "hand me the {superlative} {object|n} {source|from}"
    - "i need the {superlative} {object|n} {source|from}"
  'find_object pick find_person give':
    - "grab {object} {source|from} and hand it to {person} {person_location|in}"
    - "carry {object} {source|from} over to {person} {person_location|in}"
    - "pick up and hand {object} {source|from} to {person} {person_location|in}"
    - "!{person} {person_location|in} wants {object} from {source}"
    - "hand {object} to {person} {person_location|in}"
    - "!{person} {person_location|in} wants {object}"
    - "grab the {superlative} {object|n} {source|from} and hand it to {person} {person_location|in}"
  'find_object pick place':
    - "grab {object} {source|from} and set it down {destination|on}"
    - "carry {object} {source|from} over {destination|to}"
    - "!{object} {source|on} belongs {destination|on}"
    - "set {object} down {destination|on}"
    - "!{object} belongs {destination|on}"
    - "grab the {superlative} {object|n} {source|from} and leave it {destination|on}"
  'find_object pick place find_object pick place':
    - "carry {object} and {object2} {source|from} over {destination|to}"
    - "grab {object} {source|from}, set it {destination|on}, then do the same with {object2}"
  'find_object pick place find_object pick give\(me\)':
    - "set {object} {source|from} down {destination|on}, then hand me {object2} {source2|from}"
  'find_object pick place tell\(me\)':
    - "grab {object} {source|from}, leave it {destination|on} and then tell me {topic}"
  'find_object pick find_object place':
    - "fill {container} {destination|on} with {object} {source|from}"
    - "fill {container} {destination|on} with {object}"
  'count report\(me\)':
    - "how many {object|pl} are there {source|on}?"
    - "can you count the {object|pl} {source|on} for me?"
    - "count the {object|pl} {source|on} and let me know"
  'count_people report\(me\)':
    - "how many {person|pl} do you see {person_location|in}?"
    - "count the {person|pl} {person_location|in} and let me know the number"
    - "how many people are {room|in}?"
    - "check how many people there are {room|in} and report back"
  'find_object':
    - "search {source|on} for {object}"
    - "can you spot {object} {source|on}?"
    - "track down {object} {source|on}"
    - "search for {object}"
    - "track down {object}"
    - "search {source|on} for the {color} {object|n}"
    - "search {source|on} for the {superlative} {object|n}"
  'find_object report\(me\)':
    - "what's the {superlative} {object|n} {source|on}?"
    - "which {object|n} {source|on} is the {superlative}?"
    - "which {object|n} {source|on} is {color}?"
  'find_person':
    - "search for {person} {person_location|in}"
    - "can you track down {person} {person_location|in}?"
  'find_person answer_question':
    - "answer whatever {person} {person_location|in} asks you"
    - "!{person} {person_location|in} has a question for you"
  'find_person describe report\(me\)':
    - "what's the {attribute} of {person} {person_location|in}?"
    - "go see {person} {person_location|in} and let me know their {attribute}"
    - "what's the {attribute} of whoever is {person_location|in}?"
  'find_person describe greet_by_name':
    - "find out the {attribute} of {person} {person_location|in} and say hi to them using it"
  'find_person describe find_person report':
    - "find out the {attribute} of whoever is {source|in} and pass it on to whoever is {destination|in}"
  'find_person find_person':
    - "get acquainted with {person} {source|in} and then track them down {person_location|in}"
  'find_person follow':
    - "go after {person} {person_location|in}"
    - "find and follow {person} {person_location|in}"
    - "keep up with {person} {person_location|in}"
    - "go after {person} {person_location|in} all the way {destination|to}"
    - "track down {person} {person_location|in} and walk behind them {destination|to}"
    - "go after {person} {source|from} {destination|to}"
    - "go after {person} {person_location|in} {destination|to}, then head back {back|to}"
    - "go after {person} {person_location|in} {destination|to}, then head back to {back_me}"
  'find_person guide':
    - "show {person} {person_location|in} the way {destination|to}"
    - "walk {person} {person_location|in} over {destination|to}"
    - "show {person} {source|in} the way {destination|to}"
  'find_person guide find_person introduce':
    - "walk {person} {person_location|from} {person_location2|to} and present them to {person2}"
  'find_person greet':
    - "say hi to {person} {person_location|in}"
    - "go and say hi to {person} {person_location|in}"
  'find_person greet answer_question':
    - "say hi to {person} {person_location|in} and answer their question"
  'find_person greet follow':
    - "say hi to {person} {person_location|in} and then go after them"
    - "say hi to {person} {person_location|in} and go after them {destination|to}"
  'find_person greet guide':
    - "say hi to {person} {person_location|in} and show them the way {destination|to}"
  'find_person greet tell':
    - "say hi to {person} {person_location|in} and tell them {topic}"
  'find_person tell':
    - "let {person} {person_location|in} know {topic}"
    - "go tell {person} {person_location|in} {topic}"
    - "present yourself to {person} {person_location|in}"
  'find_person tell answer_question':
    - "present yourself to {person} {person_location|in}, they've got a question for you"
    - "could you say who you are to {person} {person_location|in} and then answer what they ask?"
  'find_person tell follow':
    - "present yourself to {person} {person_location|in} and then go after them"
    - "tell {person} {person_location|in} a bit about yourself, then go after them {destination|to}"
  'find_person tell guide':
    - "present yourself to {person} {person_location|in} and walk them over {destination|to}"
  'find_person tell tell':
    - "present yourself to {person} {person_location|in}, and after you've done that let them know {topic}"
  'tell\(me\) find_person':
    - "first tell me {topic}, then search for {person} {person_location|in}"
  'find_person offer':
    - "ask {person} {person_location|in} if they'd like {thing}"
    - "ask everybody {room|in} if they'd like {thing}"
  '(find_person offer ?)+':
    - "ask everybody {room|in} if they'd like {thing}"
    - "go round {room} and ask each person whether they want {thing}"
  'close':
    - "shut {door}"
    - "shut {door} and then head back to {back_me}"
  'open':
    - "can you get {door} open?"
    - "get {door} open and head {room|to}"
  'open find_object pick give\(me\)':
    - "get {door} open, then grab {object} {source|from} and hand it to me"
  'follow\(me\)':
    - "come with me {destination|to}"
    - "walk behind me {destination|to}"
