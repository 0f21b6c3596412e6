# Stage asr_study (voiceplan.pipeline.asr_study): recogniser variants on one seeded sample of the spoken
# splits, each planned by the rule parser and the LLM. A variant is settings over the composed `asr`.
sample_size: ${profile.sizes.asr_study_per_split}
adaptation: ${eval.spoken_adaptations[0]}   # the LLM as on the spoken points
planners: [rule, llm]                        # by name (voiceplan.planners.registry); the stage's code deps follow them
variants:
  beam: {bias: none}                                  # plain beam search, 4 of its 5 final beams
  hotwords: {bias: hotwords}                          # + the arena's words as faster-whisper hotwords
  prompt: {bias: prompt}                              # + the arena's words in an initial prompt
  diverse: {bias: none, diverse: true}                # the paper's diverse beam search (4 groups)
  sampling: {bias: none, sampling_temperature: 0.7}   # beam's best + temperature samples
