# Stage `report`: the paper's Fig. 3-5 and reports/results.md.
generalization:            # Fig. 3: [seen, unseen] pairs
  - [gpsr2024_seen, gpsr2024_unseen]
  - [alfred_valid_seen, alfred_valid_unseen]
adaptations: [none, gcd, fewshot, fewshot_gcd, lora, lora_gcd, lora_fewshot, lora_fewshot_gcd]   # Fig. 5 rows, those with results
baseline:                  # the rule parser's own tables and WER figure (reports/tables/<stem>*, figures/<stem>_wer.png)
  planner: rule
  adaptation: none
  stem: baseline
  title: Rule-based baseline
