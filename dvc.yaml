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
# the evaluation points) gain most from the run cache. Temp files a kill leaves are ignored (.dvcignore) and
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


artifacts:
  # the default trained adapter (stage train's output), as DVC's model registry knows it: `dvc artifacts get`
  # fetches it by name; MLflow registers the same weights as `voiceplan-smollm2-135m-lora` (tracking.models)
  voiceplan-smollm2-135m-lora:
    path: models/smollm2-135m-lora
    type: model
    desc: >-
      LoRA adapter (r 16, all linear projections) of SmolLM2-135M-Instruct that turns a robot's voice-command
      hypotheses and semantic map into an action plan; trained by stage train (docs/training.md), its record
      in training.json
    labels: [llm, lora, task-planning, robocup-at-home]

stages:
  generate_commands:
    cmd: python stages/generate_commands.py --from-params
    deps:
      - stages/generate_commands.py
      - src/voiceplan/arenas
      - src/voiceplan/commands/__init__.py
      - src/voiceplan/commands/builder.py
      - src/voiceplan/commands/egpsr.py
      - src/voiceplan/commands/followups.py
      - src/voiceplan/commands/generate.py
      - src/voiceplan/commands/gpsr.py
      - src/voiceplan/commands/gpsr2024.py
      - src/voiceplan/commands/map_check.py
      - src/voiceplan/commands/objects.py
      - src/voiceplan/commands/people.py
      - src/voiceplan/commands/places.py
      - src/voiceplan/commands/recipe_command.py
      - src/voiceplan/commands/recipes.py
      - src/voiceplan/commands/registry.py
      - src/voiceplan/commands/scene.py
      - src/voiceplan/commands/templates.py
      - src/voiceplan/commands/words.py
      - src/voiceplan/datasets/__init__.py
      - src/voiceplan/datasets/example.py
      - src/voiceplan/io.py
      - src/voiceplan/language
      - src/voiceplan/limits.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/generate_commands.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/plans/steps.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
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
      - src/voiceplan/alfred
      - src/voiceplan/arenas
      - src/voiceplan/datasets/__init__.py
      - src/voiceplan/datasets/example.py
      - src/voiceplan/io.py
      - src/voiceplan/limits.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/convert_alfred.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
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
      - src/voiceplan/io.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/summarize_datasets.py
      - src/voiceplan/reporting/__init__.py
      - src/voiceplan/reporting/figures.py
      - src/voiceplan/reporting/tables.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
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
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/datasets/__init__.py
      - src/voiceplan/datasets/example.py
      - src/voiceplan/datasets/splits.py
      - src/voiceplan/io.py
      - src/voiceplan/limits.py
      - src/voiceplan/metric_table.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/check_ground_truth.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/parse.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/sim
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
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
      - src/voiceplan/arenas
      - src/voiceplan/commands/__init__.py
      - src/voiceplan/commands/builder.py
      - src/voiceplan/commands/egpsr.py
      - src/voiceplan/commands/followups.py
      - src/voiceplan/commands/generate.py
      - src/voiceplan/commands/gpsr.py
      - src/voiceplan/commands/gpsr2024.py
      - src/voiceplan/commands/map_check.py
      - src/voiceplan/commands/objects.py
      - src/voiceplan/commands/people.py
      - src/voiceplan/commands/places.py
      - src/voiceplan/commands/recipe_command.py
      - src/voiceplan/commands/recipes.py
      - src/voiceplan/commands/registry.py
      - src/voiceplan/commands/scene.py
      - src/voiceplan/commands/templates.py
      - src/voiceplan/commands/words.py
      - src/voiceplan/datasets/__init__.py
      - src/voiceplan/datasets/example.py
      - src/voiceplan/datasets/splits.py
      - src/voiceplan/io.py
      - src/voiceplan/language
      - src/voiceplan/limits.py
      - src/voiceplan/operator/__init__.py
      - src/voiceplan/operator/build.py
      - src/voiceplan/operator/frames.py
      - src/voiceplan/operator/paraphrase.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/generate_commands.py
      - src/voiceplan/pipeline/make_operator.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/plans/steps.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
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

  inject_noise:
    cmd: python stages/inject_noise.py --from-params
    deps:
      - stages/inject_noise.py
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/asr/__init__.py
      - src/voiceplan/asr/noise.py
      - src/voiceplan/asr/phonetic.py
      - src/voiceplan/asr/wer.py
      - src/voiceplan/datasets/__init__.py
      - src/voiceplan/datasets/example.py
      - src/voiceplan/datasets/splits.py
      - src/voiceplan/io.py
      - src/voiceplan/limits.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/inject_noise.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
      - src/voiceplan/world
      - data/commands
      - data/alfred
      - data/operator
    params:
      - seed
      - noise
      - limits.max_word_chars
    outs:
      - data/noisy
    metrics:
      - reports/metrics/noise.json:
          cache: false

  spoken:
    cmd: python stages/spoken.py --from-params
    deps:
      - stages/spoken.py
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/asr/__init__.py
      - src/voiceplan/asr/arena_words.py
      - src/voiceplan/asr/backend.py
      - src/voiceplan/asr/diverse_beam.py
      - src/voiceplan/asr/models.py
      - src/voiceplan/asr/models.yaml
      - src/voiceplan/asr/recognize.py
      - src/voiceplan/asr/settings.py
      - src/voiceplan/asr/speech.py
      - src/voiceplan/asr/spoken.py
      - src/voiceplan/asr/text.py
      - src/voiceplan/asr/wer.py
      - src/voiceplan/config.py
      - src/voiceplan/datasets/__init__.py
      - src/voiceplan/datasets/example.py
      - src/voiceplan/datasets/splits.py
      - src/voiceplan/io.py
      - src/voiceplan/limits.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/spoken.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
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

  # Training commands spoken in several voices and rates and recognised (issue 37): real recogniser output for
  # the training data (voiceplan.pipeline.recognise_train); the WAVs are temporary, the hypotheses cached.
  recognise_train:
    cmd: python stages/recognise_train.py --from-params
    deps:
      - stages/recognise_train.py
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/asr/__init__.py
      - src/voiceplan/asr/arena_words.py
      - src/voiceplan/asr/backend.py
      - src/voiceplan/asr/diverse_beam.py
      - src/voiceplan/asr/models.py
      - src/voiceplan/asr/models.yaml
      - src/voiceplan/asr/recognize.py
      - src/voiceplan/asr/settings.py
      - src/voiceplan/asr/speech.py
      - src/voiceplan/asr/spoken.py
      - src/voiceplan/asr/text.py
      - src/voiceplan/asr/voiced.py
      - src/voiceplan/asr/wer.py
      - src/voiceplan/config.py
      - src/voiceplan/datasets/__init__.py
      - src/voiceplan/datasets/example.py
      - src/voiceplan/datasets/splits.py
      - src/voiceplan/io.py
      - src/voiceplan/limits.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/recognise_train.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
      - src/voiceplan/world
      - data/commands
      - data/operator/operator_train.jsonl
      - data/alfred/alfred_train.jsonl
    params:
      - seed
      - noise.n_hypotheses
      - recognised
      - asr
    outs:
      - data/recognised:      # what Whisper heard, small (no worlds): in git, so a fresh clone needs no rerun
          cache: false
    metrics:
      - reports/metrics/recognised.json:
          cache: false

  # The generalisation training file (issue 37, conf/training_data): inject_noise's training set plus renamed-arena
  # copies, people's phrasings, a WER ladder and the recognised training commands, under the "please repeat" rule.
  training_data:
    cmd: python stages/training_data.py --from-params
    deps:
      - stages/training_data.py
      - src/voiceplan/arenas
      - src/voiceplan/asr/__init__.py
      - src/voiceplan/asr/arena_words.py
      - src/voiceplan/asr/backend.py
      - src/voiceplan/asr/diverse_beam.py
      - src/voiceplan/asr/models.py
      - src/voiceplan/asr/models.yaml
      - src/voiceplan/asr/noise.py
      - src/voiceplan/asr/phonetic.py
      - src/voiceplan/asr/recognize.py
      - src/voiceplan/asr/speech.py
      - src/voiceplan/asr/spoken.py
      - src/voiceplan/asr/text.py
      - src/voiceplan/asr/voiced.py
      - src/voiceplan/asr/wer.py
      - src/voiceplan/augment/__init__.py
      - src/voiceplan/augment/arenas.py
      - src/voiceplan/augment/name_pools.yaml
      - src/voiceplan/augment/phrasings.py
      - src/voiceplan/augment/phrasings.yaml
      - src/voiceplan/augment/pools.py
      - src/voiceplan/augment/repeat_rule.py
      - src/voiceplan/augment/training_file.py
      - src/voiceplan/config.py
      - src/voiceplan/datasets
      - src/voiceplan/io.py
      - src/voiceplan/language/__init__.py
      - src/voiceplan/language/vocabulary.py
      - src/voiceplan/language/vocabulary.yaml
      - src/voiceplan/limits.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/training_data.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
      - src/voiceplan/world
      - ${training_data.base}
      - ${training_data.recognised.dir}
    params:
      - seed
      - training_data
      - noise.model
      - noise.n_hypotheses
      - limits.max_word_chars
      - arenas
    outs:
      - ${training_data.out}
    metrics:
      - reports/metrics/training_data.json:
          cache: false

  # Recogniser variants (arena bias, diverse beam, sampling) on a sample of the spoken splits, each planned by
  # the rule parser and the LLM (the spoken points' adaptation): reports/tables/asr_study.md.
  asr_study:
    cmd: python stages/asr_study.py --from-params
    deps:
      - stages/asr_study.py
      - src/voiceplan/alfred/__init__.py
      - src/voiceplan/alfred/alfred.yaml
      - src/voiceplan/alfred/facts.py
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/asr/__init__.py
      - src/voiceplan/asr/arena_words.py
      - src/voiceplan/asr/backend.py
      - src/voiceplan/asr/diverse_beam.py
      - src/voiceplan/asr/models.py
      - src/voiceplan/asr/models.yaml
      - src/voiceplan/asr/recognize.py
      - src/voiceplan/asr/settings.py
      - src/voiceplan/asr/speech.py
      - src/voiceplan/asr/spoken.py
      - src/voiceplan/asr/text.py
      - src/voiceplan/asr/wer.py
      - src/voiceplan/config.py
      - src/voiceplan/datasets
      - src/voiceplan/evaluation/__init__.py
      - src/voiceplan/evaluation/points.py
      - src/voiceplan/evaluation/run.py
      - src/voiceplan/io.py
      - src/voiceplan/language
      - src/voiceplan/limits.py
      - src/voiceplan/llm
      - src/voiceplan/metric_table.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/asr_study.py
      - src/voiceplan/pipeline/evaluate.py
      - src/voiceplan/planners/__init__.py
      - src/voiceplan/planners/base.py
      - src/voiceplan/planners/llm
      - src/voiceplan/planners/registry.py
      - src/voiceplan/planners/request.py
      - src/voiceplan/planners/rule
      - src/voiceplan/plans
      - src/voiceplan/reporting/__init__.py
      - src/voiceplan/reporting/reported.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/sim
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
      - src/voiceplan/tracking/sweep.py
      - src/voiceplan/world
      - conf/planner/rule.yaml
      - conf/planner/llm.yaml
      - conf/adaptation/${asr_study.adaptation}.yaml
      - data/commands
      - models/${model.name}
      - ${train.out_dir}
    params:
      - seed
      - asr
      - asr_study
      - noise.n_hypotheses
      - noise.spoken.splits
      - model
      - prompt
      - decoding
      - train.out_dir
      - limits
    outs:
      - reports/tables/asr_study.md:
          cache: false
    metrics:
      - reports/metrics/asr_study.json:
          cache: false

  # Every evaluation point is a run of stages/evaluate.py (voiceplan.pipeline.evaluate, the one code that plans
  # and scores): one matrix item per point, so `dvc repro` reruns only the points whose inputs changed. A point's
  # metrics file records which point it is (planner, adaptation, split, `wer`: a level, `clean` or `spoken`).
  # The rule parser's points (no model deps): the WER sweep (`evaluate@<planner>-<adaptation>-<split>-<wer>`),
  # the clean splits, the operator splits and the spoken sample.
  evaluate_rule_wer:
    matrix:
      split: ${noise.eval_splits}
      wer: ${noise.wer_levels}
    cmd: >-
      python stages/evaluate.py --from-params eval.planner=rule
      eval.split=${item.split} eval.wer=${item.wer}
    deps:
      - stages/evaluate.py
      - conf/planner/rule.yaml
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/config.py
      - src/voiceplan/datasets/__init__.py
      - src/voiceplan/datasets/example.py
      - src/voiceplan/datasets/splits.py
      - src/voiceplan/evaluation/__init__.py
      - src/voiceplan/evaluation/points.py
      - src/voiceplan/evaluation/run.py
      - src/voiceplan/io.py
      - src/voiceplan/language
      - src/voiceplan/limits.py
      - src/voiceplan/metric_table.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/evaluate.py
      - src/voiceplan/planners/__init__.py
      - src/voiceplan/planners/base.py
      - src/voiceplan/planners/registry.py
      - src/voiceplan/planners/request.py
      - src/voiceplan/planners/rule
      - src/voiceplan/plans
      - src/voiceplan/reporting/__init__.py
      - src/voiceplan/reporting/reported.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/sim
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
      - src/voiceplan/tracking/sweep.py
      - src/voiceplan/world
      - data/noisy/${item.split}/wer_${item.wer}.jsonl
    params:
      - eval.out_dir
      - eval.plans_dir
      - eval.family_task_types
      - limits
    outs:
      - data/plans/rule-none/${item.split}-wer_${item.wer}.jsonl
    metrics:
      - reports/metrics/eval/rule-none/${item.split}-wer_${item.wer}.json:
          cache: false

  evaluate_rule_clean:
    matrix:
      split: ${eval.splits}
    cmd: >-
      python stages/evaluate.py --from-params eval.planner=rule
      eval.split=${item.split} eval.wer=null
    deps:
      - stages/evaluate.py
      - conf/planner/rule.yaml
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/config.py
      - src/voiceplan/datasets/__init__.py
      - src/voiceplan/datasets/example.py
      - src/voiceplan/datasets/splits.py
      - src/voiceplan/evaluation/__init__.py
      - src/voiceplan/evaluation/points.py
      - src/voiceplan/evaluation/run.py
      - src/voiceplan/io.py
      - src/voiceplan/language
      - src/voiceplan/limits.py
      - src/voiceplan/metric_table.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/evaluate.py
      - src/voiceplan/planners/__init__.py
      - src/voiceplan/planners/base.py
      - src/voiceplan/planners/registry.py
      - src/voiceplan/planners/request.py
      - src/voiceplan/planners/rule
      - src/voiceplan/plans
      - src/voiceplan/reporting/__init__.py
      - src/voiceplan/reporting/reported.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/sim
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
      - src/voiceplan/tracking/sweep.py
      - src/voiceplan/world
      - data/commands
      - data/alfred
    params:
      - eval.out_dir
      - eval.plans_dir
      - eval.family_task_types
      - limits
    outs:
      - data/plans/rule-none/${item.split}-clean.jsonl
    metrics:
      - reports/metrics/eval/rule-none/${item.split}-clean.json:
          cache: false

  evaluate_rule_operator:
    matrix:
      split: ${eval.operator_splits}
    cmd: >-
      python stages/evaluate.py --from-params eval.planner=rule
      eval.split=${item.split} eval.wer=null
    deps:
      - stages/evaluate.py
      - conf/planner/rule.yaml
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/config.py
      - src/voiceplan/datasets/__init__.py
      - src/voiceplan/datasets/example.py
      - src/voiceplan/datasets/splits.py
      - src/voiceplan/evaluation/__init__.py
      - src/voiceplan/evaluation/points.py
      - src/voiceplan/evaluation/run.py
      - src/voiceplan/io.py
      - src/voiceplan/language
      - src/voiceplan/limits.py
      - src/voiceplan/metric_table.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/evaluate.py
      - src/voiceplan/planners/__init__.py
      - src/voiceplan/planners/base.py
      - src/voiceplan/planners/registry.py
      - src/voiceplan/planners/request.py
      - src/voiceplan/planners/rule
      - src/voiceplan/plans
      - src/voiceplan/reporting/__init__.py
      - src/voiceplan/reporting/reported.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/sim
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
      - src/voiceplan/tracking/sweep.py
      - src/voiceplan/world
      - data/operator/${item.split}.jsonl
    params:
      - eval.out_dir
      - eval.plans_dir
      - eval.family_task_types
      - limits
    outs:
      - data/plans/rule-none/${item.split}-clean.jsonl
    metrics:
      - reports/metrics/eval/rule-none/${item.split}-clean.json:
          cache: false

  evaluate_rule_spoken:
    matrix:
      split: ${noise.spoken.splits}
    cmd: >-
      python stages/evaluate.py --from-params eval.planner=rule
      eval.split=${item.split} eval.spoken=true eval.wer=null
    deps:
      - stages/evaluate.py
      - conf/planner/rule.yaml
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/config.py
      - src/voiceplan/datasets/__init__.py
      - src/voiceplan/datasets/example.py
      - src/voiceplan/datasets/splits.py
      - src/voiceplan/evaluation/__init__.py
      - src/voiceplan/evaluation/points.py
      - src/voiceplan/evaluation/run.py
      - src/voiceplan/io.py
      - src/voiceplan/language
      - src/voiceplan/limits.py
      - src/voiceplan/metric_table.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/evaluate.py
      - src/voiceplan/planners/__init__.py
      - src/voiceplan/planners/base.py
      - src/voiceplan/planners/registry.py
      - src/voiceplan/planners/request.py
      - src/voiceplan/planners/rule
      - src/voiceplan/plans
      - src/voiceplan/reporting/__init__.py
      - src/voiceplan/reporting/reported.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/sim
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
      - src/voiceplan/tracking/sweep.py
      - src/voiceplan/world
      - data/spoken/${item.split}.jsonl
    params:
      - eval.out_dir
      - eval.plans_dir
      - eval.family_task_types
      - limits
    outs:
      - data/plans/rule-none/${item.split}-spoken.jsonl
    metrics:
      - reports/metrics/eval/rule-none/${item.split}-spoken.json:
          cache: false

  prepare_model:
    cmd: python stages/prepare_model.py --from-params
    deps:
      - stages/prepare_model.py
      - src/voiceplan/io.py
      - src/voiceplan/llm/__init__.py
      - src/voiceplan/llm/models.py
      - src/voiceplan/llm/numerics.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/prepare_model.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
    params:
      - model
    outs:
      - models/${model.name}

  # LoRA fine-tuning with early stopping on dev action success. Checkpoints go to ${train.work_dir}
  # (outside the outs, which DVC deletes before running the stage), so a killed run resumes there.
  train:
    cmd: python stages/train.py --from-params
    # deps: exactly the stage's import closure (tests/test_dvc_deps.py). The code that trains (the closure of
    # voiceplan.training.run) is also in the checkpoint's stamp (voiceplan.training.fingerprint); the stage
    # itself adds only its output writing, MLflow logging and the curve figure. An edit that does not change
    # training is accepted with `dvc commit train` (README).
    deps:
      - stages/train.py
      - src/voiceplan/alfred/__init__.py
      - src/voiceplan/alfred/alfred.yaml
      - src/voiceplan/alfred/facts.py
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/config.py
      - src/voiceplan/datasets
      - src/voiceplan/evaluation/__init__.py
      - src/voiceplan/evaluation/run.py
      - src/voiceplan/io.py
      - src/voiceplan/limits.py
      - src/voiceplan/llm/__init__.py
      - src/voiceplan/llm/attention.py
      - src/voiceplan/llm/decoding.py
      - src/voiceplan/llm/fewshot.py
      - src/voiceplan/llm/grammar.py
      - src/voiceplan/llm/models.py
      - src/voiceplan/llm/numerics.py
      - src/voiceplan/llm/prompt.py
      - src/voiceplan/metric_table.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/train.py
      - src/voiceplan/planners/__init__.py
      - src/voiceplan/planners/base.py
      - src/voiceplan/planners/llm/__init__.py
      - src/voiceplan/planners/llm/planner.py
      - src/voiceplan/planners/llm/spec.py
      - src/voiceplan/planners/request.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/parse.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/reporting/__init__.py
      - src/voiceplan/reporting/figures.py
      - src/voiceplan/reporting/train_curve.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/closure.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/sim
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
      - src/voiceplan/tracking/registry.py
      - src/voiceplan/training/__init__.py
      - src/voiceplan/training/batching.py
      - src/voiceplan/training/callback.py
      - src/voiceplan/training/checkpoints.py
      - src/voiceplan/training/data.py
      - src/voiceplan/training/fingerprint.py
      - src/voiceplan/training/loss.py
      - src/voiceplan/training/memory.py
      - src/voiceplan/training/prefix_attention.py
      - src/voiceplan/training/resume_pack.py
      - src/voiceplan/training/run.py
      - src/voiceplan/training/sft.py
      - src/voiceplan/world
      - ${train.data}
      - models/${model.name}
    params:
      - seed
      - model
      - adaptation
      - prompt
      - decoding.dtype
      - decoding.max_new_tokens
      - decoding.grammar
      - limits
      - train
      - arenas                          # the dev commands' worlds
      - data.commands.splits            # which arena each split is in (datasets.splits.arena_key)
      - data.operator.eval_splits
      - data.operator.train
    outs:
      - ${train.out_dir}:       # the shipped adapter: committed in git (README)
          cache: false
      - reports/plots/train_curve.json:
          cache: false
      - reports/figures/train_curve.png:
          cache: false
    metrics:
      - reports/metrics/train.json:
          cache: false

  # The LLM's points (Fig. 3-5), the same script on the same files: the untrained model's adaptations (none, GCD,
  # retrieval few-shot with and without GCD) on the clean-equivalent WER 0 copies; the trained adapter's (lora,
  # lora_gcd) over every WER level; the trained default (`adaptation`, LoRA + GCD) on the clean and the operator
  # splits; the spoken sample (espeak-ng -> Whisper, stage spoken) at the recogniser's measured WER (Fig. 4's
  # star). Separate matrices, so a new adapter reruns only its points and no rule point depends on the model.
  evaluate_llm_untrained:
    matrix:
      adaptation: ${eval.untrained_adaptations}
      split: ${noise.eval_splits}
    cmd: >-
      python stages/evaluate.py --from-params eval.planner=llm eval.adaptation=${item.adaptation}
      eval.split=${item.split} eval.wer=0.0
    deps:
      - stages/evaluate.py
      - conf/planner/llm.yaml
      - src/voiceplan/alfred/__init__.py
      - src/voiceplan/alfred/alfred.yaml
      - src/voiceplan/alfred/facts.py
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/config.py
      - src/voiceplan/datasets
      - src/voiceplan/evaluation/__init__.py
      - src/voiceplan/evaluation/points.py
      - src/voiceplan/evaluation/run.py
      - src/voiceplan/io.py
      - src/voiceplan/limits.py
      - src/voiceplan/llm
      - src/voiceplan/metric_table.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/evaluate.py
      - src/voiceplan/planners/__init__.py
      - src/voiceplan/planners/base.py
      - src/voiceplan/planners/llm
      - src/voiceplan/planners/registry.py
      - src/voiceplan/planners/request.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/parse.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/reporting/__init__.py
      - src/voiceplan/reporting/reported.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/sim
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
      - src/voiceplan/tracking/sweep.py
      - src/voiceplan/world
      - conf/adaptation/${item.adaptation}.yaml
      - data/noisy/${item.split}/wer_0.0.jsonl
      - data/noisy/train.jsonl
      - models/${model.name}
    params:
      - seed
      - model
      - prompt
      - decoding
      - eval.out_dir
      - eval.plans_dir
      - eval.family_task_types
      - train.data
      - train.dev
      - eval.llm_sample.wer
      - eval.operator_splits
      - limits
    outs:
      - data/plans/llm-${item.adaptation}/${item.split}-wer_0.0.jsonl:
          cache: false
    metrics:
      - reports/metrics/eval/llm-${item.adaptation}/${item.split}-wer_0.0.json:
          cache: false

  evaluate_llm_wer:
    matrix:
      adaptation: ${eval.trained_adaptations}
      split: ${noise.eval_splits}
      wer: ${noise.wer_levels}
    cmd: >-
      python stages/evaluate.py --from-params eval.planner=llm eval.adaptation=${item.adaptation}
      eval.split=${item.split} eval.wer=${item.wer}
    deps:
      - stages/evaluate.py
      - conf/planner/llm.yaml
      - src/voiceplan/alfred/__init__.py
      - src/voiceplan/alfred/alfred.yaml
      - src/voiceplan/alfred/facts.py
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/config.py
      - src/voiceplan/datasets
      - src/voiceplan/evaluation/__init__.py
      - src/voiceplan/evaluation/points.py
      - src/voiceplan/evaluation/run.py
      - src/voiceplan/io.py
      - src/voiceplan/limits.py
      - src/voiceplan/llm
      - src/voiceplan/metric_table.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/evaluate.py
      - src/voiceplan/planners/__init__.py
      - src/voiceplan/planners/base.py
      - src/voiceplan/planners/llm
      - src/voiceplan/planners/registry.py
      - src/voiceplan/planners/request.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/parse.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/reporting/__init__.py
      - src/voiceplan/reporting/reported.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/sim
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
      - src/voiceplan/tracking/sweep.py
      - src/voiceplan/world
      - conf/adaptation/${item.adaptation}.yaml
      - data/noisy/${item.split}/wer_${item.wer}.jsonl
      - models/${model.name}
      - ${train.out_dir}
    params:
      - seed
      - model
      - prompt
      - decoding
      - eval.out_dir
      - eval.plans_dir
      - eval.family_task_types
      - train.out_dir
      - eval.llm_sample.wer
      - eval.operator_splits
      - limits
    outs:
      - data/plans/llm-${item.adaptation}/${item.split}-wer_${item.wer}.jsonl:
          cache: false
    metrics:
      - reports/metrics/eval/llm-${item.adaptation}/${item.split}-wer_${item.wer}.json:
          cache: false

  # Fig. 5's other rows of the trained adapter (eval.ablation_adaptations: without the grammar, without the
  # retrieved examples), at WER 0 only: evaluate_llm_wer sweeps every WER level for eval.trained_adaptations.
  evaluate_llm_ablation:
    matrix:
      adaptation: ${eval.ablation_adaptations}
      split: ${noise.eval_splits}
    cmd: >-
      python stages/evaluate.py --from-params eval.planner=llm eval.adaptation=${item.adaptation}
      eval.split=${item.split} eval.wer=0.0
    deps:
      - stages/evaluate.py
      - conf/planner/llm.yaml
      - src/voiceplan/alfred/__init__.py
      - src/voiceplan/alfred/alfred.yaml
      - src/voiceplan/alfred/facts.py
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/config.py
      - src/voiceplan/datasets
      - src/voiceplan/evaluation/__init__.py
      - src/voiceplan/evaluation/points.py
      - src/voiceplan/evaluation/run.py
      - src/voiceplan/io.py
      - src/voiceplan/limits.py
      - src/voiceplan/llm
      - src/voiceplan/metric_table.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/evaluate.py
      - src/voiceplan/planners/__init__.py
      - src/voiceplan/planners/base.py
      - src/voiceplan/planners/llm
      - src/voiceplan/planners/registry.py
      - src/voiceplan/planners/request.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/parse.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/reporting/__init__.py
      - src/voiceplan/reporting/reported.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/sim
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
      - src/voiceplan/tracking/sweep.py
      - src/voiceplan/world
      - conf/adaptation/${item.adaptation}.yaml
      - data/noisy/${item.split}/wer_0.0.jsonl
      - models/${model.name}
      - ${train.out_dir}
    params:
      - seed
      - model
      - prompt
      - decoding
      - eval.out_dir
      - eval.plans_dir
      - eval.family_task_types
      - train.out_dir
      - eval.llm_sample.wer
      - eval.operator_splits
      - limits
    outs:
      - data/plans/llm-${item.adaptation}/${item.split}-wer_0.0.jsonl:
          cache: false
    metrics:
      - reports/metrics/eval/llm-${item.adaptation}/${item.split}-wer_0.0.json:
          cache: false

  evaluate_llm_clean:
    matrix:
      split: ${eval.splits}
    cmd: >-
      python stages/evaluate.py --from-params eval.planner=llm eval.adaptation=${adaptation.name}
      eval.split=${item.split} eval.wer=null
    deps:
      - stages/evaluate.py
      - conf/planner/llm.yaml
      - src/voiceplan/alfred/__init__.py
      - src/voiceplan/alfred/alfred.yaml
      - src/voiceplan/alfred/facts.py
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/config.py
      - src/voiceplan/datasets
      - src/voiceplan/evaluation/__init__.py
      - src/voiceplan/evaluation/points.py
      - src/voiceplan/evaluation/run.py
      - src/voiceplan/io.py
      - src/voiceplan/limits.py
      - src/voiceplan/llm
      - src/voiceplan/metric_table.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/evaluate.py
      - src/voiceplan/planners/__init__.py
      - src/voiceplan/planners/base.py
      - src/voiceplan/planners/llm
      - src/voiceplan/planners/registry.py
      - src/voiceplan/planners/request.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/parse.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/reporting/__init__.py
      - src/voiceplan/reporting/reported.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/sim
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
      - src/voiceplan/tracking/sweep.py
      - src/voiceplan/world
      - conf/adaptation/${adaptation.name}.yaml
      - data/commands
      - data/alfred
      - models/${model.name}
      - ${train.out_dir}
    params:
      - seed
      - model
      - prompt
      - decoding
      - eval.out_dir
      - eval.plans_dir
      - eval.family_task_types
      - adaptation
      - train.out_dir
      - eval.llm_sample.clean
      - eval.operator_splits
      - limits
    outs:
      - data/plans/llm-${adaptation.name}/${item.split}-clean.jsonl:
          cache: false
    metrics:
      - reports/metrics/eval/llm-${adaptation.name}/${item.split}-clean.json:
          cache: false

  evaluate_llm_operator:
    matrix:
      split: ${eval.operator_splits}
    cmd: >-
      python stages/evaluate.py --from-params eval.planner=llm eval.adaptation=${adaptation.name}
      eval.split=${item.split} eval.wer=null
    deps:
      - stages/evaluate.py
      - conf/planner/llm.yaml
      - src/voiceplan/alfred/__init__.py
      - src/voiceplan/alfred/alfred.yaml
      - src/voiceplan/alfred/facts.py
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/config.py
      - src/voiceplan/datasets
      - src/voiceplan/evaluation/__init__.py
      - src/voiceplan/evaluation/points.py
      - src/voiceplan/evaluation/run.py
      - src/voiceplan/io.py
      - src/voiceplan/limits.py
      - src/voiceplan/llm
      - src/voiceplan/metric_table.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/evaluate.py
      - src/voiceplan/planners/__init__.py
      - src/voiceplan/planners/base.py
      - src/voiceplan/planners/llm
      - src/voiceplan/planners/registry.py
      - src/voiceplan/planners/request.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/parse.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/reporting/__init__.py
      - src/voiceplan/reporting/reported.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/sim
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
      - src/voiceplan/tracking/sweep.py
      - src/voiceplan/world
      - conf/adaptation/${adaptation.name}.yaml
      - data/operator/${item.split}.jsonl
      - models/${model.name}
      - ${train.out_dir}
    params:
      - seed
      - model
      - prompt
      - decoding
      - eval.out_dir
      - eval.plans_dir
      - eval.family_task_types
      - adaptation
      - train.out_dir
      - eval.llm_sample.operator
      - eval.operator_splits
      - limits
    outs:
      - data/plans/llm-${adaptation.name}/${item.split}-clean.jsonl:
          cache: false
    metrics:
      - reports/metrics/eval/llm-${adaptation.name}/${item.split}-clean.json:
          cache: false

  evaluate_llm_spoken:
    matrix:
      adaptation: ${eval.spoken_adaptations}
      split: ${noise.spoken.splits}
    cmd: >-
      python stages/evaluate.py --from-params eval.planner=llm eval.adaptation=${item.adaptation}
      eval.split=${item.split} eval.spoken=true eval.wer=null
    deps:
      - stages/evaluate.py
      - conf/planner/llm.yaml
      - src/voiceplan/alfred/__init__.py
      - src/voiceplan/alfred/alfred.yaml
      - src/voiceplan/alfred/facts.py
      - src/voiceplan/arenas/__init__.py
      - src/voiceplan/arenas/model.py
      - src/voiceplan/config.py
      - src/voiceplan/datasets
      - src/voiceplan/evaluation/__init__.py
      - src/voiceplan/evaluation/points.py
      - src/voiceplan/evaluation/run.py
      - src/voiceplan/io.py
      - src/voiceplan/limits.py
      - src/voiceplan/llm
      - src/voiceplan/metric_table.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/evaluate.py
      - src/voiceplan/planners/__init__.py
      - src/voiceplan/planners/base.py
      - src/voiceplan/planners/llm
      - src/voiceplan/planners/registry.py
      - src/voiceplan/planners/request.py
      - src/voiceplan/plans/__init__.py
      - src/voiceplan/plans/parse.py
      - src/voiceplan/plans/schema.py
      - src/voiceplan/reporting/__init__.py
      - src/voiceplan/reporting/reported.py
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/sim
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
      - src/voiceplan/tracking/sweep.py
      - src/voiceplan/world
      - conf/adaptation/${item.adaptation}.yaml
      - data/spoken/${item.split}.jsonl
      - models/${model.name}
      - ${train.out_dir}
    params:
      - seed
      - model
      - prompt
      - decoding
      - eval.out_dir
      - eval.plans_dir
      - eval.family_task_types
      - train.out_dir
      - limits
    outs:
      - data/plans/llm-${item.adaptation}/${item.split}-spoken.jsonl:
          cache: false
    metrics:
      - reports/metrics/eval/llm-${item.adaptation}/${item.split}-spoken.json:
          cache: false

  # The paper's Fig. 3-5, reports/results.md, the baseline's tables and WER figure and the operator table, all
  # from the evaluation points above (the paper's own numbers: src/voiceplan/reporting/paper_results.yaml).
  report:
    cmd: python stages/report.py --from-params
    deps:
      - stages/report.py
      - src/voiceplan/io.py
      - src/voiceplan/metric_table.py
      - src/voiceplan/paths.py
      - src/voiceplan/pipeline/__init__.py
      - src/voiceplan/pipeline/report.py
      - src/voiceplan/reporting/__init__.py
      - src/voiceplan/reporting/curves.py
      - src/voiceplan/reporting/figures.py
      - src/voiceplan/reporting/intervals.py
      - src/voiceplan/reporting/measured.py
      - src/voiceplan/reporting/paper.py
      - src/voiceplan/reporting/paper_figures.py
      - src/voiceplan/reporting/paper_results.yaml
      - src/voiceplan/reporting/planner_tables.py
      - src/voiceplan/reporting/reported.py
      - src/voiceplan/reporting/results.py
      - src/voiceplan/reporting/tables.py
      - src/voiceplan/reporting/targets.yaml
      - src/voiceplan/runner/__init__.py
      - src/voiceplan/runner/stage.py
      - src/voiceplan/tracking/__init__.py
      - src/voiceplan/tracking/mlflow_run.py
      - src/voiceplan/tracking/sweep.py
      - reports/metrics/asr.json
      - reports/metrics/eval
    params:
      - report
      - model.name
      - adaptation.name
      - profile.name
      - eval.splits
      - eval.operator_splits
      - noise.eval_splits
      - noise.spoken.splits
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
      - reports/tables/baseline_by_task_type.json:
          cache: false
      - reports/tables/baseline.md:
          cache: false
      - reports/plots/baseline_wer.json:
          cache: false
      - reports/figures/baseline_wer.png:
          cache: false
      - reports/tables/operator.md:
          cache: false
    metrics:
      - reports/metrics/paper_comparison.json:
          cache: false
