# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""Swarm Behavior Cloning for LeRobot.

Importing this package registers the `swarmbc` policy type and the `mujoco` env type with LeRobot's config registries;
LeRobot's plugin loader does that through the `lerobot_policy_swarmbc` distribution.
"""

from .configuration_swarmbc import SwarmBCConfig
from .envs import MujocoEnvConfig
from .modeling_swarmbc import SwarmBCPolicy
from .processor_swarmbc import make_swarmbc_pre_post_processors

__all__ = ["MujocoEnvConfig", "SwarmBCConfig", "SwarmBCPolicy", "make_swarmbc_pre_post_processors"]
