# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""Reproduces the paper's experiments: normalised return vs number of expert episodes (Fig. 3), the mean action
difference over the episode (Fig. 4) and the tau / N ablation on Walker2d (Fig. 5).

Each run records (once, cached) a dataset with `swarmbc-record`'s code, trains BC / Ensemble BC / SwarmBC with the
same model, processors and optimiser preset as `lerobot-train` (`lerobot_swarmbc.training`), and evaluates with
LeRobot's eval loop through `lerobot_swarmbc.evaluate`. Runs append to `<out>/runs.jsonl` and are skipped when already
there, so an interrupted sweep resumes; `eval/report.py` turns that file into the committed tables and plots.

    python eval/reproduce.py --experts-dir ../shared/experts            # the committed sweep (hours on 2 cores)
    python eval/reproduce.py --experts-dir ../shared/experts --quick    # a minutes-long smoke version
"""

import argparse
import json
import os
import time

# Per-step progress bars of hundreds of runs would drown the one line each run prints (tqdm reads this at import).
os.environ.setdefault("TQDM_DISABLE", "1")
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass
from pathlib import Path

METHODS = {
    # name: (n_members, tau, loss_reduction)
    "BC": (1, 0.0, "sum"),
    "Ensemble BC": (4, 0.0, "sum"),
    "Swarm BC": (4, 0.25, "sum"),
    "Swarm BC (mean)": (4, 0.25, "mean"),
}
PAPER_ENVS = ["Hopper-v5", "Walker2d-v5", "HalfCheetah-v5", "Ant-v5"]
ABLATION_ENV = "Walker2d-v5"
ABLATION_TAUS = [0.0, 0.25, 0.5, 0.75, 1.0]
ABLATION_MEMBERS = [2, 4, 6, 8]


@dataclass(frozen=True)
class Run:
    experiment: str  # "episodes" (Fig. 3/4) or "ablation" (Fig. 5)
    env_id: str
    n_demo_episodes: int
    method: str
    n_members: int
    tau: float
    loss_reduction: str
    seed: int

    @property
    def key(self) -> str:
        """What makes two runs the same training run, whatever figure they are planned for."""
        return json.dumps(
            [self.env_id, self.n_demo_episodes, self.n_members, self.tau, self.loss_reduction, self.seed]
        )


def plan(args) -> list[Run]:
    """Every run once, seed by seed (so that an interrupted sweep has all settings for its first seeds); ablation
    settings that the main grid already holds (tau = 0 / 0.25 at N = 4) are not run twice."""
    runs = []
    for env_id in args.envs:
        for n in args.episodes:
            for method in args.methods:
                n_members, tau, reduction = METHODS[method]
                for seed in args.seeds:
                    runs.append(Run("episodes", env_id, n, method, n_members, tau, reduction, seed))
    if args.ablation:
        for seed in args.seeds:
            for tau in ABLATION_TAUS:
                runs.append(Run("ablation", ABLATION_ENV, args.ablation_episodes, f"tau={tau}", 4, tau, "sum", seed))
            for n_members in ABLATION_MEMBERS:
                runs.append(
                    Run("ablation", ABLATION_ENV, args.ablation_episodes, f"N={n_members}", n_members, 0.25, "sum", seed)
                )
    unique = {}
    for run in runs:
        unique.setdefault(run.key, run)
    return sorted(unique.values(), key=lambda run: run.seed)


def dataset_root(cache: Path, env_id: str, n_episodes: int, args) -> Path:
    return cache / f"{env_id}-{n_episodes}ep-h{args.max_episode_steps or 1000}"


def ensure_dataset(cache: Path, env_id: str, n_episodes: int, args) -> Path:
    from lerobot_swarmbc.record import record

    root = dataset_root(cache, env_id, n_episodes, args)
    if not (root / "meta" / "swarmbc.json").is_file():
        record(
            env=env_id,
            root=root,
            repo_id=f"local/{root.name}",
            episodes=n_episodes,
            seed=0,
            experts_dir=args.experts_dir,
            max_episode_steps=args.max_episode_steps,
            reference_episodes=args.reference_episodes,
            overwrite=True,
        )
    return root


def execute(run: Run, root: Path, steps: int, eval_episodes: int) -> dict:
    """Trains and evaluates one run in this process (single-threaded: the sweep runs processes side by side)."""
    import torch
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from lerobot_swarmbc import SwarmBCConfig
    from lerobot_swarmbc.envs import MujocoEnvConfig
    from lerobot_swarmbc.evaluate import evaluate
    from lerobot_swarmbc.training import dataset_tensors, make_policy_for_dataset, train_in_memory

    torch.set_num_threads(1)
    torch.manual_seed(run.seed)
    dataset = LeRobotDataset(f"local/{root.name}", root=root)
    config = SwarmBCConfig(
        n_members=run.n_members, tau=run.tau, loss_reduction=run.loss_reduction, device="cpu", push_to_hub=False
    )
    policy, preprocessor, postprocessor = make_policy_for_dataset(config, dataset)
    started = time.time()
    logs = train_in_memory(policy, preprocessor, dataset_tensors(dataset), steps, seed=run.seed, progress=False)
    train_s = time.time() - started
    env_cfg = MujocoEnvConfig(task=run.env_id, dataset_root=str(root), render=False)
    result, _ = evaluate(
        policy, preprocessor, postprocessor, env_cfg, n_episodes=eval_episodes, batch_size=eval_episodes,
        seed=10_000 + 100 * run.seed,
    )
    return {
        **asdict(run),
        "steps": steps,
        "train_s": train_s,
        "eval_s": time.time() - started - train_s,
        "final_train_logs": logs,
        **result.summary(),
        "episode_returns": result.episode_returns,
        "action_difference_per_step": [round(x, 5) for x in result.action_difference_per_step.tolist()],
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--experts-dir", default=os.environ.get("SWARMBC_EXPERTS_DIR"))
    parser.add_argument("--out", type=Path, default=Path(__file__).parent / "results")
    parser.add_argument("--cache", type=Path, default=Path("outputs/reproduce-datasets"))
    parser.add_argument("--envs", nargs="+", default=PAPER_ENVS)
    parser.add_argument("--episodes", nargs="+", type=int, default=[1, 2, 4, 8])
    parser.add_argument("--methods", nargs="+", default=list(METHODS), choices=list(METHODS))
    parser.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    parser.add_argument("--steps", type=int, default=4000, help="optimiser steps per run (batch 256)")
    parser.add_argument("--eval-episodes", type=int, default=10)
    parser.add_argument("--reference-episodes", type=int, default=10)
    parser.add_argument("--max-episode-steps", type=int, default=None)
    parser.add_argument("--ablation", action=argparse.BooleanOptionalAction, default=True)
    parser.add_argument("--ablation-episodes", type=int, default=4)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--quick", action="store_true", help="1 env, 2 dataset sizes, 1 seed, short runs")
    args = parser.parse_args()
    if args.quick:
        args.envs, args.episodes, args.seeds, args.steps = ["Hopper-v5"], [1, 4], [0], 500
        args.eval_episodes, args.max_episode_steps, args.ablation = 4, 300, False
        args.out = args.out.parent / "results-quick"

    args.out.mkdir(parents=True, exist_ok=True)
    runs_file = args.out / "runs.jsonl"
    done = set()
    if runs_file.is_file():
        for line in runs_file.read_text().splitlines():
            record = json.loads(line)
            done.add(Run(**{k: record[k] for k in Run.__dataclass_fields__}).key)
    todo = [run for run in plan(args) if run.key not in done]
    print(f"{len(todo)} runs to do ({len(done)} already in {runs_file})")
    roots = {
        (run.env_id, run.n_demo_episodes): ensure_dataset(args.cache, run.env_id, run.n_demo_episodes, args)
        for run in todo
    }
    with ProcessPoolExecutor(max_workers=args.workers) as pool:
        futures = {
            pool.submit(execute, run, roots[run.env_id, run.n_demo_episodes], args.steps, args.eval_episodes): run
            for run in todo
        }
        for i, future in enumerate(as_completed(futures), 1):
            result = future.result()
            with runs_file.open("a") as f:
                f.write(json.dumps(result) + "\n")
            print(
                f"[{i}/{len(todo)}] {result['env_id']} {result['n_demo_episodes']}ep {result['method']} "
                f"seed {result['seed']}: return {result['avg_sum_reward']:.0f} "
                f"(normalised {result['normalized_return']:.2f}), action difference "
                f"{result['mean_action_difference']:.3f}, train {result['train_s']:.0f}s eval {result['eval_s']:.0f}s",
                flush=True,
            )


if __name__ == "__main__":
    main()
