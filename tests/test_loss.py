# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""Loss (2) against hand computation and independent re-implementations."""

import math

import pytest
import torch
from torch import nn

from helpers import make_policy, member_as_sequential
from lerobot_swarmbc.loss import pairwise_squared_distance_sum

STATE, ACTION = "observation.state", "action"


def hand_policy(**kwargs):
    """N=2 members, 1 input, one hidden layer of 2 ReLUs, 2 outputs, with weights chosen for hand computation.

    For s = 1: member 0 has h = relu([1, -1]) = [1, 0] and action [1, 0]; member 1 has h = relu([2, 1]) = [2, 1] and
    action [2.5, 3].
    """
    policy = make_policy(obs_dim=1, action_dim=2, n_members=2, hidden_dims=(2,), **kwargs)
    hidden, out = policy.ensemble.layers
    with torch.no_grad():
        hidden.weight.copy_(torch.tensor([[[1.0, -1.0]], [[2.0, 0.0]]]))
        hidden.bias.copy_(torch.tensor([[[0.0, 0.0]], [[0.0, 1.0]]]))
        out.weight.copy_(torch.tensor([[[1.0, 0.0], [1.0, 2.0]], [[1.0, 1.0], [0.0, 1.0]]]))
        out.bias.copy_(torch.tensor([[[0.0, 0.0]], [[0.5, 0.0]]]))
    return policy


HAND_BATCH = {STATE: torch.tensor([[1.0]]), ACTION: torch.tensor([[2.0, 1.0]])}


@pytest.mark.parametrize(
    ("reduction", "expected_bc", "expected_swarm"),
    [
        # bc: (1-2)^2 + (0-1)^2 + (2.5-2)^2 + (3-1)^2 = 6.25; swarm: ||[1,0] - [2,1]||^2 = 2
        ("sum", 6.25, 2.0),
        # bc: mean over the 2 action dims per member: 1 + 2.125; swarm: mean over the 2 hidden units: 1
        ("mean", 3.125, 1.0),
    ],
)
def test_loss_matches_hand_computation(reduction, expected_bc, expected_swarm):
    policy = hand_policy(tau=0.5, loss_reduction=reduction)
    loss, logs = policy.forward(HAND_BATCH)
    assert loss.item() == pytest.approx(expected_bc + 0.5 * expected_swarm)
    assert logs["bc_loss"] == pytest.approx(expected_bc)
    assert logs["swarm_loss"] == pytest.approx(expected_swarm)
    # Definition 3.1 for the two actions [1, 0] and [2.5, 3]
    assert logs["mean_action_difference"] == pytest.approx(math.sqrt(1.5**2 + 3**2))


def test_member_actions_match_hand_computation():
    actions = hand_policy().member_actions(HAND_BATCH)
    torch.testing.assert_close(actions, torch.tensor([[[1.0, 0.0], [2.5, 3.0]]]))
    torch.testing.assert_close(hand_policy().select_action(HAND_BATCH), torch.tensor([[1.75, 1.5]]))


def test_loss_is_averaged_over_the_batch_and_available_per_sample():
    policy = make_policy(n_members=3)
    batch = {STATE: torch.randn(5, 3), ACTION: torch.randn(5, 2)}
    per_sample, _ = policy.forward(batch, reduction="none")
    mean, _ = policy.forward(batch)
    assert per_sample.shape == (5,)
    torch.testing.assert_close(mean, per_sample.mean())
    singles = torch.stack([policy.forward({k: v[i : i + 1] for k, v in batch.items()})[0] for i in range(5)])
    torch.testing.assert_close(per_sample, singles)


def test_pairwise_identity_equals_brute_force_pairs():
    h = torch.randn(5, 7, 11, dtype=torch.float64)
    brute = sum(((h[i] - h[j]) ** 2).sum(-1) for i in range(5) for j in range(i + 1, 5))
    torch.testing.assert_close(pairwise_squared_distance_sum(h), brute)
    torch.testing.assert_close(pairwise_squared_distance_sum(h, "mean"), brute / 11)


def test_swarm_term_sums_over_all_hidden_layers():
    policy = make_policy(n_members=3, hidden_dims=(4, 6), tau=1.0)
    batch = {STATE: torch.randn(8, 3), ACTION: torch.randn(8, 2)}
    _, hiddens = policy.ensemble(batch[STATE])
    brute = sum(
        ((h[i] - h[j]) ** 2).sum(-1) for h in hiddens for i in range(3) for j in range(i + 1, 3)
    ).mean()
    _, logs = policy.forward(batch)
    assert logs["swarm_loss"] == pytest.approx(brute.item(), rel=1e-5)


def _grads(policy):
    return [p.grad.clone() for p in policy.parameters()]


def test_tau_zero_gives_each_member_the_gradient_it_would_get_alone():
    torch.manual_seed(0)
    batch = {STATE: torch.randn(16, 3), ACTION: torch.randn(16, 2)}
    ensemble = make_policy(n_members=3, tau=0.0)
    ensemble.forward(batch)[0].backward()
    for member in range(3):
        alone = make_policy(n_members=1, tau=0.0)
        with torch.no_grad():
            for p_alone, p_ens in zip(alone.parameters(), ensemble.parameters(), strict=True):
                p_alone.copy_(p_ens[member : member + 1])
        alone.forward(batch)[0].backward()
        for g_alone, g_ens in zip(_grads(alone), _grads(ensemble), strict=True):
            torch.testing.assert_close(g_ens[member : member + 1], g_alone)


def test_positive_tau_couples_the_members_gradients():
    torch.manual_seed(0)
    batch = {STATE: torch.randn(16, 3), ACTION: torch.randn(16, 2)}
    grads = {}
    for tau in (0.0, 0.25):
        torch.manual_seed(1)  # the same initial weights for both
        policy = make_policy(n_members=3, tau=tau)
        policy.forward(batch)[0].backward()
        grads[tau] = _grads(policy)
    assert not torch.allclose(grads[0.0][0], grads[0.25][0])


@pytest.mark.parametrize("reduction", ["sum", "mean"])
def test_single_member_is_plain_bc_with_mse(reduction):
    torch.manual_seed(0)
    policy = make_policy(obs_dim=4, action_dim=3, n_members=1, tau=0.25, loss_reduction=reduction)
    mlp = member_as_sequential(policy, 0)
    batch = {STATE: torch.randn(10, 4), ACTION: torch.randn(10, 3)}
    mse = nn.MSELoss()(mlp(batch[STATE]), batch[ACTION])
    expected = mse * 3 if reduction == "sum" else mse
    loss, logs = policy.forward(batch)
    torch.testing.assert_close(loss, expected)
    assert logs["swarm_loss"] == 0.0
    assert logs["mean_action_difference"] == 0.0


def test_vectorised_members_equal_a_loop_over_separate_mlps():
    torch.manual_seed(0)
    policy = make_policy(obs_dim=6, action_dim=3, n_members=4, hidden_dims=(8, 5))
    states = torch.randn(7, 6)
    actions = policy.member_actions({STATE: states})
    assert actions.shape == (7, 4, 3)
    for member in range(4):
        torch.testing.assert_close(actions[:, member], member_as_sequential(policy, member)(states))


def test_members_are_initialised_independently_like_nn_linear():
    torch.manual_seed(0)
    policy = make_policy(obs_dim=64, action_dim=2, n_members=4, hidden_dims=(256,))
    weight = policy.ensemble.layers[0].weight  # [4, 64, 256]
    bound = 1 / math.sqrt(64)
    assert weight.abs().max() <= bound
    # uniform(-b, b) has std b / sqrt(3), as nn.Linear's default init
    assert weight.std().item() == pytest.approx(bound / math.sqrt(3), rel=0.02)
    assert not torch.allclose(weight[0], weight[1])
    # members are uncorrelated
    corr = torch.corrcoef(weight.reshape(4, -1))
    assert corr.fill_diagonal_(0).abs().max() < 0.05


@pytest.mark.parametrize("reduction", ["sum", "mean"])
def test_swarm_term_gradient_equals_autograd_through_the_pairs(reduction):
    h = torch.randn(4, 6, 5, dtype=torch.float64, requires_grad=True)
    weights = torch.randn(6, dtype=torch.float64)
    (pairwise_squared_distance_sum(h, reduction) * weights).sum().backward()
    fused = h.grad.clone()
    h.grad = None
    pairs = sum(((h[i] - h[j]) ** 2).sum(-1) for i in range(4) for j in range(i + 1, 4))
    ((pairs / (5 if reduction == "mean" else 1)) * weights).sum().backward()
    torch.testing.assert_close(fused, h.grad)
    assert torch.autograd.gradcheck(lambda x: pairwise_squared_distance_sum(x, reduction), (h.detach().requires_grad_(),))
