# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""What a demo dataset was recorded with (env, expert, reference returns), kept beside LeRobot's own metadata.

LeRobot's `meta/info.json` has no place for it, so it lives in `meta/swarmbc.json`, which `push_to_hub` uploads with
the rest of `meta/`. Evaluation reads the reference returns from here to scale returns without rolling out the expert
again, and the env config reads the env kwargs and horizon so that evaluation runs the env the data came from.
"""

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

RECORDING_INFO_PATH = "meta/swarmbc.json"


@dataclass
class RecordingInfo:
    """How a dataset was recorded. Returns are undiscounted episode returns of the full-length env.

    Args:
        env_id: gymnasium id, e.g. "Hopper-v5".
        env_kwargs: keyword arguments given to `gymnasium.make` (e.g. Ant's `include_cfrc_ext_in_observation`).
        max_episode_steps: the horizon the demos were recorded with.
        expert: where the expert came from (Hub repo id or folder).
        episode_seeds: the reset seed of each recorded episode.
        episode_returns: the return of each recorded episode.
        expert_return: mean return of the expert over `reference_episodes` episodes of its own seeds.
        random_return: mean return of a uniform-random policy over `reference_episodes` episodes.
        reference_episodes: how many episodes each reference return averages.
    """

    env_id: str
    env_kwargs: dict = field(default_factory=dict)
    max_episode_steps: int = 1000
    expert: str = ""
    episode_seeds: list[int] = field(default_factory=list)
    episode_returns: list[float] = field(default_factory=list)
    expert_return: float | None = None
    random_return: float | None = None
    reference_episodes: int = 0

    def normalized_return(self, episode_return: float) -> float | None:
        """The paper's `(R - R_random) / (R_expert - R_random)`: 0 is random, 1 is the expert; None if unknown."""
        return normalized_return(episode_return, self.expert_return, self.random_return)

    def save(self, dataset_root: str | Path) -> None:
        path = Path(dataset_root) / RECORDING_INFO_PATH
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(asdict(self), indent=2) + "\n")

    @classmethod
    def load(cls, dataset_root: str | Path) -> "RecordingInfo | None":
        path = Path(dataset_root) / RECORDING_INFO_PATH
        if not path.is_file():
            return None
        return cls(**json.loads(path.read_text()))

    @classmethod
    def for_dataset(cls, repo_id: str | None, root: str | Path | None = None) -> "RecordingInfo | None":
        """From a local dataset root, else from the dataset's Hub repo; None for datasets not recorded here."""
        if root is not None and (info := cls.load(root)) is not None:
            return info
        if not repo_id:
            return None
        from huggingface_hub import hf_hub_download
        from huggingface_hub.errors import EntryNotFoundError, LocalEntryNotFoundError, RepositoryNotFoundError

        try:
            path = hf_hub_download(repo_id, RECORDING_INFO_PATH, repo_type="dataset")
        except (EntryNotFoundError, LocalEntryNotFoundError, RepositoryNotFoundError, OSError):
            return None
        return cls(**json.loads(Path(path).read_text()))


def normalized_return(episode_return: float, expert_return: float | None, random_return: float | None) -> float | None:
    """`(R - R_random) / (R_expert - R_random)`, None when a reference is missing or the two coincide."""
    if expert_return is None or random_return is None or expert_return == random_return:
        return None
    return (episode_return - random_return) / (expert_return - random_return)
