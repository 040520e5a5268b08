# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""The real `lerobot-train` finds the plugin after install, trains, checkpoints and resumes."""

import json
import subprocess
import sys

import pytest
import torch

from conftest import cli, make_state_dataset, run_cli

TRAIN_FLAGS = ["--policy.type=swarmbc", "--policy.push_to_hub=false", "--policy.device=cpu", "--batch_size=16",
               "--num_workers=0", "--log_freq=5", "--wandb.enable=false"]


def test_plugin_is_discovered_by_distribution_name_without_importing_it():
    code = (
        "import sys\n"
        "from lerobot.configs.policies import PreTrainedConfig\n"
        "from lerobot.envs.configs import EnvConfig\n"
        "from lerobot.utils.import_utils import register_third_party_plugins\n"
        "assert 'swarmbc' not in PreTrainedConfig.get_known_choices()\n"
        "assert 'lerobot_swarmbc' not in sys.modules\n"
        "register_third_party_plugins()\n"
        "print(sorted(PreTrainedConfig.get_known_choices()), sorted(EnvConfig.get_known_choices()))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    policies, envs = out.strip().split("] [")
    assert "'swarmbc'" in policies
    assert "'mujoco'" in envs


def test_distribution_name_is_what_lerobot_imports():
    from importlib.metadata import distribution

    dist = distribution("lerobot_policy_swarmbc")
    assert dist.metadata["Name"] == "lerobot_policy_swarmbc"  # raw, underscores: lerobot does not normalise it


@pytest.fixture(scope="module")
def trained(tmp_path_factory, state_dataset):
    out = tmp_path_factory.mktemp("cli") / "run"
    run_cli([cli("lerobot-train"), *TRAIN_FLAGS, "--dataset.repo_id=local/tiny_state",
             f"--dataset.root={state_dataset}", "--steps=20", "--save_freq=20", f"--output_dir={out}",
             "--policy.n_members=3", "--policy.tau=0.5"], cwd=out.parent)
    return out


def test_lerobot_train_writes_a_loadable_checkpoint(trained, state_dataset):
    from lerobot.configs.policies import PreTrainedConfig
    from lerobot.datasets.lerobot_dataset import LeRobotDatasetMetadata
    from lerobot.policies.factory import make_policy

    from lerobot_swarmbc import SwarmBCPolicy

    model_dir = trained / "checkpoints" / "000020" / "pretrained_model"
    for name in ("config.json", "model.safetensors", "train_config.json", "policy_preprocessor.json",
                 "policy_postprocessor.json"):
        assert (model_dir / name).is_file(), name
    assert json.loads((model_dir / "config.json").read_text())["type"] == "swarmbc"

    policy = SwarmBCPolicy.from_pretrained(model_dir)
    assert (policy.config.n_members, policy.config.tau) == (3, 0.5)
    config = PreTrainedConfig.from_pretrained(model_dir)
    config.pretrained_path = model_dir
    via_factory = make_policy(config, ds_meta=LeRobotDatasetMetadata("local/tiny_state", root=state_dataset))
    batch = {"observation.state": torch.randn(4, 5)}
    torch.testing.assert_close(via_factory.select_action(batch), policy.select_action(batch), rtol=0, atol=0)


def test_resume_continues_from_the_checkpoint(trained):
    config_path = trained / "checkpoints" / "last" / "pretrained_model" / "train_config.json"
    proc = run_cli([cli("lerobot-train"), "--resume=true", f"--config_path={config_path}", "--steps=30",
                    "--save_freq=10"], cwd=trained.parent)
    assert "step:25" in proc.stdout + proc.stderr  # it logged steps past 20, not from 0
    assert not (trained / "checkpoints" / "000010").exists()
    step = json.loads((trained / "checkpoints" / "000030" / "training_state" / "training_step.json").read_text())
    assert step["step"] == 30


@pytest.mark.parametrize(
    ("dataset_kwargs", "message"),
    [({"with_action": False}, "needs an 'action' output feature"),
     ({"with_state": False, "with_image": True}, "SwarmBC is a state policy")],
)
def test_lerobot_train_refuses_datasets_it_cannot_learn_from(tmp_path, dataset_kwargs, message):
    root = tmp_path / "bad"
    make_state_dataset(root, **dataset_kwargs)
    proc = run_cli([cli("lerobot-train"), *TRAIN_FLAGS, "--dataset.repo_id=local/bad", f"--dataset.root={root}",
                    "--steps=2", f"--output_dir={tmp_path / 'out'}"], cwd=tmp_path, expect_ok=False)
    assert proc.returncode != 0
    assert message in proc.stdout + proc.stderr
    assert not (tmp_path / "out" / "checkpoints").exists()


def test_a_built_wheel_ships_a_discoverable_plugin(tmp_path):
    """The regular (non-editable) install: the wheel's files alone register the policy and carry the card template."""
    import zipfile

    from conftest import REPO

    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w",
                    str(tmp_path / "dist"), str(REPO)], check=True, capture_output=True)
    wheel = next((tmp_path / "dist").glob("lerobot_policy_swarmbc-*.whl"))
    site = tmp_path / "site"
    zipfile.ZipFile(wheel).extractall(site)
    code = (
        "import lerobot_swarmbc, importlib.resources as r\n"
        "from lerobot.configs.policies import PreTrainedConfig\n"
        "from lerobot.utils.import_utils import register_third_party_plugins\n"
        "register_third_party_plugins()\n"
        "print(lerobot_swarmbc.__file__)\n"
        "print('swarmbc' in PreTrainedConfig.get_known_choices())\n"
        "print(r.files('lerobot_swarmbc').joinpath('templates/swarmbc_modelcard.md').is_file())\n"
    )
    env = {**__import__("os").environ, "PYTHONPATH": str(site)}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, env=env,
                         cwd=tmp_path).stdout.split()
    assert out[0].startswith(str(site))
    assert out[1:] == ["True", "True"]


@pytest.mark.parametrize("env", ["hopper", "walker2d", "halfcheetah", "ant"])
def test_shipped_configs_parse_with_the_papers_defaults(env):
    import draccus
    from lerobot.configs.train import TrainPipelineConfig

    import lerobot_swarmbc  # noqa: F401  (registers the swarmbc and mujoco types, as the CLIs' plugin loader does)
    from conftest import REPO

    cfg = draccus.parse(TrainPipelineConfig, config_path=REPO / "configs" / f"swarmbc_{env}.yaml",
                        args=["--dataset.root=/nonexistent"])
    assert cfg.policy.type == "swarmbc"
    assert (cfg.policy.n_members, cfg.policy.tau, cfg.policy.hidden_dims) == (4, 0.25, (256, 256))
    assert cfg.env.type == "mujoco" and cfg.env.task.lower().startswith(env)
    assert cfg.batch_size == 256 and cfg.policy.push_to_hub is False


def test_lerobot_train_runs_from_a_shipped_config(tmp_path, hopper_dataset):
    from conftest import REPO

    out = tmp_path / "run"
    run_cli([cli("lerobot-train"), f"--config_path={REPO / 'configs' / 'swarmbc_hopper.yaml'}",
             "--dataset.repo_id=local/hopper", f"--dataset.root={hopper_dataset}",
             f"--env.dataset_root={hopper_dataset}", "--steps=4", "--batch_size=16", "--env_eval_freq=4",
             "--eval.n_episodes=1", "--eval.batch_size=1", "--save_freq=4", f"--output_dir={out}"], cwd=tmp_path)
    assert (out / "checkpoints" / "000004" / "pretrained_model" / "model.safetensors").is_file()
