# Stage recognise_train (voiceplan.pipeline.recognise_train): real recogniser output for TRAINING (issue 37).
# A seeded sample of each training split is spoken by espeak-ng in several voices and speaking rates and
# recognised by conf/asr (four hypotheses, biased to the split's arena as on the robot). The stage only records
# what the recogniser heard; which of these examples keep their plan and which become "please repeat" is the
# training-data stage's rule (voiceplan.augment.repeat_rule).
splits: [gpsr_train, egpsr_train, operator_train, alfred_train]
per_split: ${profile.sizes.recognised_per_split}   # commands per split (500 x 4 = 2,000 at `full`)
voices: [en-us, en-gb, en-gb-scotland, en-us+f3, en-029]   # espeak-ng voices (`espeak-ng --voices=en`), none
                                                           # of them the spoken evaluation's (conf/noise: en-us
                                                           # at 160 wpm is the evaluation's; en-us here speaks
                                                           # at the rates below only)
rates_wpm: [135, 185]                              # speaking rates, words per minute (espeak-ng -s)
out_dir: ${paths.data}/recognised
