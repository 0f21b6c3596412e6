# `voiceplan serve` (voiceplan.serve): the planner as an HTTP service on localhost. Read by name by the CLI only
# (voiceplan.config.conf_group), so it is not part of params.yaml; the CLI options override it.
host: 127.0.0.1          # loopback only; another address needs --allow-remote (the service has no authentication)
port: 8765               # 0: any free port (the one chosen is printed)
planner: rule            # the default --planner (cascade or llm need the prepared model and the trained adapter)
asr: tiny                # the default --asr: recogniser settings for POST /plan/audio (conf/asr)
max_batch: 16            # requests planned in one plan_batch at the most (decoding.batch_size: one LLM pass)
batch_window_ms: 10      # how long the first request of a batch waits for others; a lone command pays this once
max_body_bytes: 262144   # a POST /plan body: the largest request conf/limits admits (max_input_chars 12,000 characters,
                         # at most 12 bytes each as JSON escapes, plus the fields) fits; more is refused unread (413)
max_audio_bytes: 8388608 # a POST /plan/audio upload: 30 s (the recogniser's limit) of 16-bit stereo at 48 kHz is 5.8 MB
shutdown_timeout_s: 30   # on SIGTERM/SIGINT, how long requests in flight may finish before they are cut off
