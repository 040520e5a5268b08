# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""Swarm Behavior Cloning.

Paper: J. Nüßlein, M. Zorn, P. Altmann, C. Linnhoff-Popien, "Swarm Behavior Cloning" (LMU Munich).

An ensemble of N MLP policies trained on the same demonstrations, with a term that pulls the members' hidden
activations together (loss (2)) so that their actions agree where the data is thin; it acts with the mean action (3).
"""

import math

import torch
from torch import Tensor

from lerobot.policies.pretrained import PreTrainedPolicy
from lerobot.utils.constants import ACTION, OBS_ENV_STATE, OBS_STATE

from .configuration_swarmbc import SwarmBCConfig
from .ensemble import EnsembleMLP
from .loss import swarm_bc_loss
from .metrics import mean_action_difference
from .model_card import make_model_card, training_summary


class SwarmBCPolicy(PreTrainedPolicy):
    """N vectorised MLP members; `select_action` returns their mean action, `forward` returns loss (2)."""

    config_class = SwarmBCConfig
    name = "swarmbc"

    def __init__(self, config: SwarmBCConfig, **kwargs):
        """`make_policy` also passes `dataset_stats` and `dataset_meta`; normalisation lives in the processors."""
        super().__init__(config)
        config.validate_features()
        self.config = config
        if config.cpu_threads is not None and str(config.device).startswith("cpu"):
            torch.set_num_threads(config.cpu_threads)
        self.state_keys = [key for key in (OBS_STATE, OBS_ENV_STATE) if key in config.input_features]
        self.state_dims = [math.prod(config.input_features[key].shape) for key in self.state_keys]
        self.action_dim = math.prod(config.action_feature.shape)
        self.ensemble = EnsembleMLP(
            n_members=config.n_members,
            in_dim=sum(self.state_dims),
            hidden_dims=config.hidden_dims,
            out_dim=self.action_dim,
            activation=config.activation,
        )
        self.reset()

    def get_optim_params(self) -> dict:
        return self.parameters()

    def reset(self):
        """Should be called on `env.reset()`. SwarmBC is a Markov policy and keeps no state between steps."""
        self._last_member_actions: Tensor | None = None

    @property
    def last_action_difference(self) -> Tensor | None:
        """Per-sample mean action difference (Definition 3.1, normalised action space) of the last
        `select_action` / `predict_action_chunk` call, [B]; computed when read, so acting does not pay for it."""
        if self._last_member_actions is None:
            return None
        return mean_action_difference(self._last_member_actions)

    def _state_input(self, batch: dict[str, Tensor]) -> Tensor:
        """[B, D]: the state features side by side, flattened (a 1-D state arrives as [B] from the loader)."""
        parts = []
        for key, dim in zip(self.state_keys, self.state_dims, strict=True):
            value = batch[key]
            got = value.shape[-1] if value.dim() > 1 else 1
            if got != dim:
                raise ValueError(
                    f"'{key}' has {got} values per sample but this SwarmBC policy was trained on {dim}. "
                    "Evaluate it in the env (and env kwargs) its training data was recorded in."
                )
            parts.append(value.reshape(-1, dim))
        return parts[0] if len(parts) == 1 else torch.cat(parts, dim=-1)

    @classmethod
    def _load_as_safetensor(cls, model, model_file: str, map_location: str, strict: bool):
        """Refuses weights whose shapes differ from the model built from the config (LeRobot loads non-strictly,
        and at evaluation the action size comes from the env), naming the mismatching feature."""
        from safetensors import safe_open

        expected = {name: tuple(p.shape) for name, p in model.state_dict().items()}
        with safe_open(model_file, framework="pt") as weights:
            saved = {name: tuple(weights.get_slice(name).get_shape()) for name in weights.keys()}
        mismatched = sorted(name for name in saved.keys() & expected.keys() if saved[name] != expected[name])
        if mismatched:
            last = f"ensemble.layers.{len(model.ensemble.layers) - 1}.weight"
            if last in mismatched:
                problem = (
                    f"its actions have {saved[last][-1]} dimensions but the env's have {expected[last][-1]}"
                )
            elif "ensemble.layers.0.weight" in mismatched:
                problem = (
                    f"it takes {saved['ensemble.layers.0.weight'][1]} state values but the features ask for "
                    f"{expected['ensemble.layers.0.weight'][1]}"
                )
            else:
                problem = f"the shapes of {mismatched} differ from its config"
            raise ValueError(
                f"The SwarmBC checkpoint {model_file} does not fit this setup: {problem}. Evaluate it in the env "
                "(and env kwargs) its training data was recorded in."
            )
        return super()._load_as_safetensor(model, model_file, map_location, strict)

    def member_actions(self, batch: dict[str, Tensor]) -> Tensor:
        """Every member's action, [B, N, action_dim], in the normalised action space that `forward` sees."""
        actions, _ = self.ensemble(self._state_input(batch))
        return actions.transpose(0, 1)

    @torch.no_grad()
    def predict_action_chunk(self, batch: dict[str, Tensor], **kwargs) -> Tensor:
        """The ensemble action (3), [B, 1, action_dim]. The members' disagreement on this batch is available as
        `last_action_difference` afterwards."""
        if self.training:  # a no-op traversal of every submodule otherwise, on the per-step path
            self.eval()
        actions = self.member_actions(batch)
        self._last_member_actions = actions
        return actions.mean(dim=1, keepdim=True)

    @torch.no_grad()
    def select_action(self, batch: dict[str, Tensor], **kwargs) -> Tensor:
        """The ensemble action (3), [B, action_dim]."""
        return self.predict_action_chunk(batch)[:, 0]

    def forward(self, batch: dict[str, Tensor], reduction: str = "mean") -> tuple[Tensor, dict]:
        """Loss (2) on a normalised batch: the batch mean (or per sample with `reduction="none"`) and logs.

        Logs: `bc_loss` and `swarm_loss` (the swarm term before the tau weight, so it stays comparable across
        tau; at tau = 0, where it is only logged, estimated on part of the batch, see `swarm_bc_loss`) and
        `mean_action_difference` (Definition 3.1 on the batch, normalised action space).
        """
        actions, hiddens = self.ensemble(self._state_input(batch))
        target = batch[ACTION].reshape(-1, self.action_dim)
        per_sample, bc, swarm = swarm_bc_loss(
            actions, hiddens, target, self.config.tau, self.config.loss_reduction
        )
        with torch.no_grad():
            action_difference = mean_action_difference(actions.transpose(0, 1))
        logs = {
            "bc_loss": bc.mean().item(),
            "swarm_loss": swarm.mean().item(),
            "mean_action_difference": action_difference.mean().item(),
        }
        loss = per_sample if reduction == "none" else per_sample.mean()
        return loss, logs

    def generate_model_card(self, dataset_repo_id, model_type, license, tags, cfg=None, dataset_meta=None):
        """A card that says what SwarmBC is and how this ensemble was trained (used by `lerobot-train`'s push)."""
        training = None
        if cfg is not None:
            optimizer = getattr(cfg, "optimizer", None)
            training = training_summary(
                {
                    "steps": cfg.steps,
                    "batch_size": cfg.batch_size,
                    "seed": cfg.seed,
                    "optimizer": {"type": getattr(optimizer, "type", None), "lr": getattr(optimizer, "lr", None)},
                }
            )
        return make_model_card(
            self.config, dataset_repo_id, license, tags, training=training, dataset_meta=dataset_meta
        )
