"""Run directories: kill-and-resume, checkpoint integrity, divergence, config errors."""

import csv
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time
from functools import partial
from pathlib import Path

import numpy as np
import pytest
import torch
import yaml
from rl_toy_env import make_toy_env

from passnav.algorithms.ppo.learner import TrainingDiverged
from passnav.rl.checkpoint import (
    CheckpointError,
    load_checkpoint,
    load_policy,
    rng_state,
    set_rng_state,
)
from passnav.training.config import ConfigError, TrainConfig, resolve_config, resolve_resume_config
from passnav.training.run_dir import RunExistsError
from passnav.training.train import train

REPO = Path(__file__).resolve().parents[1]
TESTS = Path(__file__).resolve().parent
TINY = {
    "ppo.n_steps": 64,
    "ppo.batch_size": 32,
    "ppo.n_epochs": 2,
    "ppo.learning_rate": 3e-4,
    "run.total_timesteps": 128,
    "run.torch_threads": 1,
    "eval_every_updates": 0,
}


def tiny_config(**overrides) -> TrainConfig:
    return resolve_config("paper", overrides={**TINY, **overrides})


def metrics_updates(run: Path) -> list[int]:
    with (run / "metrics.csv").open() as f:
        return [int(row["update"]) for row in csv.DictReader(f)]


SUBPROCESS = """
import json, sys
sys.path[:0] = sys.argv[3:5]
from functools import partial
from rl_toy_env import make_toy_env
from passnav.training.config import TrainConfig
from passnav.training.train import train
cfg = TrainConfig.model_validate(json.loads(sys.argv[1]))
train(cfg, sys.argv[2], make_env=partial(make_toy_env, step_sleep=0.01), progress=False)
"""


@pytest.mark.slow
def test_kill_and_resume(tmp_path):
    cfg = tiny_config(**{"run.total_timesteps": 64 * 12})
    run = tmp_path / "run"
    proc = subprocess.Popen(
        [sys.executable, "-c", SUBPROCESS, cfg.model_dump_json(), str(run), str(REPO), str(TESTS)],
        cwd=REPO,
    )
    last = run / "checkpoints" / "last.pt"
    deadline = time.monotonic() + 60
    while not last.exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert last.exists(), "no checkpoint appeared"
    assert not (run / "checkpoints" / "final.pt").exists(), "run finished before the kill"
    killed_at = load_checkpoint(last)
    assert 1 <= killed_at["update"] < 12
    assert killed_at["global_step"] == 64 * killed_at["update"]

    twin = tmp_path / "twin"
    shutil.copytree(run, twin)
    result = train(None, run, resume=True, make_env=make_toy_env, progress=False)
    assert result.global_step == 64 * 12 and result.updates == 12
    assert metrics_updates(run) == list(range(1, 13))  # no duplicates, no gaps
    final = load_checkpoint(run / "checkpoints" / "final.pt")
    # Adam's step counters carried on: 12 updates x 2 epochs x 2 minibatches
    assert all(int(s["step"]) == 12 * 2 * 2 for s in final["optimizer"]["state"].values())
    assert (run / "training_curves.png").stat().st_size > 0

    # continuation is a deterministic function of the checkpoint (restored RNG states)
    train(None, twin, resume=True, make_env=make_toy_env, progress=False)
    twin_final = load_checkpoint(twin / "checkpoints" / "final.pt")
    for key, tensor in final["model"].items():
        assert torch.equal(tensor, twin_final["model"][key]), key


def test_resume_restores_weights_and_refuses_other_config(tmp_path):
    run = tmp_path / "run"
    train(tiny_config(**{"run.total_timesteps": 128}), run, make_env=make_toy_env, progress=False)
    before = load_checkpoint(run / "checkpoints" / "last.pt")
    with pytest.raises(ConfigError, match="learning_rate"):
        train(tiny_config(**{"ppo.learning_rate": 1e-3}), run, resume=True, make_env=make_toy_env)
    longer = tiny_config(**{"run.total_timesteps": 192})
    result = train(longer, run, resume=True, make_env=make_toy_env, progress=False)
    assert result.global_step == 192
    assert metrics_updates(run) == [1, 2, 3]
    assert before["update"] == 2


def test_resume_with_a_new_budget_keeps_the_runs_own_settings(tmp_path):
    # `passnav train --out RUN --resume --steps N`: the run's config.yaml is the base layer,
    # not the preset, so a run trained on non-default settings can be extended.
    run = tmp_path / "run"
    train(tiny_config(**{"ppo.learning_rate": 1e-3}), run, make_env=make_toy_env, progress=False)
    cfg = resolve_resume_config(run, overrides={"run.total_timesteps": 192})
    assert cfg.ppo.learning_rate == 1e-3 and cfg.run.total_timesteps == 192
    assert train(cfg, run, resume=True, make_env=make_toy_env, progress=False).global_step == 192
    # a run of before 2026-12-24 (n_envs and init top-level in its config.yaml) resumes too,
    # by its own config or by a requested one in today's layout
    for old, requested in ((tmp_path / "old", None), (tmp_path / "old2", cfg)):
        shutil.copytree(run, old)
        data = yaml.safe_load((old / "config.yaml").read_text())
        data.update({k: data["run"].pop(k) for k in ("n_envs", "init")})
        (old / "config.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
        more = resolve_resume_config(old, overrides={"run.total_timesteps": 256})
        assert more.model_dump() == {**cfg.model_dump(), "run": {**cfg.run.model_dump(),
                                                                  "total_timesteps": 256}}
        result = train(requested and more, old, resume=True, make_env=make_toy_env,
                       progress=False)
        assert result.global_step == (256 if requested else 192)
    with pytest.raises(CheckpointError, match="nothing to resume"):
        resolve_resume_config(tmp_path / "absent", overrides={"run.total_timesteps": 192})


def test_refuses_existing_run(tmp_path):
    (tmp_path / "something").write_text("x")
    with pytest.raises(RunExistsError, match="resume"):
        train(tiny_config(), tmp_path, make_env=make_toy_env, progress=False)


def test_best_checkpoint_and_eval(tmp_path):
    cfg = tiny_config(**{"run.total_timesteps": 128, "eval_every_updates": 1, "eval_episodes": 3})
    result = train(cfg, tmp_path / "run", make_env=make_toy_env, progress=False)
    assert (tmp_path / "run" / "checkpoints" / "best.pt").exists()
    assert result.best_eval is not None and 0.0 <= result.best_eval["eval_success_rate"] <= 1.0
    policy = load_policy(tmp_path / "run" / "checkpoints" / "best.pt")
    assert policy.stack == 1


def test_corrupt_and_foreign_checkpoints(tmp_path):
    run = tmp_path / "run"
    train(tiny_config(), run, make_env=make_toy_env, progress=False)
    good = (run / "checkpoints" / "last.pt").read_bytes()
    corrupt = tmp_path / "corrupt.pt"
    corrupt.write_bytes(good[: len(good) // 2])
    with pytest.raises(CheckpointError, match="corrupt.pt") as caught:
        load_checkpoint(corrupt)
    assert "\n" not in str(caught.value)
    foreign = tmp_path / "foreign.pt"
    torch.save({"state_dict": {"w": torch.zeros(2)}}, foreign)
    with pytest.raises(CheckpointError, match="not a passnav checkpoint"):
        load_checkpoint(foreign)
    torch.save({"format": Path("not allowed by weights_only")}, foreign)
    with pytest.raises(CheckpointError, match="not a readable checkpoint"):
        load_checkpoint(foreign)
    foreign.write_text("model: yes\n")
    with pytest.raises(CheckpointError, match="foreign.pt"):
        load_checkpoint(foreign)
    with pytest.raises(CheckpointError, match="no such"):
        load_checkpoint(tmp_path / "missing.pt")


def test_nan_keeps_last_good_checkpoint(tmp_path):
    run = tmp_path / "run"
    cfg = tiny_config(**{"run.total_timesteps": 64 * 4})
    with pytest.raises(TrainingDiverged):
        train(cfg, run, make_env=partial(make_toy_env, nan_after=100), progress=False)
    last = load_checkpoint(run / "checkpoints" / "last.pt")
    assert last["update"] == 1
    assert all(torch.isfinite(t).all() for t in last["model"].values())
    assert not (run / "checkpoints" / "final.pt").exists()


def test_rng_state_round_trip(tmp_path):
    state = rng_state()
    draws = (torch.rand(3), np.random.rand(3), random.random())
    path = tmp_path / "rng.pt"
    torch.save(state, path)
    set_rng_state(torch.load(path, weights_only=True))
    again = (torch.rand(3), np.random.rand(3), random.random())
    assert torch.equal(draws[0], again[0]) and np.array_equal(draws[1], again[1])
    assert draws[2] == again[2]


def test_config_errors_name_source_field_and_value(tmp_path):
    yaml_file = tmp_path / "run.yaml"
    yaml_file.write_text("ppo:\n  learning_rat: 0.001\n")
    with pytest.raises(ConfigError, match=r"run\.yaml: ppo\.learning_rat = 0\.001"):
        resolve_config(yaml_path=yaml_file)
    with pytest.raises(ConfigError, match=r"command line: ppo\.learning_rate = -0\.1"):
        resolve_config(overrides={"ppo.learning_rate": -0.1})
    with pytest.raises(ConfigError, match=r"batch_size \(4096\) must be <= n_steps"):
        resolve_config(overrides={"ppo.batch_size": 4096})
    with pytest.raises(ConfigError, match="n_envs"):
        resolve_config(overrides={"run.n_envs": 3})
    with pytest.raises(ConfigError, match="unknown preset"):
        resolve_config(preset="nope")
    yaml_file.write_text("ppo: [1, 2\n")
    with pytest.raises(ConfigError, match="invalid YAML"):
        resolve_config(yaml_path=yaml_file)


def test_precedence_flags_over_yaml_over_preset(tmp_path):
    yaml_file = tmp_path / "run.yaml"
    yaml_file.write_text("ppo:\n  n_epochs: 5\n  gamma: 0.9\nrun:\n  n_envs: 2\n")
    cfg = resolve_config("fast", yaml_file, {"ppo.gamma": 0.95})
    assert cfg.ppo.learning_rate == 3e-4  # preset
    assert cfg.ppo.n_epochs == 5 and cfg.run.n_envs == 2  # yaml
    assert cfg.ppo.gamma == 0.95  # flag


def test_two_envs_async(tmp_path):
    cfg = tiny_config(**{"run.n_envs": 2, "run.total_timesteps": 128})
    result = train(cfg, tmp_path / "run", make_env=make_toy_env, progress=False)
    assert result.global_step == 128
    saved = json.loads(json.dumps(load_checkpoint(result.final_checkpoint)["config"]))
    assert saved["run"]["n_envs"] == 2
    assert os.path.exists(tmp_path / "run" / "config.yaml")


def test_the_best_checkpoint_rule_every_runner_shares():
    from passnav.training.periodic_eval import BestEvaluation

    def ev(success, reward):
        return {"eval_success_rate": success, "eval_collision_rate": 1 - success,
                "eval_reward_mean": reward, "eval_length_mean": 50.0}

    best = BestEvaluation()
    assert not best.offer({}, 1)  # not evaluated this update
    assert not best.offer({**ev(0.5, 1.0), "eval_success_rate": float("nan")}, 2)  # DAgger
    assert best.offer(ev(0.2, 5.0), 3) and best.best["update"] == 3
    assert not best.offer(ev(0.2, 4.0), 4)  # same success, less reward
    assert best.offer(ev(0.2, 6.0), 5)  # same success, more reward
    assert best.offer(ev(0.3, -9.0), 6)  # success first
    assert not best.offer(ev(0.3, -9.0), 7)  # a tie keeps the earlier one
    resumed = BestEvaluation(best.best)  # as a checkpoint restores it
    assert not resumed.offer(ev(0.25, 99.0), 8) and resumed.best["update"] == 6
    # DAgger runs before 2026-12-17 saved val_* names
    old = BestEvaluation({"val_success_rate": 0.9, "val_collision_rate": 0.1, "update": 4})
    assert not old.offer(ev(0.8, 9.0), 5) and old.offer(ev(0.95, 0.0), 6)


def test_one_run_state_file_and_the_older_ones_resume_the_same(tmp_path, capsys):
    """checkpoints/last.json says where a run stands (every algorithm writes it through the
    shared loop); a run made before it (its counters in last.pt only) and a run killed
    between last.pt and last.json resume exactly as the intact one."""
    cfg = tiny_config(**{"eval_every_updates": 1, "eval_episodes": 1})
    run = tmp_path / "run"
    first = train(cfg, run, make_env=make_toy_env, progress=False)
    state = json.loads((run / "checkpoints" / "last.json").read_text())
    assert state == {"format": "passnav-run-state-v1", "algo": "ppo", "checkpoint": "last.pt",
                     "update": 2, "global_step": 128, "best_eval": first.best_eval}
    older, behind = tmp_path / "older", tmp_path / "behind"
    shutil.copytree(run, older)
    (older / "checkpoints" / "last.json").unlink()
    shutil.copytree(run, behind)
    (behind / "checkpoints" / "last.json").write_text(json.dumps({**state, "update": 1,
                                                                  "global_step": 64}))
    more = tiny_config(**{"eval_every_updates": 1, "eval_episodes": 1,
                          "run.total_timesteps": 192})
    finals = []
    for r in (run, older, behind):
        result = train(more, r, resume=True, make_env=make_toy_env, progress=False)
        assert result.updates == 3 and metrics_updates(r) == [1, 2, 3]
        finals.append(load_checkpoint(r / "checkpoints" / "final.pt")["model"])
    assert "at update 2, last.json at 1 (a kill between the two)" in capsys.readouterr().err
    for other in finals[1:]:
        assert all(torch.equal(finals[0][k], other[k]) for k in finals[0])
    (run / "checkpoints" / "last.json").write_text("{")
    with pytest.raises(CheckpointError, match="last.json: not a run state"):
        train(None, run, resume=True, make_env=make_toy_env, progress=False)
