# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""The LeRobot policy contract: registration, shapes, save/load, processors, and refusals of bad input."""

import copy

import pytest
import torch
from lerobot.configs.types import FeatureType, PolicyFeature
from lerobot.policies.factory import get_policy_class, make_policy_config, make_pre_post_processors

from helpers import make_policy
from lerobot_swarmbc import SwarmBCConfig, SwarmBCPolicy, make_swarmbc_pre_post_processors

STATE, ACTION = "observation.state", "action"


def test_registered_under_swarmbc_with_paper_defaults():
    assert get_policy_class("swarmbc") is SwarmBCPolicy
    config = make_policy_config("swarmbc")
    assert isinstance(config, SwarmBCConfig)
    assert (config.n_members, config.tau, config.hidden_dims, config.loss_reduction) == (4, 0.25, (256, 256), "sum")


def test_select_action_is_the_member_mean_and_keeps_the_disagreement():
    policy = make_policy(n_members=3)
    batch = {STATE: torch.randn(6, 3)}
    members = policy.member_actions(batch)
    action = policy.select_action(batch)
    assert action.shape == (6, 2)
    torch.testing.assert_close(action, members.mean(dim=1))
    assert policy.last_action_difference.shape == (6,)
    assert (policy.last_action_difference > 0).all()
    chunk = policy.predict_action_chunk(batch)
    assert chunk.shape == (6, 1, 2)
    policy.reset()
    assert policy.last_action_difference is None


def test_forward_does_not_mutate_the_batch_and_logs_floats():
    policy = make_policy()
    batch = {STATE: torch.randn(4, 3), ACTION: torch.randn(4, 2), "index": torch.arange(4)}
    before = copy.deepcopy(batch)
    _, logs = policy.forward(batch)
    assert batch.keys() == before.keys()
    for key in batch:
        torch.testing.assert_close(batch[key], before[key])
    assert {"bc_loss", "swarm_loss", "mean_action_difference"} <= logs.keys()
    assert all(isinstance(v, float) for v in logs.values())


def test_batch_of_one_and_one_dimensional_action():
    policy = make_policy(obs_dim=4, action_dim=1)
    # the data loader yields a shape-(1,) feature as [B]
    loss, _ = policy.forward({STATE: torch.randn(5, 4), ACTION: torch.randn(5)})
    assert loss.ndim == 0
    assert policy.select_action({STATE: torch.randn(1, 4)}).shape == (1, 1)


def test_save_load_round_trip_gives_identical_actions(tmp_path):
    torch.manual_seed(0)
    policy = make_policy(n_members=3, tau=0.5, hidden_dims=(16, 8), loss_reduction="mean")
    policy.save_pretrained(tmp_path)
    assert (tmp_path / "model.safetensors").is_file() and (tmp_path / "config.json").is_file()
    loaded = SwarmBCPolicy.from_pretrained(tmp_path)
    assert (loaded.config.n_members, loaded.config.tau, loaded.config.loss_reduction) == (3, 0.5, "mean")
    batch = {STATE: torch.randn(9, 3)}
    torch.testing.assert_close(loaded.member_actions(batch), policy.member_actions(batch), rtol=0, atol=0)
    torch.testing.assert_close(loaded.select_action(batch), policy.select_action(batch), rtol=0, atol=0)


def test_processors_normalise_with_dataset_stats_and_round_trip(tmp_path):
    policy = make_policy()
    stats = {
        STATE: {"mean": torch.tensor([1.0, 2.0, 3.0]), "std": torch.tensor([2.0, 4.0, 0.5])},
        ACTION: {"mean": torch.tensor([-1.0, 1.0]), "std": torch.tensor([0.1, 10.0])},
    }
    pre, post = make_swarmbc_pre_post_processors(policy.config, dataset_stats=stats)
    state = torch.tensor([[3.0, 2.0, 2.5]])
    action = torch.tensor([[-0.9, 21.0]])
    out = pre({STATE: state, ACTION: action})
    torch.testing.assert_close(out[STATE], torch.tensor([[1.0, 0.0, -1.0]]), atol=1e-5, rtol=0)
    torch.testing.assert_close(out[ACTION], torch.tensor([[1.0, 2.0]]), atol=1e-5, rtol=0)
    torch.testing.assert_close(post(out[ACTION]), action, atol=1e-5, rtol=0)

    pre.save_pretrained(tmp_path)
    post.save_pretrained(tmp_path)
    # the way lerobot-eval loads them back next to a checkpoint
    pre_loaded, post_loaded = make_pre_post_processors(policy.config, pretrained_path=str(tmp_path))
    torch.testing.assert_close(pre_loaded({STATE: state, ACTION: action})[STATE], out[STATE])
    torch.testing.assert_close(post_loaded(out[ACTION]), post(out[ACTION]))


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"n_members": 0}, "n_members"),
        ({"tau": -1.0}, "tau"),
        ({"loss_reduction": "median"}, "loss_reduction"),
        ({"hidden_dims": ()}, "hidden_dims"),
        ({"activation": "softmax"}, "activation"),
        ({"optimizer_type": "sgd"}, "optimizer_type"),
    ],
)
def test_bad_config_values_are_refused_naming_the_field(kwargs, field):
    with pytest.raises(ValueError, match=field):
        SwarmBCConfig(**kwargs)


def test_image_only_features_are_refused_as_not_a_state_policy():
    config = SwarmBCConfig(
        input_features={"observation.image": PolicyFeature(FeatureType.VISUAL, (3, 8, 8))},
        output_features={ACTION: PolicyFeature(FeatureType.ACTION, (2,))},
    )
    with pytest.raises(ValueError, match="state policy"):
        SwarmBCPolicy(config)


def test_missing_action_is_refused():
    config = SwarmBCConfig(input_features={STATE: PolicyFeature(FeatureType.STATE, (3,))}, output_features={})
    with pytest.raises(ValueError, match="'action'"):
        SwarmBCPolicy(config)


def test_wrong_state_size_is_a_clear_error():
    policy = make_policy(obs_dim=3)
    with pytest.raises(ValueError, match="has 5 values per sample but this SwarmBC policy was trained on 3"):
        policy.select_action({STATE: torch.randn(2, 5)})


def test_optimizer_preset_follows_the_config():
    adam = SwarmBCConfig(optimizer_lr=3e-4).get_optimizer_preset()
    adamw = SwarmBCConfig(optimizer_type="adamw", optimizer_weight_decay=0.1).get_optimizer_preset()
    assert (adam.type, adam.lr) == ("adam", 3e-4)
    assert (adamw.type, adamw.weight_decay) == ("adamw", 0.1)
