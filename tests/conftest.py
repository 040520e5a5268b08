# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""Shared fixtures: tiny datasets made in the test session and one checkpoint trained by the real `lerobot-train`."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
os.environ.setdefault("HF_HUB_OFFLINE", "1")


def cli(name: str) -> str:
    """A console script of this venv (lerobot-train, swarmbc-record, ...)."""
    return str(BIN / name)


def run_cli(args: list[str], cwd: Path, timeout: int = 600, expect_ok: bool = True) -> subprocess.CompletedProcess:
    env = {**os.environ, "HF_HUB_OFFLINE": "1", "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
    proc = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    if expect_ok and proc.returncode != 0:
        raise AssertionError(f"{args[0]} exited {proc.returncode}\nstdout:\n{proc.stdout[-4000:]}\nstderr:\n{proc.stderr[-6000:]}")
    return proc


@pytest.fixture
def fake_hub(monkeypatch):
    """huggingface_hub talking to `FakeHub` instead of the network (offline mode lifted for it alone)."""
    import httpx
    import huggingface_hub
    from huggingface_hub.utils import _http

    from fake_hub import FakeHub

    hub = FakeHub()
    monkeypatch.setattr(huggingface_hub.constants, "HF_HUB_OFFLINE", False)
    monkeypatch.setenv("HF_TOKEN", "hf_fake_token_for_tests")
    huggingface_hub.set_client_factory(lambda: httpx.Client(transport=httpx.MockTransport(hub)))
    yield hub
    huggingface_hub.set_client_factory(_http.default_client_factory)


@pytest.fixture(scope="session")
def experts_dir() -> Path:
    """The RL-Zoo experts folder: $SWARMBC_EXPERTS_DIR, else ../shared/experts beside the repo."""
    path = Path(os.environ.get("SWARMBC_EXPERTS_DIR") or REPO.parent / "shared" / "experts")
    if not (path / "sb3").is_dir():
        pytest.fail(f"No experts folder at {path}; set SWARMBC_EXPERTS_DIR to a folder holding sb3/<algo>-<env>/.")
    return path


def make_state_dataset(root: Path, obs_dim: int = 5, action_dim: int = 2, episodes: int = 2, frames: int = 30,
                       with_action: bool = True, with_state: bool = True, with_image: bool = False, seed: int = 0):
    """A small LeRobotDataset v3 of random state -> linear-action frames, written as a user's dataset would be."""
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    rng = np.random.default_rng(seed)
    features = {}
    if with_state:
        features["observation.state"] = {"dtype": "float32", "shape": (obs_dim,), "names": None}
    if with_image:
        features["observation.image"] = {"dtype": "image", "shape": (8, 8, 3), "names": ["height", "width", "channels"]}
    if with_action:
        features["action"] = {"dtype": "float32", "shape": (action_dim,), "names": None}
    else:
        features["observation.velocity"] = {"dtype": "float32", "shape": (action_dim,), "names": None}
    dataset = LeRobotDataset.create(repo_id=f"local/{root.name}", fps=10, features=features, root=root,
                                    use_videos=False)
    weights = rng.normal(size=(obs_dim, action_dim))
    for _ in range(episodes):
        for _ in range(frames):
            state = rng.normal(size=obs_dim).astype(np.float32)
            frame = {"task": "imitate"}
            if with_state:
                frame["observation.state"] = state
            if with_image:
                frame["observation.image"] = rng.integers(0, 255, (8, 8, 3), dtype=np.uint8)
            key = "action" if with_action else "observation.velocity"
            frame[key] = np.tanh(state @ weights).astype(np.float32)
            dataset.add_frame(frame)
        dataset.save_episode()
    dataset.finalize()
    return dataset


@pytest.fixture(scope="session")
def state_dataset(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("datasets") / "tiny_state"
    make_state_dataset(root)
    return root


@pytest.fixture(scope="session")
def hopper_dataset(tmp_path_factory, experts_dir) -> Path:
    """2 Hopper-v5 demos of 60 steps from the real TQC expert, with reference returns."""
    root = tmp_path_factory.mktemp("datasets") / "hopper"
    run_cli([cli("swarmbc-record"), "--env", "Hopper", "--episodes", "2", "--root", str(root), "--repo-id",
             "local/hopper", "--experts-dir", str(experts_dir), "--max-episode-steps", "60",
             "--reference-episodes", "2"], cwd=root.parent)
    return root


@pytest.fixture(scope="session")
def hopper_checkpoint(tmp_path_factory, hopper_dataset) -> Path:
    """A SwarmBC checkpoint trained by the real `lerobot-train` on the Hopper demos."""
    out = tmp_path_factory.mktemp("train") / "hopper"
    run_cli([cli("lerobot-train"), "--policy.type=swarmbc", "--policy.push_to_hub=false", "--policy.device=cpu",
             "--dataset.repo_id=local/hopper", f"--dataset.root={hopper_dataset}", "--steps=30", "--batch_size=32",
             "--num_workers=0", "--save_freq=30", "--log_freq=10", "--wandb.enable=false", f"--output_dir={out}"],
            cwd=out.parent)
    return out / "checkpoints" / "last" / "pretrained_model"


@pytest.fixture(scope="session")
def swarmbc_eval(tmp_path_factory, hopper_checkpoint):
    out = tmp_path_factory.mktemp("eval") / "swarmbc"
    proc = run_cli([cli("swarmbc-eval"), f"--policy.path={hopper_checkpoint}", "--env.task=Hopper-v5", "--env.type=mujoco", "--eval.n_episodes=2", "--eval.batch_size=2",
                    "--eval.use_async_envs=false", "--policy.device=cpu", "--seed=100",
                    f"--output_dir={out}"], cwd=out.parent)
    return out, proc
