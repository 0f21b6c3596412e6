# ASR error simulation (filled by the ASR issue)
wer_levels: [0.0, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0]
train_wer: 0.1
n_hypotheses: 4
catastrophic_train: ${profile.sizes.catastrophic_train}
