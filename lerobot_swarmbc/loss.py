# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""Loss (2) of the paper, split into its two terms so that training can log them and weigh the second by tau."""

from collections.abc import Sequence

import torch
from torch import Tensor


def _reduce_entries(squared: Tensor, reduction: str) -> Tensor:
    """Reduces a squared difference over its last (vector) axis: "sum" is ||x||^2, "mean" is mean(x^2)."""
    return squared.sum(dim=-1) if reduction == "sum" else squared.mean(dim=-1)


class _PairwiseSquaredDistanceSum(torch.autograd.Function):
    """Forward and backward of `N * sum_i ||h_i - mean_j h_j||^2` in one node each: the gradient is simply
    `2 N (h_i - mean_j h_j)` (the centred terms sum to zero), so autograd need not record and replay the mean,
    difference, square and sum separately. (torch.var over the member axis would be one kernel, but is ~30x
    slower on CPU for this layout.)"""

    @staticmethod
    def forward(ctx, h: Tensor, scale: float) -> Tensor:
        centred = h - h.mean(dim=0, keepdim=True)
        ctx.save_for_backward(centred)
        ctx.scale = h.shape[0] * scale
        return ctx.scale * centred.square().sum(dim=(0, 2))

    @staticmethod
    def backward(ctx, grad: Tensor):
        (centred,) = ctx.saved_tensors
        return centred * (2 * ctx.scale * grad)[None, :, None], None


def pairwise_squared_distance_sum(h: Tensor, reduction: str = "sum") -> Tensor:
    """`sum_{i<j} ||h_i - h_j||^2` over the members on axis 0 of h [N, B, m], per sample -> [B].

    Uses the identity `sum_{i<j} ||h_i - h_j||^2 = N * sum_i ||h_i - mean_j h_j||^2`: one pass over the N members
    instead of N(N-1)/2 pair differences, and, being centred, free of the cancellation of `N sum h^2 - (sum h)^2`.
    With reduction "mean" each squared norm is averaged over the m units instead of summed.
    """
    return _PairwiseSquaredDistanceSum.apply(h, 1.0 if reduction == "sum" else 1.0 / h.shape[-1])


def behavior_cloning_term(member_actions: Tensor, target: Tensor, reduction: str = "sum") -> Tensor:
    """`sum_i ||pi_i(s) - a||^2` per sample: member_actions [N, B, A], target [B, A] -> [B]."""
    return _reduce_entries((member_actions - target.unsqueeze(0)).square(), reduction).sum(dim=0)


def swarm_term(hiddens: Sequence[Tensor], reduction: str = "sum") -> Tensor:
    """`sum_k sum_{i<j} ||h_ik(s) - h_jk(s)||^2` per sample, over hidden activations h_k [N, B, m_k] -> [B]."""
    return sum(pairwise_squared_distance_sum(h, reduction) for h in hiddens)


LOG_ONLY_SAMPLES = 64


def swarm_bc_loss(
    member_actions: Tensor, hiddens: Sequence[Tensor], target: Tensor, tau: float, reduction: str = "sum"
) -> tuple[Tensor, Tensor, Tensor]:
    """Loss (2) per sample, with its two terms for logging.

    Args:
        member_actions: [N, B, A] every member's action pi_i(s).
        hiddens: the hidden activations h_k, each [N, B, m_k].
        target: [B, A] the demonstrated action a.
        tau: weight of the swarm term. At 0 the term gets no gradient and is returned for the logs only, estimated
            on the first `LOG_ONLY_SAMPLES` samples (the same mean in expectation, at a quarter of a 256 batch's cost:
            computing it on the full batch made an Ensemble BC step 15 % slower).
        reduction: "sum" (||.||^2, the paper read literally) or "mean" (mean over vector entries, as nn.MSELoss).

    Returns:
        (loss, bc, swarm): loss and bc [B], swarm [B] (at tau = 0: [min(B, LOG_ONLY_SAMPLES)]); loss = bc + tau * swarm.
    """
    bc = behavior_cloning_term(member_actions, target, reduction)
    if tau > 0:
        swarm = swarm_term(hiddens, reduction)
        return bc + tau * swarm, bc, swarm
    with torch.no_grad():
        swarm = swarm_term([h[:, :LOG_ONLY_SAMPLES] for h in hiddens], reduction)
    return bc, bc, swarm
