# Grammar of voiceplan's command language for the rule-based planner (voiceplan.planners.rule).
#
# A command is a chain of clauses, optionally joined by a <joiner> ("go to the kitchen then find the cola
# and take it"); each clause has a kind (the task frame's action) and slots. The planner turns each kind
# into plan steps (planner.py). Notation (see grammar.py):
#   word  literal (normalised: lower case, "an" reads "a")   @type  lexicon phrase   $group  vocabulary.yaml
#   <rule>  sub-rule   [x]  optional   (a | b)  choice   key=item  capture
# Forms are tried in the order written: put the more specific form first.

lexicon:
  # lexicon type: vocabulary.yaml key (a list, or a mapping whose keys are the phrases)
  vocabulary:
    pose: poses
    gesture: gestures
    color: colors
    garment: garments
    superlative: superlatives
    attribute: person_attributes
    topic: tell_topics
    offer_thing: dialogue.offer_things
  # the parser's own phrases: type -> {surface: canonical value}
  phrases:
    attribute: {gender: gender, clothing: clothing}
    objref: {object: object, something: object, anything: object, thing: object, item: object}
    category: {objects: object}
    gender_plural: {men: man, women: woman, boys: boy, girls: girl}

rules:
  det:
    - "(the | a | some)"
  joiner:
    - "and then"
    - "$joiners"
  place_phrase:
    - "(in | at | on) the place=@place"
  where:
    - "<place_phrase>"
    - {form: "there", set: {there: true}}

  # objects -------------------------------------------------------------------------------------------
  object_core:                         # "heaviest drink", "red cup", "cola", "object"
    - "[info=(@superlative | @color)] ref=@objref"
  object:                              # "the cola", "a drink", "the heaviest drink", "an object", "some water"
    - "[<det>] <object_core>"
  object_or_it:
    - "<object>"
    - {form: "it", set: {it: true}}

  # people --------------------------------------------------------------------------------------------
  pdesc:                               # what a person does or wears
    - "info=@gesture"
    - "info=@pose"
    - "wearing [a] info=@clothing"
  who:                                 # a person phrase, with where the person is
    - "name=@name [<where>]"
    - "<det> person [<where>] who is <pdesc>"
    - "<det> person <pdesc> [<where>]"
    - "<det> info=@desc_word person [<where>]"
    - "<det> info=@gender [<where>]"
    - "<det> person [<where>]"
    - "someone [<where>]"              # GPSR "find someone at the couch"
  pronoun:
    - {form: "(them | him | her | they)", set: {pronoun: true}}
  pronoun_at:                          # "them in the office": look for the same person again elsewhere
    - {form: "(them | him | her) <place_phrase>", set: {pronoun: true}}
  person:
    - "<who>"
    - "<pronoun>"
  recipient:
    - {form: "me", set: {operator: true}}
    - "<person>"
  poss:
    - "(their | his | her)"
  subj_is:
    - "(they are | he is | she is)"
  by_name:
    - {form: "by <poss> name", set: {by_name: true}}
  group:                               # people to count
    - "people <pdesc>"
    - "info=@desc_word people"
    - "info=@gender_plural"
    - "persons <pdesc>"                # the 2024 generator's plural: "persons raising their left arm"
    - "info=@desc_word persons"        # "waving persons", "sitting persons"
    - "people"
  place_verb:
    - "$place"
    - "$store"
    - "$serve"
  bring_verb:
    - "$bring"
    - "$serve"
  # everyday forms of issue 10 ("could you grab a cola from the kitchen for me", "I need the sponge, please",
  # "what's the heaviest thing on the shelf?", "who is sitting in the office?", "... and go after him"). Other
  # synonyms (search for, say hi to, walk, track down, shut, ...) are left out on purpose: the held-out operator
  # templates use them, and adding them after reading those templates would make the operator measurement no
  # longer blind. (hand, set, leave, spot and go after are read since they are official GPSR/EGPSR synonyms in
  # language/vocabulary.yaml: they come in through $bring, $place, $find and $follow, not from the templates.)
  take_verb:
    - "$take"
    - "$retrieve"
    - "grab"
  what_is:
    - "(whats | what is | which is)"
  pdesc_at:                            # "who is sitting in the office": a person by what they do, and where
    - "<pdesc> [<where>]"

clauses:
  go:
    - "$go [the] place=@place"
    - "$go_room [the] place=@room"     # "enter the kitchen"
  come_back:
    - {form: "$come_back to me", set: {operator: true}}
    - "$come_back to [the] place=@place"
  take:
    - "$take obj=<object> and obj2=<object> from the source=@place"
    - "<take_verb> obj=<object_or_it> [from the source=@place]"
    - "pick obj=<object_or_it> up [from the source=@place]"
  bring:
    - {form: "$bring_me obj=<object> [from the source=@place]", set: {to: {operator: true}}}
    - {form: "<take_verb> obj=<object> [from the source=@place] for me", set: {to: {operator: true}}}
    - {form: "(i need | i want | id like | can i have) obj=<object> [from the source=@place]", set: {to: {operator: true}}}
    - "<bring_verb> obj=<object_or_it> [over] [from the source=@place] to to=<recipient>"
    - "<bring_verb> to to=<who> obj=<object> [from the source=@place]"   # "bring to Mary at the bed the coke"
    - "$offer obj=<object> from the source=@place to to=<recipient>"
  place:
    - "<place_verb> obj=<object> and obj2=<object> [from the source=@place] on the dest=@place"
    - "<place_verb> obj=<object_or_it> [from the source=@place] on the dest=@place"
    - {form: "<place_verb> them on the dest=@place", set: {them: true}}
    - "$carry obj=<object_or_it> [from the source=@place] to the dest=@place"   # "take the cola to the desk"
  pour:
    - "$pour obj=<object_or_it> [from the source=@place] into the container=@object on the dest=@place"
  find_object:
    - "$find obj=<object> [<place_phrase>]"
  find_person:
    - "($find | $meet) who=<who>"
    - "$find who=<pronoun_at>"
  count_objects:
    - "$count what=@category [there] are <place_phrase>"
    - "$count what=@category there are"
    - "count the what=@category [<place_phrase>] and tell me how many there are"
    - "count the what=@category [<place_phrase>] and $report me"
    - "how many what=@category are there [<place_phrase>]"
  count_people:
    - "$count <group> [there] are [<place_phrase>] [there]"
    - "$count people [there] are <pdesc> [<place_phrase>] [there]"
    - "$count people <place_phrase> are <pdesc>"
    - "$count people <place_phrase> are info=@gender_plural"     # GPSR "... in the kitchen are women"
    - "count the <group> [<place_phrase>] and tell me how many there are"
    - "how many <group> are there [<place_phrase>]"
    - "how many people are <pdesc> [<place_phrase>]"
    - "how many people <place_phrase> are <pdesc>"
  tell_attribute:                      # describe a person, tell the operator (or another person)
    - {form: "tell me [what is] the attr=@attribute of about=<person>", set: {to: {operator: true}}}
    - {form: "tell me what about=<who> is wearing", set: {attr: clothing, to: {operator: true}}}
    - {form: "tell me what <subj_is> wearing", set: {attr: clothing, about: {pronoun: true}, to: {operator: true}}}
    - {form: "tell me what gesture about=<who> is making", set: {attr: gesture, to: {operator: true}}}
    - {form: "tell me if about=<person> is a man or a woman", set: {attr: gender, to: {operator: true}}}
    - {form: "tell me if <subj_is> sitting standing or lying", set: {attr: pose, about: {pronoun: true}, to: {operator: true}}}
    - {form: "tell me <poss> attr=@attribute", set: {about: {pronoun: true}, to: {operator: true}}}
    - {form: "$describe the attr=@attribute of about=<person> to me", set: {to: {operator: true}}}
    - {form: "<what_is> the attr=@attribute of about=<person>", set: {to: {operator: true}}}
    - {form: "who is about=<pdesc_at>", set: {attr: name, to: {operator: true}}}
    - "$tell the attr=@attribute of about=<who> to to=<who>"
    - "tell to=<who> the attr=@attribute of about=<who>"
  tell_object:                         # find an object by a property, tell the operator which it is
    - "tell me (what is | which is) the obj=<object_core> (<place_phrase> | there)"
    - "<what_is> the obj=<object_core> (<place_phrase> | there)"
    - "tell me what the obj=<object_core> <place_phrase> is"
    - "tell me whats the obj=<object_core> (<place_phrase> | there)"   # "what's", apostrophe normalised away
    - "tell me the name of the obj=<object_core> <place_phrase>"
    - {form: "tell me what it is", set: {obj: {it: true}}}
  ask_name:
    - {form: "ask <poss> name", set: {about: {pronoun: true}}}
  greet:
    - "$greet who=<person> [<by_name>]"
  tell_topic:
    - "$tell topic=@topic to to=<recipient>"
    - "tell to=<recipient> topic=@topic"
    - {form: "$tell topic=@topic", set: {to: {pronoun: true}}}   # "find Angel and tell the time": to them
  answer:
    - "$answer the $question_nouns of who=<who>"
    - "$answer a $question_nouns to who=<who>"     # GPSR "answer a question to the person at the desk"
    - {form: "$answer (<poss> | a) $question_nouns", set: {who: {pronoun: true}}}
  follow:
    - {form: "$follow me [to the dest=@place]", set: {who: {operator: true}}}
    - "$follow who=<person> [from the source=@place] [to the dest=@place]"
    - "go after who=<person> [from the source=@place] [to the dest=@place]"
  guide:
    - "$guide who=<person> [from the source=@place] to the dest=@place"
  offer_all:
    - "$offer thing=@offer_thing to (everyone | all the people) [<where>]"
  offer:
    - "$offer thing=@offer_thing to to=<person>"
    - "$offer to=<person> thing=@offer_thing"
  introduce_self:
    - "$introduce yourself [to who=<who>]"
  introduce:
    - "$introduce who=<person> to to=<who>"
  door:
    - {form: "$open (the door=@door | it)", set: {act: open}}
    - {form: "$close (the door=@door | it)", set: {act: close}}
