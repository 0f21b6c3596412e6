# The recogniser (voiceplan.asr.recognize.Recognizer: Whisper via faster-whisper, CPU int8), read by the
# spoken stage and `voiceplan transcribe --asr base`.
model: base              # tiny.en | base (packaged wheels) | a local CTranslate2 dir | a hub id
beam_size: 5             # plain beam search width
diverse: false           # true: the paper's diverse beam search (our implementation, ~5x slower on CPU)
diversity_penalty: 1.0   # Hamming penalty between beam groups (diverse only)
beams_per_group: 1
