# @package hydra.launcher
# An example SLURM cluster set-up for sweeps (hydra-submitit-launcher): each sweep point is one SLURM job.
#   python stages/evaluate.py -m hydra/launcher=slurm_example eval.wer=0.0,0.1,0.3 adaptation=none,gcd,lora,lora_gcd
# Copy this file and adapt partition, account and resources to your cluster; any field can also be set on the
# command line (hydra.launcher.partition=...). Fields: hydra_plugins.hydra_submitit_launcher.config.SlurmQueueConf.
defaults:
  - submitit_slurm
partition: gpu
account: null
timeout_min: 120
nodes: 1
tasks_per_node: 1
cpus_per_task: 8
gpus_per_node: 1
mem_gb: 32
array_parallelism: 32          # at most this many points at once
setup:                         # run on the node before the job: the project's venv
  - source .venv/bin/activate
