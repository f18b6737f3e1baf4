"""Every committed result stays loadable (issue 25): each ``config.yaml`` under docs/data/ and
policies/ validates (a key that moved since loads with a one-line notice), each study YAML
of experiments/ and docs/data/ validates as a sweep, and each shipped policy loads."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from helpers import ROOT

from passnav.rl.checkpoint import load_policy, policy_config
from passnav.studies.schema import load_sweep_config
from passnav.training.config import TrainConfig

RUN_CONFIGS = sorted(p for d in ("docs/data", "policies") for p in (ROOT / d).rglob("config.yaml"))
POLICIES = sorted((ROOT / "policies").glob("*/policy.pt")) + sorted(
    (ROOT / "passnav/data/policies").glob("*/policy.pt"))


def is_study(data: dict) -> bool:
    return any(k in data for k in ("rows", "grid", "seeds"))


@pytest.mark.parametrize("path", RUN_CONFIGS, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_committed_config_loads(path: Path):
    data = yaml.safe_load(path.read_text())
    if is_study(data):
        load_sweep_config(path)
    else:
        TrainConfig.model_validate(data)


def test_the_moved_dagger_generator_becomes_the_random_curriculum(capsys, monkeypatch):
    import passnav.core.errors

    monkeypatch.setattr(passnav.core.errors, "_SAID", set())  # notices are once per process
    path = ROOT / "docs/data/pilot/s2024/config.yaml"
    data = yaml.safe_load(path.read_text())
    cfg = TrainConfig.model_validate(data)
    assert cfg.curriculum.kind == "random"
    assert cfg.curriculum.random.model_dump(mode="json") == data["dagger"]["generator"]
    assert "dagger.generator is now curriculum.random" in capsys.readouterr().err


@pytest.mark.parametrize("path", POLICIES, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_shipped_policy_loads(path: Path):
    policy = load_policy(path)
    assert policy.obs_shape[0] >= 1
    # and the run config inside it validates, holding its runner's own section only
    cfg = TrainConfig.model_validate(policy_config(path))
    dumped = cfg.model_dump()
    assert cfg.settings is not None and sum(k in dumped for k in ("ppo", "offpolicy", "dagger")) == 1
