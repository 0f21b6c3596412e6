# The robot benchmark (voiceplan.bench.robot, `python -m voiceplan.bench robot` -> reports/bench/robot.json):
# issue 36's latency from a WAV to a plan in a fresh process, and the planner service under a bounded load.
split: gpsr2024_unseen   # the eval split the commands come from: <--data>/commands/<split>.jsonl (stage generate)
commands: 24             # N: a seeded sample of the split (datasets.splits.sample_examples), each spoken once
seed: 0                  # the sample's seed
planners: [llm, cascade] # conf/planner names, each timed from a WAV and served; llm and cascade plan a lone
                         # command with the robot's decoding (conf/decoding/robot.yaml), as `voiceplan plan` does
model: null              # a prepared model folder (null: the pipeline's, models/<model.name>)
adapter: null            # a LoRA adapter folder (null: the trained one, train.out_dir, where the adaptation uses LoRA)
adaptation: null         # a conf/adaptation name (null: the pipeline's)
asr: base                # the recogniser, conf/asr (base: the pipeline's, as the spoken stage recognises)
voice: en-us             # espeak-ng's voice and speed for the WAVs (voiceplan.asr.speech), made before any timing
rate_wpm: 160
wav_to_plan:
  time_limit_s: 1800     # the fresh process is killed past this (its model load included)
service:
  clients: [1, 8]        # concurrency levels, one after another on the same server
  requests_per_client: 8 # M: each client's text requests, one after another (POST /plan {"command": ...})
  start_timeout_s: 300   # from the spawn until /health answers (the model is loaded before the port opens)
  time_limit_s: 900      # all levels together: past it no client sends another request
  request_timeout_s: 120 # one request (8 clients wait for one batch of 8 on the LLM; more is a hang)
  stop_timeout_s: 90     # after SIGTERM (the service answers what is in flight: conf/serve shutdown_timeout_s
                         # 30 s, then stops its planner), then SIGKILL
