# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""`swarmbc-push`: publish an existing SwarmBC checkpoint on the Hub, with its evaluation on the model card.

`lerobot-train --policy.push_to_hub=true` pushes at the end of training, before any evaluation. This pushes a
checkpoint folder (`.../checkpoints/<step>/pretrained_model`) as LeRobot does (one commit of config, weights, train
config, processors and card), and with `--eval-dir` (a `swarmbc-eval` output folder) adds the evaluation results and
plot.
"""

import argparse
import json
import shutil
import sys
import tempfile
from pathlib import Path

from .evaluate import ACTION_DIFFERENCE_PLOT, SWARMBC_EVAL_INFO
from .model_card import make_model_card, training_summary

CHECKPOINT_PATTERNS = ("config.json", "model.safetensors", "train_config.json", "policy_*.json", "policy_*.safetensors")


def _dataset_meta(train_config: dict):
    dataset = train_config.get("dataset") or {}
    root = dataset.get("root")
    if not root or not Path(root).is_dir():
        return None
    from lerobot.datasets.dataset_metadata import LeRobotDatasetMetadata

    return LeRobotDatasetMetadata(dataset.get("repo_id"), root=root)


def push_checkpoint(
    checkpoint: str | Path,
    repo_id: str,
    eval_dir: str | Path | None = None,
    private: bool = False,
    license: str | None = "apache-2.0",
    tags: list[str] | None = None,
) -> str:
    """Uploads `checkpoint` (and `eval_dir`'s report) to the model repo `repo_id`; returns the commit URL."""
    from huggingface_hub import HfApi

    from .modeling_swarmbc import SwarmBCPolicy

    checkpoint = Path(checkpoint)
    if not (checkpoint / "config.json").is_file() or not (checkpoint / "model.safetensors").is_file():
        raise ValueError(
            f"{checkpoint} is not a policy checkpoint (no config.json and model.safetensors): pass the "
            "'pretrained_model' folder, e.g. outputs/train/<run>/checkpoints/last/pretrained_model."
        )
    policy = SwarmBCPolicy.from_pretrained(checkpoint)
    policy.config.repo_id = repo_id
    train_config = json.loads((checkpoint / "train_config.json").read_text()) if (
        checkpoint / "train_config.json").is_file() else {}
    evaluation = None
    if eval_dir is not None:
        report = Path(eval_dir) / SWARMBC_EVAL_INFO
        if not report.is_file():
            raise ValueError(f"No {SWARMBC_EVAL_INFO} in {eval_dir}: pass the --output_dir of a swarmbc-eval run.")
        evaluation = json.loads(report.read_text())["aggregated"]
    card = make_model_card(
        policy.config,
        (train_config.get("dataset") or {}).get("repo_id"),
        license=license,
        tags=tags,
        training=training_summary(train_config) if train_config else None,
        dataset_meta=_dataset_meta(train_config),
        evaluation=evaluation,
    )
    api = HfApi()
    repo_id = api.create_repo(repo_id=repo_id, private=private, exist_ok=True).repo_id
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        for pattern in CHECKPOINT_PATTERNS:
            for path in checkpoint.glob(pattern):
                shutil.copy2(path, folder / path.name)
        card.save(str(folder / "README.md"))
        if eval_dir is not None:
            for name in (SWARMBC_EVAL_INFO, ACTION_DIFFERENCE_PLOT, "eval_info.json"):
                if (Path(eval_dir) / name).is_file():
                    (folder / "eval").mkdir(exist_ok=True)
                    shutil.copy2(Path(eval_dir) / name, folder / "eval" / name)
        commit = api.upload_folder(
            repo_id=repo_id,
            repo_type="model",
            folder_path=folder,
            commit_message="Upload SwarmBC policy" + (" with evaluation" if evaluation else ""),
        )
    return commit.commit_url


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="swarmbc-push", description=__doc__.splitlines()[0])
    parser.add_argument("checkpoint", help="a 'pretrained_model' folder written by lerobot-train")
    parser.add_argument("--repo-id", required=True, help="<user>/<model>")
    parser.add_argument("--eval-dir", help="the --output_dir of a swarmbc-eval run, for the card's results")
    parser.add_argument("--private", action="store_true")
    parser.add_argument("--license", default="apache-2.0")
    parser.add_argument("--tags", nargs="*", default=None)
    args = parser.parse_args(argv)
    try:
        url = push_checkpoint(args.checkpoint, args.repo_id, args.eval_dir, args.private, args.license, args.tags)
    except ValueError as exc:
        print(f"swarmbc-push: error: {exc}", file=sys.stderr)
        return 2
    print(f"Pushed {args.checkpoint} to {url}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
