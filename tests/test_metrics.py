# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""Definition 3.1 against a brute-force double loop."""

import itertools

import pytest
import torch

from lerobot_swarmbc.metrics import mean_action_difference


def brute_force(actions: torch.Tensor) -> float:
    n = actions.shape[0]
    distances = [torch.linalg.norm(actions[i] - actions[j]).item() for i, j in itertools.combinations(range(n), 2)]
    return 2 / (n * (n - 1)) * sum(distances)


@pytest.mark.parametrize("n_members", [2, 3, 4, 7])
def test_matches_double_loop(n_members):
    torch.manual_seed(n_members)
    actions = torch.randn(5, n_members, 3, dtype=torch.float64)
    result = mean_action_difference(actions)
    assert result.shape == (5,)
    for b in range(5):
        assert result[b].item() == pytest.approx(brute_force(actions[b]))


def test_leading_dimensions_are_kept():
    actions = torch.randn(2, 3, 4, 6)
    assert mean_action_difference(actions).shape == (2, 3)


def test_identical_members_and_single_member_give_zero():
    same = torch.randn(4, 1, 3).expand(4, 5, 3)
    assert torch.count_nonzero(mean_action_difference(same)) == 0
    assert torch.count_nonzero(mean_action_difference(torch.randn(4, 1, 3))) == 0


def test_two_members_is_their_distance():
    actions = torch.tensor([[[0.0, 0.0], [3.0, 4.0]]])
    assert mean_action_difference(actions).item() == pytest.approx(5.0)
