"""The DAgger recipes, registered as whole-run presets (:data:`PRESETS`, with the runner).
Both pin the ``ppo:`` and ``run:`` sections of the paper preset (the recipe was first written
on it; :func:`passnav.algorithms.ppo.presets.ppo_preset`), so their configs are what they were.

* ``dagger_quad``: the shipped default pilot's recipe, what ``passnav train --curriculum``
  runs (since 2026-12-25): DAgger from the privileged scripted teacher (soft gain, closing
  time 1.5 s, blended look-ahead), 16 rounds of 5,000 env steps (80k), on 300 corridors
  of the generator's whole space from the training seed stream, with image noise and gusts
  of wind up to 8 m/s drawn per episode, on the quadrotor (``env.drone.model: quadrotor``,
  AirSim's generic quad under simple_flight, :mod:`passnav.sim.bodies.quadrotor`; no
  camera-tilt stand-in: its camera tilts with the body). It learns from the teacher, not
  from reward (docs/results.md; experiments/quadrotor_faithful/confirm.yaml). Since
  2026-12-25 its fit runs in bf16 (``run.precision``) and it validates every 4th round:
  the same bars at 3 seeds (experiments/faster_learning/confirm.yaml).
* ``dagger_pilot`` (was ``pilot``): the same recipe on the sphere (the default pilot's
  until 2026-12-25; the legacy push ``wind_max`` 1.0 and the camera-tilt stand-in in
  place of gusts; experiments/dagger/blend.yaml is the same recipe as a file).
"""

from __future__ import annotations

from typing import Any

from passnav.algorithms.ppo.presets import ppo_preset
from passnav.curriculum.config import whole_space
from passnav.training.config import SPHERE

#: The recipe's ``dagger:`` section (on the sphere; ``dagger_quad`` changes its wind).
PILOT_DAGGER: dict[str, Any] = {
    "steps_per_round": 5000, "epochs": 4, "max_updates_per_round": 400,
    "teacher": {"closing_time": 1.5, "lookahead": "blend", "blend_distance": 1.0},
    "noise_max": 0.2, "wind_max": 1.0, "tilt_max": 0.1}
_DAGGER_PILOT: dict[str, Any] = {
    "algo": "dagger", **ppo_preset("paper", total_timesteps=80_000, torch_threads=1),
    "env": {"obs_dtype": "uint8", **SPHERE},
    "curriculum": {"kind": "random", "random": whole_space().model_dump(mode="json")},
    "dagger": PILOT_DAGGER}
PRESETS: dict[str, dict[str, Any]] = {
    "dagger_pilot": _DAGGER_PILOT,
    # the same recipe on the faithful quadrotor, with its camera (no tilt stand-in) and the
    # wind as air speed: gusts up to 8 m/s drawn per episode (issue 45's confirmation,
    # experiments/quadrotor_faithful/confirm.yaml; the shipped default pilot's recipe)
    # since 2026-12-25 (issue 47) its fit runs in bf16 and it validates every 4th round and the
    # last: the same bars at 3 seeds, 0.8x the CPU time (experiments/faster_learning/
    # confirm.yaml); the shipped dagger_quad_s2024 trained in fp32, validating every round
    "dagger_quad": {**_DAGGER_PILOT,
                    "run": {**_DAGGER_PILOT["run"], "precision": "bf16"},
                    "env": {**_DAGGER_PILOT["env"], "drone": {"model": "quadrotor"}},
                    "dagger": {**PILOT_DAGGER, "tilt_max": 0.0, "wind_max": 0.0,
                               "gust_max": 8.0, "val_every": 4}},
}
