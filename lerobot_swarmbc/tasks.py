# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""The MuJoCo tasks of the paper: gymnasium ids, the kwargs that give the paper's observations, default experts."""

from dataclasses import dataclass, field

import gymnasium as gym


@dataclass(frozen=True)
class TaskSpec:
    """One environment as recorded and evaluated here.

    Args:
        env_id: gymnasium id.
        default_expert: Hub repo id (RL-Zoo layout) of the expert that records demos by default.
        env_kwargs: kwargs for `gymnasium.make`, the same when recording and when evaluating.
        pad_expert_observation: the default expert saw a longer observation than `env_kwargs` give; pad with zeros.
        description: the dataset's task string.
    """

    env_id: str
    default_expert: str | None = None
    env_kwargs: dict = field(default_factory=dict)
    pad_expert_observation: bool = False
    description: str = ""


PAPER_TASKS = {
    spec.env_id: spec
    for spec in (
        TaskSpec("Hopper-v5", "sb3/tqc-Hopper-v3", description="Hop forward as fast as possible."),
        TaskSpec("Walker2d-v5", "sb3/sac-Walker2d-v3", description="Walk forward as fast as possible."),
        TaskSpec("HalfCheetah-v5", "sb3/sac-HalfCheetah-v3", description="Run forward as fast as possible."),
        # The paper's Ant has a 27-dim observation (no contact forces); the v3 expert saw 111 values, 84 of them
        # contact forces, which it is fed as zeros.
        TaskSpec(
            "Ant-v5",
            "sb3/trpo-Ant-v3",
            env_kwargs={"include_cfrc_ext_in_observation": False},
            pad_expert_observation=True,
            description="Walk forward as fast as possible.",
        ),
    )
}


def resolve_task(name: str) -> TaskSpec:
    """"Hopper", "hopper" and "Hopper-v5" name the same task; any other registered gymnasium id gets a bare spec
    (no default expert)."""
    by_short_name = {spec.env_id.split("-")[0].lower(): spec for spec in PAPER_TASKS.values()}
    if name in PAPER_TASKS:
        return PAPER_TASKS[name]
    if name.lower() in by_short_name:
        return by_short_name[name.lower()]
    if name in gym.registry:
        return TaskSpec(name, description=f"{name} from demonstrations.")
    raise ValueError(
        f"Unknown env {name!r}. Use one of the paper's tasks {sorted(PAPER_TASKS)} (or their short names "
        f"{sorted(n.split('-')[0] for n in PAPER_TASKS)}), or any registered gymnasium id such as 'InvertedPendulum-v5'."
    )


def make_env(spec: TaskSpec, max_episode_steps: int | None = None, **kwargs) -> gym.Env:
    """`gymnasium.make` with the task's kwargs; `max_episode_steps` shortens (or lengthens) the TimeLimit."""
    return gym.make(spec.env_id, max_episode_steps=max_episode_steps, **spec.env_kwargs, **kwargs)
