"""Speech recognition and its errors.

`noise` simulates ASR errors on clean transcripts (the paper's dataset expansion, Sec. IV.B), built on
the phonetic neighbours of `phonetic`; the speech modules turn audio into N-best hypotheses.
The package imports nothing: import from the submodules (the WER measure is `wer`, apart from the noise
model, so what measures and what perturbs change apart).
"""
