# Bounds on the work one input can cause in the command-line tools (`voiceplan plan`, `voiceplan noise`):
# hostile or clumsy input gets a clear refusal instead of minutes of work or megabytes of reason text.
# Each is also a CLI option (--max-chars, --max-hypotheses, --max-words, --max-reason-chars).
max_chars: 10000          # characters in one command or hypothesis (longer: an empty plan saying so)
max_hypotheses: 16        # hypotheses in one input line (more: an empty plan saying so; the paper uses 4)
max_words: 500            # words of a command given to `voiceplan noise` (more: an error)
max_reason_chars: 1000    # an empty plan's reason is cut here and ends in "... (truncated)"
