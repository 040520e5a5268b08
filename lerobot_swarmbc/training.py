# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""Training on a small state dataset held in memory, for sweeps of many runs (the eval harness, benchmarks).

It builds the policy and processors with LeRobot's factories from the dataset's metadata and statistics, takes the
optimizer from the policy's training preset and clips gradients as `lerobot-train` does, so a run here trains the
same model as `lerobot-train --policy.type=swarmbc` would; only the data loader is replaced by random minibatches
of tensors normalised once, since a state dataset of a few thousand frames fits in memory many times over.
"""

import torch
from lerobot.policies.factory import make_policy, make_pre_post_processors
from lerobot.utils.constants import ACTION, OBS_STATE
from tqdm.auto import trange

from .configuration_swarmbc import SwarmBCConfig


def dataset_tensors(dataset) -> dict[str, torch.Tensor]:
    """All `observation.state` and `action` frames of a LeRobotDataset as float32 tensors [T, D], [T, A]."""
    rows = dataset.hf_dataset.with_format("torch", columns=[OBS_STATE, ACTION])[:]
    return {OBS_STATE: rows[OBS_STATE].float(), ACTION: rows[ACTION].float()}


def make_policy_for_dataset(config: SwarmBCConfig, dataset):
    """(policy, preprocessor, postprocessor) as `lerobot-train` builds them for this dataset."""
    policy = make_policy(config, ds_meta=dataset.meta)
    preprocessor, postprocessor = make_pre_post_processors(config, dataset_stats=dataset.meta.stats)
    return policy, preprocessor, postprocessor


def train_in_memory(
    policy,
    preprocessor,
    frames: dict[str, torch.Tensor],
    steps: int,
    batch_size: int = 256,
    seed: int = 0,
    progress: bool = True,
) -> dict[str, float]:
    """`steps` optimiser steps on uniformly drawn minibatches of `frames`; returns the last step's logs."""
    generator = torch.Generator().manual_seed(seed)
    normalised = preprocessor(dict(frames))
    states, actions = normalised[OBS_STATE], normalised[ACTION]
    optimizer_config = policy.config.get_optimizer_preset()
    optimizer = optimizer_config.build(policy.get_optim_params())
    policy.train()
    logs: dict[str, float] = {}
    for _ in trange(steps, desc="Training in memory", disable=not progress, leave=False):
        index = torch.randint(len(states), (min(batch_size, len(states)),), generator=generator)
        loss, logs = policy.forward({OBS_STATE: states[index], ACTION: actions[index]})
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(policy.parameters(), optimizer_config.grad_clip_norm)
        optimizer.step()
        logs["loss"] = loss.item()
    policy.eval()
    return logs
