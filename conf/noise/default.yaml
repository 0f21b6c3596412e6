# ASR error simulation (the paper's dataset expansion, Sec. IV.B).
wer_levels: [0.0, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0]   # eval copies of `eval_splits` at each level
eval_splits: [gpsr2024_seen, gpsr2024_unseen]
train_splits: [gpsr_train, egpsr_train, alfred_train]
train_wer: 0.1                                    # simple errors in the training data
n_hypotheses: 4
catastrophic_train: ${profile.sizes.catastrophic_train}   # training examples that must yield the empty plan
out_dir: ${paths.data}/noisy
model:                     # voiceplan.asr.noise.NoiseModel
  sub_weight: 0.7          # shares of substitutions / deletions / insertions / merges
  del_weight: 0.15
  ins_weight: 0.1
  merge_weight: 0.05
  distance_scale: 2.0      # p(neighbour) ~ exp(-scale * phoneme distance) * count^frequency_weight
  frequency_weight: 0.2
  n_neighbours: 10
  vocabulary_size: 20000
  split_penalty: 1.0
  catastrophic_wer: 1.0
  cutoff_share: 0.5        # catastrophic: share cut off mid-sentence (the rest garbled)
  cutoff_keep: 0.6
  cutoff_wer: 0.1
  first_at_target: true    # the best hypothesis carries the target WER too, like a real recogniser's
spoken:                    # real speech: espeak-ng synthesis -> Whisper (faster-whisper, CPU int8)
  splits: ${noise.eval_splits}
  sample_size: ${profile.sizes.spoken_per_split}   # commands sampled per split
  model: base              # tiny.en | base (packaged wheels) | a local CTranslate2 dir | a hub id
  diverse: false           # true: the paper's diverse beam search (our implementation, ~5x slower on CPU)
  diversity_penalty: 1.0   # Hamming penalty between beam groups (diverse only)
  beams_per_group: 1
  snr_db: null             # null: clean synthesis; a number: added noise at that SNR (dB)
  noise_kind: white        # white | pink
  out_dir: ${paths.data}/spoken
  workdir: ${paths.data}/spoken/wav
