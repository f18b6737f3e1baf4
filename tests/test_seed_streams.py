"""No training level equals an evaluation level, whatever the run's seed.

The shipped evaluation sets are `passnav generate` sets (levels.yaml, parsed by
passnav.levels.shipped). A curriculum's
generator seed is its base seed plus ``run.seed``, so a run can be given exactly the seed of
an evaluation set; its levels still come from the training stream.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from passnav.curriculum.config import CurriculumSettings
from passnav.curriculum.schedulers import make_scheduler
from passnav.levels import shipped
from passnav.levels.generator import GeneratorConfig, layout

REPO = Path(__file__).resolve().parents[1]


def _shipped_sets() -> list[tuple[str, GeneratorConfig, int]]:
    """(name, generator config, count) of each shipped set, parsed by the package's own code."""
    out = []
    for name, args in shipped.shipped_sets().items():
        cfg, count, _ = shipped.generator_options(args)
        out.append((name, cfg, count))
    return out


def _key(level) -> tuple:
    return tuple((w.passage.shape, w.passage.y, w.passage.z, w.passage.size, w.x)
                 for w in level.walls)


SETS = _shipped_sets()


def test_levels_yaml_lists_the_three_shipped_sets():
    assert {s[0] for s in SETS} >= {"main", "gen1", "gen2"}


@pytest.mark.parametrize("name, cfg, count", SETS, ids=[s[0] for s in SETS])
@pytest.mark.parametrize("kind", ["plr", "random", "ladder"])
def test_a_run_seeded_onto_an_evaluation_set_never_regenerates_it(kind, name, cfg, count):
    seed = cfg.seed
    evaluation = {_key(layout(cfg, i)) for i in range(count)}
    generator = cfg.model_dump(exclude={"seed"})  # the evaluation set's own distribution
    if kind == "plr":
        settings = CurriculumSettings(kind="plr", plr={"generator": generator})
        base = settings.plr.seed
    elif kind == "random":
        settings = CurriculumSettings(kind="random", random=generator)
        base = settings.random.seed
    else:  # a one-stage ladder whose stage is the evaluation set's distribution
        settings = CurriculumSettings(kind="ladder", ladder={
            "stages": [{"name": "full", "generator": generator}]})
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
