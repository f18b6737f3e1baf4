"""The entry points agree (issue 25): bare ``--curriculum``, ``--preset dagger_pilot`` and ``--algo
dagger`` on the default levels are one run, ``--algo dagger --levels X`` is the pilot's DAgger
on X, and DAgger's validation corridors are split off from the training ones."""

from __future__ import annotations

from pathlib import Path

from passnav.algorithms.dagger.corridors import split_validation
from passnav.training.config import resolve_config, resolve_run


def test_bare_curriculum_preset_pilot_and_algo_dagger_are_one_run():
    bare = resolve_run(None, None, {"curriculum.kind": "random"})  # --curriculum (alone)
    pilot = resolve_run("dagger_quad", None, {})  # the default body's recipe
    dagger = resolve_run(None, None, {"algo": "dagger"})
    assert bare.model_dump() == pilot.model_dump() == dagger.model_dump()
    assert pilot.algo == "dagger" and pilot.curriculum.kind == "random"
    assert resolve_run(None, None, {}).model_dump() == resolve_config("paper").model_dump()


def test_a_named_body_picks_its_own_dagger_recipe():
    """--curriculum --drone quadrotor is the dagger_quad preset (no camera-tilt stand-in on a
    body whose camera tilts with it; gusts of air in m/s for the legacy push), --drone sphere
    the sphere's dagger_pilot."""
    quad = resolve_run(None, None, {"curriculum.kind": "random", "env.drone.model": "quadrotor"})
    assert quad.model_dump() == resolve_config("dagger_quad").model_dump()
    assert quad.env.drone.model == "quadrotor" and quad.dagger.tilt_max == 0.0
    sphere = resolve_run(None, None, {"algo": "dagger", "env.drone.model": "sphere"})
    assert sphere.model_dump() == resolve_config("dagger_pilot").model_dump()
    # the two recipes differ in the body, the tilt stand-in and the wind, and (since
    # 2026-12-25) the quadrotor's fit in bf16 with a validation every 4th round
    a, b = quad.model_dump(), sphere.model_dump()
    assert a["dagger"] == {**b["dagger"], "tilt_max": 0.0, "wind_max": 0.0, "gust_max": 8.0,
                           "val_every": 4}
    assert a["run"] == {**b["run"], "precision": "bf16"}
    assert {k: v for k, v in a.items() if k not in ("env", "dagger", "run")} \
        == {k: v for k, v in b.items() if k not in ("env", "dagger", "run")}
    # PPO presets keep the body they are given
    ppo = resolve_run(None, None, {"curriculum.kind": "plr", "env.drone.model": "quadrotor"})
    assert ppo.algo == "ppo" and ppo.env.drone.model == "quadrotor"


def test_algo_dagger_on_given_levels_is_the_pilot_recipe_there():
    cfg = resolve_run(None, None, {"algo": "dagger", "levels": ["levels/gen1"]})
    pilot = resolve_config("dagger_quad")  # the default body's recipe
    assert cfg.curriculum.kind == "none" and cfg.levels == ["levels/gen1"]
    assert cfg.dagger == pilot.dagger and cfg.env == pilot.env
    assert cfg.settings == pilot.settings and "ppo" not in cfg.model_dump()  # its own only


def test_the_old_preset_names_load_with_a_notice(capsys, monkeypatch):
    import passnav.core.errors

    monkeypatch.setattr(passnav.core.errors, "_SAID", set())
    assert resolve_config("pilot") == resolve_config("dagger_pilot")
    assert resolve_config("pilot_ppo") == resolve_config("ppo_plr")
    err = capsys.readouterr().err
    assert "preset 'pilot' is now 'dagger_pilot'" in err and "'pilot_ppo' is now 'ppo_plr'" in err


def test_validation_corridors_are_held_back_from_training():
    dirs = [Path(f"level_{i:03d}") for i in range(20)]
    train, val = split_validation(dirs, val_levels=20)
    assert len(val) == 4 and train == dirs[:16] and val == dirs[16:]
    assert not set(train) & set(val)
    train, val = split_validation(dirs, val_levels=2)
    assert val == dirs[18:] and train == dirs[:18]


def test_too_few_corridors_validate_on_the_training_ones_and_say_so(capsys, monkeypatch):
    import passnav.core.errors

    monkeypatch.setattr(passnav.core.errors, "_SAID", set())
    dirs = [Path("a"), Path("b")]
    assert split_validation(dirs, val_levels=20) == (dirs, dirs)
    assert "too few to hold validation corridors back" in capsys.readouterr().err
