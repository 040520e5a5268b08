# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""The figures people compare: action difference over an episode (paper Fig. 4)."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def plot_action_difference(curves: dict[str, np.ndarray], path: str | Path, title: str = "") -> None:
    """One line per policy: the mean action difference (Definition 3.1) at every timestep of the episodes."""
    fig, ax = plt.subplots(figsize=(7, 4))
    for label, curve in curves.items():
        ax.plot(np.arange(len(curve)), curve, label=label, linewidth=1.2)
    ax.set_xlabel("timestep")
    ax.set_ylabel("mean action difference")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
