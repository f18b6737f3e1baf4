"""Success by difficulty (issue 26): the four measures and their bins on hand-built corridors
with known answers, and the report every evaluation carries."""

from __future__ import annotations

import math

import pytest

from passnav.evaluation.difficulty import bin_of, measures, success_by_difficulty
from passnav.levels.generator import GeneratorConfig, layout
from passnav.levels.model import LEVEL_FILE, Passage


def corridor(tmp_path, name, walls):
    """A level.yaml with ``walls`` = [(x, shape, size, y, z)] on the generator's corridor."""
    base = layout(GeneratorConfig(walls=len(walls), seed=1))
    new = [base.walls[i].model_copy(update={
        "x": x, "passage": Passage(shape=shape, size=size, y=y, z=z)})
        for i, (x, shape, size, y, z) in enumerate(walls)]
    exit_x = new[-1].x + new[-1].thickness / 2 + 0.4
    corr = base.corridor.model_copy(update={"length": exit_x + 1.0})
    level = base.model_copy(update={"name": name, "walls": new, "exit_x": exit_x,
                                    "corridor": corr})
    level = type(level).model_validate(level.model_dump())  # the geometry rules hold
    path = tmp_path / name
    path.mkdir()
    (path / LEVEL_FILE).write_text(level.to_yaml())
    return level, path


def test_the_four_measures_of_a_hand_built_corridor(tmp_path):
    one, _ = corridor(tmp_path, "one", [(5.0, "cube", 1.2, 0.0, 2.0)])
    three, _ = corridor(tmp_path, "three", [(4.0, "cube", 2.0, 0.0, 2.0),
                                            (6.5, "sphere", 2.0, 1.2, 2.0),
                                            (11.0, "cube", 2.4, 1.2, 2.6)])
    m1, m3 = measures(one), measures(three)
    assert m1["passage"] == 1.2 and math.isnan(m1["spacing"]) and m1["walls"] == 1
    assert m1["offset"] == 0.0
    t = three.walls[1].thickness  # a sphere's hole is narrowest at the wall faces
    assert m3["passage"] == pytest.approx(2 * math.sqrt(1.0 - (t / 2) ** 2))
    assert m3["spacing"] == pytest.approx(2.5) and m3["walls"] == 3
    assert m3["offset"] == pytest.approx(1.2)  # (0, 2) -> (1.2, 2): 1.2; then 0.6
    assert bin_of("passage", m3["passage"])[0] == "1.8-2.0"
    assert bin_of("spacing", m3["spacing"])[0] == "2.5-3.0"
    assert bin_of("offset", m3["offset"])[0] == "1.0-1.5"
    assert bin_of("passage", 0.5)[0] == "<0.6" and bin_of("passage", 2.5)[0] == "2.4+"
    assert bin_of("walls", 3.0)[0] == "3" and bin_of("walls", 15.0)[0] == "15+"
    assert bin_of("spacing", math.nan)[0] == "single wall"


def test_success_by_difficulty_weights_episodes_and_orders_bins(tmp_path):
    _, one = corridor(tmp_path, "one", [(5.0, "cube", 1.2, 0.0, 2.0)])
    _, three = corridor(tmp_path, "three", [(4.0, "cube", 2.0, 0.0, 2.0),
                                            (6.5, "sphere", 2.0, 1.2, 2.0),
                                            (11.0, "cube", 2.4, 1.2, 2.6)])
    outcomes = [(one, True), (one, False), (three, True), (three, True), (three, True),
                (three, False)]
    by = success_by_difficulty(outcomes)
    assert [(r["bin"], r["corridors"], r["episodes"], r["success"]) for r in by["walls"]] == [
        ("1", 1, 2, 0.5), ("3", 1, 4, 0.75)]
    assert [r["bin"] for r in by["passage"]] == ["1.2-1.4", "1.8-2.0"]
    assert [r["bin"] for r in by["spacing"]] == ["single wall", "2.5-3.0"]
    assert [(r["bin"], r["success"]) for r in by["offset"]] == [("0.0-0.5", 0.5),
                                                                 ("1.0-1.5", 0.75)]
    assert set(success_by_difficulty(outcomes, which=["walls"])) == {"walls"}


def test_every_evaluation_reports_success_by_difficulty():
    from helpers import LEVELS

    from passnav.evaluation.evaluate import EvalRequest, evaluate
    from passnav.evaluation.policies import PolicySpec

    summary, episodes = evaluate(EvalRequest(PolicySpec(scripted="straight"),
                                             str(LEVELS / "main"), sets=1, episodes=4, workers=1))
    by = summary["by_difficulty"]
    assert set(by) == {"passage", "spacing", "walls", "offset"}
    for rows in by.values():
        assert sum(r["episodes"] for r in rows) == 4
    assert by["walls"] == [{"bin": "5", "lo": 5.0, "hi": 6.0,
                            "corridors": len({e.level for e in episodes}), "episodes": 4,
                            "success": summary["success"]["mean"]}]
