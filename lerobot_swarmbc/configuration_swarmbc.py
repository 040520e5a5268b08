# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""Configuration of the Swarm Behavior Cloning policy (Nüßlein et al., "Swarm Behavior Cloning")."""

from dataclasses import dataclass, field

from lerobot.configs import NormalizationMode, PreTrainedConfig
from lerobot.optim import AdamConfig, AdamWConfig

LOSS_REDUCTIONS = ("sum", "mean")
ACTIVATIONS = ("relu", "tanh", "gelu", "silu", "elu")
OPTIMIZERS = ("adam", "adamw")


@PreTrainedConfig.register_subclass("swarmbc")
@dataclass
class SwarmBCConfig(PreTrainedConfig):
    """Configuration class for SwarmBCPolicy.

    SwarmBC trains `n_members` MLPs on the same state -> action pairs with the paper's loss (2):

        L(s, a) = sum_i ||pi_i(s) - a||^2 + tau * sum_k sum_{i<j} ||h_ik(s) - h_jk(s)||^2

    and acts with the mean of the members' actions (3). `tau = 0` is Ensemble BC and `n_members = 1` is plain BC,
    so the paper's baselines are this same policy with other settings.

    Args:
        n_obs_steps: Number of observation steps; SwarmBC is a Markov policy and only supports 1.
        normalization_mapping: Normalisation per feature type. The loss is computed on MEAN_STD-normalised actions,
            so `tau` weighs the swarm term against action errors measured in standard deviations.
        n_members: Number of MLP members N in the ensemble (paper default 4). The ensemble action is their mean.
        hidden_dims: Width of each hidden layer of every member (paper: an MLP; here (256, 256)). The swarm term
            compares the members' activations after each of these layers.
        activation: Non-linearity after every hidden layer: one of "relu", "tanh", "gelu", "silu", "elu".
        tau: Weight of the swarm term on the members' hidden-activation differences (paper default 0.25).
            0 disables it (Ensemble BC).
        loss_reduction: How each squared norm in loss (2) is reduced over its vector's entries. "sum" reads (2)
            literally: ||x||^2 summed over action dimensions and hidden units. "mean" averages over the entries
            instead, as `nn.MSELoss` would, which divides the swarm term by the hidden width and the action term by
            the action dimension and so changes the balance between the two. Both keep the sums over members,
            layers and member pairs. Results differ per environment, so this is a choice, not a detail.
        optimizer_type: "adam" or "adamw" for the training preset that `lerobot-train` uses.
        optimizer_lr: Learning rate of the training preset.
        optimizer_weight_decay: Weight decay of the training preset (decoupled for "adamw").
        optimizer_grad_clip_norm: Gradient-norm clipping applied by `lerobot-train`.
        cpu_threads: torch intra-op threads when the policy runs on the CPU (set when the policy is built; None
            leaves torch's default). SwarmBC's matmuls are too small to gain from several threads, and on a
            machine with few cores extra threads fight the data-loader workers and other processes: measured on 2
            cores, a step took 9 ms on 1 thread and up to 340 ms on 2 while another process ran.
    """

    # Input / output structure.
    n_obs_steps: int = 1

    normalization_mapping: dict[str, NormalizationMode] = field(
        default_factory=lambda: {
            "STATE": NormalizationMode.MEAN_STD,
            "ENV": NormalizationMode.MEAN_STD,
            "ACTION": NormalizationMode.MEAN_STD,
        }
    )

    # Architecture.
    n_members: int = 4
    hidden_dims: tuple[int, ...] = (256, 256)
    activation: str = "relu"

    # Training and loss computation.
    tau: float = 0.25
    loss_reduction: str = "sum"

    # Training preset
    optimizer_type: str = "adam"
    optimizer_lr: float = 1e-3
    optimizer_weight_decay: float = 0.0
    optimizer_grad_clip_norm: float = 10.0

    # Runtime.
    cpu_threads: int | None = 1

    def __post_init__(self):
        super().__post_init__()
        self.hidden_dims = tuple(self.hidden_dims)
        if self.n_obs_steps != 1:
            raise ValueError(f"SwarmBC is a Markov policy: `n_obs_steps` must be 1. Got {self.n_obs_steps}.")
        if self.n_members < 1:
            raise ValueError(
                f"`n_members` must be at least 1 (1 is plain BC, the paper uses 4). Got {self.n_members}."
            )
        if self.tau < 0:
            raise ValueError(f"`tau` must be >= 0 (0 is Ensemble BC, the paper uses 0.25). Got {self.tau}.")
        if not self.hidden_dims or any(d < 1 for d in self.hidden_dims):
            raise ValueError(
                f"`hidden_dims` must list at least one positive layer width, e.g. (256, 256). Got {self.hidden_dims}."
            )
        if self.loss_reduction not in LOSS_REDUCTIONS:
            raise ValueError(f"`loss_reduction` must be one of {LOSS_REDUCTIONS}. Got {self.loss_reduction!r}.")
        if self.activation not in ACTIVATIONS:
            raise ValueError(f"`activation` must be one of {ACTIVATIONS}. Got {self.activation!r}.")
        if self.cpu_threads is not None and self.cpu_threads < 1:
            raise ValueError(f"`cpu_threads` must be at least 1, or None for torch's default. Got {self.cpu_threads}.")
        if self.optimizer_type not in OPTIMIZERS:
            raise ValueError(f"`optimizer_type` must be one of {OPTIMIZERS}. Got {self.optimizer_type!r}.")

    def get_optimizer_preset(self) -> AdamConfig | AdamWConfig:
        optimizer_cls = AdamConfig if self.optimizer_type == "adam" else AdamWConfig
        return optimizer_cls(
            lr=self.optimizer_lr,
            weight_decay=self.optimizer_weight_decay,
            grad_clip_norm=self.optimizer_grad_clip_norm,
        )

    def get_scheduler_preset(self) -> None:
        return None

    def validate_features(self) -> None:
        if self.robot_state_feature is None and self.env_state_feature is None:
            found = sorted(self.input_features) or "none"
            raise ValueError(
                "SwarmBC is a state policy: it needs an 'observation.state' (or 'observation.environment_state') "
                f"input feature, found input features: {found}. Image-only datasets are not supported; record the "
                "robot's state vector as 'observation.state'."
            )
        if self.action_feature is None:
            found = sorted(self.output_features) or "none"
            raise ValueError(
                f"SwarmBC needs an 'action' output feature to imitate, found output features: {found}. "
                "Use a dataset with an 'action' column."
            )

    @property
    def observation_delta_indices(self) -> None:
        return None

    @property
    def action_delta_indices(self) -> None:
        return None

    @property
    def reward_delta_indices(self) -> None:
        return None
