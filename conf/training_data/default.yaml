# Stage training_data (voiceplan.pipeline.training_data): the training file of the generalisation recipe
# (issue 37; docs/data.md, "The training file"). It adds to inject_noise's training set:
#   renamed  - copies of the generated training commands in arenas drawn from the name pools
#              (voiceplan.augment.arenas), a group of commands per drawn arena so micro-batches share a prefix;
#   phrased  - a share of those copies re-said as people say them (voiceplan.augment.phrasings);
#   ladder   - copies at higher simulated WER, each with its plan or "please repeat" (voiceplan.augment.repeat_rule);
#   recognised - stage recognise_train's real recogniser output, under the same rule.
# Nothing here reads an evaluation split; a copy holding a name only the unseen arena has is dropped.
base: ${noise.out_dir}/train.jsonl
renamed:
  splits: [gpsr_train, egpsr_train, operator_train]   # the training arena's commands (ALFRED keeps its scenes)
  copies: ${profile.sizes.renamed_copies}              # renamed copies per command
  group_size: 16                                       # commands per drawn arena (2 micro-batches of 8)
  wer: ${noise.train_wer}                              # their hypotheses, drawn again from the renamed command
phrased:
  share: 0.5           # of the renamed copies of generated (not operator) commands, re-said
ladder:
  levels: [0.2, 0.3, 0.5, 0.7]
  per_level: ${profile.sizes.ladder_per_level}         # copies per level, drawn from the renamed and phrased ones
recognised:
  dir: ${recognised.out_dir}
  splits: ${recognised.splits}
out: ${paths.data}/training/train.jsonl
