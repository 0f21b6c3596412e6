# Which fields each action may carry when the simulator executes it (docs/actions.md); any other field
# must be absent. `object_or_person`: exactly one of object / person is set, and object_info goes with
# object, person_info with person. Loaded and checked against the plan schema by sim/field_rules.py.
move_to: {required: [destination]}
find_object: {required: [object], optional: [object_info, output]}
pick: {required: [object]}
place: {required: [destination], optional: [object]}
give: {required: [person], optional: [object]}
find_person: {optional: [person, person_info, output]}
follow: {required: [person], optional: [destination]}
guide: {required: [person, destination]}
say: {required: [text], optional: [person]}
answer_question: {optional: [person]}
ask: {required: [person, text], optional: [output]}
count: {required: [output], optional: [object, object_info, person, person_info], object_or_person: true}
describe: {optional: [object, object_info, person, person_info, output], object_or_person: true}
open: {required: [destination]}
close: {required: [destination]}
toggle: {required: [object]}
heat: {required: [object]}
cool: {required: [object]}
clean: {required: [object]}
