# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""Evaluation in MuJoCo through the real `lerobot-eval` / `swarmbc-eval`, checked against an independent rollout."""

import itertools
import json
import re

import numpy as np
import pytest
import torch

from conftest import cli, run_cli
from lerobot_swarmbc.envs import MujocoEnvConfig
from lerobot_swarmbc.evaluate import EvaluationResult
from lerobot_swarmbc.recording_info import RecordingInfo, normalized_return

EVAL_FLAGS = ["--env.type=mujoco", "--eval.n_episodes=2", "--eval.batch_size=2", "--eval.use_async_envs=false",
              "--policy.device=cpu", "--seed=100"]


def test_lerobot_eval_runs_the_plugin_env_headless(tmp_path, hopper_checkpoint, hopper_dataset, swarmbc_eval):
    out = tmp_path / "lerobot"
    run_cli([cli("lerobot-eval"), f"--policy.path={hopper_checkpoint}", "--env.task=Hopper-v5",
             f"--env.dataset_root={hopper_dataset}", *EVAL_FLAGS, f"--output_dir={out}"], cwd=tmp_path)
    info = json.loads((out / "eval_info.json").read_text())
    overall = info["overall"]
    assert overall["n_episodes"] == 2
    assert overall["pc_success"] == 0.0  # no fake 100 %: these tasks have no success
    assert len(list((out / "videos").rglob("*.mp4"))) == 2
    # swarmbc-eval runs the same loop on the same seeds: the same returns
    ours = json.loads((swarmbc_eval[0] / "swarmbc_eval_info.json").read_text())
    np.testing.assert_allclose(info["per_task"][0]["metrics"]["sum_rewards"],
                               [ep["sum_reward"] for ep in ours["per_episode"]])


@torch.no_grad()
def _independent_rollout(checkpoint, dataset_root, seed):
    """Re-runs one episode by hand (gymnasium + safetensors stats) and brute-forces Definition 3.1 per step."""
    import gymnasium as gym
    from safetensors.torch import load_file

    from lerobot_swarmbc import SwarmBCPolicy

    policy = SwarmBCPolicy.from_pretrained(checkpoint)
    stats = load_file(checkpoint / "policy_preprocessor_step_3_normalizer_processor.safetensors")
    info = RecordingInfo.load(dataset_root)
    env = gym.make(info.env_id, max_episode_steps=info.max_episode_steps, **info.env_kwargs)
    obs, _ = env.reset(seed=seed)
    total, curve = 0.0, []
    while True:
        state = (torch.tensor(obs, dtype=torch.float32) - stats["observation.state.mean"]) / (
            stats["observation.state.std"] + 1e-8)
        normalised = policy.member_actions({"observation.state": state[None]})[0]
        actions = normalised * (stats["action.std"] + 1e-8) + stats["action.mean"]
        pairs = [torch.linalg.norm(actions[i] - actions[j]).item()
                 for i, j in itertools.combinations(range(len(actions)), 2)]
        curve.append(float(np.mean(pairs)))
        obs, reward, terminated, truncated, _ = env.step(actions.mean(0).numpy())
        total += reward
        if terminated or truncated:
            return total, curve


def test_swarmbc_eval_reports_what_an_independent_rollout_computes(swarmbc_eval, hopper_checkpoint, hopper_dataset):
    out, proc = swarmbc_eval
    report = json.loads((out / "swarmbc_eval_info.json").read_text())
    assert (out / "eval_info.json").is_file() and (out / "action_difference.png").stat().st_size > 1000
    info = RecordingInfo.load(hopper_dataset)  # found through the checkpoint's train_config.json
    agg = report["aggregated"]
    assert (agg["expert_return"], agg["random_return"]) == (info.expert_return, info.random_return)
    for episode in report["per_episode"]:
        ret, curve = _independent_rollout(hopper_checkpoint, hopper_dataset, episode["seed"])
        assert episode["sum_reward"] == pytest.approx(ret, rel=1e-4)
        assert episode["length"] == len(curve) <= 60  # the dataset's horizon, not the env's 1000
        assert episode["normalized_return"] == pytest.approx(
            (ret - info.random_return) / (info.expert_return - info.random_return), rel=1e-4)
        assert episode["mean_action_difference"] == pytest.approx(np.mean(curve), rel=1e-3)
    lengths = [ep["length"] for ep in report["per_episode"]]
    assert len(report["action_difference_per_step"]) == max(lengths)
    assert "normalized_return" in proc.stdout


def test_normalised_return_arithmetic():
    assert normalized_return(55.0, expert_return=100.0, random_return=10.0) == pytest.approx(0.5)
    assert normalized_return(10.0, 100.0, 10.0) == 0.0 and normalized_return(100.0, 100.0, 10.0) == 1.0
    assert normalized_return(-80.0, 100.0, 10.0) == pytest.approx(-1.0)
    assert normalized_return(5.0, None, 10.0) is None and normalized_return(5.0, 3.0, 3.0) is None
    result = EvaluationResult("Hopper-v5", episode_returns=[30.0, 50.0], episode_lengths=[2, 3],
                              episode_seeds=[0, 1], episode_action_differences=[[1.0, 3.0], [2.0, 2.0, 5.0]],
                              expert_return=90.0, random_return=10.0)
    summary = result.summary()
    assert summary["normalized_return"] == pytest.approx(((30 - 10) / 80 + (50 - 10) / 80) / 2)
    assert summary["mean_action_difference"] == pytest.approx((2.0 + 3.0) / 2)
    np.testing.assert_allclose(result.action_difference_per_step, [1.5, 2.5, 5.0])


def test_env_config_gives_the_papers_observations():
    ant = MujocoEnvConfig(task="Ant")
    assert ant.task == "Ant-v5" and ant.features["agent_pos"].shape == (27,) and ant.fps == 20
    assert MujocoEnvConfig(task="Walker2d-v5").features["action"].shape == (6,)


def test_unknown_task_is_a_clear_error(tmp_path, hopper_checkpoint):
    proc = run_cli([cli("lerobot-eval"), f"--policy.path={hopper_checkpoint}", "--env.task=Hopper-v9", *EVAL_FLAGS,
                    f"--output_dir={tmp_path / 'out'}"], cwd=tmp_path, expect_ok=False)
    assert proc.returncode != 0
    assert "Unknown env 'Hopper-v9'" in proc.stdout + proc.stderr


def test_policy_env_dimension_mismatch_is_a_clear_error(tmp_path, hopper_checkpoint):
    proc = run_cli([cli("swarmbc-eval"), f"--policy.path={hopper_checkpoint}", "--env.task=Walker2d-v5",
                    *EVAL_FLAGS, f"--output_dir={tmp_path / 'out'}"], cwd=tmp_path, expect_ok=False)
    assert proc.returncode != 0
    assert "was recorded in Hopper-v5 but --env.task is Walker2d-v5" in proc.stdout + proc.stderr
    proc = run_cli([cli("lerobot-eval"), f"--policy.path={hopper_checkpoint}", "--env.task=Walker2d-v5",
                    *EVAL_FLAGS, f"--output_dir={tmp_path / 'out2'}"], cwd=tmp_path, expect_ok=False)
    assert proc.returncode != 0
    assert "its actions have 3 dimensions but the env's have 6" in proc.stdout + proc.stderr


def test_lerobot_train_evaluates_in_the_plugin_env_while_training(tmp_path, hopper_dataset):
    out = tmp_path / "train"
    proc = run_cli([cli("lerobot-train"), "--policy.type=swarmbc", "--policy.push_to_hub=false",
                    "--policy.device=cpu", "--dataset.repo_id=local/hopper", f"--dataset.root={hopper_dataset}",
                    "--env.type=mujoco", "--env.task=Hopper-v5", f"--env.dataset_root={hopper_dataset}",
                    "--env.render=false", "--env_eval_freq=10", "--eval.n_episodes=1", "--eval.batch_size=1",
                    "--steps=10", "--batch_size=16", "--num_workers=0", "--save_freq=10", "--log_freq=5",
                    "--wandb.enable=false", f"--output_dir={out}"], cwd=tmp_path)
    logs = proc.stdout + proc.stderr
    assert "Eval policy at step 10" in logs
    overall = re.search(r"Suite overall aggregated: (\{.*\})", logs)
    assert overall, logs[-3000:]
    assert "'n_episodes': 1" in overall.group(1) and "'pc_success': 0.0" in overall.group(1)
    assert re.search(r"'avg_sum_reward': [-0-9.]+", overall.group(1))


@pytest.mark.parametrize(("task", "obs_dim", "action_dim"),
                         [("Hopper-v5", 11, 3), ("Walker2d-v5", 17, 6), ("HalfCheetah-v5", 17, 6), ("Ant-v5", 27, 8)])
def test_vectorised_envs_speak_lerobots_observation_format(task, obs_dim, action_dim):
    from lerobot.envs.utils import preprocess_observation

    env_cfg = MujocoEnvConfig(task=task, episode_length=5, render=False)
    vector_env = env_cfg.create_envs(n_envs=2)["mujoco"][0]
    observation, _ = vector_env.reset(seed=[1, 2])
    assert preprocess_observation(observation)["observation.state"].shape == (2, obs_dim)
    assert list(vector_env.call("task")) == [env_cfg.spec.description] * 2
    for _ in range(5):
        observation, reward, terminated, truncated, info = vector_env.step(np.zeros((2, action_dim), np.float32))
    assert truncated.all() and not info["is_success"].any()
    assert vector_env.call("_max_episode_steps")[0] == 5
    vector_env.close()


def test_lerobot_eval_default_async_envs(tmp_path, hopper_checkpoint, hopper_dataset):
    """lerobot-eval's default: AsyncVectorEnv workers started with forkserver, which pickle the env config."""
    out = tmp_path / "async"
    run_cli([cli("lerobot-eval"), f"--policy.path={hopper_checkpoint}", "--env.type=mujoco", "--env.task=Hopper-v5",
             f"--env.dataset_root={hopper_dataset}", "--env.render=false", "--eval.n_episodes=2",
             "--eval.batch_size=2", "--policy.device=cpu", f"--output_dir={out}"], cwd=tmp_path)
    overall = json.loads((out / "eval_info.json").read_text())["overall"]
    assert overall["n_episodes"] == 2 and overall["pc_success"] == 0.0
