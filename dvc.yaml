# The whole data flow. Each stage is a thin Hydra app (stages/) calling one library function;
# params come from params.yaml, composed from conf/ (`dvc exp run` or `make params`).
# Plots are declared once here (the files are stage outputs below); `dvc plots show` renders them.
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
  - reports/figures/train_curve.png

stages:
  generate_commands:
    cmd: python stages/generate_commands.py --from-params
    deps:
      - stages/generate_commands.py
      - src/voiceplan/pipeline/generate_commands.py
      - src/voiceplan/commands
      - src/voiceplan/arenas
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
      - src/voiceplan/pipeline/convert_alfred.py
      - src/voiceplan/alfred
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
      - src/voiceplan/pipeline/summarize_datasets.py
      - reports/datasets/commands.json
      - reports/datasets/alfred.json
    params:
      - profile.name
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
      - src/voiceplan/pipeline/check_ground_truth.py
      - src/voiceplan/sim
      - data/commands
      - data/alfred
    params:
      - eval.splits
    metrics:
      - reports/metrics/ground_truth.json:
          cache: false

  inject_noise:
    cmd: python stages/inject_noise.py --from-params
    deps:
      - stages/inject_noise.py
      - src/voiceplan/pipeline/inject_noise.py
      - src/voiceplan/asr/noise.py
      - src/voiceplan/asr/phonetic.py
      - data/commands
      - data/alfred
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
      - src/voiceplan/pipeline/evaluate_baseline.py
      - src/voiceplan/evaluation
      - src/voiceplan/planners
      - src/voiceplan/sim
      - data/commands
      - data/alfred
      - data/noisy
      - data/spoken
    params:
      - eval.splits
      - noise.wer_levels
      - noise.eval_splits
      - noise.spoken.splits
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
      - src/voiceplan/pipeline/spoken.py
      - src/voiceplan/asr/speech.py
      - src/voiceplan/asr/recognize.py
      - src/voiceplan/asr/diverse_beam.py
      - src/voiceplan/asr/models.py
      - src/voiceplan/asr/spoken.py
      - data/commands
    params:
      - seed
      - noise.n_hypotheses
      - noise.spoken
    outs:
      - data/spoken
    metrics:
      - reports/metrics/asr.json:
          cache: false

  prepare_model:
    cmd: python stages/prepare_model.py --from-params
    deps:
      - stages/prepare_model.py
      - src/voiceplan/pipeline/prepare_model.py
      - src/voiceplan/llm/models.py
      - src/voiceplan/io.py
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
      - ${train.data}
      - models/${model.name}
    params:
      - seed
      - model
      - adaptation
      - prompt
      - decoding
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
      - data/commands
      - data/alfred
      - models/${model.name}
      - ${train.out_dir}
    params:
      - seed
      - model
      - adaptation
      - prompt
      - decoding
      - train.out_dir
      - eval.splits
      - eval.llm
    outs:
      - ${eval.llm.plans_dir}
    metrics:
      - reports/metrics/llm.json:
          cache: false
