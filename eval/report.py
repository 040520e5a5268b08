# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""Turns `eval/results/runs.jsonl` (written by `eval/reproduce.py`) into the committed tables and figures:

- `fig3_normalized_return.png`: normalised return vs number of expert episodes per env and method (paper Fig. 3);
- `fig4_action_difference.png`: mean action difference over the episode's timesteps (paper Fig. 4);
- `fig5_ablation.png`: normalised return vs tau and vs N on Walker2d (paper Fig. 5);
- `RESULTS.md`: the numbers behind them (mean ± std over seeds; each seed's value averages its eval episodes).
"""

import argparse
import json
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

METHOD_ORDER = ["BC", "Ensemble BC", "Swarm BC", "Swarm BC (mean)"]


def load_runs(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]


def group(runs, *keys) -> dict[tuple, list[dict]]:
    groups = defaultdict(list)
    for run in runs:
        groups[tuple(run[k] for k in keys)].append(run)
    return groups


def mean_std(values) -> tuple[float, float]:
    return float(np.mean(values)), float(np.std(values))


def fig3(runs, out: Path) -> list[str]:
    envs = sorted({r["env_id"] for r in runs})
    methods = [m for m in METHOD_ORDER if any(r["method"] == m for r in runs)]
    fig, axes = plt.subplots(1, len(envs), figsize=(4 * len(envs), 3.6), squeeze=False)
    table = ["| env | expert episodes | " + " | ".join(methods) + " |", "|---|---|" + "---|" * len(methods)]
    by = group(runs, "env_id", "method", "n_demo_episodes")
    for ax, env in zip(axes[0], envs, strict=True):
        sizes = sorted({r["n_demo_episodes"] for r in runs if r["env_id"] == env})
        for method in methods:
            stats = [mean_std([r["normalized_return"] for r in by[env, method, n]]) for n in sizes if by[env, method, n]]
            if not stats:
                continue
            mean, std = np.array(stats).T
            ax.plot(sizes[: len(mean)], mean, marker="o", label=method)
            ax.fill_between(sizes[: len(mean)], mean - std, mean + std, alpha=0.15)
        ax.set_title(env)
        ax.set_xlabel("expert episodes in D")
        ax.set_ylabel("normalised return")
        ax.set_xticks(sizes)
        ax.grid(alpha=0.3)
        for n in sizes:
            cells = []
            for method in methods:
                values = [r["normalized_return"] for r in by[env, method, n]]
                cells.append(f"{np.mean(values):.2f} ± {np.std(values):.2f}" if values else "")
            table.append(f"| {env} | {n} | " + " | ".join(cells) + " |")
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "fig3_normalized_return.png", dpi=110)
    plt.close(fig)
    return table


def fig4(runs, out: Path) -> list[str]:
    envs = sorted({r["env_id"] for r in runs})
    methods = [m for m in METHOD_ORDER if m != "BC" and any(r["method"] == m for r in runs)]
    largest = {env: max(r["n_demo_episodes"] for r in runs if r["env_id"] == env) for env in envs}
    fig, axes = plt.subplots(1, len(envs), figsize=(4 * len(envs), 3.6), squeeze=False)
    table = ["| env | expert episodes | " + " | ".join(methods) + " | Swarm BC vs Ensemble BC |",
             "|---|---|" + "---|" * (len(methods) + 1)]
    by = group(runs, "env_id", "method", "n_demo_episodes")
    for ax, env in zip(axes[0], envs, strict=True):
        for method in methods:
            curves = [r["action_difference_per_step"] for r in by[env, method, largest[env]]]
            if not curves:
                continue
            length = max(len(c) for c in curves)
            padded = np.full((len(curves), length), np.nan)
            for i, c in enumerate(curves):
                padded[i, : len(c)] = c
            ax.plot(np.nanmean(padded, axis=0), label=method, linewidth=1)
        ax.set_title(f"{env}, {largest[env]} expert episodes")
        ax.set_xlabel("timestep")
        ax.set_ylabel("mean action difference")
        ax.grid(alpha=0.3)
        for n in sorted({r["n_demo_episodes"] for r in runs if r["env_id"] == env}):
            means = {m: np.mean([r["mean_action_difference"] for r in by[env, m, n]]) for m in methods if by[env, m, n]}
            change = ""
            if "Swarm BC" in means and "Ensemble BC" in means:
                change = f"{100 * (means['Swarm BC'] / means['Ensemble BC'] - 1):+.0f} %"
            table.append(f"| {env} | {n} | " + " | ".join(f"{means.get(m, float('nan')):.3f}" for m in methods)
                         + f" | {change} |")
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "fig4_action_difference.png", dpi=110)
    plt.close(fig)
    return table


def fig5(runs, env: str, n_episodes: int, out: Path) -> list[str]:
    """tau at N = 4 and N at tau = 0.25 ("sum" reduction), from every run of that env and dataset size, including
    the main grid's Ensemble BC (tau = 0) and Swarm BC (tau = 0.25, N = 4)."""
    pool = [r for r in runs if r["env_id"] == env and r["n_demo_episodes"] == n_episodes and r["loss_reduction"] == "sum"
            and r["n_members"] > 1]
    series = {
        "tau": group([r for r in pool if r["n_members"] == 4], "tau"),
        "N": group([r for r in pool if r["tau"] == 0.25], "n_members"),
    }
    fig, axes = plt.subplots(1, 2, figsize=(8, 3.4))
    table = ["| setting | seeds | normalised return | mean action difference |", "|---|---|---|---|"]
    for ax, (label, by) in zip(axes, series.items(), strict=True):
        values = sorted(v for (v,) in by)
        if not values:
            continue
        mean, std = np.array([mean_std([r["normalized_return"] for r in by[v,]]) for v in values]).T
        ax.errorbar(values, mean, yerr=std, marker="o", capsize=3)
        ax.set_xlabel(label + (" (N = 4)" if label == "tau" else " (tau = 0.25)"))
        ax.set_ylabel("normalised return")
        ax.set_xticks(values)
        ax.grid(alpha=0.3)
        for v in values:
            rs = by[v,]
            table.append(f"| {label} = {v} | {len(rs)} | {np.mean([r['normalized_return'] for r in rs]):.2f} ± "
                         f"{np.std([r['normalized_return'] for r in rs]):.2f} | "
                         f"{np.mean([r['mean_action_difference'] for r in rs]):.3f} |")
    fig.suptitle(f"Ablation on {env} ({n_episodes} expert episodes)")
    fig.tight_layout()
    fig.savefig(out / "fig5_ablation.png", dpi=110)
    plt.close(fig)
    return table


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, default=Path(__file__).parent / "results")
    args = parser.parse_args()
    runs = load_runs(args.results / "runs.jsonl")
    main_runs = [r for r in runs if r["experiment"] == "episodes"]
    ablation = [r for r in runs if r["experiment"] == "ablation"]
    first = runs[0]
    lines = [
        "# Reproduction of the paper's experiments",
        "",
        "Written by `eval/report.py` from `runs.jsonl` (one line per run, written by `eval/reproduce.py`).",
        f"Each run: a dataset of the first n expert episodes (seeds 0..n-1), {first['steps']} Adam steps at batch 256"
        " (256x256 ReLU members, MEAN_STD-normalised states and actions), then "
        f"{first['n_episodes']} evaluation episodes of 1000 steps on their own seeds through LeRobot's eval loop. "
        "Mean ± std over seeds. Normalised return: (R - R_random) / (R_expert - R_random) with the reference returns "
        "stored in each dataset. Mean action difference: Definition 3.1 in the env's action units, averaged over "
        "all timesteps of the evaluation episodes.",
        "",
        "## Normalised return vs number of expert episodes (Fig. 3)",
        "",
        "![fig3](fig3_normalized_return.png)",
        "",
        *fig3(main_runs, args.results),
        "",
        "## Mean action difference (Fig. 4)",
        "",
        "![fig4](fig4_action_difference.png)",
        "",
        *fig4(main_runs, args.results),
    ]
    if ablation:
        env, n = ablation[0]["env_id"], ablation[0]["n_demo_episodes"]
        lines += ["", "## Ablation of tau and N (Fig. 5)", "", "![fig5](fig5_ablation.png)", "",
                  *fig5(runs, env, n, args.results)]
    seeds = sorted({r["seed"] for r in runs})
    lines += ["", f"Runs: {len(runs)} ({len(main_runs)} main, {len(ablation)} ablation), seeds {seeds}.", ""]
    (args.results / "RESULTS.md").write_text("\n".join(lines))
    print(f"Wrote {args.results / 'RESULTS.md'} and the figures from {len(runs)} runs")


if __name__ == "__main__":
    main()
