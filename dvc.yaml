# The whole data flow. Each stage is a thin Hydra app (stages/) calling one library function;
# params come from params.yaml, composed from conf/ (`dvc exp run` or `make params`).
# Plots are declared once here (the files are stage outputs below); `dvc plots show` renders them.
#
# Kills: no output sets `persist: true`, on purpose. DVC deletes a stage's outputs before running it, so a
# killed stage leaves them missing (never half-written: voiceplan.io writes atomically); `dvc status`
# reports that and `dvc repro` restores them, from the run cache when these deps/params ran before, else by
# rerunning the (deterministic) stage. Per stage we weighed `persist: true` (a kill keeps the previous
# outputs) against that, and the run cache wins for every stage here: persist turns the run cache off for
# the whole stage (dvc/stage/cache.py: _can_hash), and the directory outputs (data/commands, data/alfred,
# data/noisy, data/spoken) would keep stale files from an earlier config (e.g. a split since removed);
# the git-tracked reports are small and rewritten by the same run. The expensive stages (spoken,
# evaluate_baseline) gain most from the run cache. Temp files a kill leaves are ignored (.dvcignore) and
# removed when the next stage starts (voiceplan/runner/stage.py); MLflow runs it left RUNNING are marked
# KILLED then (voiceplan/tracking).
#
# Each stage lists as deps the voiceplan code it imports (tests/test_dvc_deps.py computes the import closure
# of stages/<stage>.py and fails on a module no dep covers, or a src dep the stage never imports).
plots:
  - datasets:
      template: bar_horizontal
      x: examples
      y:
        reports/plots/datasets.json: split
  - baseline_wer:
      x: wer
      y:
        reports/plots/baseline_wer.json: [sr, ec, empty, sr_or_empty]
  - train_curve:
      x: step
      y:
        reports/plots/train_curve.json: [dev_action_success, dev_sr, loss]
  - reports/figures/datasets.png
  - reports/figures/baseline_wer.png
  # the paper's result figures (stage report): the same data as its PNGs
  - fig3_generalization:
      template: bar_horizontal
      x: sr
      y:
        reports/plots/fig3_generalization.json: label
  - fig4_wer:
      template: scatter
      x: wer
      y:
        reports/plots/fig4_wer.json: [sr, ec, empty, sr_or_empty]
  - fig5_ablation:
      template: bar_horizontal
      x: sr
      y:
        reports/plots/fig5_ablation.json: adaptation
  - reports/figures/fig3_generalization.png
  - reports/figures/fig4_wer.png
  - reports/figures/fig5_ablation.png
  - reports/figures/train_curve.png

stages:
  generate_commands:
    cmd: python stages/generate_commands.py --from-params
    deps:
      - stages/generate_commands.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/generate_commands.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking
      - src/voiceplan/io.py
      - src/voiceplan/paths.py
      - src/voiceplan/commands
      - src/voiceplan/language
      - src/voiceplan/arenas
      - src/voiceplan/datasets/__init__.py
      - src/voiceplan/datasets/example.py
      - src/voiceplan/plans
      - src/voiceplan/world
    params:
      - seed
      - arenas
      - data.commands
    outs:
      - data/commands
      - reports/datasets/commands.json:
          cache: false

  convert_alfred:
    cmd: python stages/convert_alfred.py --from-params
    deps:
      - stages/convert_alfred.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/convert_alfred.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking
      - src/voiceplan/io.py
      - src/voiceplan/paths.py
      - src/voiceplan/alfred
      - src/voiceplan/arenas
      - src/voiceplan/datasets/__init__.py
      - src/voiceplan/datasets/example.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/parse.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/world
    params:
      - seed
      - data.alfred
    outs:
      - data/alfred
      - reports/datasets/alfred.json:
          cache: false

  summarize_datasets:
    cmd: python stages/summarize_datasets.py --from-params
    deps:
      - stages/summarize_datasets.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/summarize_datasets.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking
      - src/voiceplan/io.py
      - src/voiceplan/paths.py
      - src/voiceplan/reporting/__init__.py
      - src/voiceplan/reporting/figures.py
      - src/voiceplan/reporting/tables.py
      - reports/datasets/commands.json
      - reports/datasets/alfred.json
    params:
      - profile.name
      - splits.all
    metrics:
      - reports/metrics/datasets.json:
          cache: false
    outs:
      - reports/plots/datasets.json:
          cache: false
      - reports/figures/datasets.png:
          cache: false
      - reports/tables/datasets.md:
          cache: false

  check_ground_truth:
    cmd: python stages/check_ground_truth.py --from-params
    deps:
      - stages/check_ground_truth.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/check_ground_truth.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking
      - src/voiceplan/io.py
      - src/voiceplan/paths.py
      - src/voiceplan/sim
      - src/voiceplan/datasets
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/parse.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/world
      - data/commands
      - data/alfred
      - data/operator
    params:
      - eval.splits
      - eval.operator_splits
    metrics:
      - reports/metrics/ground_truth.json:
          cache: false

  make_operator:
    cmd: python stages/make_operator.py --from-params
    deps:
      - stages/make_operator.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/make_operator.py
      - src/voiceplan/pipeline/generate_commands.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking
      - src/voiceplan/io.py
      - src/voiceplan/paths.py
      - src/voiceplan/operator
      - src/voiceplan/commands
      - src/voiceplan/language
      - src/voiceplan/datasets
      - src/voiceplan/arenas
      - src/voiceplan/plans
      - src/voiceplan/world
      - data/commands
      - data/alfred
    params:
      - seed
      - arenas
      - data.commands.map_omit_share
      - data.operator
    outs:
      - data/operator
      - reports/datasets/operator.json:
          cache: false

  evaluate_operator:
    cmd: python stages/evaluate_operator.py --from-params
    deps:
      - stages/evaluate_operator.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/evaluate_operator.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking
      - src/voiceplan/io.py
      - src/voiceplan/paths.py
      - src/voiceplan/evaluation
      - src/voiceplan/reporting
      - src/voiceplan/planners/__init__.py
      - src/voiceplan/planners/base.py
      - src/voiceplan/planners/rule
      - src/voiceplan/language
      - src/voiceplan/sim
      - src/voiceplan/datasets
      - src/voiceplan/arenas
      - src/voiceplan/plans
      - src/voiceplan/world
      - src/voiceplan/alfred
      - src/voiceplan/llm
      - src/voiceplan/planners/llm.py
      - src/voiceplan/pipeline/evaluate.py
      - src/voiceplan/pipeline/llm_planning.py
      - data/operator
      - models/${model.name}
      - ${train.out_dir}
      - src/voiceplan/limits.py
      - src/voiceplan/planners/request.py
    params:
      - eval.operator_splits
      - eval.operator_planners
      - eval.operator_llm_sample
      - seed
      - model
      - adaptation
      - prompt
      - decoding
      - train.out_dir
      - limits
    metrics:
      - reports/metrics/operator.json:
          cache: false
    outs:
      - reports/tables/operator.md:
          cache: false

  inject_noise:
    cmd: python stages/inject_noise.py --from-params
    deps:
      - stages/inject_noise.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/inject_noise.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking
      - src/voiceplan/io.py
      - src/voiceplan/paths.py
      - src/voiceplan/asr/__init__.py
      - src/voiceplan/asr/noise.py
      - src/voiceplan/asr/phonetic.py
      - src/voiceplan/datasets
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/parse.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/world
      - data/commands
      - data/alfred
      - data/operator
    params:
      - seed
      - noise
    outs:
      - data/noisy
    metrics:
      - reports/metrics/noise.json:
          cache: false

  evaluate_baseline:
    cmd: python stages/evaluate_baseline.py --from-params
    deps:
      - stages/evaluate_baseline.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/evaluate_baseline.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking
      - src/voiceplan/io.py
      - src/voiceplan/paths.py
      - src/voiceplan/evaluation
      - src/voiceplan/reporting
      - src/voiceplan/planners/__init__.py
      - src/voiceplan/planners/base.py
      - src/voiceplan/planners/rule
      - src/voiceplan/language
      - src/voiceplan/sim
      - src/voiceplan/datasets
      - src/voiceplan/arenas
      - src/voiceplan/plans
      - src/voiceplan/world
      - src/voiceplan/alfred
      - src/voiceplan/llm
      - src/voiceplan/planners/llm.py
      - data/commands
      - data/alfred
      - data/noisy
      - data/spoken
      - src/voiceplan/limits.py
      - src/voiceplan/planners/request.py
    params:
      - eval.splits
      - noise.wer_levels
      - noise.eval_splits
      - noise.spoken.splits
      - eval.baseline
      - limits
    metrics:
      - reports/metrics/baseline.json:
          cache: false
      - reports/metrics/baseline_spoken.json:
          cache: false
      - reports/metrics/baseline_wer.json:
          cache: false
    outs:
      - reports/tables/baseline_by_task_type.json:
          cache: false
      - reports/tables/baseline.md:
          cache: false
      - reports/plots/baseline_wer.json:
          cache: false
      - reports/figures/baseline_wer.png:
          cache: false

  spoken:
    cmd: python stages/spoken.py --from-params
    deps:
      - stages/spoken.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/spoken.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking
      - src/voiceplan/io.py
      - src/voiceplan/paths.py
      - src/voiceplan/asr/__init__.py
      - src/voiceplan/asr/speech.py
      - src/voiceplan/asr/recognize.py
      - src/voiceplan/asr/diverse_beam.py
      - src/voiceplan/asr/models.py
      - src/voiceplan/asr/models.yaml
      - src/voiceplan/asr/spoken.py
      - src/voiceplan/asr/noise.py
      - src/voiceplan/asr/phonetic.py
      - src/voiceplan/datasets
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/parse.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/world
      - data/commands
    params:
      - seed
      - noise.n_hypotheses
      - noise.spoken
      - asr
    outs:
      - data/spoken
    metrics:
      - reports/metrics/asr.json:
          cache: false

  # One evaluation point per matrix item (`evaluate@<planner>-<adaptation>-<split>-<wer>`): `dvc repro`
  # reruns only the points whose inputs changed. The LLM planner's adaptations join the matrix once its
  # `train` stage exists.
  evaluate:
    matrix:
      planner: [rule]
      adaptation: [none]
      split: ${noise.eval_splits}
      wer: ${noise.wer_levels}
    cmd: >-
      python stages/evaluate.py --from-params eval.planner=${item.planner} eval.adaptation=${item.adaptation}
      eval.split=${item.split} eval.wer=${item.wer}
    deps:
      - stages/evaluate.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/evaluate.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking
      - src/voiceplan/io.py
      - src/voiceplan/paths.py
      - src/voiceplan/evaluation
      - src/voiceplan/reporting
      - src/voiceplan/planners/__init__.py
      - src/voiceplan/planners/base.py
      - src/voiceplan/planners/rule
      - src/voiceplan/language
      - src/voiceplan/sim
      - src/voiceplan/datasets
      - src/voiceplan/arenas
      - src/voiceplan/plans
      - src/voiceplan/world
      - src/voiceplan/alfred
      - src/voiceplan/llm
      - src/voiceplan/planners/llm.py
      - src/voiceplan/pipeline/llm_planning.py
      - data/noisy/${item.split}/wer_${item.wer}.jsonl
      - src/voiceplan/limits.py
      - src/voiceplan/planners/request.py
    params:
      - eval.out_dir
      - eval.plans_dir
      - limits
    outs:
      - data/plans/${item.planner}-${item.adaptation}/${item.split}-wer_${item.wer}.jsonl
    metrics:
      - reports/metrics/eval/${item.planner}-${item.adaptation}/${item.split}-wer_${item.wer}.json:
          cache: false

  # The paper's Fig. 3-5 and reports/results.md from the metrics files above (the paper's own numbers:
  # src/voiceplan/reporting/paper_results.yaml), the LLM's rows from plan_eval's reports/metrics/llm.json.
  report:
    cmd: python stages/report.py --from-params
    deps:
      - stages/report.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/report.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking
      - src/voiceplan/io.py
      - src/voiceplan/paths.py
      - src/voiceplan/reporting
      - reports/metrics/baseline.json
      - reports/metrics/baseline_wer.json
      - reports/metrics/baseline_spoken.json
      - reports/metrics/asr.json
      - reports/metrics/eval
      - reports/metrics/llm.json
      - reports/metrics/operator.json
    params:
      - report
      - model.name
      - adaptation.name
      - profile.name
      - noise.eval_splits
      - eval.out_dir
    outs:
      - reports/figures/fig3_generalization.png:
          cache: false
      - reports/figures/fig4_wer.png:
          cache: false
      - reports/figures/fig5_ablation.png:
          cache: false
      - reports/plots/fig3_generalization.json:
          cache: false
      - reports/plots/fig4_wer.json:
          cache: false
      - reports/plots/fig5_ablation.json:
          cache: false
      - reports/results.md:
          cache: false
    metrics:
      - reports/metrics/paper_comparison.json:
          cache: false

  prepare_model:
    cmd: python stages/prepare_model.py --from-params
    deps:
      - stages/prepare_model.py
      - src/voiceplan/pipeline/prepare_model.py
      - src/voiceplan/llm/models.py
      - src/voiceplan/io.py
      - src/voiceplan/llm
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking
    params:
      - model
    outs:
      - models/${model.name}

  # LoRA fine-tuning with early stopping on dev action success. Checkpoints go to ${train.work_dir}
  # (outside the outs, which DVC deletes before running the stage), so a killed run resumes there.
  train:
    cmd: python stages/train.py --from-params
    deps:
      - stages/train.py
      - src/voiceplan/pipeline/train.py
      - src/voiceplan/pipeline/llm_planning.py
      - src/voiceplan/training
      - src/voiceplan/llm
      - src/voiceplan/planners
      - src/voiceplan/evaluation
      - src/voiceplan/sim
      - src/voiceplan/reporting/train_curve.py
      - src/voiceplan/alfred
      - src/voiceplan/arenas
      - src/voiceplan/datasets
      - src/voiceplan/io.py
      - src/voiceplan/limits.py
      - src/voiceplan/language
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/plans
      - src/voiceplan/reporting
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking
      - src/voiceplan/world
      - ${train.data}
      - models/${model.name}
    params:
      - seed
      - model
      - adaptation
      - prompt
      - decoding
      - limits
      - train
    outs:
      - ${train.out_dir}
      - reports/plots/train_curve.json:
          cache: false
      - reports/figures/train_curve.png:
          cache: false
    metrics:
      - reports/metrics/train.json:
          cache: false

  plan_eval:
    cmd: python stages/plan_eval.py --from-params
    deps:
      - stages/plan_eval.py
      - src/voiceplan/pipeline/plan_eval.py
      - src/voiceplan/pipeline/llm_planning.py
      - src/voiceplan/llm
      - src/voiceplan/planners
      - src/voiceplan/evaluation
      - src/voiceplan/sim
      - src/voiceplan/alfred
      - src/voiceplan/arenas
      - src/voiceplan/datasets
      - src/voiceplan/io.py
      - src/voiceplan/language
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/plans
      - src/voiceplan/reporting
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking
      - src/voiceplan/world
      - data/commands
      - data/alfred
      - models/${model.name}
      - ${train.out_dir}
      - src/voiceplan/limits.py
    params:
      - seed
      - model
      - adaptation
      - prompt
      - decoding
      - train.out_dir
      - eval.splits
      - eval.llm
      - limits
    outs:
      - ${eval.llm.plans_dir}
    metrics:
      - reports/metrics/llm.json:
          cache: false

  # The LLM's points of the same `evaluate` script (Fig. 4 and Fig. 5): the untrained model's adaptations
  # (none, GCD, retrieval few-shot with and without GCD) on the clean-equivalent WER 0 copies, and the trained
  # adapter's (lora, lora_gcd) over every WER level. Two matrices, so a new adapter reruns only its points.
  evaluate_untrained:
    matrix:
      adaptation: ${eval.untrained_adaptations}
      split: ${noise.eval_splits}
    cmd: >-
      python stages/evaluate.py --from-params eval.planner=llm eval.adaptation=${item.adaptation}
      eval.split=${item.split} eval.wer=0.0
    deps:
      - stages/evaluate.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/evaluate.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking
      - src/voiceplan/io.py
      - src/voiceplan/paths.py
      - src/voiceplan/evaluation
      - src/voiceplan/reporting
      - src/voiceplan/planners/__init__.py
      - src/voiceplan/planners/base.py
      - src/voiceplan/planners/rule
      - src/voiceplan/language
      - src/voiceplan/sim
      - src/voiceplan/datasets
      - src/voiceplan/arenas
      - src/voiceplan/plans
      - src/voiceplan/world
      - src/voiceplan/alfred
      - src/voiceplan/llm
      - src/voiceplan/planners/llm.py
      - src/voiceplan/pipeline/llm_planning.py
      - conf/adaptation/${item.adaptation}.yaml
      - data/noisy/${item.split}/wer_0.0.jsonl
      - data/noisy/train.jsonl
      - models/${model.name}
      - src/voiceplan/limits.py
      - src/voiceplan/planners/request.py
    params:
      - seed
      - model
      - prompt
      - decoding
      - train.data
      - train.dev
      - eval.llm_point_sample
      - eval.out_dir
      - eval.plans_dir
      - limits
    outs:
      - data/plans/llm-${item.adaptation}/${item.split}-wer_0.0.jsonl
    metrics:
      - reports/metrics/eval/llm-${item.adaptation}/${item.split}-wer_0.0.json:
          cache: false

  evaluate_trained:
    matrix:
      adaptation: ${eval.trained_adaptations}
      split: ${noise.eval_splits}
      wer: ${noise.wer_levels}
    cmd: >-
      python stages/evaluate.py --from-params eval.planner=llm eval.adaptation=${item.adaptation}
      eval.split=${item.split} eval.wer=${item.wer}
    deps:
      - stages/evaluate.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/evaluate.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking
      - src/voiceplan/io.py
      - src/voiceplan/paths.py
      - src/voiceplan/evaluation
      - src/voiceplan/reporting
      - src/voiceplan/planners/__init__.py
      - src/voiceplan/planners/base.py
      - src/voiceplan/planners/rule
      - src/voiceplan/language
      - src/voiceplan/sim
      - src/voiceplan/datasets
      - src/voiceplan/arenas
      - src/voiceplan/plans
      - src/voiceplan/world
      - src/voiceplan/alfred
      - src/voiceplan/llm
      - src/voiceplan/planners/llm.py
      - src/voiceplan/pipeline/llm_planning.py
      - conf/adaptation/${item.adaptation}.yaml
      - data/noisy/${item.split}/wer_${item.wer}.jsonl
      - models/${model.name}
      - ${train.out_dir}
      - src/voiceplan/limits.py
      - src/voiceplan/planners/request.py
    params:
      - seed
      - model
      - prompt
      - decoding
      - train.out_dir
      - eval.llm_point_sample
      - eval.out_dir
      - eval.plans_dir
      - limits
    outs:
      - data/plans/llm-${item.adaptation}/${item.split}-wer_${item.wer}.jsonl
    metrics:
      - reports/metrics/eval/llm-${item.adaptation}/${item.split}-wer_${item.wer}.json:
          cache: false

  # The trained model on the spoken sample (espeak-ng -> Whisper, stage spoken): Fig. 4's point at the
  # recogniser's measured WER, beside the rule-based one (evaluate_baseline)
  evaluate_spoken:
    matrix:
      adaptation: ${eval.spoken_adaptations}
      split: ${noise.spoken.splits}
    cmd: >-
      python stages/evaluate.py --from-params eval.planner=llm eval.adaptation=${item.adaptation}
      eval.split=${item.split} eval.spoken=true eval.wer=null
    deps:
      - stages/evaluate.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/evaluate.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking
      - src/voiceplan/io.py
      - src/voiceplan/paths.py
      - src/voiceplan/evaluation
      - src/voiceplan/reporting
      - src/voiceplan/planners/__init__.py
      - src/voiceplan/planners/base.py
      - src/voiceplan/planners/rule
      - src/voiceplan/language
      - src/voiceplan/sim
      - src/voiceplan/datasets
      - src/voiceplan/arenas
      - src/voiceplan/plans
      - src/voiceplan/world
      - src/voiceplan/alfred
      - src/voiceplan/llm
      - src/voiceplan/planners/llm.py
      - src/voiceplan/pipeline/llm_planning.py
      - conf/adaptation/${item.adaptation}.yaml
      - data/spoken/${item.split}.jsonl
      - models/${model.name}
      - ${train.out_dir}
      - src/voiceplan/limits.py
      - src/voiceplan/planners/request.py
    params:
      - seed
      - model
      - prompt
      - decoding
      - train.out_dir
      - eval.out_dir
      - eval.plans_dir
      - limits
    outs:
      - data/plans/llm-${item.adaptation}/${item.split}-spoken.jsonl
    metrics:
      - reports/metrics/eval/llm-${item.adaptation}/${item.split}-spoken.json:
          cache: false
