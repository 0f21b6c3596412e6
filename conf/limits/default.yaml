# Bounds on the work one input can cause in the command-line tools (`voiceplan plan`, `voiceplan noise`) and in
# every planner (voiceplan.planners.request checks them before any planner or model code runs): hostile or
# clumsy input gets a clear refusal instead of minutes of work or megabytes of reason text. Nothing over a
# limit is cut to fit: it is refused, with a reason naming the limit.
# The first four are also CLI options (--max-chars, --max-hypotheses, --max-words, --max-reason-chars).
max_chars: 10000          # characters in one command or hypothesis: the one hypothesis-length limit, every planner
max_hypotheses: 16        # hypotheses in one input line (more: an empty plan saying so; the paper uses 4)
max_words: 500            # words of a command given to `voiceplan noise` (more: an error)
# characters in one word (whitespace-separated token) that `voiceplan noise` and stage `inject_noise` corrupt (more:
# an error); the phonetic search costs about the square of a word's length, and the longest word in the arenas,
# vocabularies and templates has 23
max_word_chars: 64
max_reason_chars: 1000    # every reason and note is cut here, keeping its start and end, saying so
# the semantic map (docs/data.md): the arenas have 4-5 rooms with up to 32 names, ALFRED scenes 1 room with up
# to 69 names of at most 17 characters (the committed data)
max_rooms: 64             # rooms in one map
max_names_per_room: 512   # surfaces, locations and the objects they list, in one room
max_name_chars: 100       # characters in one room, surface, location or object name
# the whole request: the map as compact JSON (what the LLM reads, about 1,500 characters for an arena) plus every
# hypothesis; a character proxy for prompt size that needs no tokenizer
max_input_chars: 12000
# the LLM planner's rendered prompt in tokens (the arena prompts are about 600): a ceiling on prefill time and
# memory that characters alone cannot give (one emoji can be several tokens)
max_prompt_tokens: 4096
# characters of an input line's id (as compact JSON), which every output line copies back (more: the line is
# unreadable, its id null); the longest dataset ids (ALFRED's) have about 120
max_id_chars: 1000
