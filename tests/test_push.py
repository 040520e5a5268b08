# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""Pushing to the Hub with the real huggingface_hub client; only its HTTP transport is replaced by a fake Hub."""

import json

from lerobot_swarmbc.push import main as swarmbc_push


def test_swarmbc_push_uploads_checkpoint_card_and_evaluation(fake_hub, hopper_checkpoint, swarmbc_eval):
    eval_dir, _ = swarmbc_eval
    assert swarmbc_push([str(hopper_checkpoint), "--repo-id", "alice/swarmbc-hopper", "--eval-dir",
                         str(eval_dir)]) == 0
    files = fake_hub.files["alice/swarmbc-hopper"]
    for name in ("config.json", "model.safetensors", "train_config.json", "policy_preprocessor.json",
                 "policy_postprocessor.json", "README.md", "eval/swarmbc_eval_info.json",
                 "eval/action_difference.png"):
        assert name in files, name
    assert files["model.safetensors"] == (hopper_checkpoint / "model.safetensors").read_bytes()
    card = files["README.md"].decode()
    for tag in ("- robotics", "- lerobot", "- swarmbc"):
        assert tag in card
    assert "| Ensemble members N | 4 |" in card and "| Swarm weight tau | 0.25 |" in card
    assert "local/hopper" in card  # the training dataset
    assert "No evaluation results" not in card
    summary = json.loads((eval_dir / "swarmbc_eval_info.json").read_text())["aggregated"]
    assert f"{summary['avg_sum_reward']:.1f}" in card
    assert f"{summary['normalized_return']:.3f}" in card
    assert f"R_expert = {summary['expert_return']:.1f}" in card
    assert f"{summary['mean_action_difference']:.4f}" in card
    assert "swarmbc-eval --policy.path=" in card  # the command that produced the numbers
    assert "lerobot-eval --policy.path=alice/swarmbc-hopper" in card


def test_lerobot_train_push_path_writes_the_swarmbc_card(fake_hub, hopper_checkpoint, hopper_dataset):
    """What `lerobot-train --policy.push_to_hub=true --policy.repo_id=...` calls at the end of training."""
    from lerobot.configs.train import TrainPipelineConfig
    from lerobot.datasets.dataset_metadata import LeRobotDatasetMetadata

    from lerobot_swarmbc import SwarmBCPolicy

    cfg = TrainPipelineConfig.from_pretrained(hopper_checkpoint)
    policy = SwarmBCPolicy.from_pretrained(hopper_checkpoint)
    policy.config.repo_id = "bob/swarmbc-hopper"
    policy.push_model_to_hub(cfg, dataset_meta=LeRobotDatasetMetadata("local/hopper", root=hopper_dataset))
    files = fake_hub.files["bob/swarmbc-hopper"]
    assert {"config.json", "model.safetensors", "train_config.json", "README.md"} <= files.keys()
    card = files["README.md"].decode()
    assert "Swarm Behavior Cloning" in card and "- swarmbc" in card
    assert "Recorded in:** `Hopper-v5`" in card and "sb3/tqc-Hopper-v3" in card
    assert "| Training steps | 30 |" in card
    assert "_No evaluation results yet._" in card


def test_push_refuses_a_folder_that_is_not_a_checkpoint(tmp_path, fake_hub, capsys):
    assert swarmbc_push([str(tmp_path), "--repo-id", "alice/x"]) == 2
    assert "is not a policy checkpoint" in capsys.readouterr().err
    assert fake_hub.requests == []
