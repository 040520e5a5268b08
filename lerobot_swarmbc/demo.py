# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""`swarmbc-demo`: the main job end to end with the real command-line tools.

1. `swarmbc-record`: Hopper-v5 demos from the default SB3 expert (`sb3/tqc-Hopper-v3`, found in
   `$SWARMBC_EXPERTS_DIR` or on the Hub);
2. `lerobot-train --policy.type=swarmbc` on them;
3. `lerobot-eval` in MuJoCo (returns; videos with `--videos`, since software rendering costs ~0.1 s a frame), then `swarmbc-eval` (the same loop, plus the normalised return and
   the members' mean action difference);
4. a table of the results.

The default takes a few minutes on 2 CPU cores; `--full` is the paper-sized run (8 episodes, longer training,
20 evaluation episodes).
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

BIN = Path(sys.executable).parent


def _run(step: str, args: list[str]) -> None:
    print(f"\n==> {step}\n    {' '.join(args)}", flush=True)
    started = time.time()
    proc = subprocess.run([str(BIN / args[0]), *args[1:]])
    if proc.returncode != 0:
        sys.exit(f"swarmbc-demo: {args[0]} failed with exit code {proc.returncode} (see its output above).")
    print(f"    done in {time.time() - started:.0f}s", flush=True)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="swarmbc-demo", description=__doc__.splitlines()[0])
    parser.add_argument("--env", default="Hopper-v5")
    parser.add_argument("--output-dir", type=Path, default=Path("outputs/demo"))
    parser.add_argument("--experts-dir", default=os.environ.get("SWARMBC_EXPERTS_DIR"))
    parser.add_argument("--full", action="store_true", help="paper-sized: 8 episodes, 20000 steps, 20 eval episodes")
    parser.add_argument("--episodes", type=int, help="expert episodes to record (default 4, --full 8)")
    parser.add_argument("--steps", type=int, help="training steps (default 2000, --full 20000)")
    parser.add_argument("--eval-episodes", type=int, help="evaluation episodes (default 4, --full 20)")
    parser.add_argument("--videos", action="store_true", help="render lerobot-eval's videos (slow without a GPU)")
    parser.add_argument("--tau", type=float, default=0.25)
    parser.add_argument("--n-members", type=int, default=4)
    args = parser.parse_args(argv)
    episodes = args.episodes or (8 if args.full else 4)
    steps = args.steps or (20000 if args.full else 2000)
    eval_episodes = args.eval_episodes or (20 if args.full else 4)
    out = args.output_dir.resolve()
    dataset, train, lerobot_eval, swarmbc_eval = (out / name for name in ("dataset", "train", "eval", "swarmbc_eval"))
    experts = ["--experts-dir", args.experts_dir] if args.experts_dir else []

    _run("Record expert demonstrations", [
        "swarmbc-record", "--env", args.env, "--episodes", str(episodes), "--root", str(dataset),
        "--repo-id", "local/swarmbc-demo", "--overwrite", *experts,
    ])
    if train.exists():
        shutil.rmtree(train)
    _run("Train SwarmBC with lerobot-train", [
        "lerobot-train", "--policy.type=swarmbc", "--policy.push_to_hub=false", "--policy.device=cpu",
        f"--policy.n_members={args.n_members}", f"--policy.tau={args.tau}",
        "--dataset.repo_id=local/swarmbc-demo", f"--dataset.root={dataset}", f"--steps={steps}", "--batch_size=256",
        # State frames are cheap to load but LeRobot's per-frame access is not: 2 forked workers beat 0 and the
        # default 4 spawned ones on 2 cores.
        "--num_workers=2", "--dataloader_multiprocessing_context=fork", f"--save_freq={steps}", "--log_freq=500", "--wandb.enable=false", f"--output_dir={train}",
    ])
    checkpoint = train / "checkpoints" / "last" / "pretrained_model"
    eval_flags = [
        f"--policy.path={checkpoint}", "--env.type=mujoco", f"--env.task={args.env}", f"--env.dataset_root={dataset}",
        f"--eval.n_episodes={eval_episodes}", f"--eval.batch_size={min(eval_episodes, 4)}",
        "--eval.use_async_envs=false", "--policy.device=cpu",
    ]
    _run("Evaluate with lerobot-eval", [
        "lerobot-eval", *eval_flags, f"--env.render={str(args.videos or args.full).lower()}",
        f"--output_dir={lerobot_eval}",
    ])
    _run("Evaluate with swarmbc-eval (the same loop, plus the paper's metrics)", [
        "swarmbc-eval", *eval_flags, "--env.render=false", f"--output_dir={swarmbc_eval}",
    ])

    lerobot_return = json.loads((lerobot_eval / "eval_info.json").read_text())["overall"]["avg_sum_reward"]
    summary = json.loads((swarmbc_eval / "swarmbc_eval_info.json").read_text())["aggregated"]
    normalised = summary["normalized_return"]
    rows = [
        ("env", args.env),
        ("policy", f"SwarmBC, N={args.n_members}, tau={args.tau}, {steps} steps on {episodes} expert episodes"),
        ("episodes evaluated", str(summary["n_episodes"])),
        ("return (lerobot-eval)", f"{lerobot_return:.1f}"),
        ("return (swarmbc-eval)", f"{summary['avg_sum_reward']:.1f} ± {summary['std_sum_reward']:.1f}"),
        ("normalised return", "n/a" if normalised is None else f"{normalised:.3f}"),
        ("expert / random return", f"{summary['expert_return']:.1f} / {summary['random_return']:.1f}"),
        ("mean action difference", f"{summary['mean_action_difference']:.4f}"),
    ]
    width = max(len(name) for name, _ in rows)
    print("\n" + "\n".join(f"{name:<{width}}  {value}" for name, value in rows))
    print(f"\nCheckpoint: {checkpoint}\nReports: {lerobot_eval / 'eval_info.json'}, "
          f"{swarmbc_eval / 'swarmbc_eval_info.json'}, {swarmbc_eval / 'action_difference.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
