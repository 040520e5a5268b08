# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""`swarmbc-record`: record expert demonstrations in a MuJoCo env as a LeRobotDataset v3.

The paper's datasets hold 1 to 8 episodes of an SB3 expert. Besides the frames, the dataset keeps (in
`meta/swarmbc.json`) the env kwargs and horizon, the episode seeds, and the mean returns of the expert and of a
uniform-random policy on their own seeds, so that evaluation can scale returns as the paper does.
"""

import argparse
import logging
import shutil
import sys
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm.auto import tqdm

from .experts import EXPERTS_DIR_ENV, ExpertError, load_expert
from .recording_info import RecordingInfo
from .tasks import TaskSpec, make_env, resolve_task

REFERENCE_SEED_OFFSET = {"expert": 1_000_000, "random": 2_000_000}


@dataclass
class Episode:
    observations: np.ndarray  # [T, D] float32, the observation each action was taken in
    actions: np.ndarray  # [T, A] float32
    rewards: np.ndarray  # [T] float32
    terminated: bool
    truncated: bool

    @property
    def episode_return(self) -> float:
        return float(self.rewards.astype(np.float64).sum())


def run_episode(env, act: Callable[[np.ndarray], np.ndarray], seed: int) -> Episode:
    """One episode of `act` from `env.reset(seed=seed)` until termination or the TimeLimit."""
    observation, _ = env.reset(seed=seed)
    env.action_space.seed(seed)
    observations, actions, rewards = [], [], []
    while True:
        action = np.asarray(act(observation), dtype=np.float32)
        observations.append(np.asarray(observation, dtype=np.float32))
        actions.append(action)
        observation, reward, terminated, truncated, _ = env.step(action)
        rewards.append(reward)
        if terminated or truncated:
            break
    return Episode(
        np.stack(observations), np.stack(actions), np.asarray(rewards, dtype=np.float32), terminated, truncated
    )


def mean_return(env, act: Callable[[np.ndarray], np.ndarray], seeds: list[int], desc: str) -> float:
    returns = [run_episode(env, act, seed).episode_return for seed in tqdm(seeds, desc=desc, leave=False)]
    return float(np.mean(returns))


def dataset_features(observation_dim: int, action_dim: int) -> dict:
    return {
        "observation.state": {"dtype": "float32", "shape": (observation_dim,), "names": None},
        "action": {"dtype": "float32", "shape": (action_dim,), "names": None},
        "next.reward": {"dtype": "float32", "shape": (1,), "names": None},
        "next.done": {"dtype": "bool", "shape": (1,), "names": None},
        "next.terminated": {"dtype": "bool", "shape": (1,), "names": None},
        "next.truncated": {"dtype": "bool", "shape": (1,), "names": None},
    }


def default_repo_id(spec: TaskSpec, episodes: int) -> str:
    return f"local/swarmbc-{spec.env_id.lower()}-{episodes}ep"


def _check_target(root: Path, overwrite: bool) -> None:
    if root.exists() and (root.is_file() or any(root.iterdir())):
        if not overwrite:
            raise FileExistsError(
                f"{root} already exists and is not empty. Pass --overwrite to replace it, or choose another --root."
            )


def record(
    env: str,
    root: str | Path,
    repo_id: str | None = None,
    expert: str | None = None,
    episodes: int = 8,
    seed: int = 0,
    experts_dir: str | Path | None = None,
    max_episode_steps: int | None = None,
    reference_episodes: int = 10,
    overwrite: bool = False,
    push_to_hub: bool = False,
    private: bool = False,
):
    """Records `episodes` expert episodes into a LeRobotDataset at `root` and returns it (see the module docstring).

    The dataset is written to a temporary folder beside `root` and moved there only when complete, so an
    interrupted or failed run leaves `root` as it was.
    """
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    if episodes < 1:
        raise ValueError(f"--episodes must be at least 1. Got {episodes}.")
    spec = resolve_task(env)
    expert = expert or spec.default_expert
    if expert is None:
        raise ValueError(f"{spec.env_id} has no default expert; name one with --expert (folder or Hub repo id).")
    root = Path(root).expanduser().resolve()
    _check_target(root, overwrite)
    repo_id = repo_id or default_repo_id(spec, episodes)

    gym_env = make_env(spec, max_episode_steps=max_episode_steps)
    policy = load_expert(expert, gym_env, experts_dir=experts_dir, pad_observation=spec.pad_expert_observation)
    horizon = gym_env.spec.max_episode_steps
    fps = round(1.0 / gym_env.unwrapped.dt)
    observation_dim = int(np.prod(gym_env.observation_space.shape))
    action_dim = int(np.prod(gym_env.action_space.shape))

    root.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{root.name}.partial-", dir=root.parent))
    try:
        dataset = LeRobotDataset.create(
            repo_id=repo_id,
            fps=fps,
            features=dataset_features(observation_dim, action_dim),
            root=staging / "dataset",
            robot_type=spec.env_id.split("-")[0].lower(),
            use_videos=False,
        )
        seeds = [seed + i for i in range(episodes)]
        recorded = []
        try:
            for episode_seed in tqdm(seeds, desc=f"Recording {spec.env_id} demos from {expert}"):
                episode = run_episode(gym_env, policy, episode_seed)
                n_steps = len(episode.rewards)
                for t in range(n_steps):
                    last = t == n_steps - 1
                    dataset.add_frame(
                        {
                            "observation.state": episode.observations[t],
                            "action": episode.actions[t],
                            "next.reward": episode.rewards[t : t + 1],
                            "next.done": np.array([last]),
                            "next.terminated": np.array([last and episode.terminated]),
                            "next.truncated": np.array([last and episode.truncated]),
                            "task": spec.description,
                        }
                    )
                dataset.save_episode()
                recorded.append(episode)
        finally:
            # Also on failure: LeRobot's writers flush on garbage collection, which would re-create the staging
            # folder after it is removed.
            dataset.finalize()

        info = RecordingInfo(
            env_id=spec.env_id,
            env_kwargs=dict(spec.env_kwargs),
            max_episode_steps=horizon,
            expert=expert,
            episode_seeds=seeds,
            episode_returns=[e.episode_return for e in recorded],
            reference_episodes=reference_episodes,
        )
        if reference_episodes > 0:
            info.expert_return = mean_return(
                gym_env, policy, [REFERENCE_SEED_OFFSET["expert"] + seed + i for i in range(reference_episodes)],
                "Expert reference return",
            )
            info.random_return = mean_return(
                gym_env, lambda _: gym_env.action_space.sample(),
                [REFERENCE_SEED_OFFSET["random"] + seed + i for i in range(reference_episodes)],
                "Random reference return",
            )
        info.save(staging / "dataset")
        if root.exists():
            shutil.rmtree(root) if root.is_dir() else root.unlink()
        (staging / "dataset").rename(root)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
        gym_env.close()

    dataset = LeRobotDataset(repo_id, root=root)
    frames = sum(len(e.rewards) for e in recorded)
    print(
        f"Recorded {len(recorded)} episodes ({frames} frames, {fps} fps) of {spec.env_id} from {expert} into {root}: "
        f"mean return {np.mean(info.episode_returns):.1f}"
        + (
            f" (expert reference {info.expert_return:.1f}, random {info.random_return:.1f})"
            if info.expert_return is not None
            else ""
        )
    )
    if push_to_hub:
        dataset.push_to_hub(
            tags=["swarmbc", "mujoco", spec.env_id, "expert-demonstrations"],
            license="apache-2.0",
            private=private,
            dataset_description=_dataset_description(info, frames),
        )
    return dataset


def _dataset_description(info: RecordingInfo, frames: int) -> str:
    returns = ", ".join(f"{r:.1f}" for r in info.episode_returns)
    lines = [
        f"Expert demonstrations in the MuJoCo env `{info.env_id}`"
        + (f" with `{info.env_kwargs}`" if info.env_kwargs else "")
        + f", recorded with [lerobot_policy_swarmbc](https://pypi.org/project/lerobot_policy_swarmbc/) "
        "for Swarm Behavior Cloning.",
        "",
        f"- **Expert:** `{info.expert}` (Stable-Baselines3, deterministic actions)",
        f"- **Episodes:** {len(info.episode_returns)} ({frames} frames), horizon {info.max_episode_steps}, "
        f"reset seeds {info.episode_seeds}",
        f"- **Episode returns:** {returns}",
    ]
    if info.expert_return is not None:
        lines.append(
            f"- **Reference returns** ({info.reference_episodes} episodes each, own seeds): expert "
            f"{info.expert_return:.1f}, uniform-random policy {info.random_return:.1f}. They are stored in "
            "`meta/swarmbc.json` for the normalised return `(R - R_random) / (R_expert - R_random)`."
        )
    return "\n".join(lines)


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(prog="swarmbc-record", description=__doc__.splitlines()[0])
    parser.add_argument("--env", required=True, help="Hopper, Walker2d, HalfCheetah, Ant (or their -v5 ids)")
    parser.add_argument("--expert", help="expert folder or Hub repo id (default: the env's default expert)")
    parser.add_argument("--episodes", type=int, default=8, help="number of expert episodes to record")
    parser.add_argument("--seed", type=int, default=0, help="reset seed of the first episode (then +1 each)")
    parser.add_argument("--root", help="dataset folder (default: $HF_LEROBOT_HOME/<repo-id>)")
    parser.add_argument("--repo-id", help="dataset repo id (default: local/swarmbc-<env>-<episodes>ep)")
    parser.add_argument("--experts-dir", help=f"folder searched for '<repo id>/' before the Hub (also ${EXPERTS_DIR_ENV})")
    parser.add_argument("--max-episode-steps", type=int, help="shorter horizon than the env's default (1000)")
    parser.add_argument("--reference-episodes", type=int, default=10, help="episodes per reference return")
    parser.add_argument("--overwrite", action="store_true", help="replace a non-empty --root")
    parser.add_argument("--push-to-hub", action="store_true", help="upload the dataset to --repo-id on the Hub")
    parser.add_argument("--private", action="store_true", help="make the pushed dataset private")
    return parser.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    logging.basicConfig(level=logging.WARNING)
    args = parse_args(argv)
    from lerobot.utils.constants import HF_LEROBOT_HOME

    try:
        spec = resolve_task(args.env)
        repo_id = args.repo_id or default_repo_id(spec, args.episodes)
        record(
            env=args.env,
            root=args.root or HF_LEROBOT_HOME / repo_id,
            repo_id=repo_id,
            expert=args.expert,
            episodes=args.episodes,
            seed=args.seed,
            experts_dir=args.experts_dir,
            max_episode_steps=args.max_episode_steps,
            reference_episodes=args.reference_episodes,
            overwrite=args.overwrite,
            push_to_hub=args.push_to_hub,
            private=args.private,
        )
    except (ValueError, FileExistsError, ExpertError) as exc:
        print(f"swarmbc-record: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
