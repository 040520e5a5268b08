# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""Speed benchmarks: what the ensemble costs against its arithmetic, and where LeRobot's loops add to it.

Ratios measured in one run on one CPU thread (the policy's `cpu_threads` default), printed as JSON:

1. a training step (forward, backward, Adam) at batch 256, 256x256 hidden, Hopper (11->3) and Ant (27->8) sizes:
   SwarmBC N=4 against N=1, against a Python loop over 4 `nn.Sequential` MLPs, against the bare batched-matmul floor
   (the same matmuls with no policy code), and the swarm term's overhead against the same term in bare code;
2. `lerobot-train` samples/s against the raw in-memory loop (`lerobot_swarmbc.training`) on the same data;
3. `select_action` latency at batch 1 with the processors, against a bare forward of the ensemble;
4. evaluation env-steps/s with 8 vectorised envs against one env.

    python eval/bench.py            # a few minutes
    python eval/bench.py --quick    # about a minute
"""

import argparse
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import torch
from torch import nn

os.environ.setdefault("TQDM_DISABLE", "1")
torch.set_num_threads(1)
BATCH, HIDDEN, N = 256, (256, 256), 4
SIZES = {"hopper": (11, 3), "ant": (27, 8)}


def timed(fn, repeats: int, warmup: int) -> float:
    """Median seconds per call over `repeats` blocks of calls, after `warmup` calls."""
    for _ in range(warmup):
        fn()
    block = 10
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(block):
            fn()
        samples.append((time.perf_counter() - start) / block)
    return statistics.median(samples)


def swarmbc_step(obs_dim, act_dim, n_members, tau):
    from lerobot.configs.types import FeatureType, PolicyFeature

    from lerobot_swarmbc import SwarmBCConfig, SwarmBCPolicy

    config = SwarmBCConfig(
        input_features={"observation.state": PolicyFeature(FeatureType.STATE, (obs_dim,))},
        output_features={"action": PolicyFeature(FeatureType.ACTION, (act_dim,))},
        n_members=n_members, tau=tau, hidden_dims=HIDDEN, device="cpu",
    )
    policy = SwarmBCPolicy(config)
    optimizer = torch.optim.Adam(policy.parameters(), lr=1e-3)
    batch = {"observation.state": torch.randn(BATCH, obs_dim), "action": torch.randn(BATCH, act_dim)}

    def step():
        loss, _ = policy.forward(batch)
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()

    return step


def loop_of_mlps_step(obs_dim, act_dim):
    mlps = [nn.Sequential(nn.Linear(obs_dim, HIDDEN[0]), nn.ReLU(), nn.Linear(*HIDDEN), nn.ReLU(),
                          nn.Linear(HIDDEN[1], act_dim)) for _ in range(N)]
    optimizer = torch.optim.Adam([p for m in mlps for p in m.parameters()], lr=1e-3)
    x, y = torch.randn(BATCH, obs_dim), torch.randn(BATCH, act_dim)

    def step():
        loss = sum(((m(x) - y) ** 2).sum(-1).mean() for m in mlps)
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()

    return step


def bare_batched_step(obs_dim, act_dim, swarm: bool):
    """The floor: the ensemble's matmuls on raw tensors, the BC loss, optionally the swarm term via the identity
    sum_{i<j} ||h_i - h_j||^2 = N sum_i ||h_i||^2 - ||sum_i h_i||^2."""
    dims = [obs_dim, *HIDDEN, act_dim]
    weights = [torch.randn(N, a, b).mul_(a**-0.5).requires_grad_() for a, b in zip(dims[:-1], dims[1:])]
    biases = [torch.zeros(N, 1, b, requires_grad=True) for b in dims[1:]]
    optimizer = torch.optim.Adam(weights + biases, lr=1e-3)
    x, y = torch.randn(BATCH, obs_dim), torch.randn(BATCH, act_dim)

    def step():
        h = torch.relu(torch.matmul(x, weights[0]) + biases[0])
        swarm_term = 0.0
        for k in (1,):
            if swarm:
                swarm_term = swarm_term + (N * h.square().sum((0, 2)) - h.sum(0).square().sum(-1))
            h = torch.relu(torch.baddbmm(biases[k], h, weights[k]))
        if swarm:
            swarm_term = swarm_term + (N * h.square().sum((0, 2)) - h.sum(0).square().sum(-1))
        out = torch.baddbmm(biases[2], h, weights[2])
        loss = ((out - y).square().sum(-1).sum(0) + 0.25 * swarm_term).mean() if swarm else \
            (out - y).square().sum(-1).sum(0).mean()
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()

    return step


def bench_training_step(repeats, warmup) -> dict:
    results = {}
    for name, (obs_dim, act_dim) in SIZES.items():
        t = {
            "swarmbc_n4": timed(swarmbc_step(obs_dim, act_dim, N, 0.25), repeats, warmup),
            "swarmbc_n4_tau0": timed(swarmbc_step(obs_dim, act_dim, N, 0.0), repeats, warmup),
            "swarmbc_n1": timed(swarmbc_step(obs_dim, act_dim, 1, 0.25), repeats, warmup),
            "loop_of_4_mlps": timed(loop_of_mlps_step(obs_dim, act_dim), repeats, warmup),
            "bare_batched": timed(bare_batched_step(obs_dim, act_dim, False), repeats, warmup),
            "bare_batched_swarm": timed(bare_batched_step(obs_dim, act_dim, True), repeats, warmup),
        }
        results[name] = {
            "ms": {k: round(v * 1e3, 3) for k, v in t.items()},
            "swarmbc_n4_over_n1": t["swarmbc_n4"] / t["swarmbc_n1"],
            "swarmbc_n4_over_loop_of_4": t["swarmbc_n4_tau0"] / t["loop_of_4_mlps"],
            "swarmbc_tau0_over_bare_floor": t["swarmbc_n4_tau0"] / t["bare_batched"],
            "swarm_term_overhead": t["swarmbc_n4"] / t["swarmbc_n4_tau0"],
            "bare_swarm_term_overhead": t["bare_batched_swarm"] / t["bare_batched"],
            "swarm_overhead_vs_bare": (t["swarmbc_n4"] / t["swarmbc_n4_tau0"])
            / (t["bare_batched_swarm"] / t["bare_batched"]),
        }
    return results


def make_dataset(root: Path, episodes: int):
    """Hopper-like random frames (11 -> 3) in a LeRobotDataset, so the benchmark needs no expert."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
    from conftest import make_state_dataset

    return make_state_dataset(root, obs_dim=11, action_dim=3, episodes=episodes, frames=1000)


def bench_lerobot_train(steps: int, workdir: Path) -> dict:
    from lerobot_swarmbc import SwarmBCConfig
    from lerobot_swarmbc.training import dataset_tensors, make_policy_for_dataset, train_in_memory

    dataset = make_dataset(workdir / "ds", episodes=4)
    config = SwarmBCConfig(device="cpu", push_to_hub=False)
    policy, preprocessor, _ = make_policy_for_dataset(config, dataset)
    frames = dataset_tensors(dataset)
    train_in_memory(policy, preprocessor, frames, 20, progress=False)
    start = time.perf_counter()
    train_in_memory(policy, preprocessor, frames, steps, progress=False)
    raw = steps * BATCH / (time.perf_counter() - start)
    results = {"raw_in_memory_samples_per_s": raw}
    bin_dir = Path(sys.executable).parent
    for label, workers in {"lerobot_train_workers0": ["--num_workers=0"],
                           "lerobot_train_workers2_fork": ["--num_workers=2",
                                                           "--dataloader_multiprocessing_context=fork"]}.items():
        out = workdir / label
        proc = subprocess.run(
            [str(bin_dir / "lerobot-train"), "--policy.type=swarmbc", "--policy.push_to_hub=false",
             "--policy.device=cpu", f"--dataset.repo_id=local/ds", f"--dataset.root={workdir / 'ds'}",
             f"--steps={steps}", f"--batch_size={BATCH}", f"--log_freq={max(steps // 4, 1)}", "--save_checkpoint=false",
             "--wandb.enable=false", f"--output_dir={out}", *workers],
            capture_output=True, text=True, env={**os.environ, "HF_HUB_OFFLINE": "1"},
        )
        rates = [float(r) for r in re.findall(r"smp/s:([0-9.]+)", proc.stdout + proc.stderr)]
        if proc.returncode != 0 or not rates:
            raise RuntimeError(f"lerobot-train failed:\n{proc.stderr[-3000:]}")
        rate = statistics.median(rates[1:] or rates)  # the first window includes start-up
        results[f"{label}_samples_per_s"] = rate
        results[f"{label}_over_raw"] = rate / raw
    return results


def bench_select_action(repeats, warmup) -> dict:
    from lerobot.configs.types import FeatureType, PolicyFeature

    from lerobot_swarmbc import SwarmBCConfig, SwarmBCPolicy, make_swarmbc_pre_post_processors

    config = SwarmBCConfig(
        input_features={"observation.state": PolicyFeature(FeatureType.STATE, (11,))},
        output_features={"action": PolicyFeature(FeatureType.ACTION, (3,))},
        device="cpu",
    )
    policy = SwarmBCPolicy(config).eval()
    stats = {"observation.state": {"mean": torch.zeros(11), "std": torch.ones(11)},
             "action": {"mean": torch.zeros(3), "std": torch.ones(3)}}
    pre, post = make_swarmbc_pre_post_processors(config, stats)
    observation = {"observation.state": torch.randn(1, 11), "task": [""]}

    def with_processors():
        with torch.inference_mode():
            post(policy.select_action(pre(observation)))

    x = torch.randn(1, 11)
    (w0, w1, w2), (b0, b1, b2) = ([layer.weight.detach() for layer in policy.ensemble.layers],
                                  [layer.bias.detach() for layer in policy.ensemble.layers])

    def bare():  # the same arithmetic on raw tensors: the floor
        with torch.inference_mode():
            h = torch.relu(torch.matmul(x, w0) + b0)
            h = torch.relu(torch.baddbmm(b1, h, w1))
            torch.baddbmm(b2, h, w2).mean(0)

    t_full, t_bare = timed(with_processors, repeats, warmup), timed(bare, repeats, warmup)
    return {"us": {"select_action_with_processors": t_full * 1e6, "bare_ensemble_forward": t_bare * 1e6},
            "select_action_over_bare": t_full / t_bare}


def bench_env_steps(steps: int) -> dict:
    import numpy as np

    from lerobot_swarmbc.envs import MujocoEnvConfig

    results = {}
    for n_envs in (1, 8):
        env_cfg = MujocoEnvConfig(task="Hopper-v5", render=False)
        env = env_cfg.create_envs(n_envs)["mujoco"][0]
        env.reset(seed=0)
        actions = np.zeros((n_envs, 3), dtype=np.float32)
        start = time.perf_counter()
        for _ in range(steps):
            env.step(actions)
        results[f"env_steps_per_s_{n_envs}_envs"] = steps * n_envs / (time.perf_counter() - start)
        env.close()
    results["vectorised_8_over_1"] = results["env_steps_per_s_8_envs"] / results["env_steps_per_s_1_envs"]
    return results


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repeats: about a minute")
    parser.add_argument("--output", type=Path, help="also write the JSON here")
    args = parser.parse_args()
    repeats, warmup = (5, 5) if args.quick else (20, 20)
    with tempfile.TemporaryDirectory() as tmp:
        report = {
            "machine": {"processor": platform.processor() or platform.machine(), "cpus": os.cpu_count(),
                        "torch": torch.__version__, "torch_threads": torch.get_num_threads(),
                        "python": platform.python_version()},
            "training_step": bench_training_step(repeats, warmup),
            "lerobot_train": bench_lerobot_train(150 if args.quick else 600, Path(tmp)),
            "select_action": bench_select_action(repeats * 10, warmup * 10),
            "evaluation": bench_env_steps(200 if args.quick else 1000),
        }
    text = json.dumps(report, indent=2)
    print(text)
    if args.output:
        args.output.write_text(text + "\n")


if __name__ == "__main__":
    main()
