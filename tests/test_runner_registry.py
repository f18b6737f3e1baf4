"""One runner contract: an algorithm registered in one place (its module and one
:func:`register_runner` line, here this file) trains through ``passnav train`` with its own
settings and no other edit, and what it writes is an ordinary run."""

from __future__ import annotations

import math
import re

import pytest
import torch
from helpers import LEVELS, ROOT
from pydantic import BaseModel, ConfigDict, Field
from typer.testing import CliRunner

from passnav.algorithms import BUILTIN_ALGOS
from passnav.cli import app
from passnav.core.files import read_yaml
from passnav.evaluation.evaluate import EvalRequest, evaluate
from passnav.evaluation.policies import PolicySpec
from passnav.training.config import ConfigError, resolve_config
from passnav.training.registry import RUNNERS, Runner, RunRequest, register_runner

LEVEL = str(LEVELS / "main" / "level_000")


class ConstantSettings(BaseModel):
    """The dummy algorithm's own section (``constant:``): nothing borrowed from PPO."""

    model_config = ConfigDict(extra="forbid")

    steps_per_update: int = Field(64, ge=1, description="Env steps per 'update'.")
    log_std_init: float = Field(0.0, description="The fresh network's action log-std.")


def _check(cfg) -> None:
    """The dummy runner's own check of a whole config."""
    if cfg.constant.steps_per_update % cfg.run.n_envs:
        raise ValueError("constant.steps_per_update must be divisible by n_envs")


def _constant(request: RunRequest):
    """A dummy algorithm: a fresh network whose actor flies straight ahead, one 'update' per
    constant.steps_per_update env steps, handed to the shared loop as every runner does (the
    loop writes the rows, the evaluations, best / last / final and the run state resume
    reads)."""
    from passnav.envs.passage_nav import PassageNavEnv
    from passnav.levels.model import discover_all, load_level
    from passnav.rl.checkpoint import load_checkpoint, training_checkpoint, write_checkpoint
    from passnav.rl.networks import actor_critic_for, policy_actor
    from passnav.training.loop import TrainingLoop

    cfg, ckpt = request.cfg, request.out_dir / "checkpoints"

    def make_env():
        return PassageNavEnv(level=[load_level(p) for p in discover_all(cfg.levels)],
                             config=cfg.env.model_dump(mode="json"))

    env = make_env()
    policy = actor_critic_for(env.observation_space.shape, cfg.settings.log_std_init)
    env.close()
    optimizer = torch.optim.Adam(policy.parameters())
    n = cfg.settings.steps_per_update
    updates = math.ceil(cfg.run.total_timesteps / n)
    done = 0
    if request.state is not None:
        policy.load_state_dict(load_checkpoint(ckpt / "last.pt")["model"])
        done = request.state.update
    with torch.no_grad():
        for p in policy.actor_mean.parameters():
            p.zero_()

    def save(name, path):
        write_checkpoint(training_checkpoint(policy, optimizer, k * n, k,
                                             cfg.model_dump(mode="json")), path)

    loop = TrainingLoop(request, save, columns=("update", "global_step", "eval_success_rate"),
                        total=updates * n, eval_env=make_env, eval_episodes=1, eval_every=2,
                        state=request.state)
    with loop:
        for k in range(done + 1, updates + 1):
            evaluation = loop.evaluate(policy_actor(policy)) if loop.eval_due(k) else {}
            loop.end_update({"update": k, "global_step": k * n}, evaluation, last_due=True)
        k = updates
        return loop.finish(updates, updates * n)


@pytest.fixture
def constant(monkeypatch):
    """The dummy runner, registered for one test (removed again after it)."""
    monkeypatch.setitem(RUNNERS, "constant", None)
    register_runner("constant", Runner(_constant, "flies straight", settings=ConstantSettings,
                                       check=_check))


def test_the_builtin_runners_are_the_help_s_list():
    assert tuple(RUNNERS)[:5] == BUILTIN_ALGOS


def test_a_registered_runner_owns_its_section(constant):
    cfg = resolve_config("paper", overrides={"algo": "constant", "constant.steps_per_update": 32})
    assert cfg.settings == ConstantSettings(steps_per_update=32)
    dumped = cfg.model_dump()
    assert "constant" in dumped and "ppo" not in dumped  # the preset's ppo: is not its own
    with pytest.raises(ConfigError, match=r"constant\.steps_per_updat = 1: Extra inputs"):
        resolve_config("paper", overrides={"algo": "constant", "constant.steps_per_updat": 1})
    with pytest.raises(ConfigError, match="constant.steps_per_update must be divisible"):
        resolve_config("paper", overrides={"algo": "constant", "run.n_envs": 3})
    # a PPO config keeps to its own section
    assert "constant" not in resolve_config("paper").model_dump()


def test_a_registered_algorithm_trains_through_passnav_train(tmp_path, constant):
    run = tmp_path / "run"
    (tmp_path / "run.yaml").write_text("constant: {steps_per_update: 128}\n")
    cli = CliRunner()
    args = ["train", "--algo", "constant", "--config", str(tmp_path / "run.yaml"), "--levels",
            LEVEL, "--steps", "256", "--out", str(run), "--no-progress"]
    r = cli.invoke(app, args, prog_name="passnav")
    assert r.exit_code == 0, r.output
    assert (run / "config.yaml").read_text().count("algo: constant") == 1
    saved = read_yaml(run / "config.yaml")
    assert saved["constant"] == {"steps_per_update": 128, "log_std_init": 0.0}
    assert "ppo" not in saved
    rows = [row.split(",") for row in (run / "metrics.csv").read_text().splitlines()[1:]]
    assert [row[:2] for row in rows] == [["1", "128"], ["2", "256"]]
    assert rows[0][2] == "" and float(rows[1][2]) in (0.0, 1.0)  # evaluated every 2 updates
    assert (run / "checkpoints" / "best.pt").exists()
    assert '"update": 2' in (run / "checkpoints" / "last.json").read_text()
    # resume with a larger budget: the same runner continues from its last.pt
    r = cli.invoke(app, ["train", "--out", str(run), "--resume", "--steps", "384",
                         "--no-progress"], prog_name="passnav")
    assert r.exit_code == 0, r.output
    assert (run / "metrics.csv").read_text().count("\n") == 4
    # what it wrote is an ordinary policy: passnav eval flies it
    summary, _ = evaluate(EvalRequest(PolicySpec(str(run / "checkpoints" / "final.pt")), LEVEL,
                                      sets=1, episodes=2, workers=1))
    assert summary["length"]["mean"] > 0
    # an unregistered name fails in one line
    r = cli.invoke(app, ["train", "--algo", "nope", "--out", str(tmp_path / "x")],
                   prog_name="passnav")
    assert r.exit_code == 2 and "constant" in r.output


def test_only_the_ppo_runner_and_its_config_read_the_ppo_section():
    """Every runner reads its own section: none but PPO's runner and config (and the dated
    conversions of its old layout) reads ``ppo:``
    (DAgger's log-std, the off-policy rows and every check of n_steps are their own)."""
    read = re.compile(r"""(cfg|config|self)\.ppo\b|\[["']ppo["']\]|get\(["']ppo["']""")
    ppo = {f"passnav/algorithms/ppo/{name}.py" for name in  # (and its migrations, the dated
           ("learner", "settings", "runner", "migrations")}  # conversions of what ppo: held)
    found = [f"{path.relative_to(ROOT)}:{n}: {line.strip()}"
             for path in sorted((ROOT / "passnav").rglob("*.py"))
             if str(path.relative_to(ROOT)) not in ppo
             for n, line in enumerate(path.read_text().splitlines(), 1) if read.search(line)]
    assert not found, "\n".join(found)
