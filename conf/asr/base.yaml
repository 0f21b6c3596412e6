# The recogniser (voiceplan.asr.recognize.Recognizer: Whisper via faster-whisper on CPU), read by the
# spoken stage, `voiceplan transcribe --asr base`, `plan --audio` and `serve` (voiceplan.asr.settings).
model: base              # tiny.en | base (packaged wheels) | a local CTranslate2 dir | a hub id
beam_size: 5             # plain beam search width
diverse: false           # true: the paper's diverse beam search (our implementation, ~5x slower on CPU)
diversity_penalty: 1.0   # Hamming penalty between beam groups (diverse only)
beams_per_group: 1
sampling_temperature: 0.0  # > 0: beam search's best, then temperature samples (not with diverse)
sampling_seed: ${seed}        # CTranslate2's sampler, reseeded for every audio
compute_type: float32    # CTranslate2 compute type: float32 (the same transcripts on every CPU: docs/speech.md) | int8
cpu_threads: 2
# Recognition that knows the arena (voiceplan.asr.arena_words): its person names, rooms, locations, object
# categories and objects go into Whisper's previous-text slot before the transcript.
#   none: plain recognition; hotwords: the words as one list (faster-whisper's `hotwords`);
#   prompt: the words in prompt_template's sentence (faster-whisper's `initial_prompt`).
bias: hotwords         # chosen on stage asr_study (docs/speech.md): entity errors 0.27 -> 0.01 / 0.19 -> 0.07
prompt_template: "{names} went to the {rooms}, to the {locations}, and took the {categories}: {objects}."
# CTranslate2's CPU backend, pinned through the libraries' own switches so that every x86-64 machine
# computes the same transcripts (voiceplan.asr.backend; docs/reproducibility.md has the measurements).
backend_env: {}
