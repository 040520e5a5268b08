# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""The one loader of Stable-Baselines3 experts in the RL-Zoo layout, for every part of the project.

An expert is a folder (or the Hub repo `sb3/<algo>-<env>` it mirrors) with `<algo>-<env>.zip`, optionally
`vec_normalize.pkl` and `config.yml`. The RL-Zoo agents were pickled with the old `gym` package and trained on v3
MuJoCo envs; this module reads them into gymnasium and feeds them v5 observations exactly as they saw them in training:
VecNormalize statistics applied by SB3's own `normalize_obs`, and zero padding where the expert saw more than the env
gives (Ant-v5 without contact forces: 27 values, then the 84 contact-force entries the expert saw, as zeros).
"""

import base64
import io
import json
import os
import pickle
import zipfile
from dataclasses import dataclass
from pathlib import Path

import gymnasium as gym
import numpy as np

EXPERTS_DIR_ENV = "SWARMBC_EXPERTS_DIR"
EXPERT_FILE_PATTERNS = ["*.zip", "vec_normalize.pkl", "config.yml", "env_kwargs.yml"]


class ExpertError(ValueError):
    """An expert that cannot be found or does not fit the env; the message says what to do."""


class _GymToGymnasiumUnpickler(pickle.Unpickler):
    """Reads pickles of the old `gym` package (spaces, VecNormalize) as their gymnasium counterparts."""

    def find_class(self, module, name):
        if module == "gym" or module.startswith("gym."):
            module = "gymnasium" + module[len("gym") :]
        return super().find_class(module, name)


def _unpickle_gym(data: bytes):
    return _GymToGymnasiumUnpickler(io.BytesIO(data)).load()


def _algorithms() -> dict:
    from sb3_contrib import TQC, TRPO
    from stable_baselines3 import PPO, SAC, TD3

    return {"sac": SAC, "td3": TD3, "ppo": PPO, "tqc": TQC, "trpo": TRPO}


def resolve_expert_dir(expert: str, experts_dir: str | Path | None = None) -> Path:
    """A local folder as is; a Hub repo id (`sb3/tqc-Hopper-v3`) from `experts_dir`, then `$SWARMBC_EXPERTS_DIR`
    (`<dir>/sb3/tqc-Hopper-v3/`), then the Hub."""
    local = Path(expert).expanduser()
    if local.is_dir():
        return local
    if expert.count("/") != 1:
        raise ExpertError(
            f"Expert {expert!r} is neither a folder nor a Hub repo id like 'sb3/tqc-Hopper-v3'. Pass a folder holding "
            "'<algo>-<env>.zip' (and 'vec_normalize.pkl' if the agent normalised observations) or a repo id."
        )
    searched = []
    for root in (experts_dir, os.environ.get(EXPERTS_DIR_ENV)):
        if root:
            candidate = Path(root).expanduser() / expert
            if candidate.is_dir():
                return candidate
            searched.append(str(candidate))
    from huggingface_hub import snapshot_download

    try:
        return Path(snapshot_download(expert, allow_patterns=EXPERT_FILE_PATTERNS))
    except Exception as exc:  # offline, missing repo, no permission: all end the same way for the user
        where = f" (looked in {', '.join(searched)})" if searched else ""
        raise ExpertError(
            f"Could not get expert {expert!r} from the Hub: {exc.__class__.__name__}: {exc}. Without Hub access, point "
            f"--experts-dir or ${EXPERTS_DIR_ENV} at a folder holding '{expert}/'{where}."
        ) from exc


def _find_zip(folder: Path) -> Path:
    named = folder / f"{folder.name}.zip"
    if named.is_file():
        return named
    zips = sorted(folder.glob("*.zip"))
    if len(zips) != 1:
        raise ExpertError(
            f"Expected exactly one '<algo>-<env>.zip' in expert folder {folder}, found {[z.name for z in zips]}."
        )
    return zips[0]


def _saved_spaces(zip_path: Path) -> dict:
    """The observation and action spaces the expert was saved with, read from the zip's `data` as gymnasium spaces."""
    with zipfile.ZipFile(zip_path) as archive:
        data = json.loads(archive.read("data"))
    return {
        key: _unpickle_gym(base64.b64decode(data[key][":serialized:"])) for key in ("observation_space", "action_space")
    }


@dataclass
class Expert:
    """A deterministic SB3 policy that takes the env's observations and returns env actions.

    Args:
        model: the SB3 algorithm instance.
        vec_normalize: the VecNormalize wrapper the agent was trained with, or None.
        env_observation_dim: the size of the env's observations; the expert's own may be larger (zero padded).
        source: where it was loaded from, for messages and dataset metadata.
    """

    model: object
    vec_normalize: object | None
    env_observation_dim: int
    source: str

    @property
    def expert_observation_dim(self) -> int:
        return int(np.prod(self.model.observation_space.shape))

    def adapt_observation(self, observation: np.ndarray) -> np.ndarray:
        """Env observation(s) [..., D_env] -> what the expert was trained on [..., D_expert]."""
        observation = np.asarray(observation, dtype=np.float64)
        missing = self.expert_observation_dim - observation.shape[-1]
        if missing > 0:
            observation = np.concatenate([observation, np.zeros((*observation.shape[:-1], missing))], axis=-1)
        if self.vec_normalize is not None:
            observation = self.vec_normalize.normalize_obs(observation)
        return observation

    def __call__(self, observation: np.ndarray) -> np.ndarray:
        action, _ = self.model.predict(self.adapt_observation(observation), deterministic=True)
        return action


def load_expert(
    expert: str, env: gym.Env, experts_dir: str | Path | None = None, pad_observation: bool = False
) -> Expert:
    """Loads `expert` (folder or Hub repo id) for `env`, checking that its spaces fit.

    Args:
        expert: folder in the RL-Zoo layout or Hub repo id such as "sb3/tqc-Hopper-v3".
        env: the env the expert will act in (only its spaces are read).
        experts_dir: a folder searched for Hub repo ids before the Hub (also `$SWARMBC_EXPERTS_DIR`).
        pad_observation: allow an expert trained on longer observations, fed the env's values followed by zeros.
    """
    folder = resolve_expert_dir(expert, experts_dir)
    zip_path = _find_zip(folder)
    algo = zip_path.stem.split("-")[0].lower()
    algorithms = _algorithms()
    if algo not in algorithms:
        raise ExpertError(
            f"Unknown algorithm {algo!r} in expert file {zip_path.name}; expected '<algo>-<env>.zip' with algo one of "
            f"{sorted(algorithms)}."
        )
    spaces = _saved_spaces(zip_path)
    expert_obs_dim = int(np.prod(spaces["observation_space"].shape))
    env_obs_dim = int(np.prod(env.observation_space.shape))
    env_id = env.spec.id if env.spec else "the env"
    if expert_obs_dim < env_obs_dim or (expert_obs_dim > env_obs_dim and not pad_observation):
        raise ExpertError(
            f"Expert {expert!r} was trained on {expert_obs_dim}-dim observations but {env_id} gives {env_obs_dim}-dim "
            "ones. Use an expert trained on this env, or an env configuration with the observation it was trained on."
        )
    if spaces["action_space"].shape != env.action_space.shape:
        raise ExpertError(
            f"Expert {expert!r} outputs {spaces['action_space'].shape[0]}-dim actions but {env_id} takes "
            f"{env.action_space.shape[0]}-dim ones. Use an expert trained on this env."
        )
    constant = lambda _: 0.0  # noqa: E731  schedules are only needed to keep training, which we never do
    model = algorithms[algo].load(
        zip_path,
        device="cpu",
        custom_objects={
            **spaces,
            "lr_schedule": constant,
            "learning_rate": 0.0,
            "clip_range": constant,
        },
    )
    vec_normalize = None
    if (folder / "vec_normalize.pkl").is_file():
        vec_normalize = _unpickle_gym((folder / "vec_normalize.pkl").read_bytes())
        vec_normalize.training = False
        vec_normalize.norm_reward = False
    return Expert(model=model, vec_normalize=vec_normalize, env_observation_dim=env_obs_dim, source=expert)
