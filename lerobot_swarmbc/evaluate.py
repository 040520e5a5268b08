# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""`swarmbc-eval`: `lerobot-eval` plus what the paper reports, from the same rollouts.

It takes exactly `lerobot-eval`'s arguments, builds env, policy and processors with LeRobot's factories and runs
LeRobot's own rollout loop (`lerobot.scripts.lerobot_eval.eval_policy`). It asks that loop for the episodes'
observations, feeds them to every member (`member_actions`) and adds, next to lerobot's `eval_info.json`:

- `swarmbc_eval_info.json`: per-episode return and normalised return `(R - R_random) / (R_expert - R_random)` from the
  dataset's reference returns, and the mean action difference (Definition 3.1) at every timestep, in the env's
  action units, averaged over the episodes;
- `action_difference.png`: that difference over the episode's timesteps (the paper's Fig. 4).
"""

import dataclasses
import json
import shlex
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from lerobot.configs import parser
from lerobot.configs.eval import EvalPipelineConfig

from .metrics import mean_action_difference
from .recording_info import normalized_return

SWARMBC_EVAL_INFO = "swarmbc_eval_info.json"
ACTION_DIFFERENCE_PLOT = "action_difference.png"


@dataclass
class EvaluationResult:
    """What `swarmbc_eval_info.json` holds. `action_difference_per_step[t]` averages the episodes that reach t."""

    task: str
    episode_returns: list[float]
    episode_lengths: list[int]
    episode_seeds: list[int | None]
    episode_action_differences: list[list[float]]
    expert_return: float | None = None
    random_return: float | None = None
    command: str = ""

    @property
    def action_difference_per_step(self) -> np.ndarray:
        longest = max(self.episode_lengths)
        padded = np.full((len(self.episode_lengths), longest), np.nan)
        for i, curve in enumerate(self.episode_action_differences):
            padded[i, : len(curve)] = curve
        return np.nanmean(padded, axis=0)

    @property
    def normalized_returns(self) -> list[float | None]:
        return [normalized_return(r, self.expert_return, self.random_return) for r in self.episode_returns]

    def summary(self) -> dict:
        """The aggregate numbers people compare (also what the model card shows)."""
        returns = np.asarray(self.episode_returns)
        normalized = self.normalized_returns
        return {
            "task": self.task,
            "n_episodes": len(returns),
            "avg_sum_reward": float(returns.mean()),
            "std_sum_reward": float(returns.std()),
            "normalized_return": None if normalized[0] is None else float(np.mean(normalized)),
            "expert_return": self.expert_return,
            "random_return": self.random_return,
            "mean_action_difference": float(np.mean([np.mean(c) for c in self.episode_action_differences])),
            "avg_episode_length": float(np.mean(self.episode_lengths)),
            "command": self.command,
        }

    def to_json(self) -> dict:
        return {
            "aggregated": self.summary(),
            "per_episode": [
                {
                    "episode_ix": i,
                    "seed": seed,
                    "sum_reward": ret,
                    "normalized_return": norm,
                    "length": length,
                    "mean_action_difference": float(np.mean(curve)),
                }
                for i, (seed, ret, norm, length, curve) in enumerate(
                    zip(
                        self.episode_seeds,
                        self.episode_returns,
                        self.normalized_returns,
                        self.episode_lengths,
                        self.episode_action_differences,
                        strict=True,
                    )
                )
            ],
            "action_difference_per_step": self.action_difference_per_step.tolist(),
        }

    def save(self, output_dir: str | Path) -> None:
        """Writes the JSON and the per-timestep plot into `output_dir`."""
        from .plots import plot_action_difference

        output_dir = Path(output_dir)
        output_dir.mkdir(parents=True, exist_ok=True)
        (output_dir / SWARMBC_EVAL_INFO).write_text(json.dumps(self.to_json(), indent=2) + "\n")
        summary = self.summary()
        title = f"{self.task}: return {summary['avg_sum_reward']:.0f}"
        if summary["normalized_return"] is not None:
            title += f" (normalised {summary['normalized_return']:.2f})"
        plot_action_difference(
            {"SwarmBC policy": self.action_difference_per_step}, output_dir / ACTION_DIFFERENCE_PLOT, title
        )


@torch.no_grad()
def member_actions_in_env_units(policy, preprocessor, postprocessor, states: torch.Tensor) -> torch.Tensor:
    """Every member's action for raw states [T, D], unnormalised to the env's action units: [T, N, A]."""
    from lerobot.utils.constants import OBS_STATE

    batch = preprocessor({OBS_STATE: states, "task": [""] * len(states)})
    actions = policy.member_actions(batch)  # [T, N, A], normalised
    n_steps, n_members, action_dim = actions.shape
    unnormalised = postprocessor(actions.reshape(n_steps * n_members, action_dim))
    return unnormalised.reshape(n_steps, n_members, action_dim)


def evaluate(
    policy,
    preprocessor,
    postprocessor,
    env_cfg,
    n_episodes: int,
    batch_size: int,
    seed: int | None = 1000,
    use_async_envs: bool = False,
    max_episodes_rendered: int = 0,
    videos_dir: Path | None = None,
    command: str = "",
) -> tuple[EvaluationResult, dict]:
    """Runs LeRobot's rollout loop on `env_cfg` and returns (SwarmBC metrics, lerobot's own eval info)."""
    from lerobot.envs.factory import make_env_pre_post_processors
    from lerobot.envs.utils import close_envs
    from lerobot.scripts.lerobot_eval import eval_policy
    from lerobot.utils.constants import OBS_STATE

    envs = env_cfg.create_envs(n_envs=min(batch_size, n_episodes), use_async_envs=use_async_envs)
    vector_env = envs[env_cfg.type][0]
    env_preprocessor, env_postprocessor = make_env_pre_post_processors(env_cfg=env_cfg, policy_cfg=policy.config)
    try:
        info = eval_policy(
            env=vector_env,
            policy=policy,
            env_preprocessor=env_preprocessor,
            env_postprocessor=env_postprocessor,
            preprocessor=preprocessor,
            postprocessor=postprocessor,
            n_episodes=n_episodes,
            max_episodes_rendered=max_episodes_rendered,
            videos_dir=videos_dir,
            return_episode_data=True,
            start_seed=seed,
        )
    finally:
        close_envs(envs)

    episodes = info.pop("episodes")
    curves, lengths = [], []
    for episode_ix in range(n_episodes):
        frames = episodes["episode_index"] == episode_ix
        # Each episode's frames end with the observation after its last step, at which no action was taken.
        states = episodes[OBS_STATE][frames][:-1]
        actions = member_actions_in_env_units(policy, preprocessor, postprocessor, states)
        curves.append(mean_action_difference(actions).tolist())
        lengths.append(len(states))
    recording = getattr(env_cfg, "recording", None)
    result = EvaluationResult(
        task=env_cfg.task,
        episode_returns=[ep["sum_reward"] for ep in info["per_episode"]],
        episode_lengths=lengths,
        episode_seeds=[ep["seed"] for ep in info["per_episode"]],
        episode_action_differences=curves,
        expert_return=recording.expert_return if recording else None,
        random_return=recording.random_return if recording else None,
        command=command,
    )
    return result, info


def _with_training_dataset(env_cfg, pretrained_path: Path | None):
    """The env as the policy's training data was recorded (kwargs, horizon, reference returns), unless the user
    named a dataset: read from the checkpoint's `train_config.json`. The env config loads the recording info itself
    and keeps its defaults for a dataset not recorded by swarmbc-record."""
    if env_cfg.dataset_root or env_cfg.dataset_repo_id or pretrained_path is None:
        return env_cfg
    train_config = Path(pretrained_path) / "train_config.json"
    if not train_config.is_file():
        return env_cfg
    dataset = json.loads(train_config.read_text()).get("dataset") or {}
    return dataclasses.replace(env_cfg, dataset_root=dataset.get("root"), dataset_repo_id=dataset.get("repo_id"))


def _run(cfg) -> EvaluationResult:
    from lerobot.policies.factory import make_policy, make_pre_post_processors
    from lerobot.utils.random_utils import set_seed

    if cfg.policy is None or cfg.policy.pretrained_path is None:
        raise ValueError("swarmbc-eval needs a trained policy: pass --policy.path=<checkpoint folder or Hub repo>.")
    if cfg.policy.type != "swarmbc":
        raise ValueError(
            f"swarmbc-eval reports SwarmBC's member statistics, but --policy.path is a {cfg.policy.type!r} policy; "
            "use lerobot-eval for it."
        )
    set_seed(cfg.seed)
    env_cfg = _with_training_dataset(cfg.env, cfg.policy.pretrained_path)
    policy = make_policy(cfg=cfg.policy, env_cfg=env_cfg, rename_map=cfg.rename_map)
    policy.eval()
    preprocessor, postprocessor = make_pre_post_processors(
        policy_cfg=cfg.policy,
        pretrained_path=cfg.policy.pretrained_path,
        preprocessor_overrides={"device_processor": {"device": str(policy.config.device)}},
    )
    output_dir = Path(cfg.output_dir)
    command = "swarmbc-eval " + " ".join(shlex.quote(arg) for arg in sys.argv[1:])
    result, lerobot_info = evaluate(
        policy,
        preprocessor,
        postprocessor,
        env_cfg,
        n_episodes=cfg.eval.n_episodes,
        batch_size=cfg.eval.batch_size,
        seed=cfg.seed,
        use_async_envs=cfg.eval.use_async_envs,
        max_episodes_rendered=10,
        videos_dir=output_dir / "videos",
        command=command,
    )
    output_dir.mkdir(parents=True, exist_ok=True)
    (output_dir / "eval_info.json").write_text(json.dumps(lerobot_info, indent=2) + "\n")
    result.save(output_dir)
    summary = result.summary()
    print(json.dumps({k: v for k, v in summary.items() if k != "command"}, indent=2))
    print(f"Wrote {output_dir / SWARMBC_EVAL_INFO} and {output_dir / ACTION_DIFFERENCE_PLOT}")
    return result


@parser.wrap()
def _cli(cfg: EvalPipelineConfig) -> EvaluationResult:
    return _run(cfg)


def main() -> int:
    from lerobot.utils.import_utils import register_third_party_plugins
    from lerobot.utils.utils import init_logging

    init_logging()
    register_third_party_plugins()
    try:
        _cli()
    except ValueError as exc:
        print(f"swarmbc-eval: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
