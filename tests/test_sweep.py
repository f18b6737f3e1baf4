"""passnav sweep / compare: expansion, local and Ray backends, failure handling (issue 7)."""

from __future__ import annotations

import json

import pytest
from helpers import LEVELS, ROOT, passnav

from passnav.core.errors import PassnavError
from passnav.studies.compare import aggregate, write_comparison
from passnav.studies.grid import expand
from passnav.studies.schema import SweepConfig
from passnav.studies.sweep import run_one, run_sweep
from passnav.training.config import resolve_config

LEVEL = str(LEVELS / "main" / "level_000")
TINY = {"ppo.n_steps": 32, "ppo.batch_size": 16, "ppo.n_epochs": 1, "eval_every_updates": 0,
        "levels": [LEVEL], "env.max_steps": 10}


def tiny_sweep(**extra) -> SweepConfig:
    data = {"preset": "fast", "base": TINY, "steps": 32, "seeds": [1, 2],
            "eval": {"levels": [LEVEL], "episodes": 2}, "workers": 2, **extra}
    return SweepConfig.model_validate(data)


def test_expand_grid_rows_and_seeds(tmp_path):
    cfg = SweepConfig.model_validate({
        "rows": [{"name": "PPO", "overrides": {"algo": "ppo"}},
                 {"name": "SAC", "overrides": {"algo": "sac"}}],
        "grid": {"env.frame_stack": [1, 3]}, "seeds": [7, 8], "steps": 100})
    specs = expand(cfg, tmp_path)
    assert len(specs) == 2 * 2 * 2
    assert specs[0].name == "PPO_frame_stack=1_s7" and specs[0].overrides["env.frame_stack"] == 1
    assert all(s.overrides["run.total_timesteps"] == 100 for s in specs)
    assert len({s.out for s in specs}) == 8
    with pytest.raises(ValueError, match="duplicate"):
        SweepConfig.model_validate({"rows": [{"name": "a"}, {"name": "a"}]})
    with pytest.raises(PassnavError, match="same directory"):
        expand(SweepConfig.model_validate({"rows": [{"name": "a b"}, {"name": "a_b"}]}), tmp_path)
    # run_name: the folders of a one-row study may drop the row; it must name the seed
    one = expand(SweepConfig.model_validate({"seeds": [7], "run_name": "s{seed}"}), tmp_path)
    assert [s.name for s in one] == ["s7"] and one[0].out.endswith("runs/s7")
    with pytest.raises(PassnavError, match="same directory"):
        expand(SweepConfig.model_validate({"rows": [{"name": "a"}, {"name": "b"}],
                                           "run_name": "s{seed}"}), tmp_path)
    for bad in ("run", "{row}", "{row}_{step}"):
        with pytest.raises(ValueError, match="run_name"):
            SweepConfig.model_validate({"run_name": bad})


def _numbers(results):
    return [(r["name"], r["eval"], r["final_policy_loss"], r["final_value_loss"], r["steps"])
            for r in results]


@pytest.mark.slow
def test_local_and_ray_backends_give_the_same_results(tmp_path):
    ray = pytest.importorskip("ray")
    local = run_sweep(tiny_sweep(), tmp_path / "local")
    assert [r["status"] for r in local] == ["ok", "ok"]
    assert (tmp_path / "local" / "sweep.csv").read_text().count("\n") == 3
    # a rerun skips finished runs and returns the same numbers
    assert _numbers(run_sweep(tiny_sweep(), tmp_path / "local")) == _numbers(local)
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        remote = run_sweep(tiny_sweep(backend="ray"), tmp_path / "ray")
    finally:
        ray.shutdown()
    assert _numbers(remote) == _numbers(local)
    # each run directory is complete
    run = tmp_path / "ray" / "runs" / "base_s1"
    for name in ("config.yaml", "metrics.csv", "result.json", "checkpoints/final.pt"):
        assert (run / name).exists(), name


@pytest.mark.slow
def test_a_failed_run_is_retried_once_and_does_not_stop_the_sweep(tmp_path):
    cfg = tiny_sweep(rows=[{"name": "good"},
                           {"name": "bad", "overrides": {"levels": [str(tmp_path / "missing")]}}],
                     seeds=[1])
    results = run_sweep(cfg, tmp_path / "s")
    by = {r["row"]: r for r in results}
    assert by["good"]["status"] == "ok" and by["good"]["attempts"] == 1
    assert by["bad"]["status"] == "failed" and by["bad"]["attempts"] == 2
    assert "missing" in by["bad"]["error"]
    table = aggregate(results)
    assert [t["row"] for t in table] == ["good"]
    js, cs, md, png = write_comparison(results, tmp_path / "s")  # passnav compare's files
    assert json.loads(js.read_text()) == table and "good" in md.read_text()
    assert png.name == "compare_curves.png" and png.stat().st_size > 1000


@pytest.mark.slow
def test_a_larger_budget_continues_the_runs(tmp_path):
    first = run_sweep(tiny_sweep(seeds=[1], workers=1), tmp_path / "s")
    assert first[0]["steps"] == 32
    # run.snapshots keeps update 1's checkpoint; a condition evaluates it, not final.pt
    early = {"name": "early", "checkpoint": "update_0001", "levels": [LEVEL], "episodes": 1}
    (spec,) = expand(tiny_sweep(seeds=[1], workers=1, steps=64,
                                base={**TINY, "run.snapshots": [1]},
                                eval={"levels": [LEVEL], "episodes": 2, "conditions": [early]}),
                     tmp_path / "s2")
    assert run_one(spec)["status"] == "ok"  # in this process: no worker to start
    run = tmp_path / "s2" / "runs" / "base_s1"
    assert sorted(p.name for p in (run / "checkpoints").glob("update_*")) == ["update_0001.pt"]
    report = json.loads((run / "eval_early.json").read_text())
    assert report["meta"]["policy"].endswith("update_0001.pt")
    more = run_sweep(tiny_sweep(seeds=[1], workers=1, steps=64), tmp_path / "s")
    assert more[0]["status"] == "ok" and more[0]["steps"] == 64 and more[0]["budget"] == 64
    metrics = (tmp_path / "s" / "runs" / "base_s1" / "metrics.csv").read_text().splitlines()
    assert [line.split(",")[0] for line in metrics[1:]] == ["1", "2"]
    with pytest.raises(ValueError, match="counted from 1"):
        resolve_config("fast", None, {"run.snapshots": [0]})
    # a row that continues another study's run: a copy, resumed to this sweep's budget
    source = tmp_path / "s2" / "runs" / "base_s{seed}"
    (spec,) = expand(tiny_sweep(seeds=[1], workers=1, steps=96,
                                rows=[{"name": "longer", "continues": str(source)}]),
                     tmp_path / "s3")
    cont = run_one(spec)  # in this process: no worker to start
    assert cont["status"] == "ok", cont.get("error")
    assert cont["steps"] == 96 and cont["budget"] == 96
    copy = tmp_path / "s3" / "runs" / "longer_s1"
    assert not (copy / "eval_early.json").exists()  # the source's evaluations stay behind
    assert len((copy / "metrics.csv").read_text().splitlines()) == 4  # 2 copied + 1 more
    assert len((run / "metrics.csv").read_text().splitlines()) == 3  # the source untouched
    # a row that evaluates a policy file: no training, the same evaluations
    shipped = "policies/paper_s{seed}/policy.pt"
    def policy_row(**eval_):  # in this process: no worker to start
        (spec,) = expand(SweepConfig.model_validate({
            "rows": [{"name": "shipped", "policy": str(ROOT / shipped)}], "seeds": [2024],
            "eval": {"levels": [LEVEL], "episodes": 1, **eval_}}), tmp_path / "s4")
        return run_one(spec)

    with pytest.raises(PassnavError, match="update_0001.pt does not exist"):
        policy_row(conditions=[early])
    ev = policy_row()
    assert ev["status"] == "ok", ev.get("error")
    assert set(ev["eval"]) == {LEVEL} and ev["policy"].endswith("paper_s2024/policy.pt")
    assert not (tmp_path / "s4" / "runs" / "shipped_s2024" / "checkpoints").exists()
    # the privileged teacher, in the default env (blind: no camera), as a study row
    (spec,) = expand(SweepConfig.model_validate({
        "rows": [{"name": "teacher", "teacher": {"closing_time": 1.5, "lookahead": "blend"}}],
        "seeds": [0], "eval": {"levels": [], "conditions": [
            {"name": "windy", "levels": [LEVEL], "episodes": 2, "wind": 1.0}]}}), tmp_path / "s6")
    ev = run_one(spec)
    assert ev["algo"] == "teacher" and ev["eval"][f"windy:{LEVEL}"]["success_rate"] == 1.0
    meta = json.loads((tmp_path / "s6" / "runs" / "teacher_s0" / "eval_windy.json").read_text())
    assert meta["meta"]["policy"] == "scripted:teacher" and meta["meta"]["wind"] == 1.0
    with pytest.raises(ValueError, match="lookahead"):
        SweepConfig.model_validate({"rows": [{"name": "t", "teacher": {"lookahead": "far"}}]})
    # several files: an ensemble (the mean of their actions), evaluated in each condition
    (spec,) = expand(SweepConfig.model_validate({
        "rows": [{"name": "pair", "policy": [str(ROOT / shipped)] * 2}], "seeds": [2024],
        "eval": {"levels": [], "conditions": [{**early, "checkpoint": "final"}]}}),
        tmp_path / "s5")
    ev = run_one(spec)
    assert set(ev["eval"]) == {f"early:{LEVEL}"} and ev["policy"].count(" + ") == 1
    report = json.loads((tmp_path / "s5" / "runs" / "pair_s2024" / "eval_early.json").read_text())
    assert report["meta"]["policy"].count("paper_s2024/policy.pt") == 2
    with pytest.raises(ValueError, match="continues takes the run's own config"):
        SweepConfig.model_validate({"rows": [{"name": "x", "continues": "r", "preset": "fast"}]})


@pytest.mark.slow
def test_a_dagger_study_evaluates_its_conditions_and_times_its_training(tmp_path):
    """eval.conditions: named evaluations (wind, the run's own training corridors) written in
    full with their difficulty bins; a DAgger run's final.pt is the one evaluated; the
    training's CPU seconds land in train_time.json and result.json. A row's own run YAML
    applies, and ``publish`` copies each run's small files (never its checkpoints) and the
    summary."""
    arm = tmp_path / "arm.yaml"
    arm.write_text("dagger: {max_updates_per_round: 2}\n")
    cfg = SweepConfig.model_validate({
        "preset": "dagger_pilot", "steps": 200, "seeds": [3], "workers": 1,
        "rows": [{"name": "base", "config": str(arm)}], "publish": str(tmp_path / "pub"),
        "level_sets": {"tiny": {"args": ["--shape", "cube", "--count", "1", "--seed", "7",
                                         "--walls", "1", "--no-map"]}},
        "base": {"dagger.steps_per_round": 100, "dagger.batch_size": 32,
                 "dagger.train_levels": 3, "dagger.val_levels": 1,
                 "curriculum.random.walls": 1},
        "eval": {"levels": [LEVEL], "episodes": 2,
                 "conditions": [
                     {"name": "windy", "levels": [LEVEL], "episodes": 2, "wind": 1.0,
                      "tilt": 0.1},
                     {"name": "train_gap", "levels": ["{run}/levels/train"], "episodes": 3,
                      "max_steps": "auto"},
                     {"name": "own", "levels": ["{sweep}/levels/tiny"], "episodes": 1}]}})
    (result,) = run_sweep(cfg, tmp_path / "s")
    assert result["status"] == "ok", result.get("error")
    run = tmp_path / "s" / "runs" / "base_s3"
    # keyed as written ({run} kept), so the seeds of a study share one key
    assert set(result["eval"]) == {LEVEL, f"windy:{LEVEL}", "train_gap:{run}/levels/train",
                                   "own:{sweep}/levels/tiny"}
    assert (tmp_path / "s" / "levels" / "tiny" / "level_000" / "level.yaml").exists()
    gap = json.loads((run / "eval_train_gap.json").read_text())
    assert gap["results"][0]["episodes_per_set"] == 3 and "by_difficulty" in gap["results"][0]
    assert json.loads((run / "eval_windy.json").read_text())["meta"]["wind"] == 1.0
    times = json.loads((run / "train_time.json").read_text())
    assert times["train_cpu_s"] > 0 and times["sessions"] == 1 and times["finished"]
    assert result["train_cpu_s"] == times["train_cpu_s"]
    summary = json.loads((tmp_path / "s" / "seeds.json").read_text())
    gap = next(e for e in summary if e["evaluation"].startswith("train_gap:"))
    assert gap["seeds"] == [3] and gap["success_min"] == gap["success_per_seed"][0]
    assert gap["train_cpu_min_per_seed"][0] > 0
    assert "**min**" in (tmp_path / "s" / "seeds.md").read_text()
    assert "max_updates_per_round: 2" in (run / "config.yaml").read_text()  # the row's YAML
    pub = tmp_path / "pub"
    assert sorted(p.name for p in (pub / "base_s3").iterdir()) == sorted(
        ["config.yaml", "metrics.csv", "training_curves.png", "train_time.json", "result.json",
         "teacher_check.json", "eval_windy.json", "eval_windy.csv", "eval_train_gap.json",
         "eval_train_gap.csv", "eval_own.json", "eval_own.csv",
         *[p.name for p in run.glob("eval_*.png")]])
    with pytest.raises(ValueError, match="unsupported option '--bogus'"):
        SweepConfig.model_validate({"level_sets": {"x": {"args": ["--bogus"]}}})
    assert (pub / "seeds.md").read_bytes() == (tmp_path / "s" / "seeds.md").read_bytes()
    # `passnav report` rewrites the same bytes from sweep.json alone
    before = (tmp_path / "s" / "seeds.md").read_bytes()
    (tmp_path / "s" / "seeds.md").unlink()
    r = passnav("report", tmp_path / "s")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "s" / "seeds.md").read_bytes() == before
    r = passnav("report", tmp_path / "nothing")
    assert r.returncode == 2 and "sweep.json" in r.stderr and "Traceback" not in r.stderr
    with pytest.raises(ValueError, match="duplicate"):
        SweepConfig.model_validate({"eval": {"conditions": [{"name": "a", "levels": ["x"]},
                                                            {"name": "a", "levels": ["y"]}]}})


def test_publish_summary_false_copies_the_runs_alone(tmp_path):
    """Sweeps that publish their runs to one directory (experiments/table2/offpolicy_*.yaml)
    set publish_summary: false, so one's sweep.json never overwrites another's."""
    from passnav.studies.sweep import publish_run

    run, out = tmp_path / "s" / "runs" / "a_s1", tmp_path / "s"
    run.mkdir(parents=True)
    (run / "config.yaml").write_text("algo: sac\n")
    (out / "sweep.json").write_text("[]")
    publish_run(run, None, tmp_path / "pub")
    assert (tmp_path / "pub" / "a_s1" / "config.yaml").is_file()
    assert not (tmp_path / "pub" / "sweep.json").exists()
    publish_run(run, out, tmp_path / "pub")
    assert (tmp_path / "pub" / "sweep.json").read_text() == "[]"
    assert SweepConfig.model_validate({"publish_summary": False}).publish_summary is False


def test_a_resumed_sweep_redoes_only_the_evaluations_it_had_not_finished(tmp_path, monkeypatch):
    """A sweep killed between two evaluations of a run keeps the finished one: the rerun reads
    RUN/eval_NAME.json back (same settings, same level sets) and flies only what is missing;
    other settings, or a policy newer than the file, are flown again."""
    import passnav.evaluation.conditions as conditions

    shipped = str(ROOT / "policies" / "paper_s2024" / "policy.pt")
    conds = [{"name": "calm", "levels": [LEVEL], "episodes": 2, "seed": 3},
             {"name": "windy", "levels": [LEVEL], "episodes": 2, "seed": 3, "wind": 1.0}]

    def study(conditions):
        (spec,) = expand(SweepConfig.model_validate({
            "rows": [{"name": "shipped", "policy": shipped}], "seeds": [2024],
            "eval": {"levels": [], "conditions": conditions}}), tmp_path / "s")
        return spec

    first = run_one(study(conds))
    assert first["status"] == "ok", first.get("error")
    run = tmp_path / "s" / "runs" / "shipped_s2024"
    (run / "result.json").unlink()  # killed after both files were written
    (run / "eval_windy.json").unlink()  # ... or before the second one
    flown = []
    real = conditions.evaluate_levels
    monkeypatch.setattr(conditions, "evaluate_levels",
                        lambda *a, **k: flown.append(a[2]) or real(*a, **k))
    again = run_one(study(conds))
    assert again["eval"] == first["eval"] and flown == [LEVEL]  # windy only
    (run / "result.json").unlink()
    flown.clear()
    changed = [conds[0], {**conds[1], "episodes": 3}]
    assert run_one(study(changed))["status"] == "ok" and flown == [LEVEL]  # windy again
