# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""Pre/post-processing for SwarmBC: LeRobot's own steps, as for the built-in state policies (ACT, TDMPC)."""

from typing import Any

import torch
from lerobot.processor import PolicyAction, PolicyProcessorPipeline, make_default_pre_post_processors

from .configuration_swarmbc import SwarmBCConfig


def make_swarmbc_pre_post_processors(
    config: SwarmBCConfig,
    dataset_stats: dict[str, dict[str, torch.Tensor]] | None = None,
) -> tuple[
    PolicyProcessorPipeline[dict[str, Any], dict[str, Any]],
    PolicyProcessorPipeline[PolicyAction, PolicyAction],
]:
    """Builds the pipelines `lerobot-train` and `lerobot-eval` wrap around the policy.

    Pre-processing: rename (none), add a batch dimension, move to `config.device`, normalise state and action with
    the dataset statistics (MEAN_STD by default). Post-processing: unnormalise the ensemble action, move to CPU.
    The statistics are saved next to the checkpoint, so a loaded policy acts in the dataset's units.
    """
    return make_default_pre_post_processors(config, dataset_stats)
