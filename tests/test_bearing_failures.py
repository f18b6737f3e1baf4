"""passnav.analysis.bearings (``passnav analyze bearings``): transitions, their bearings and
outcomes, and its files."""

from __future__ import annotations

import json
import math

import numpy as np

from passnav.analysis import bearings as bf
from passnav.levels.generator import GeneratorConfig, layout


def _corridor():
    return layout(GeneratorConfig(walls=3, spacing=(4.0, 4.0), seed=11))


def test_a_transition_reads_its_bearing_at_the_previous_slabs_exit():
    level = _corridor()
    walls = level.walls
    xs = np.linspace(level.start.x, walls[-1].x + 1.0, 400)
    track = np.column_stack([xs, np.zeros_like(xs), np.full_like(xs, 2.0)])  # the centre line
    rows = bf.transitions(track, walls, passed=len(walls))
    assert [r["wall"] for r in rows] == [1, 2, 3] and not any(r["failed"] for r in rows)
    exit_x = walls[0].x + walls[0].thickness / 2
    ref = track[np.nonzero(xs >= exit_x)[0][0]]
    w = walls[1]
    dx = w.x - w.thickness / 2 - ref[0]
    want = math.degrees(math.atan2(math.hypot(w.passage.y, w.passage.z - 2.0), dx))
    assert math.isclose(rows[1]["bearing_deg"], want, abs_tol=0.01)
    assert math.isclose(rows[1]["lateral_deg"], math.degrees(math.atan2(w.passage.y, dx)),
                        abs_tol=0.01)


def test_a_failed_episode_counts_the_transition_it_failed_and_none_after():
    level = _corridor()
    walls = level.walls
    xs = np.linspace(level.start.x, walls[1].x - 0.5, 200)  # ends before wall 2
    track = np.column_stack([xs, np.zeros_like(xs), np.full_like(xs, 2.0)])
    rows = bf.transitions(track, walls, passed=1)
    assert [(r["wall"], r["failed"]) for r in rows] == [(1, False), (2, True)]
    inside = np.linspace(level.start.x, walls[0].x, 50)  # ended inside slab 1
    rows = bf.transitions(np.column_stack([inside, 0 * inside, 0 * inside + 2]), walls, 0)
    assert [(r["wall"], r["failed"]) for r in rows] == [(1, True)]


def test_the_table_bins_by_bearing_and_writes_its_files(tmp_path):
    rows = {"fresh": [{"bearing_deg": 5.0, "failed": False}, {"bearing_deg": 30.0, "failed": True},
                      {"bearing_deg": 31.0, "failed": False}],
            "own": [{"bearing_deg": 50.0, "failed": True}]}
    table = bf.table(rows)
    get = {(r["set"], r["bearing_deg"]): r for r in table}
    assert get[("fresh", "25-35")]["failure_rate"] == 0.5 and get[("fresh", "25-35")]["flown"] == 2
    assert get[("fresh", "0-15")]["failure_rate"] == 0.0
    assert get[("own", ">=45")]["failure_rate"] == 1.0 and get[("own", "0-15")]["flown"] == 0
    md = bf.markdown(table)
    assert "| fresh | 0.000 (0/1) | – (0/0) | 0.500 (1/2) |" in md
    assert bf.plot(table, "t")[:4] == b"\x89PNG"
    bf.write(tmp_path / "t", {"policy": "p"}, rows, "t")
    assert json.loads((tmp_path / "t.json").read_text())["table"] == table
    lines = (tmp_path / "t_transitions.csv").read_text().splitlines()
    assert lines[0] == "set,bearing_deg,failed" and len(lines) == 5
    assert {p.name for p in tmp_path.iterdir()} == {"t.json", "t.csv", "t.md", "t.png",
                                                    "t_transitions.csv"}
