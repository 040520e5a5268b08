# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""Recording demos from real SB3 experts as LeRobotDatasets, and every way it can be asked to do the wrong thing."""

import numpy as np
import pytest

from conftest import cli, run_cli
from lerobot_swarmbc.experts import ExpertError, load_expert
from lerobot_swarmbc.recording_info import RecordingInfo
from lerobot_swarmbc.record import record
from lerobot_swarmbc.tasks import make_env, resolve_task

SHAPES = {"Hopper-v5": (11, 3, 125), "Walker2d-v5": (17, 6, 125), "HalfCheetah-v5": (17, 6, 20), "Ant-v5": (27, 8, 20)}


@pytest.mark.parametrize("env_id", list(SHAPES))
def test_records_two_short_episodes_from_the_default_expert(tmp_path, experts_dir, env_id):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    root = tmp_path / "ds"
    proc = run_cli([cli("swarmbc-record"), "--env", env_id.split("-")[0], "--episodes", "2", "--seed", "3",
                    "--root", str(root), "--repo-id", "local/ds", "--experts-dir", str(experts_dir),
                    "--max-episode-steps", "25", "--reference-episodes", "1"], cwd=tmp_path)
    assert "Recorded 2 episodes" in proc.stdout
    obs_dim, action_dim, fps = SHAPES[env_id]
    dataset = LeRobotDataset("local/ds", root=root)
    assert dataset.fps == fps
    assert dataset.num_episodes == 2
    assert dataset.features["observation.state"]["shape"] == (obs_dim,)
    assert dataset.features["action"]["shape"] == (action_dim,)
    frame = dataset[0]
    assert frame["observation.state"].dtype.is_floating_point and frame["observation.state"].shape == (obs_dim,)
    info = RecordingInfo.load(root)
    assert info.env_id == env_id and info.episode_seeds == [3, 4] and info.max_episode_steps == 25
    assert info.expert_return is not None and info.random_return is not None
    table = dataset.hf_dataset.with_format("numpy")[:]
    for episode in range(2):
        rows = table["episode_index"] == episode
        assert table["next.reward"][rows].sum() == pytest.approx(info.episode_returns[episode], rel=1e-5)
        done = table["next.done"][rows].reshape(-1)
        assert done[-1] and not done[:-1].any()
        # full-length expert episodes never fall within 25 steps: truncated by the horizon, not terminated
        assert table["next.truncated"][rows].reshape(-1)[-1]
        assert not table["next.terminated"][rows].any()


def test_episodes_are_reproducible_from_their_seeds(tmp_path, experts_dir):
    a = record("Hopper", tmp_path / "a", episodes=1, seed=7, experts_dir=experts_dir, max_episode_steps=20,
               reference_episodes=0)
    b = record("Hopper-v5", tmp_path / "b", episodes=1, seed=7, experts_dir=experts_dir, max_episode_steps=20,
               reference_episodes=0)
    table_a, table_b = (d.hf_dataset.with_format("numpy")[:] for d in (a, b))
    np.testing.assert_array_equal(table_a["action"], table_b["action"])
    np.testing.assert_array_equal(table_a["observation.state"], table_b["observation.state"])


EXPERT_SCORES = {"Hopper-v5": 3062, "Walker2d-v5": 3961, "HalfCheetah-v5": 9276, "Ant-v5": 5135}


@pytest.mark.slow
@pytest.mark.parametrize("env_id", list(EXPERT_SCORES))
def test_full_expert_episodes_score_as_measured(experts_dir, env_id):
    """DEVELOPERS.md's 5-episode means on gymnasium 1.4 + mujoco 4.0; Hopper's expert sometimes falls, hence 15%."""
    from lerobot_swarmbc.record import run_episode

    spec = resolve_task(env_id)
    env = make_env(spec)
    expert = load_expert(spec.default_expert, env, experts_dir=experts_dir, pad_observation=spec.pad_expert_observation)
    returns = [run_episode(env, expert, seed).episode_return for seed in range(5)]
    assert np.mean(returns) == pytest.approx(EXPERT_SCORES[env_id], rel=0.15)


def _train_tiny_expert(folder):
    """A real SB3 PPO agent with VecNormalize, trained for a few steps and saved in the RL-Zoo/Hub layout."""
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import VecNormalize

    venv = VecNormalize(make_vec_env("Hopper-v5", n_envs=1, seed=0), norm_reward=False)
    model = PPO("MlpPolicy", venv, n_steps=64, batch_size=32, n_epochs=1, seed=0, device="cpu",
                policy_kwargs={"net_arch": [16]})
    model.learn(128)
    folder.mkdir(parents=True)
    model.save(folder / f"{folder.name}.zip")
    venv.save(folder / "vec_normalize.pkl")
    (folder / "config.yml").write_text("policy: MlpPolicy\nnormalize: true\n")
    return model, venv


def test_a_second_expert_source_in_hub_layout_is_fed_as_sb3_would(tmp_path, monkeypatch):
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import VecNormalize

    experts = tmp_path / "experts"
    model, _ = _train_tiny_expert(experts / "sb3" / "ppo-Hopper-v5")
    monkeypatch.setenv("SWARMBC_EXPERTS_DIR", str(experts))
    dataset = record("Hopper", tmp_path / "ds", expert="sb3/ppo-Hopper-v5", episodes=1, max_episode_steps=15,
                     reference_episodes=0)
    table = dataset.hf_dataset.with_format("numpy")[:]
    # SB3's own loading path: VecNormalize.load on a fresh vec env, then normalize_obs, then predict
    reference = VecNormalize.load(str(experts / "sb3" / "ppo-Hopper-v5" / "vec_normalize.pkl"),
                                  make_vec_env("Hopper-v5", n_envs=1))
    reference.training = False
    expected, _ = model.predict(reference.normalize_obs(table["observation.state"].astype(np.float64)),
                                deterministic=True)
    np.testing.assert_allclose(table["action"], expected, rtol=1e-5, atol=1e-6)


def test_hub_repo_ids_fall_back_to_the_hub(tmp_path, monkeypatch):
    experts = tmp_path / "hub-cache"
    _train_tiny_expert(experts / "ppo-Hopper-v5")
    calls = []

    def fake_snapshot_download(repo_id, allow_patterns=None, **kwargs):
        calls.append((repo_id, allow_patterns))
        return str(experts / "ppo-Hopper-v5")

    monkeypatch.delenv("SWARMBC_EXPERTS_DIR", raising=False)
    monkeypatch.setattr("huggingface_hub.snapshot_download", fake_snapshot_download)
    env = make_env(resolve_task("Hopper"))
    expert = load_expert("someone/ppo-Hopper-v5", env)
    assert calls[0][0] == "someone/ppo-Hopper-v5" and "*.zip" in calls[0][1]
    assert expert(np.zeros(11)).shape == (3,)


def test_missing_expert_offline_says_how_to_point_at_a_folder(tmp_path, monkeypatch):
    monkeypatch.delenv("SWARMBC_EXPERTS_DIR", raising=False)
    env = make_env(resolve_task("Hopper"))
    with pytest.raises(ExpertError, match="SWARMBC_EXPERTS_DIR"):
        load_expert("sb3/tqc-Hopper-v3", env, experts_dir=tmp_path)


def test_unknown_env_is_refused_with_the_choices(tmp_path, experts_dir):
    proc = run_cli([cli("swarmbc-record"), "--env", "Hoppr", "--root", str(tmp_path / "x"),
                    "--experts-dir", str(experts_dir)], cwd=tmp_path, expect_ok=False)
    assert proc.returncode == 2
    assert "Unknown env 'Hoppr'" in proc.stderr and "Hopper-v5" in proc.stderr
    assert not (tmp_path / "x").exists()


def test_expert_that_does_not_fit_the_env_names_the_dimensions(tmp_path, experts_dir):
    proc = run_cli([cli("swarmbc-record"), "--env", "Walker2d", "--expert", "sb3/tqc-Hopper-v3", "--root",
                    str(tmp_path / "x"), "--experts-dir", str(experts_dir)], cwd=tmp_path, expect_ok=False)
    assert proc.returncode == 2
    assert "trained on 11-dim observations but Walker2d-v5 gives 17-dim" in proc.stderr


def test_ant_expert_without_padding_is_refused(experts_dir):
    env = make_env(resolve_task("Ant"))
    with pytest.raises(ExpertError, match="111-dim observations but Ant-v5 gives 27-dim"):
        load_expert("sb3/trpo-Ant-v3", env, experts_dir=experts_dir, pad_observation=False)


def test_non_empty_target_needs_overwrite(tmp_path, experts_dir):
    root = tmp_path / "ds"
    root.mkdir()
    (root / "notes.txt").write_text("mine")
    proc = run_cli([cli("swarmbc-record"), "--env", "Hopper", "--root", str(root), "--experts-dir",
                    str(experts_dir), "--max-episode-steps", "5"], cwd=tmp_path, expect_ok=False)
    assert proc.returncode == 2 and "--overwrite" in proc.stderr
    assert (root / "notes.txt").read_text() == "mine"
    record("Hopper", root, episodes=1, experts_dir=experts_dir, max_episode_steps=5, reference_episodes=0,
           overwrite=True)
    assert not (root / "notes.txt").exists() and (root / "meta" / "info.json").is_file()


def test_interrupted_recording_leaves_nothing_behind(tmp_path, experts_dir, monkeypatch):
    import lerobot_swarmbc.record as record_module

    real_run_episode = record_module.run_episode
    calls = []

    def interrupted(env, act, seed):
        calls.append(seed)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return real_run_episode(env, act, seed)

    monkeypatch.setattr(record_module, "run_episode", interrupted)
    with pytest.raises(KeyboardInterrupt):
        record("Hopper", tmp_path / "ds", episodes=3, experts_dir=experts_dir, max_episode_steps=10)
    assert list(tmp_path.iterdir()) == []


def test_push_to_hub_uploads_the_dataset_with_its_card(tmp_path, experts_dir, fake_hub):
    record("Hopper", tmp_path / "ds", repo_id="carol/hopper-demos", episodes=1, experts_dir=experts_dir,
           max_episode_steps=10, reference_episodes=1, push_to_hub=True)
    files = fake_hub.files["carol/hopper-demos"]
    assert "meta/info.json" in files and "meta/swarmbc.json" in files
    assert any(name.startswith("data/") and name.endswith(".parquet") for name in files)
    card = files["README.md"].decode()
    assert "Hopper-v5" in card and "sb3/tqc-Hopper-v3" in card and "Reference returns" in card
    assert "- swarmbc" in card and "- LeRobot" in card
