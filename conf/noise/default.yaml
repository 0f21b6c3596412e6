# ASR error simulation (the paper's dataset expansion, Sec. IV.B).
wer_levels: [0.0, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0]   # eval copies of `eval_splits` at each level
eval_splits: ${splits.test}
train_splits: ${splits.train}
augment_splits: ${splits.augment}                 # paraphrased training commands, noised like train_splits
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
spoken:                    # real speech: espeak-ng synthesis -> the recogniser of conf/asr
  splits: ${splits.test}
  sample_size: ${profile.sizes.spoken_per_split}   # commands sampled per split
  snr_db: null             # null: clean synthesis; a number: added noise at that SNR (dB)
  noise_kind: white        # white | pink
  out_dir: ${paths.data}/spoken
  workdir: ${paths.data}/spoken/wav
