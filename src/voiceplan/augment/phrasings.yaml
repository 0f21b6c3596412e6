# TRAINING-ONLY phrasings for generated commands (voiceplan.augment.phrasings; issue 37): a GPSR/EGPSR
# command is re-said the way people say it ("after you reach the cupboard, fill me in on ...") while its plan
# stays the same, so the fine-tuned planner learns more than the generators' word orders.
#
# Held out: nothing here may come from the evaluation templates (operator/templates_eval.yaml). A test
# (tests/augment/test_phrasings.py) checks that no literal piece of three words or more of a frame, wrapper or
# synonym below occurs in an evaluation template, and that no frame or wrapper equals an evaluation wrapper
# or core. The evaluation verbs (grab, hand, carry, set, leave, search, track down, spot, show the way,
# walk, go after, keep up with, say hi, shut, present yourself, head (over/back/to), let me know) are not used
# as replacements either.

# Probability of each transformation, drawn from the caller's random.Random.
p:
  reorder: 0.45       # a command of 2-3 clauses is re-said with a frame (frames:), when one fits
  front: 0.5          # "on the desk, leave the cloth" (a single clause, or the last one), when reorder did not fire
  verb: 0.5           # per clause: its opening verb phrase becomes a training-only synonym (verbs:)
  wrap: 0.55          # the whole command gets a politeness wrapper (wrappers:)
  filler: 0.2         # one hesitation word at a clause boundary (fillers:)
  there: 0.6          # per repeat: "... waving in the kitchen" -> "... waving there" after an earlier "the kitchen"
  article: 0.15       # per "the": dropped ("take the cup from kitchen")

# Clause reordering. {first} is the first clause, {rest} the others joined with one of rest_joiners.
# rest_without_pronoun: the frame says {rest} before {first}, so it is used only when {rest} has none of
# pronouns: ("bring it to me, but first take the apple" is wrong English).
frames:
  - "after you {first}, {rest}"
  - "once you {first}, {rest}"
  - "as soon as you {first}, {rest}"
  - "first of all {first}, and after that {rest}"
  - text: "{rest}, but first {first}"
    rest_without_pronoun: true
  - text: "{rest}, but before that {first}"
    rest_without_pronoun: true
rest_joiners: [", then ", " and "]

# Words that refer back to something said before (a {rest} with one of them is not said before {first}).
pronouns: [it, them, him, her, they, their, there, he, she, his, its]

# Verbs that open a clause in the generators' commands but are missing from language/vocabulary.yaml's verbs
# ("reach the cupboard, count the food, and tell me ..."; "face the person, ask their name, and ..."):
# clauses are also split before these.
clause_verbs: [count, ask]

# Politeness wrappers around the whole command ({core}).
# verb_start: only when the command still opens with a verb ("could you kindly after you ..." is wrong);
# no_me: only when the command has no "me" ("bring it to me for me" is wrong).
wrappers:
  - "{core}, if that's okay"
  - "alright, {core}"
  - "if you don't mind, {core}"
  - text: "right away, {core}"
    verb_start: true
  - "{core}, whenever you're ready"
  - text: "could you kindly {core}?"
    verb_start: true
  - text: "i'd appreciate it if you could {core}"
    verb_start: true
  - text: "would you be so kind as to {core}?"
    verb_start: true
  - text: "{core} for me"
    no_me: true

# Hesitations, inserted only where a clause starts (never inside a name).
fillers: [uh, um, er, erm, hmm, well]

# Clause-opening verb phrases (said:, as the generators say them) and their training-only synonyms (as:).
# Only unambiguous verbs: never "take" (take-object, bring and guide in vocabulary.yaml) or plain "get".
# A phrase is replaced only when it is the longest verb phrase opening the clause ("put away" is not "put").
verbs:
  - said: [go to, navigate to, move to, reach]
    as: [proceed to, make your way to, travel to]
  - said: [enter, get into]
    as: [make your way into, step into]
  - said: [tell me how many]
    as: [fill me in on how many, let me hear how many]
  - said: [tell me]
    as: [fill me in on, let me hear]
  - said: [pick up, grasp, fetch, retrieve]
    as: [get hold of, take hold of, collect]
  - said: [look for, locate, find, pinpoint, spot]
    as: [look around for, seek out, hunt for]
  - said: [greet, salute, say hello to, handshake]
    as: [wave hello to, give a greeting to]
  - said: [follow, come behind, go behind, come after, go after]
    as: [tag along with, trail]
  - said: [guide, escort, lead, accompany, conduct]
    as: [usher, steer]
  - said: [meet, contact, get to know, get acquainted with, face]
    as: [approach, make contact with]
  - said: [come back, go back, return]
    as: [make your way back, get back]
  - said: [bring me, give me, hand me]
    as: [pass me]
  - said: [put, place]
    as: [lay]

# Place fronting: a clause "<verb> <object> on|in the <place>" -> "on the <place>, <verb> <object>" (a single
# clause or the last one, and not when <object> is one of pronouns:).
front_verbs: [put, place, leave, set]
front_prepositions: ["on", "in"]   # quoted: YAML reads a bare on as true
