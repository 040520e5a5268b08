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
    n_members = actions.shape[-2]
    if n_members < 2:
        return actions.new_zeros(actions.shape[:-2])
    rows, cols = torch.triu_indices(n_members, n_members, offset=1, device=actions.device)
    pair_distances = torch.linalg.vector_norm(actions[..., rows, :] - actions[..., cols, :], dim=-1)
    return pair_distances.mean(dim=-1)
