# SwarmBC with the paper's defaults (N = 4, tau = 0.25) on Ant-v5 demos recorded by swarmbc-record:
#   swarmbc-record --env Ant --episodes 8 --root data/ant-8ep
#   lerobot-train --config_path=configs/swarmbc_ant.yaml --dataset.root=data/ant-8ep
# Any field can be overridden on the command line, e.g. --policy.tau=0 (Ensemble BC) or --policy.n_members=1 (BC).
dataset:
  repo_id: local/swarmbc-ant-v5-8ep
policy:
  type: swarmbc
  n_members: 4
  tau: 0.25
  loss_reduction: sum
  hidden_dims: [256, 256]
  activation: relu
  optimizer_type: adam
  optimizer_lr: 0.001
  device: cpu
  push_to_hub: false
env:
  type: mujoco
  task: Ant-v5
  render: false
steps: 20000
batch_size: 256
# LeRobot loads frames one at a time; 2 forked workers are the fastest setting on 2 cores (eval/bench.py).
num_workers: 2
dataloader_multiprocessing_context: fork
env_eval_freq: 5000
eval:
  n_episodes: 5
  batch_size: 5
  use_async_envs: false
save_freq: 5000
log_freq: 500
seed: 1000
wandb:
  enable: false
