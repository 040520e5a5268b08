# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""`--env.type=mujoco`: gymnasium's MuJoCo tasks for `lerobot-eval` and `lerobot-train`'s periodic evaluation.

LeRobot 0.6 has no env config for them, and its eval loop expects dict observations, a `task` attribute and an
`is_success` entry in `info`. The env is built with the kwargs and horizon the demos were recorded with: read from the
dataset (`--env.dataset_root` / `--env.dataset_repo_id`), else the paper's defaults for the task.
"""

import os
from dataclasses import dataclass, field

import gymnasium as gym
import numpy as np
from lerobot.configs import FeatureType, PolicyFeature
from lerobot.envs.configs import EnvConfig
from lerobot.envs.utils import freeze_after_episode_end
from lerobot.utils.constants import ACTION, OBS_STATE

from .recording_info import RecordingInfo
from .tasks import TaskSpec, resolve_task

# lerobot-eval renders up to 10 episodes to video; on a machine without a display MuJoCo needs an offscreen GL.
if not os.environ.get("DISPLAY"):
    os.environ.setdefault("MUJOCO_GL", "egl")

STATE_KEY = "agent_pos"  # lerobot's preprocess_observation maps this key to observation.state


class StateObservationWrapper(gym.Wrapper):
    """Flat MuJoCo observations as `{"agent_pos": float32}`, the task string as attributes, `is_success` = False.

    These tasks have no success condition; without the explicit False, lerobot-eval would count every episode as a
    success (it reads a missing `is_success` as a non-empty default list).
    """

    def __init__(self, env: gym.Env, task_description: str):
        super().__init__(env)
        self.rendering = env.render_mode == "rgb_array"
        self.observation_space = gym.spaces.Dict(
            {STATE_KEY: gym.spaces.Box(-np.inf, np.inf, env.observation_space.shape, np.float32)}
        )
        self.task = self.task_description = task_description

    def reset(self, **kwargs):
        observation, info = self.env.reset(**kwargs)
        return {STATE_KEY: observation.astype(np.float32)}, info

    def step(self, action):
        observation, reward, terminated, truncated, info = self.env.step(action)
        info["is_success"] = False
        return {STATE_KEY: observation.astype(np.float32)}, reward, terminated, truncated, info

    def render(self):
        """The MuJoCo frame, or with rendering off (`--env.render=false`) a black placeholder: lerobot-eval always
        writes videos of its first episodes, and rendering costs more than simulating these tasks."""
        if self.rendering:
            return self.env.render()
        return np.zeros((16, 16, 3), dtype=np.uint8)


@EnvConfig.register_subclass("mujoco")
@dataclass
class MujocoEnvConfig(EnvConfig):
    """A gymnasium MuJoCo task (Hopper-v5, Walker2d-v5, HalfCheetah-v5, Ant-v5 or another registered id).

    Args:
        task: gymnasium id or short name ("Hopper").
        dataset_root: a dataset recorded by `swarmbc-record`; its env kwargs and horizon are used.
        dataset_repo_id: the same, from the Hub (or the dataset's repo id alongside `dataset_root`).
        episode_length: horizon; default the dataset's, else the env's own (1000 for these tasks).
        env_kwargs: extra `gymnasium.make` kwargs on top of the dataset's or the task's defaults.
        fps: set from the env's control rate (1/dt); used for videos.
        render: render the videos lerobot-eval writes (headless with MUJOCO_GL=egl, the default here without a
            display); false makes them black placeholders and evaluation several times faster.
    """

    task: str | None = "Hopper-v5"
    dataset_root: str | None = None
    dataset_repo_id: str | None = None
    episode_length: int | None = None
    env_kwargs: dict = field(default_factory=dict)
    render: bool = True
    features: dict[str, PolicyFeature] = field(default_factory=dict)
    features_map: dict[str, str] = field(default_factory=lambda: {ACTION: ACTION, STATE_KEY: OBS_STATE})

    def __post_init__(self):
        self.spec: TaskSpec = resolve_task(self.task)
        self.task = self.spec.env_id
        self.recording = RecordingInfo.for_dataset(self.dataset_repo_id, self.dataset_root)
        if self.recording is not None and self.recording.env_id != self.spec.env_id:
            raise ValueError(
                f"The dataset was recorded in {self.recording.env_id} but --env.task is {self.spec.env_id}; "
                "evaluate in the env the policy was trained for."
            )
        probe = self._make_gym_env(render=False)
        self.fps = round(1.0 / probe.unwrapped.dt)
        self.features = {
            ACTION: PolicyFeature(type=FeatureType.ACTION, shape=probe.action_space.shape),
            STATE_KEY: PolicyFeature(type=FeatureType.STATE, shape=probe.observation_space.shape),
        }
        probe.close()

    @property
    def make_kwargs(self) -> dict:
        """The `gymnasium.make` kwargs: the recording's (or the task's) kwargs, then `env_kwargs`."""
        base = self.recording.env_kwargs if self.recording is not None else self.spec.env_kwargs
        return {**base, **self.env_kwargs}

    @property
    def max_episode_steps(self) -> int | None:
        if self.episode_length is not None:
            return self.episode_length
        return self.recording.max_episode_steps if self.recording is not None else None

    @property
    def gym_kwargs(self) -> dict:
        kwargs = {**self.make_kwargs, "max_episode_steps": self.max_episode_steps}
        if self.render:
            kwargs["render_mode"] = "rgb_array"
        return kwargs

    def _make_gym_env(self, render: bool = True) -> gym.Env:
        kwargs = self.gym_kwargs
        if not render:
            kwargs.pop("render_mode", None)
        return gym.make(self.task, disable_env_checker=self.disable_env_checker, **kwargs)

    def make_wrapped_env(self) -> gym.Env:
        """One env as lerobot's eval loop wants it (dict observation, task attributes, `is_success`)."""
        return StateObservationWrapper(self._make_gym_env(render=self.render), self.spec.description)

    def create_envs(self, n_envs: int, use_async_envs: bool = False) -> dict[str, dict[int, gym.vector.VectorEnv]]:
        """`{"mujoco": {0: VectorEnv}}` of `n_envs` copies; each freezes after its episode ends, as lerobot's own
        async envs do, so that a finished env adds no reward while the others run on."""
        use_async = use_async_envs and n_envs > 1
        env_cls = gym.vector.AsyncVectorEnv if use_async else gym.vector.SyncVectorEnv
        extra = {"context": "forkserver"} if use_async else {}
        env_fns = [freeze_after_episode_end(self.make_wrapped_env) for _ in range(n_envs)]
        vector_env = env_cls(env_fns, autoreset_mode=gym.vector.AutoresetMode.SAME_STEP, **extra)
        return {self.type: {0: vector_env}}
