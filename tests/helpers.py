# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""Small builders shared by the unit tests."""

import torch
from lerobot.configs.types import FeatureType, PolicyFeature
from torch import nn

from lerobot_swarmbc import SwarmBCConfig, SwarmBCPolicy


def make_policy(obs_dim=3, action_dim=2, **config_kwargs) -> SwarmBCPolicy:
    config = SwarmBCConfig(
        input_features={"observation.state": PolicyFeature(FeatureType.STATE, (obs_dim,))},
        output_features={"action": PolicyFeature(FeatureType.ACTION, (action_dim,))},
        device="cpu",
        **config_kwargs,
    )
    return SwarmBCPolicy(config)


def member_as_sequential(policy: SwarmBCPolicy, member: int) -> nn.Sequential:
    """Member `member` of the ensemble rebuilt as a plain nn.Sequential of nn.Linear with the same weights."""
    modules = []
    layers = policy.ensemble.layers
    for k, layer in enumerate(layers):
        linear = nn.Linear(layer.in_features, layer.out_features)
        with torch.no_grad():
            linear.weight.copy_(layer.weight[member].T)
            linear.bias.copy_(layer.bias[member, 0])
        modules.append(linear)
        if k < len(layers) - 1:
            modules.append(nn.ReLU())
    return nn.Sequential(*modules)
