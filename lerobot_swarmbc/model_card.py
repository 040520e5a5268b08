# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""The Hub model card of a SwarmBC ensemble: what the method is, N, tau, the data, and evaluation results if any."""

from importlib.resources import files
from pathlib import Path

from huggingface_hub import ModelCard, ModelCardData
from lerobot import __version__ as lerobot_version

from .recording_info import RecordingInfo


def _variant(config) -> str:
    if config.n_members == 1:
        return "plain BC, N = 1"
    if config.tau == 0:
        return f"Ensemble BC, N = {config.n_members}, tau = 0"
    return f"N = {config.n_members}, tau = {config.tau}"


def training_summary(train_config: dict) -> dict:
    """The card's training table from a train config as saved in `train_config.json` (or `asdict` of one)."""
    optimizer = train_config.get("optimizer") or {}
    return {
        "steps": train_config.get("steps"),
        "batch_size": train_config.get("batch_size"),
        "seed": train_config.get("seed"),
        "optimizer": optimizer.get("type"),
        "lr": optimizer.get("lr"),
        "lerobot_version": lerobot_version,
    }


def make_model_card(
    config,
    dataset_repo_id: str | None,
    license: str | None = None,
    tags: list[str] | None = None,
    training: dict | None = None,
    dataset_meta=None,
    evaluation: dict | None = None,
) -> ModelCard:
    """Builds the card from the policy config, a `training_summary`, the dataset metadata when known, and the
    summary written by `swarmbc-eval` (`evaluation`), which replaces the "no evaluation results" line."""
    recording = None
    dataset = None
    if dataset_meta is not None:
        dataset = {
            "repo_id": dataset_meta.repo_id,
            "episodes": dataset_meta.total_episodes,
            "frames": dataset_meta.total_frames,
            "fps": dataset_meta.fps,
        }
        recording = RecordingInfo.load(Path(dataset_meta.root))
    env_task = (evaluation or {}).get("task") or (recording.env_id if recording else "<task, e.g. Hopper-v5>")
    card_data = ModelCardData(
        license=license or "apache-2.0",
        library_name="lerobot",
        pipeline_tag="robotics",
        tags=sorted(set(tags or []) | {"robotics", "lerobot", "swarmbc", "behavior-cloning", "ensemble"}),
        model_name="swarmbc",
        datasets=dataset_repo_id,
    )
    template = files("lerobot_swarmbc").joinpath("templates/swarmbc_modelcard.md").read_text(encoding="utf-8")
    card = ModelCard.from_template(
        card_data,
        template_str=template,
        variant=_variant(config),
        n_members=config.n_members,
        tau=config.tau,
        loss_reduction=config.loss_reduction,
        hidden_dims=" x ".join(str(d) for d in config.hidden_dims),
        activation=config.activation,
        input_features=config.input_features,
        output_features=config.output_features,
        license=license or "apache-2.0",
        dataset=dataset,
        recording=recording,
        training=training,
        policy_repo_id=config.repo_id or "<hf_user>/<policy_repo_id>",
        env_task=env_task,
        evaluation=evaluation,
    )
    return card
