# The small recogniser, plain beam search: seconds, not minutes (profile smoke; `voiceplan transcribe`'s default).
defaults:
  - base
  - _self_
model: tiny.en
