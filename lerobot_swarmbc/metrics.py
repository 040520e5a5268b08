# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""Definition 3.1 of the paper, the one implementation used by training logs, evaluation and tests."""

import torch
from torch import Tensor


def mean_action_difference(actions: Tensor) -> Tensor:
    """Mean pairwise L2 distance between the members' actions: `2 / (N (N-1)) * sum_{i<j} ||a_i - a_j||`.

    Args:
        actions: [..., N, A], the N members' actions for each leading index.

    Returns:
        [...]: the mean action difference per leading index; 0 when N = 1 (there is no pair to disagree).
    """
    *leading, n_members, action_dim = actions.shape
    if n_members < 2:
        return actions.new_zeros(leading)
    flat = actions.reshape(-1, n_members, action_dim)
    # Every ordered pair i != j once each way, so the sum is twice the sum over i < j; the exact (not matmul)
    # distance keeps identical members at exactly 0.
    distances = torch.cdist(flat, flat, compute_mode="donot_use_mm_for_euclid_dist")
    return (distances.sum(dim=(-2, -1)) / (n_members * (n_members - 1))).reshape(leading)
