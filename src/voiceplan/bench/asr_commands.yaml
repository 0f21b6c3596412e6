# Command templates for the ASR benchmark (voiceplan.bench.asr), filled with an arena's words.
# GPSR-style phrasings; {object}, {placement}, {room}, {name}, {gesture} come from conf/env/<arena>.yaml.
templates:
  - bring me a {object} from the {placement}
  - go to the {room} and find {name}
  - put the {object} on the {placement}
  - take the {object} from the {placement} and give it to {name}
  - find the person {gesture} in the {room}
  - navigate to the {placement} in the {room}
  - tell me how many {object} there are on the {placement}
  - follow {name} to the {room}
  - look for a {object} in the {room} and bring it to me
  - guide {name} from the {placement} to the {room}
