"""No training level equals an evaluation level, whatever the run's seed.

The shipped evaluation sets are `passnav generate` sets (levels.yaml). A curriculum's
generator seed is its base seed plus ``ppo.seed``, so a run can be given exactly the seed of
an evaluation set; its levels still come from the training stream.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from passnav.core.files import read_yaml
from passnav.curriculum.config import CurriculumSettings
from passnav.curriculum.schedulers import make_scheduler
from passnav.levels.generator import GeneratorConfig, layout

REPO = Path(__file__).resolve().parents[1]


def _shipped_sets() -> list[tuple[str, str, int, int]]:
    """(name, shape, seed, count) of each set in levels.yaml."""
    out = []
    for name, spec in read_yaml(REPO / "levels.yaml").items():
        args = [str(a) for a in spec["args"]]
        opt = {args[i].lstrip("-"): args[i + 1] for i in range(0, len(args), 2)}
        out.append((name, opt.get("shape", "cube"), int(opt["seed"]), int(opt.get("count", 1))))
    return out


def _key(level) -> tuple:
    return tuple((w.passage.shape, w.passage.y, w.passage.z, w.passage.size, w.x)
                 for w in level.walls)


SETS = _shipped_sets()


def test_levels_yaml_lists_the_three_shipped_sets():
    assert {s[0] for s in SETS} >= {"main", "gen1", "gen2"}


@pytest.mark.parametrize("name, shape, seed, count", SETS)
@pytest.mark.parametrize("kind", ["plr", "random", "ladder"])
def test_a_run_seeded_onto_an_evaluation_set_never_regenerates_it(kind, name, shape, seed, count):
    evaluation = {_key(layout(GeneratorConfig(shape=shape, seed=seed), i)) for i in range(count)}
    if kind == "plr":
        settings = CurriculumSettings(kind="plr", plr={"generator": {"shape": shape}})
        base = settings.plr.seed
    elif kind == "random":
        settings = CurriculumSettings(kind="random", random={"shape": shape})
        base = settings.random.seed
    else:  # a one-stage ladder whose stage is the evaluation set's distribution
        settings = CurriculumSettings(kind="ladder", ladder={
            "stages": [{"name": "full", "generator": {"shape": shape}}]})
        base = settings.ladder.seed
    run_seed = seed - base  # the run's levels then use exactly the evaluation set's seed
    scheduler = make_scheduler(settings, run_seed)
    choices = [scheduler.sample() for _ in range(count)]
    assert all(c.config.seed == seed for c in choices)
    assert sorted(c.index for c in choices)[:count] == list(range(count))
    # without the training stream the run would have drawn the evaluation set itself
    assert {_key(layout(c.config, c.index)) for c in choices} == evaluation
    trained = {_key(layout(c.config, c.index, training=True)) for c in choices}
    assert not trained & evaluation
