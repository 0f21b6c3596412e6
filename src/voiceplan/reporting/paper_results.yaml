# The numbers the paper reports, typed once, each with where the paper states it. Nothing of ours is here:
# reports/results.md puts the value the pipeline measured beside each one (voiceplan.reporting.results).
#
# Source: "Large Language Model-Based Robot Task Planning from Voice Command Transcriptions" (SocRob@Home,
# RoboCup 2024), text in shared/paper/llm-robot-task-planning.txt. The paper prints its figures as charts
# without a table, so the values below are the ones its text states ("around", "approximately"); `approx`
# marks them. Model: Phi-3-mini-4k-instruct fine-tuned with LoRA, decoded with grammar-constrained decoding.
#
# How ours is computed (`ours`):
#   source:  llm (the trained default adaptation, LoRA + GCD, on each split's clean commands:
#            reports/metrics/eval/llm-<adaptation>/<split>-clean.json) | rule (rule-none/<split>-clean.json)
#            | eval (reports/metrics/eval/<planner>-<adaptation>/<split>-wer_<level>.json; `adaptation: trained` is
#            the trained default, conf `adaptation`: LoRA + GCD, retrieval-tuned in profile full)
#   reduce:  mean (over `splits`) | drop (splits[0] - splits[1]) | min (over splits and every WER level)
# How the verdict reads our 95 % interval (voiceplan.reporting.intervals.verdict), `direction`:
#   higher (default): reproduced when the paper's value is inside our interval or below it (we do better);
#   equal: only inside counts (a drop, "near zero", "fails": being far off either way is not the paper's result)
paper: "Large Language Model-Based Robot Task Planning from Voice Command Transcriptions"
model: Phi-3-mini-4k-instruct (LoRA + GCD)
claims:
  sr_robocup:
    label: SR on RoboCup@Home (GPSR 2024) commands, trained model
    value: 0.70
    approx: true
    cite: "Sec. VII: 'a success rate of around 70% for RoboCup instructions'"
    ours: {source: llm, metric: sr, reduce: mean, splits: [gpsr2024_seen, gpsr2024_unseen]}
  sr_alfred:
    label: SR on ALFRED, trained model
    value: 0.55
    approx: true
    cite: "Abstract; Sec. VII: 'a success rate of around 55% on the ALFRED dataset, even in unseen environments'"
    ours: {source: llm, metric: sr, reduce: mean, splits: [alfred_valid_seen, alfred_valid_unseen]}
  drop_unseen_robocup:
    label: SR drop seen -> unseen arena, RoboCup 2024 commands (points)
    value: 0.075
    unit: points
    approx: false
    direction: equal
    cite: "Sec. VI.B, Fig. 3: 'a drop of 7.5% for the RoboCup 2024 dataset'"
    ours: {source: llm, metric: sr, reduce: drop, splits: [gpsr2024_seen, gpsr2024_unseen]}
  drop_unseen_alfred:
    label: SR drop seen -> unseen environments, ALFRED (points)
    value: 0.015
    unit: points
    approx: false
    direction: equal
    cite: "Sec. VI.B, Fig. 3: 'only a 1.5% drop in success rate on the ALFRED dataset'"
    ours: {source: llm, metric: sr, reduce: drop, splits: [alfred_valid_seen, alfred_valid_unseen]}
  sr_llm_wer_03:
    label: SR of the trained model at WER 0.3 (GPSR commands)
    value: 0.65
    approx: true
    cite: "Sec. VI.C, Fig. 4: 'maintaining a success rate of approximately 65% with a WER of 30%'"
    ours: {source: eval, planner: llm, adaptation: trained, wer: 0.3, metric: sr, reduce: mean,
           splits: [gpsr2024_seen, gpsr2024_unseen]}
  sr_rule_clean:
    label: SR of the rule-based approach without ASR errors
    value: 1.0
    approx: false
    cite: "Sec. VI.C, Fig. 4: 'the rule-based approach, though achieving a 100% success rate in the absence of errors'"
    ours: {source: eval, planner: rule, adaptation: none, wer: 0.0, metric: sr, reduce: mean,
           splits: [gpsr2024_seen, gpsr2024_unseen]}
  sr_rule_wer_03:
    label: SR of the rule-based approach as WER increases (the paper gives no level; ours at WER 0.3)
    value: 0.10
    approx: true
    direction: equal
    cite: "Sec. VI.C, Fig. 4: 'quickly drops to 10% as WER increases'"
    ours: {source: eval, planner: rule, adaptation: none, wer: 0.3, metric: sr, reduce: mean,
           splits: [gpsr2024_seen, gpsr2024_unseen]}
  sr_or_empty_min:
    label: lowest "valid plan or empty plan" rate over WER levels, trained model (ours - SR or empty)
    value: 0.70
    approx: false
    bound: lower
    cite: "Sec. VI.C, Fig. 4: 'execution success and empty plans should sum to 100%. The results show this combined metric never falls below 70%'"
    ours: {source: eval, planner: llm, adaptation: trained, metric: sr_or_empty, reduce: min,
           splits: [gpsr2024_seen, gpsr2024_unseen]}
  sr_untrained:
    label: SR of the untrained model, with or without GCD (near zero)
    value: 0.0
    approx: true
    direction: equal
    cite: "Sec. VI.D, Fig. 5: 'success rates drop to near zero with the original model, regardless of GCD'"
    ours: {source: eval, planner: llm, adaptation: gcd, wer: 0.0, metric: sr, reduce: mean,
           splits: [gpsr2024_seen, gpsr2024_unseen]}
  invalid_no_adaptation:
    label: unparseable-plan rate with no adaptation (no JSON plans at all)
    value: 1.0
    approx: false
    direction: equal
    cite: "Fig. 5 caption: 'Bars for \"no adaptation\" are not shown, as this setup failed to generate JSON plans.'"
    ours: {source: eval, planner: llm, adaptation: none, wer: 0.0, metric: invalid, reduce: mean,
           splits: [gpsr2024_seen, gpsr2024_unseen]}
