# The official RoboCup@Home command generators, read from their public grammars, and which of OUR
# templates say each of their task types (our templates are our own; no official code or grammar is
# used by the generators). tests/test_official_coverage.py checks this table against the code:
#   - every official task type lists at least one of our templates, and each listed template exists;
#   - every official verb synonym is in one of the vocabulary.yaml groups listed for it, or is named in
#     `not_ours` with the reason we leave it out;
#   - what we do not cover is listed under `not_covered` with the reason (so the gap is visible);
#   - the rule planner reads each command of `examples` (the official phrasing) to the actions given.
#
# A template reference is `[family:]kind/variant/index` into the family's TEMPLATES (variant `-` is the
# empty variant); `followup.person/...` and `followup.object/...` are the gpsr2024 follow-ups
# (commands/followups.py). `note` says where our phrasing differs from the official one.

generators:
  robocup2024:
    source: "github.com/johaq/CommandGenerator, gpsr_commands.py (CommandGenerator: verb_dict, generate_command_start, generate_command_followup)"
    family: gpsr2024
    # official verb placeholder -> its synonyms as the grammar speaks them; `go` is always followed by
    # the preposition "to" ({goVerb} {toLocPrep}), so its synonyms are written with it.
    verbs:
      take: {official: [take, get, grasp, fetch], ours: [take]}
      place: {official: [put, place], ours: [place]}
      deliver: {official: [bring, give, deliver], ours: [bring]}
      bring: {official: [bring, give], ours: [bring]}
      go: {official: [go to, navigate to], ours: [go]}
      find: {official: [find, locate, look for], ours: [find]}
      talk: {official: [tell, say], ours: [tell]}
      answer: {official: [answer], ours: [answer]}
      meet: {official: [meet], ours: [meet]}
      tell: {official: [tell], ours: [tell]}
      greet: {official: [greet, salute, say hello to, introduce yourself to], ours: [greet, introduce_yourself]}
      remember: {official: [meet, contact, get to know, get acquainted with], ours: [meet]}
      count: {official: [tell me how many], ours: [count]}
      describe:
        official: [tell me how, describe]
        ours: [describe]
        not_ours: {tell me how: "the official table lists it, but no 2024 task uses the describe verbs"}
      offer: {official: [offer], ours: [offer]}
      follow: {official: [follow], ours: [follow]}
      guide: {official: [guide, escort, take, lead], ours: [guide]}
      accompany: {official: [accompany], ours: [guide]}
    tasks:
      goToLoc:
        ours: [go_find/object/0, go_find/person/0, go_find/meet/0, find_person_then/go_find/0,
               find_person_then/go_meet/0, find_object_then/go/0]
        note: "the official command always continues (find / meet / find and take); go_find stops at finding"
      takeObjFromPlcmt: {ours: [take_object/-/0, take_object/-/1]}
      findPrsInRoom: {ours: [find_person_then/find/0]}
      findObjInRoom: {ours: [find_object_then/-/0]}
      meetPrsAtBeac: {ours: [find_person_then/meet/0]}
      countObjOnPlcmt: {ours: [count_objects/-/0]}
      countPrsInRoom: {ours: [count_people/-/3, count_people/-/4]}
      tellPrsInfoInLoc: {ours: [tell_person_info/-/0, tell_person_info/-/1]}
      tellObjPropOnPlcmt: {ours: [tell_object_property/-/0]}
      talkInfoToGestPrsInRoom: {ours: [tell_topic/-/0]}
      answerToGestPrsInRoom: {ours: [answer_question/-/0]}
      followNameFromBeacToRoom: {ours: [follow_named/-/0]}
      guideNameFromBeacToBeac: {ours: [guide_person/-/0]}
      guidePrsFromBeacToBeac: {ours: [guide_person/-/0]}
      guideClothPrsFromBeacToBeac: {ours: [guide_person/-/0]}
      bringMeObjFromPlcmt: {ours: [bring_me/-/0]}
      tellCatPropOnPlcmt: {ours: [tell_object_property/-/0]}
      greetClothDscInRm: {ours: [greet_person/-/0, greet_person/introduce/0]}
      greetNameInRm: {ours: [greet_person/-/0, greet_person/introduce/0]}
      meetNameAtLocThenFindInRm: {ours: [meet_then_find/-/0]}
      countClothPrsInRoom: {ours: [count_clothing/-/0]}
      tellPrsInfoAtLocToPrsAtLoc: {ours: [relay_person_info/-/0]}
      followPrsAtLoc: {ours: [follow_gesture/-/0]}
      # follow-ups (generate_command_followup)
      findObj: {ours: [find_object_then/go/0]}
      findPrs: {ours: [find_person_then/go_find/0]}
      meetName: {ours: [find_person_then/go_meet/0]}
      placeObjOnPlcmt: {ours: [followup.object/place/0]}
      deliverObjToMe: {ours: [followup.object/to_operator/0]}
      deliverObjToPrsInRoom: {ours: [followup.object/to_person/0]}
      deliverObjToNameAtBeac: {ours: [followup.object/to_person/0]}
      talkInfo: {ours: [followup.person/tell/2]}
      answerQuestion: {ours: [followup.person/answer/1]}
      followPrs: {ours: [followup.person/follow/0]}
      followPrsToRoom: {ours: [followup.person/follow_to/0]}
      guidePrsToBeacon: {ours: [followup.person/guide/0]}
      takeObj: {ours: [find_object_then/-/0, find_object_then/go/0]}
    not_covered: []

  gpsr2018:
    source: "github.com/kyordhel/GPSRCmdGen, GPSRCmdGen/Resources/GPSRGrammar.txt and CommonRules.txt"
    family: gpsr
    verbs:
      vbbtake: {official: [bring, take], ours: [carry]}
      vbplace: {official: [put, place], ours: [place]}
      vbbring: {official: [bring, give], ours: [bring]}
      vbdeliver: {official: [bring, give, deliver], ours: [bring]}
      vbtake: {official: [get, grasp, take, pick up], ours: [take]}
      vbspeak: {official: [tell, say], ours: [tell]}
      vbgopl: {official: [go to, navigate to], ours: [go]}
      vbgor: {official: [go to, navigate to, enter], ours: [go_room]}
      vbfind: {official: [find, locate, look for], ours: [find]}
      vbguide: {official: [guide, escort, take], ours: [guide]}
      vbfollow: {official: [follow], ours: [follow]}
      vbserve: {official: [serve, arrange, deliver, distribute, give, provide], ours: [serve, bring]}
      vbmeet: {official: [contact, face, find, greet], ours: [meet, find, greet]}
      vbtakeout:
        official: [take out, dump]
        ours: []
        not_ours: {take out: "no garbage task (see not_covered)", dump: "no garbage task (see not_covered)"}
      vbcleanup:
        official: [clean out, clean up, tidy op, neaten, order]
        ours: []
        not_ours:
          clean out: "no clean-up task (see not_covered)"
          clean up: "no clean-up task (see not_covered)"
          tidy op: "no clean-up task (see not_covered)"
          neaten: "no clean-up task (see not_covered)"
          order: "no clean-up task (see not_covered)"
    tasks:
      "fndppl: $talk to $whowhere": {ours: [find_people/talk/0, find_people/answer/0]}
      "fndppl: $findp in the {room} and $talk": {ours: [find_people/talk/1, find_people/answer/1]}
      "fndppl: $goroom, $findp, and $talk": {ours: [find_people/talk/2, find_people/answer/2]}
      "fndppl: tell me the (name | gender | pose) of the person at the {beacon}":
        ours: [find_people/name_at/0, find_people/attribute_at/0, find_people/gender_at/0]
      "fndppl: tell me the (name | gender | pose) of the person in the {room}":
        ours: [find_people/name_desc/0, find_people/pose_named/0]
        note: "ours names the person by a description or a name"
      "fndppl: tell me how many people in the {room} are ($pgenderp | $pose)":
        ours: [find_people/count_are/0]
      "fndobj: $vbfind the {aobject?} in the {room}": {ours: [find_objects/find_room/0]}
      "fndobj: tell me how many {category} there are on the {placement}": {ours: [find_objects/count_at/0]}
      "fndobj: tell me what's the $oprop object on the {placement}": {ours: [find_objects/superlative_at/2]}
      "fndobj: tell me what's the $oprop {category} on the {placement}": {ours: [find_objects/superlative_at/2]}
      "common fndobj: tell me how many $object there are in the {placement}":
        ours: [find_objects/count_at/0, find_objects/count_room/0]
      "guide (task group)": {ours: [guide/named/0, guide/named/1, guide/named/2, guide/described/0]}
      "follow (task group)": {ours: [follow/to/0, follow/open/0, follow/open/2, follow/me/0]}
      "followout: meet {name} at the {beacon}, $vbfollow {pron}, and $goroom":
        ours: [follow_out_and_back/to_place/1]
        note: "ours says where the person is followed to (the official one leaves the arena)"
      "incomplete: $vbbring me the {object?}": {ours: [incomplete/to_me/0]}
      "incomplete: $vbdeliver {object?} to $someone": {ours: [incomplete/to_person/0]}
      "man: $vbbtake the {aobject} from the {room} to the {placement 2}":
        ours: ["egpsr:retrieve_from_storage/place/2"]
      "man: $vbbring me the {aobject} from the {placement}": {ours: [deliver/me/0]}
      "man: $takefrom and ($delivme | $delivat)": {ours: [deliver/me/1, deliver/person/1]}
      "man: $takefrom and $place": {ours: [deliver/place/0]}
      "common man: $take the $object to the {placement 2}": {ours: [incomplete/to_place/2]}
      "common man: $vbplace the $object on the {placement 2}": {ours: [incomplete/to_place/1]}
      "common man: $vbdeliver the $object to $someone": {ours: [deliver/person/0]}
      "common man: $vbbtake the $object from the {placement 1} to the {placement 2}": {ours: [deliver/place/3]}
      "common man: $goplace, $vbfind the $object, and ($delivme | $delivat)":
        ours: [deliver/me/2, "egpsr:chained_triple/go_find_bring/0"]
      "common man: $goplace, $vbfind the $object, and $place": {ours: [deliver/place/2]}
      "complexman: $vbbtake the {kobject} to the {placement 2}": {ours: [incomplete/to_place/2]}
      "complexman: $vbbring me the $oprop (object | {category}) from the {placement 2}":
        ours: [complex_manipulation/superlative_me/0]
      "partyhost: $vbmeet {name 1} at the {beacon 1} and introduce {pron} to {name 2} at the {beacon 2}":
        ours: [party_host/introduce/1]
      "partyhost: $vbserve (drinks | snacks) to $phpeopler":
        ours: ["egpsr:offer_to_all/offer/0"]
        note: "ours offers (says) rather than carries a tray"
    not_covered:
      - {official: "fndobj: tell me which are the three $oprop objects on the {placement}", why: "a ranked list of three: our plans tell one object"}
      - {official: "fndobj: $vbfind three {category} in the {room}", why: "find_object finds one object"}
      - {official: "fndobj: $vbfind the {category} in the {room} (a plural category: 'find the snacks')", why: "find_object finds one object: ours says 'find a snack' (find_objects/find_room)"}
      - {official: "followout: ... $vbfollow {pron}, and $vbguide {pron} back", why: "follow outside the arena, then guide back: not simulated"}
      - {official: "incomplete: $vbfollow {name} / $vbguide {name} to the {beacon 2} / meet {name} and $vbguide {pron}", why: "incomplete person commands need where the person is, which the semantic map does not hold"}
      - {official: "man: $vbbtake my $luggage to the $taxi", why: "no luggage or taxi in our arenas"}
      - {official: "$pmain = $polite $main (please, could you, robot please, could you please)", why: "politeness forms are read by the rule planner's normaliser and said in the operator splits (issue 10), not generated here"}
      - {official: "complexman: the (left | right) most object / the object $relpos the {object}", why: "no spatial relations between objects in our world state"}
      - {official: "complexman: $vbcleanup the {room} / $vbtakeout the $garbage", why: "no clean-up or garbage action in the executor"}
      - {official: "partyhost: meet {name} at the $door and introduce {pron} to everyone / ask {pron} to leave / guide {pron} to {pron pos} $taxi", why: "no group introduction, dismissal or taxi in the executor"}

  gpsr2018_categories:
    # the category grammars share CommonRules.txt (its verbs are under gpsr2018); the productions below
    # are the ones they add to it
    source: "github.com/kyordhel/GPSRCmdGen, GPSRCmdGen/Resources/Category1Grammar.txt, Category2Grammar.txt, Category3Grammar.txt"
    family: gpsr
    verbs: {}
    tasks:
      "cat1 deliver: $vbbring (me | to $someoneb) the {kobject} from the {placement}":
        ours: [deliver/me/0, deliver/person/2]
      "cat1 deliver: $vbdeliver the {kobject} to the {placement}":
        ours: [incomplete/to_place/2]
        note: "ours says bring or take (group carry), not give or deliver, for a placement"
      "cat1 fndppl: $talk to $someoneb": {ours: [find_people/talk/0, find_people/answer/0]}
      "cat1 fndppl: $goroom, $findp, and $talk ($findp: $vbfind ({name} | a person | someone))":
        ours: [find_people/talk/2, find_people/someone/1]
      "cat1 fndppl: find someone in the {room} and $talk": {ours: [find_people/someone/0]}
      "cat2 findp: $vbfind a ({gesture} | $pose) person": {ours: [find_people/locate/0]}
      "cat2 fndobj: tell me what's the $oprop (object | {category}) in the {placement}":
        ours: [find_objects/superlative_at/2]
      "cat3 complexman: pour some cereals into the bowl": {ours: ["egpsr:pour/nearest/0"]}
    not_covered:
      - {official: "cat3 complexman: $goroom (all doors to the room closed)", why: "our commands always do something at the destination; a lone move_to is inside every plan"}
      - {official: "cat3 complexman: $vbbring me the $oprop (object | {category}) from the {object} from the {placement}", why: "no objects inside containers in our world state"}
      - {official: "cat3 erroneous: the object or person is not where the command says, or is of the wrong kind", why: "our ground truth assumes a true command: no goal for noticing and reporting the error"}

  gpsr2018_incomplete:
    source: "github.com/kyordhel/GPSRCmdGen, GPSRCmdGen/Resources/IncompleteCommandsGrammar.txt"
    family: gpsr
    verbs:
      vbdeliver: {official: [bring, carry, deliver, take], ours: [bring]}
      vbfind: {official: [find, look for], ours: [find]}
      vbfollow: {official: [follow], ours: [follow]}
      vbgoto: {official: [go to, navigate to, reach, get into], ours: [go, go_room]}
      vbtake: {official: [take, grasp, get], ours: [take]}
      vbspeak:
        official: [tell, say, speak]
        ours: [tell]
        not_ours: {speak: "only as 'speak the time', which is not English; ours says tell or say"}
    tasks:
      "complex: $vbtake the {aobject?} from the {placement 1} and $vbdeliver it to $target":
        ours: [incomplete/to_me/1, incomplete/to_place/0, incomplete/to_person/0]
      "complex: $goroom and $vbfind the {aobject?}": {ours: [find_objects/find_room/1]}
      "complex: $goroom, $vbfind a person and ($talk | $follow)":
        ours: [find_people/someone/1, follow/open/1]
    not_covered:
      - {official: "talk: $vbspeak (your name | the name of your team | what time is it | the date)", why: "not among our tell topics (language/vocabulary.yaml tell_topics), which the executor's dialogue says"}
      - {official: "complex: $vbtake the {aobject} from the {placement 1} and $vbdeliver it (destination unsaid)", why: "a command without a destination: no ground truth"}

  egpsr2018:
    source: "github.com/kyordhel/GPSRCmdGen, EGPSRCmdGen/Resources/EGPSRGrammar.txt"
    family: egpsr
    verbs:
      vbdeliver:
        official: [bring, deliver to, give, hand]
        ours: [bring]
        not_ours: {deliver to: "only in 'deliver to me the ...'; ours says 'deliver ... to me' (group bring)"}
      vbfind: {official: [find, locate, spot, pinpoint, look for], ours: [find]}
      vbfollow:
        official: [follow, come behind, go behind, come after, go after, accompany]
        ours: [follow]
        not_ours: {accompany: "the same grammar also guides with it; ours reads 'accompany' as guide"}
      vbgopl: {official: [go to, navigate to], ours: [go]}
      vbgor: {official: [go to, navigate to, enter], ours: [go_room]}
      vbgreet: {official: [greet, salute, handshake], ours: [greet]}
      vbguide: {official: [guide, escort, take, lead, accompany, conduct], ours: [guide]}
      vbmeet: {official: [meet, contact, get to know, get acquainted with], ours: [meet]}
      vbplace: {official: [put, place, leave, set], ours: [place]}
      vbpour: {official: [pour, serve], ours: [pour]}
      vbreport: {official: [inform, report to], ours: [report]}
      vbspeak: {official: [tell, say], ours: [tell]}
      vbtake: {official: [get, grasp, take, retrieve, pick up], ours: [take]}
    tasks:
      "bring from description: $vbdeliver me the $bdwhat from the {placement 1}":
        ours: [bring_by_description/color_me/0, bring_by_description/superlative_me/0]
      "bring from description: take the $bdwhat from the {placement 1} to the {placement 2}":
        ours: [bring_by_description/superlative_place/1]
      "bring from/to storage: put the {object} into the $storage":
        ours: [store/one/0]
        note: "ours stores on a placement (no containers to put into)"
      "bring from/to storage: pick up a {category} from the {placement} and put it into the $storage":
        ours: [store/one/1]
      "bring from/to storage: $vbdeliver me some {category} from the $storage": {ours: [retrieve_from_storage/me/1]}
      "bring to person: bring the {object} to the $person in the $room": {ours: [bring_to_person/described/0]}
      "complex commands (double and triple tasks)":
        ours: [chained_triple/go_find_bring/0, chained_triple/go_take_place/0, chained_triple/go_take_give/0,
               chained_triple/go_find_guide/0, chained_triple/go_find_follow/0, chained_triple/go_find_tell/0,
               chained_triple/go_find_answer/0, chained_triple/take_place_tell/0, chained_triple/tell_go_find/0]
      "count objects: tell $repwho how many $countwhat are in the {placement 1}": {ours: [count_objects/at/0]}
      "count objects: count the $countwhat at the {placement 1} and $report": {ours: [count_objects/at/2]}
      "count people: tell me how many $people there are in the $room": {ours: [count_people/everyone/0]}
      "count people: tell me how many $peoplege in the $room": {ours: [count_people/described/0]}
      "count people: tell me how many $ppl in the $room are $peopleDsc": {ours: ["gpsr2024:count_people/-/1"]}
      "describe person: describe the person $posture at the {beacon} to me":
        ours: [describe_person/pose/1, describe_person/gesture/1]
        note: "ours asks for one attribute ('describe the pose of ...')"
      "doors: open the (entrance | exit | corridor) door": {ours: [doors/open/0]}
      "doors: close the (entrance | exit | corridor) door": {ours: [doors/close/0]}
      "find object: $vbfind the {sobject} in the {room}": {ours: [find_object/room/0]}
      "follow: $vbfollow the $fgwhor / the person at the {beacon}": {ours: [follow_guide/follow/0]}
      "guide: $vbguide the person at the {beacon 1} to the (exit | {beacon 2})": {ours: [follow_guide/guide/0]}
      "guide: $vbguide the $fgwhor to the (exit | {room 2})": {ours: [follow_guide/guide/1]}
      "greet: $greet the $person in the $room": {ours: [greet/greet/0]}
      "greet: (say hello | introduce yourself) to the $person in the $room":
        ours: [greet/greet/0, "gpsr:party_host/introduce_self/0"]
      "host: offer something to (eat | drink) to all the $people in the $room": {ours: [offer_to_all/offer/1]}
      "meet and greet: $vbmeet {name} at the {beacon 1}, then greet {pron} in the $room": {ours: [meet_and_greet/greet/0]}
      "meet and greet: $vbmeet {name} at the {beacon 1}, then find {pron} in the $room": {ours: ["gpsr2024:meet_then_find/-/0"]}
      "pouring: $vbpour some $pourable in a $canpourin": {ours: [pour/nearest/0]}
    not_covered:
      - {official: "bring from description: ... the {category} at the $rpos {placement 1} / at the {placement 1}'s $rpos", why: "no positions on a placement in our world state"}
      - {official: "bring from description / pouring: $vbdeliver me something (some $pourable) in a $canpourin", why: "no contents in containers in our world state"}
      - {official: "describe person: tell me how the person $posture at the {beacon} looks like", why: "a free description: our describe steps tell one attribute"}
      - {official: "describe object: describe the objects in the {placement} to $repwho", why: "a list of objects: our plans tell one"}
      - {official: "serving: $vbplace a $tableware on the {placement} and a $cutlery (on | in) it / on its (left | right)", why: "no relative placement in our world state"}
      - {official: "$polite $task / $task $please (please, could you, robot please, could you please)", why: "politeness forms are read by the rule planner's normaliser and said in the operator splits (issue 10), not generated here"}

# Commands as the official generators print them (our arena words), one or more per task type: the rule
# planner must read each to a plan with these actions (tests/test_official_coverage.py). Every task
# type (and 2024 follow-up) of every generator above has at least one.
examples:
  robocup2024:
    arena: robocup2024
    commands:
      - {tasks: ["goToLoc", "findObj", "takeObj", "deliverObjToMe"],
         say: "Navigate to the kitchen then find a drink and get it and bring it to me",
         actions: [move_to, find_object, pick, move_to, give]}
      - {tasks: ["goToLoc", "findPrs", "answerQuestion"],
         say: "Go to the desk then find the waving person and answer a quiz",
         actions: [move_to, find_person, answer_question]}
      - {tasks: ["goToLoc", "meetName", "followPrsToRoom"],
         say: "Go to the living room then meet Sophie and follow them to the office",
         actions: [move_to, find_person, follow]}
      - {tasks: ["takeObjFromPlcmt", "placeObjOnPlcmt"],
         say: "Fetch a fruit from the coffee table and put it on the desk",
         actions: [move_to, find_object, pick, move_to, place]}
      - {tasks: ["takeObjFromPlcmt", "deliverObjToPrsInRoom"],
         say: "Grasp a cola from the kitchen counter and give it to the person pointing to the right in the office",
         actions: [move_to, find_object, pick, move_to, find_person, give]}
      - {tasks: ["takeObjFromPlcmt", "deliverObjToNameAtBeac"],
         say: "Get an apple from the kitchen counter and deliver it to Julia in the living room",
         actions: [move_to, find_object, pick, move_to, find_person, give]}
      - {tasks: ["findPrsInRoom", "talkInfo"],
         say: "Find a sitting person in the kitchen and tell your teams name",
         actions: [move_to, find_person, say]}
      - {tasks: ["findPrsInRoom", "followPrsToRoom"],
         say: "Look for a lying person in the living room and follow them to the kitchen",
         actions: [move_to, find_person, follow]}
      - {tasks: ["findObjInRoom", "takeObj", "placeObjOnPlcmt"],
         say: "Find a cola in the kitchen then take it and place it on the desk",
         actions: [move_to, find_object, pick, move_to, place]}
      - {tasks: ["meetPrsAtBeac", "guidePrsToBeacon"],
         say: "Meet Emma in the office and guide them to the kitchen",
         actions: [move_to, find_person, guide]}
      - {tasks: ["countObjOnPlcmt"],
         say: "Tell me how many drinks there are on the kitchen cabinet",
         actions: [move_to, count, move_to, say]}
      - {tasks: ["countPrsInRoom"],
         say: "Tell me how many lying persons are in the living room",
         actions: [move_to, count, move_to, say]}
      - {tasks: ["countPrsInRoom"],
         say: "Tell me how many persons raising their left arm are in the kitchen",
         actions: [move_to, count, move_to, say]}
      - {tasks: ["tellPrsInfoInLoc"],
         say: "Tell me the name of the person at the couch",
         actions: [move_to, find_person, describe, move_to, say]}
      - {tasks: ["tellPrsInfoInLoc"],
         say: "Tell me the gesture of the person in the office",
         actions: [move_to, find_person, describe, move_to, say]}
      - {tasks: ["tellObjPropOnPlcmt"],
         say: "Tell me what is the heaviest object on the shelf",
         actions: [move_to, find_object, move_to, say]}
      - {tasks: ["tellCatPropOnPlcmt"],
         say: "Tell me what is the smallest drink on the kitchen cabinet",
         actions: [move_to, find_object, move_to, say]}
      - {tasks: ["talkInfoToGestPrsInRoom"],
         say: "Tell your teams affiliation to the person raising their right arm in the kitchen",
         actions: [move_to, find_person, say]}
      - {tasks: ["talkInfoToGestPrsInRoom"],
         say: "Say the day of the month to the waving person in the office",
         actions: [move_to, find_person, say]}
      - {tasks: ["answerToGestPrsInRoom"],
         say: "Answer the question of the person pointing to the left in the living room",
         actions: [move_to, find_person, answer_question]}
      - {tasks: ["followNameFromBeacToRoom"],
         say: "Follow Sara from the desk to the kitchen",
         actions: [move_to, find_person, follow]}
      - {tasks: ["guideNameFromBeacToBeac"],
         say: "Guide Laura from the couch to the office",
         actions: [move_to, find_person, guide]}
      - {tasks: ["guidePrsFromBeacToBeac"],
         say: "Take the waving person from the coathanger to the dinner table",
         actions: [move_to, find_person, guide]}
      - {tasks: ["guidePrsFromBeacToBeac"],
         say: "Escort the standing person from the desk to the kitchen counter",
         actions: [move_to, find_person, guide]}
      - {tasks: ["guideClothPrsFromBeacToBeac"],
         say: "Lead the person wearing a blue t shirt from the shelf to the living room",
         actions: [move_to, find_person, guide]}
      - {tasks: ["bringMeObjFromPlcmt"],
         say: "Give me an orange from the coffee table",
         actions: [move_to, find_object, pick, move_to, give]}
      - {tasks: ["greetClothDscInRm", "followPrs"],
         say: "Salute the person wearing a red coat in the kitchen and follow them",
         actions: [move_to, find_person, say, follow]}
      - {tasks: ["greetClothDscInRm", "answerQuestion"],
         say: "Introduce yourself to the person wearing a gray jacket in the office and answer a question",
         actions: [move_to, find_person, say, answer_question]}
      - {tasks: ["greetNameInRm", "guidePrsToBeacon"],
         say: "Say hello to Hayley in the living room and guide them to the exit",
         actions: [move_to, find_person, say, guide]}
      - {tasks: ["meetNameAtLocThenFindInRm"],
         say: "Get acquainted with Fleur at the desk then find them in the office",
         actions: [move_to, find_person, move_to, find_person]}
      - {tasks: ["countClothPrsInRoom"],
         say: "Tell me how many people in the kitchen are wearing white blouses",
         actions: [move_to, count, move_to, say]}
      - {tasks: ["tellPrsInfoAtLocToPrsAtLoc"],
         say: "Tell the pose of the person at the desk to the person at the couch",
         actions: [move_to, find_person, describe, move_to, find_person, say]}
      - {tasks: ["followPrsAtLoc"],
         say: "Follow the sitting person at the couch",
         actions: [move_to, find_person, follow]}
      - {tasks: ["followPrsAtLoc", "followPrs"],
         say: "Follow the person raising their left arm in the office",
         actions: [move_to, find_person, follow]}
  gpsr2018:
    arena: gpsr2018
    commands:
      - {tasks: ["fndppl: tell me the (name | gender | pose) of the person at the {beacon}"],
         say: "Tell me the name of the person at the bed",
         actions: [move_to, find_person, describe, move_to, say]}
      - {tasks: ["fndppl: tell me the (name | gender | pose) of the person at the {beacon}"],
         say: "Tell me the gender of the person at the couch",
         actions: [move_to, find_person, describe, move_to, say]}
      - {tasks: ["fndppl: tell me the (name | gender | pose) of the person in the {room}"],
         say: "Tell me the name of the woman in the kitchen",
         actions: [move_to, find_person, describe, move_to, say]}
      - {tasks: ["fndobj: $vbfind the {aobject?} in the {room}"],
         say: "Find the sponge in the living room",
         actions: [move_to, find_object]}
      - {tasks: ["fndobj: tell me how many {category} there are on the {placement}"],
         say: "Tell me how many drinks there are on the counter",
         actions: [move_to, count, move_to, say]}
      - {tasks: ["fndobj: tell me what's the $oprop {category} on the {placement}"],
         say: "Tell me what's the biggest drink on the bookcase",
         actions: [move_to, find_object, move_to, say]}
      - {tasks: ["common fndobj: tell me how many $object there are in the {placement}"],
         say: "Tell me how many cutlery there are in the cupboard",
         actions: [move_to, count, move_to, say]}
      - {tasks: ["guide (task group)"],
         say: "Guide Mary from the bed to the kitchen",
         actions: [move_to, find_person, guide]}
      - {tasks: ["guide (task group)"],
         say: "Escort the person waving in the bedroom to the dining room",
         actions: [move_to, find_person, guide]}
      - {tasks: ["follow (task group)"],
         say: "Follow Linda from the couch to the kitchen",
         actions: [move_to, find_person, follow]}
      - {tasks: ["follow (task group)"],
         say: "Meet Alex at the bed and follow him",
         actions: [move_to, find_person, follow]}
      - {tasks: ["followout: meet {name} at the {beacon}, $vbfollow {pron}, and $goroom"],
         say: "Meet Francis at the desk, follow him to the kitchen, and go back to the bedroom",
         actions: [move_to, find_person, follow, move_to]}
      - {tasks: ["incomplete: $vbbring me the {object?}"],
         say: "Bring me the coke",
         actions: [move_to, find_object, pick, move_to, give]}
      - {tasks: ["incomplete: $vbdeliver {object?} to $someone"],
         say: "Deliver the coke to Mary at the bed",
         actions: [move_to, find_object, pick, move_to, find_person, give]}
      - {tasks: ["man: $vbbring me the {aobject} from the {placement}"],
         say: "Give me the orange from the counter",
         actions: [move_to, find_object, pick, move_to, give]}
      - {tasks: ["man: $takefrom and ($delivme | $delivat)"],
         say: "Take the apple from the counter and bring it to me",
         actions: [move_to, find_object, pick, move_to, give]}
      - {tasks: ["man: $takefrom and $place"],
         say: "Get the apple from the counter and put it on the dining table",
         actions: [move_to, find_object, pick, move_to, place]}
      - {tasks: ["common man: $vbplace the $object on the {placement 2}"],
         say: "Put the fork on the dining table",
         actions: [move_to, find_object, pick, move_to, place]}
      - {tasks: ["common man: $vbdeliver the $object to $someone"],
         say: "Bring the coke to Jennifer at the couch",
         actions: [move_to, find_object, pick, move_to, find_person, give]}
      - {tasks: ["common man: $goplace, $vbfind the $object, and ($delivme | $delivat)"],
         say: "Go to the counter, find the apple, and bring it to me",
         actions: [move_to, find_object, pick, move_to, give]}
      - {tasks: ["common man: $goplace, $vbfind the $object, and $place"],
         say: "Go to the counter, find the apple, and put it on the dining table",
         actions: [move_to, find_object, pick, move_to, place]}
      - {tasks: ["complexman: $vbbring me the $oprop (object | {category}) from the {placement 2}"],
         say: "Bring me the heaviest drink from the counter",
         actions: [move_to, find_object, pick, move_to, give]}
      - {tasks: ["complexman: $vbbtake the {kobject} to the {placement 2}"],
         say: "Take the coke to the dining table",
         actions: [move_to, find_object, pick, move_to, place]}
      - {tasks: ["partyhost: $vbserve (drinks | snacks) to $phpeopler"],
         say: "Offer something to drink to everyone in the kitchen",
         actions: [move_to, find_person, say, move_to, find_person, say, move_to, find_person, say, move_to, find_person, say, move_to, find_person, say]}
      - {tasks: ["fndppl: tell me how many people in the {room} are ($pgenderp | $pose)"],
         say: "Tell me how many people in the kitchen are women",
         actions: [move_to, count, move_to, say]}
      - {tasks: ["fndppl: tell me how many people in the {room} are ($pgenderp | $pose)"],
         say: "Tell me how many people in the bedroom are sitting",
         actions: [move_to, count, move_to, say]}
      - {tasks: ["man: $vbbtake the {aobject} from the {room} to the {placement 2}"],
         say: "Take the coke from the kitchen to the dining table",
         actions: [move_to, find_object, pick, move_to, place]}
      - {tasks: ["fndppl: $talk to $whowhere"],
         say: "Tell the time to the person waving in the kitchen",
         actions: [move_to, find_person, say]}
      - {tasks: ["fndppl: $findp in the {room} and $talk"],
         say: "Find a man in the kitchen and answer a question",
         actions: [move_to, find_person, answer_question]}
      - {tasks: ["fndppl: $goroom, $findp, and $talk"],
         say: "Go to the bedroom, find Mary, and say something about yourself",
         actions: [move_to, find_person, say]}
      - {tasks: ["fndobj: tell me what's the $oprop object on the {placement}"],
         say: "Tell me what's the heaviest object on the bookcase",
         actions: [move_to, find_object, move_to, say]}
      - {tasks: ["common man: $vbbtake the $object from the {placement 1} to the {placement 2}"],
         say: "Bring the coke from the counter to the dining table",
         actions: [move_to, find_object, pick, move_to, place]}
      - {tasks: ["common man: $take the $object to the {placement 2}"],
         say: "Take the sponge to the side table",
         actions: [move_to, find_object, pick, move_to, place]}
      - {tasks: ["partyhost: $vbmeet {name 1} at the {beacon 1} and introduce {pron} to {name 2} at the {beacon 2}"],
         say: "Meet Mary at the bed and introduce her to Linda at the couch",
         actions: [move_to, find_person, guide, move_to, find_person, say]}
  gpsr2018_categories:
    arena: gpsr2018
    commands:
      - {tasks: ["cat1 deliver: $vbdeliver the {kobject} to the {placement}"],
         say: "Bring the sponge to the side table",
         actions: [move_to, find_object, pick, move_to, place]}
      - {tasks: ["cat1 fndppl: $talk to $someoneb"],
         say: "Say the time to Mary in the bedroom",
         actions: [move_to, find_person, say]}
      - {tasks: ["cat2 findp: $vbfind a ({gesture} | $pose) person"],
         say: "Find a waving person in the kitchen",
         actions: [move_to, find_person]}
      - {tasks: ["cat2 fndobj: tell me what's the $oprop (object | {category}) in the {placement}"],
         say: "Tell me what's the lightest object in the cupboard",
         actions: [move_to, find_object, move_to, say]}
      - {tasks: ["cat3 complexman: pour some cereals into the bowl"],
         say: "Pour some cereal into the bowl on the dining table",
         actions: [move_to, find_object, pick, move_to, find_object, place]}
      - {tasks: ["cat1 deliver: $vbbring (me | to $someoneb) the {kobject} from the {placement}"],
         say: "Bring to Mary at the bed the coke from the counter",
         actions: [move_to, find_object, pick, move_to, find_person, give]}
      - {tasks: ["cat1 fndppl: find someone in the {room} and $talk"],
         say: "Find someone at the couch and tell the day of the week",
         actions: [move_to, find_person, say]}
      - {tasks: ["cat1 fndppl: $goroom, $findp, and $talk ($findp: $vbfind ({name} | a person | someone))"],
         say: "Go to the kitchen, find a person, and answer a question",
         actions: [move_to, find_person, answer_question]}
  egpsr2018:
    arena: gpsr2018
    commands:
      - {tasks: ["bring from description: $vbdeliver me the $bdwhat from the {placement 1}"],
         say: "Bring me the red cup from the counter",
         actions: [move_to, find_object, pick, move_to, give]}
      - {tasks: ["bring from description: take the $bdwhat from the {placement 1} to the {placement 2}"],
         say: "Take the biggest drink from the counter to the dining table",
         actions: [move_to, find_object, pick, move_to, place]}
      - {tasks: ["bring from/to storage: put the {object} into the $storage"],
         say: "Store the coke from the counter on the cupboard",
         actions: [move_to, find_object, pick, move_to, place]}
      - {tasks: ["bring from/to storage: pick up a {category} from the {placement} and put it into the $storage"],
         say: "Pick up the coke from the counter and store it on the cupboard",
         actions: [move_to, find_object, pick, move_to, place]}
      - {tasks: ["bring to person: bring the {object} to the $person in the $room"],
         say: "Bring the coke from the counter to the man in the kitchen",
         actions: [move_to, find_object, pick, move_to, find_person, give]}
      - {tasks: ["count objects: tell $repwho how many $countwhat are in the {placement 1}"],
         say: "Tell me how many drinks there are on the counter",
         actions: [move_to, count, move_to, say]}
      - {tasks: ["count people: tell me how many $people there are in the $room"],
         say: "Tell me how many people there are in the kitchen",
         actions: [move_to, count, move_to, say]}
      - {tasks: ["count people: tell me how many $peoplege in the $room"],
         say: "Tell me how many women are in the kitchen",
         actions: [move_to, count, move_to, say]}
      - {tasks: ["count people: tell me how many $ppl in the $room are $peopleDsc"],
         say: "Tell me how many people in the kitchen are waving",
         actions: [move_to, count, move_to, say]}
      - {tasks: ["describe person: describe the person $posture at the {beacon} to me"],
         say: "Describe the pose of the man at the couch to me",
         actions: [move_to, find_person, describe, move_to, say]}
      - {tasks: ["doors: open the (entrance | exit | corridor) door"],
         say: "Open the kitchen door",
         actions: [move_to, open]}
      - {tasks: ["doors: close the (entrance | exit | corridor) door"],
         say: "Close the bedroom door",
         actions: [move_to, close]}
      - {tasks: ["find object: $vbfind the {sobject} in the {room}"],
         say: "Find the coke in the kitchen",
         actions: [move_to, find_object]}
      - {tasks: ["follow: $vbfollow the $fgwhor / the person at the {beacon}"],
         say: "Follow the woman in the kitchen",
         actions: [move_to, find_person, follow]}
      - {tasks: ["guide: $vbguide the person at the {beacon 1} to the (exit | {beacon 2})"],
         say: "Guide the person at the couch to the exit",
         actions: [move_to, find_person, guide]}
      - {tasks: ["guide: $vbguide the $fgwhor to the (exit | {room 2})"],
         say: "Guide the man in the kitchen to the bedroom",
         actions: [move_to, find_person, guide]}
      - {tasks: ["greet: $greet the $person in the $room"],
         say: "Greet the woman in the kitchen",
         actions: [move_to, find_person, say]}
      - {tasks: ["greet: (say hello | introduce yourself) to the $person in the $room"],
         say: "Say hello to the woman in the kitchen",
         actions: [move_to, find_person, say]}
      - {tasks: ["host: offer something to (eat | drink) to all the $people in the $room"],
         say: "Offer something to eat to all the people in the kitchen",
         actions: [move_to, find_person, say, move_to, find_person, say, move_to, find_person, say, move_to, find_person, say, move_to, find_person, say]}
      - {tasks: ["meet and greet: $vbmeet {name} at the {beacon 1}, then greet {pron} in the $room"],
         say: "Meet Mary at the bed and greet her",
         actions: [move_to, find_person, say]}
      - {tasks: ["meet and greet: $vbmeet {name} at the {beacon 1}, then find {pron} in the $room"],
         say: "Meet Mary at the bed then find her in the bedroom",
         actions: [move_to, find_person, move_to, find_person]}
      - {tasks: ["pouring: $vbpour some $pourable in a $canpourin"],
         say: "Pour some grape juice into the cup on the dining table",
         actions: [move_to, find_object, pick, move_to, find_object, place]}
      - {tasks: ["complex commands (double and triple tasks)"],
         say: "Enter the kitchen, find the coke, and give it to me",
         actions: [move_to, find_object, pick, move_to, give]}
      - {tasks: ["count objects: count the $countwhat at the {placement 1} and $report"],
         say: "Count the drinks at the counter and inform me",
         actions: [move_to, count, move_to, say]}
      - {tasks: ["find object: $vbfind the {sobject} in the {room}"],
         say: "Pinpoint the sponge in the kitchen",
         actions: [move_to, find_object]}
      - {tasks: ["bring from/to storage: $vbdeliver me some {category} from the $storage"],
         say: "Hand me the coke from the counter",
         actions: [move_to, find_object, pick, move_to, give]}
      - {tasks: ["follow: $vbfollow the $fgwhor / the person at the {beacon}"],
         say: "Come behind the woman in the kitchen",
         actions: [move_to, find_person, follow]}
      - {tasks: ["guide: $vbguide the person at the {beacon 1} to the (exit | {beacon 2})"],
         say: "Conduct the person at the couch to the bedroom",
         actions: [move_to, find_person, guide]}
      - {tasks: ["greet: $greet the $person in the $room"],
         say: "Handshake the woman in the kitchen",
         actions: [move_to, find_person, say]}
  gpsr2018_incomplete:
    arena: gpsr2018
    commands:
      - {tasks: ["complex: $vbtake the {aobject?} from the {placement 1} and $vbdeliver it to $target"],
         say: "Take the coke from the counter and carry it to me",
         actions: [move_to, find_object, pick, move_to, give]}
      - {tasks: ["complex: $goroom and $vbfind the {aobject?}"],
         say: "Go to the kitchen and find the coke",
         actions: [move_to, find_object]}
      - {tasks: ["complex: $goroom, $vbfind a person and ($talk | $follow)"],
         say: "Go to the kitchen, find a person and follow her",
         actions: [move_to, find_person, follow]}

