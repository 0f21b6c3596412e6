# The project's own bar for the shipped LLM planner (issue 19: "Reach the paper"), in the same form as the
# paper's claims (paper_results.yaml, whose header explains `ours`), each a rate that must reach `value`.
# reports/results.md shows each with our value, its 95 % Wilson interval and n: met (ours >= the target),
# within the interval (below it, but the target inside our interval) or missed. The bar is not lowered to meet it.
source: "issue 19, 'Reach the paper' (LoRA + GCD, the shipped adapter, the full-size samples)"
claims:
  sr_gpsr2024_seen_clean:
    label: SR gpsr2024_seen, clean commands (one hypothesis)
    value: 0.70
    ours: {source: llm, metric: sr, reduce: mean, splits: [gpsr2024_seen]}
  sr_gpsr2024_seen_four:
    label: SR gpsr2024_seen, clean commands as four hypotheses (WER 0)
    value: 0.70
    ours: {source: eval, planner: llm, adaptation: trained, wer: 0.0, metric: sr, reduce: mean, splits: [gpsr2024_seen]}
  sr_gpsr2024_unseen_clean:
    label: SR gpsr2024_unseen, clean commands (one hypothesis)
    value: 0.625
    ours: {source: llm, metric: sr, reduce: mean, splits: [gpsr2024_unseen]}
  sr_gpsr2024_unseen_four:
    label: SR gpsr2024_unseen, clean commands as four hypotheses (WER 0)
    value: 0.625
    ours: {source: eval, planner: llm, adaptation: trained, wer: 0.0, metric: sr, reduce: mean, splits: [gpsr2024_unseen]}
  sr_alfred_valid_seen:
    label: SR ALFRED valid seen
    value: 0.55
    ours: {source: llm, metric: sr, reduce: mean, splits: [alfred_valid_seen]}
  sr_alfred_valid_unseen:
    label: SR ALFRED valid unseen
    value: 0.55
    ours: {source: llm, metric: sr, reduce: mean, splits: [alfred_valid_unseen]}
  sr_wer_03_seen:
    label: SR at WER 0.3, gpsr2024_seen
    value: 0.65
    ours: {source: eval, planner: llm, adaptation: trained, wer: 0.3, metric: sr, reduce: mean, splits: [gpsr2024_seen]}
  sr_wer_03_unseen:
    label: SR at WER 0.3, gpsr2024_unseen
    value: 0.65
    ours: {source: eval, planner: llm, adaptation: trained, wer: 0.3, metric: sr, reduce: mean, splits: [gpsr2024_unseen]}
  sr_or_empty_min_seen:
    label: lowest SR-or-empty over the WER levels, gpsr2024_seen
    value: 0.70
    ours: {source: eval, planner: llm, adaptation: trained, metric: sr_or_empty, reduce: min, splits: [gpsr2024_seen]}
  sr_or_empty_min_unseen:
    label: lowest SR-or-empty over the WER levels, gpsr2024_unseen
    value: 0.70
    ours: {source: eval, planner: llm, adaptation: trained, metric: sr_or_empty, reduce: min, splits: [gpsr2024_unseen]}
  empty_wer_1:
    label: empty plans at WER 1.0 (nothing left of the command), gpsr2024 seen and unseen
    value: 0.90
    ours: {source: eval, planner: llm, adaptation: trained, wer: 1.0, metric: empty, reduce: mean,
           splits: [gpsr2024_seen, gpsr2024_unseen]}
  ambition_gpsr2024:
    label: our ambition beyond the paper, SR on gpsr2024 clean commands (seen and unseen)
    value: 0.90
    ours: {source: llm, metric: sr, reduce: mean, splits: [gpsr2024_seen, gpsr2024_unseen]}
  operator_gap_gpsr2018:
    label: "operator commands against generated ones, gpsr2018 arena: SR operator_gpsr2018 - gpsr2024_seen (points; at most 5 below)"
    value: -0.05
    unit: points
    ours: {source: llm, metric: sr, reduce: drop, splits: [operator_gpsr2018, gpsr2024_seen]}
  operator_gap_robocup2024:
    label: "operator commands against generated ones, robocup2024 arena: SR operator_robocup2024 - gpsr2024_unseen (points; at most 5 below)"
    value: -0.05
    unit: points
    ours: {source: llm, metric: sr, reduce: drop, splits: [operator_robocup2024, gpsr2024_unseen]}
