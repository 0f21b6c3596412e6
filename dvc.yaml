# The whole data flow. Each stage is a thin Hydra app (stages/) calling one library function;
# params come from params.yaml, composed from conf/ (`dvc exp run` or `make params`).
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
      - src/voiceplan/sim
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
    plots:
      - reports/plots/datasets.json:
          cache: false
          template: bar_horizontal
          x: examples
          y: split
      - reports/figures/datasets.png:
          cache: false
