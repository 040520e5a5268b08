# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""N MLPs evaluated as one module: every layer holds the weights of all members, so a forward pass is a handful of
batched matmuls whatever N is, and the hidden activations the swarm term needs come out of the same pass."""

import math

import torch
from torch import Tensor, nn

ACTIVATION_CLASSES = {"relu": nn.ReLU, "tanh": nn.Tanh, "gelu": nn.GELU, "silu": nn.SiLU, "elu": nn.ELU}


class EnsembleLinear(nn.Module):
    """`n_members` independent affine maps: weight [N, in, out], bias [N, 1, out].

    Initialised entry by entry like `nn.Linear` (uniform in +-1/sqrt(in)), so each member is distributed exactly as a
    separately created `nn.Linear` would be, and independently of the others.
    """

    def __init__(self, n_members: int, in_features: int, out_features: int):
        super().__init__()
        self.in_features = in_features
        self.out_features = out_features
        self.weight = nn.Parameter(torch.empty(n_members, in_features, out_features))
        self.bias = nn.Parameter(torch.empty(n_members, 1, out_features))
        self.reset_parameters()

    def reset_parameters(self) -> None:
        bound = 1.0 / math.sqrt(self.in_features)
        nn.init.uniform_(self.weight, -bound, bound)
        nn.init.uniform_(self.bias, -bound, bound)

    def forward(self, x: Tensor) -> Tensor:
        """[B, in] (one input shared by all members) or [N, B, in] -> [N, B, out]."""
        if x.dim() == 2:
            return torch.matmul(x, self.weight) + self.bias
        return torch.baddbmm(self.bias, x, self.weight)


class EnsembleMLP(nn.Module):
    """`n_members` MLPs of identical shape; returns their outputs and every hidden layer's activations."""

    def __init__(
        self, n_members: int, in_dim: int, hidden_dims: tuple[int, ...], out_dim: int, activation: str = "relu"
    ):
        super().__init__()
        dims = [in_dim, *hidden_dims, out_dim]
        self.n_members = n_members
        self.layers = nn.ModuleList(
            EnsembleLinear(n_members, d_in, d_out) for d_in, d_out in zip(dims[:-1], dims[1:], strict=True)
        )
        self.activation = ACTIVATION_CLASSES[activation]()

    def forward(self, x: Tensor) -> tuple[Tensor, list[Tensor]]:
        """x [B, in] -> (outputs [N, B, out], hidden activations h_k [N, B, hidden_dims[k]] after the activation)."""
        hiddens = []
        h = x
        last = len(self.layers) - 1
        for k, layer in enumerate(self.layers):  # (slicing a ModuleList builds a new module on every call)
            h = layer(h)
            if k == last:
                return h, hiddens
            h = self.activation(h)
            hiddens.append(h)
