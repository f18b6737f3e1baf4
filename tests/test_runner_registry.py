"""One runner contract: an algorithm registered in passnav.training.runners trains through
``passnav train`` with no other edit, and what it writes is an ordinary run."""

from __future__ import annotations

import math

import torch
from helpers import LEVELS
from typer.testing import CliRunner

from passnav.cli import app
from passnav.evaluation.evaluate import EvalRequest, evaluate
from passnav.evaluation.policies import PolicySpec
from passnav.training import runners  # noqa: F401  (the built-in runners)
from passnav.training.registry import BUILTIN_ALGOS, RUNNERS, Runner, RunRequest, register_runner

LEVEL = str(LEVELS / "main" / "level_000")


def _constant(request: RunRequest):
    """A dummy algorithm: a fresh network whose actor flies straight ahead, one 'update' per
    ppo.n_steps env steps, handed to the shared loop as every runner does (the loop writes
    the rows, the evaluations, best / last / final and the run state resume reads)."""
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
    policy = actor_critic_for(env.observation_space.shape, cfg.ppo.log_std_init)
    env.close()
    optimizer = torch.optim.Adam(policy.parameters())
    n, updates = cfg.ppo.n_steps, math.ceil(cfg.run.total_timesteps / cfg.ppo.n_steps)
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


def test_the_builtin_runners_are_the_help_s_list():
    assert tuple(RUNNERS)[:5] == BUILTIN_ALGOS


def test_a_registered_algorithm_trains_through_passnav_train(tmp_path, monkeypatch):
    monkeypatch.setitem(RUNNERS, "constant", None)  # removed again after the test
    register_runner("constant", Runner(_constant, "flies straight"))
    run = tmp_path / "run"
    (tmp_path / "run.yaml").write_text("ppo: {n_steps: 128, batch_size: 64}\n")
    cli = CliRunner()
    args = ["train", "--algo", "constant", "--config", str(tmp_path / "run.yaml"), "--levels",
            LEVEL, "--steps", "256", "--out", str(run), "--no-progress"]
    r = cli.invoke(app, args, prog_name="passnav")
    assert r.exit_code == 0, r.output
    assert (run / "config.yaml").read_text().count("algo: constant") == 1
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
