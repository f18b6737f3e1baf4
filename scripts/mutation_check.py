"""Check that the tests notice deliberate bugs (mutations). Not part of CI.

    .venv/bin/python scripts/mutation_check.py [NAME ...]   # NAME: a name or its start (dagger:)

For each mutation: copy passnav/, tests/, levels/, examples/, policies/ (the shipped pilots
some tests fly) and pyproject.toml to a temp dir, apply the bug by an exact string
replacement (the script fails loudly if the target text is gone, i.e. the code moved and this
script needs updating), run the named tests there with this python (``-m pytest -x -q``, cwd
and PYTHONPATH = the copy, so the copy's passnav is imported, which the run prints, with the
failure's first ``E`` line), and print one line per mutation: ``caught`` (a test failed on
an assertion), ``BROKE`` (the tests failed on another error, e.g. a file missing from the
copy or a mutation that no longer runs: that proves nothing about the tests) or
``SURVIVED``. Exits 1 unless every mutation was caught.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
COPY = ("passnav", "tests", "levels", "examples", "policies", "pyproject.toml")
IGNORE = shutil.ignore_patterns(".git", ".venv", "runs", "__pycache__", "*.egg-info", ".ruff_cache")


@dataclass(frozen=True)
class Mutation:
    name: str
    file: str
    old: str
    new: str
    tests: tuple[str, ...]


MUTATIONS = [
    Mutation(
        "ppo: no ratio clipping", "passnav/algorithms/ppo/learner.py",
        "                pg_loss = torch.max(\n"
        "                    -mb_adv * ratio, -mb_adv * ratio.clamp(1 - clip_range, 1 + clip_range)\n"
        "                ).mean()\n",
        "                pg_loss = (-mb_adv * ratio).mean()\n",
        ("tests/test_rl_ppo.py",)),
    Mutation(
        "world: contacts once per action", "passnav/sim/bodies/sphere.py",
        "            if contacts(bodyA=body, **cid):\n"
        "                collided = True\n"
        "                break\n"
        "        pos, _ = pb.getBasePositionAndOrientation(body, **self.cid)\n",
        "        if contacts(bodyA=body, **cid):\n"
        "            collided = True\n"
        "        pos, _ = pb.getBasePositionAndOrientation(body, **self.cid)\n",
        ("tests/test_env.py",)),
    Mutation(
        "policy ignores the pixels", "passnav/rl/networks.py",
        "        mean = self.actor_mean(features)\n",
        "        mean = self.actor_mean(features * 0)\n",  # learns one constant action
        ("tests/test_train_smoke.py",)),
    Mutation(
        "check_level: always ok", "passnav/sim/checks.py",
        "        return not self.problems\n",
        "        return True\n",
        ("tests/test_checks.py", "tests/test_cli_levels.py")),
]

#: DAgger's two faults that a test of the runner must see, each against each test of a real
#: run (tests/test_dagger_runner.py): the teacher flies every step (behaviour cloning), and
#: the labels are the actions flown (the student's own, where it flies).
DAGGER_FAULTS = {
    "behaviour cloning": ("        if self.rng.random() < self.beta:\n", "        if True:\n"),
    "student labels": ("        self.labels.append(label)\n",
                       "        self.labels.append(action)\n"),
}
MUTATIONS += [
    Mutation(f"dagger: {fault} ({test.split('_', 2)[2]})", "passnav/envs/rollout.py",
             old, new, (f"tests/test_dagger_runner.py::{test}",))
    for fault, (old, new) in DAGGER_FAULTS.items()
    for test in ("test_the_student_flies_a_share_of_the_later_rounds",
                 "test_the_stored_labels_are_the_teachers_actions_on_the_stored_states")
]

#: The quadrotor's physics, each behaviour its test names (tests/test_quadrotor.py,
#: tests/test_bodies.py, tests/test_speed_scale.py): simple_flight's cascade, the body's
#: limits, its spins, drag and camera, its shape, the wind and the speed scale.
QUAD, BODY = "passnav/sim/bodies/quadrotor.py", "tests/test_quadrotor.py::"
MUTATIONS += [
    Mutation("body: velocity stage not clipped", QUAD,
             "                roll_goal = (1.0 if g > 1.0 else -1.0 if g < -1.0 else g) * tilt\n",
             "                roll_goal = g * tilt\n",
             (BODY + "test_the_tilt_cap_changes_a_flight_only_where_it_is_reached",)),
    Mutation("body: angle stage unscaled (the 2026-12-24 gain)", QUAD,
             "                pg = (1.0 if g > 1.0 else -1.0 if g < -1.0 else g) * rmax\n",
             "                pg = min(max(g, -rmax), rmax)\n",
             (BODY + "test_lateral_step_response_is_simple_flights",)),
    Mutation("body: velocity error in the world frame", QUAD,
             "                bz = r02 * ex + r12 * ey + r22 * ez\n",
             "                bz = ez\n",
             (BODY + "test_the_vertical_loop_reads_its_error_in_the_body_frame",)),
    Mutation("body: the z integral does not leak", QUAD,
             "                iz = iz * leak + dt * e_ned * kiz\n",
             "                iz = iz + dt * e_ned * kiz\n",
             (BODY + "test_hover_holds_level_and_sinks_at_the_integral_leaks_rate",)),
    Mutation("body: no hover integral at reset", QUAD,
             "        self.integral = self.hover_integral()\n",
             "        self.integral = 0.0\n",
             (BODY + "test_hover_holds_level_and_sinks_at_the_integral_leaks_rate",)),
    Mutation("body: mirror asymmetric (roll mixed into one rotor twice)", QUAD,
             "                u1 = throttle - o_r - o_p - o_y\n",
             "                u1 = throttle - 2.0 * o_r - o_p - o_y\n",
             (BODY + "test_left_right_and_up_down_are_symmetric",)),
    Mutation("body: rotors never saturate", QUAD,
             "                u0 = 0.0 if u0 < 0.0 else 1.0 if u0 > 1.0 else u0\n"
             "                u1 = 0.0 if u1 < 0.0 else 1.0 if u1 > 1.0 else u1\n"
             "                u2 = 0.0 if u2 < 0.0 else 1.0 if u2 > 1.0 else u2\n"
             "                u3 = 0.0 if u3 < 0.0 else 1.0 if u3 > 1.0 else u3\n",
             "                u0, u1, u2, u3 = (u * high for u in (u0, u1, u2, u3)) if high > 1.0 "
             "else (u0, u1, u2, u3)\n",
             (BODY + "test_rotor_saturation_limits_the_climb",)),
    Mutation("body: the thrust does not tilt", QUAD,
             "            ay = f * r12 + dy + wy\n", "            ay = dy + wy\n",
             (BODY + "test_the_thrust_tilts_with_the_body",)),
    Mutation("body: the 2026-12-24 spins", QUAD,
             "                tz = qmax * (m0 + m3 - m1 - m2)\n",
             "                tz = qmax * (m1 + m2 - m0 - m3)\n",
             (BODY + "test_the_yaw_rate_loop_damps_a_spin_through_the_rotors_reaction",)),
    Mutation("body: the 2026-12-24 drag areas", QUAD,
             "            side = 4 * math.pi * d * cfg.propeller_height\n",
             "            side = 4 * d * cfg.propeller_height\n",
             (BODY + "test_a_gust_on_the_quadrotor_converts_to_airsims_push",
              BODY + "test_a_gust_of_known_speed_drifts_as_the_drag_law_predicts")),
    Mutation("body: the gust ignored by the quadrotor's drag", QUAD,
             "                ax_, ay_, az_ = vx - ux, vy - uy, vz - uz\n"
             "                bx = r00 * ax_",
             "                ax_, ay_, az_ = vx, vy, vz\n"
             "                bx = r00 * ax_",
             (BODY + "test_a_gust_of_known_speed_drifts_as_the_drag_law_predicts",)),
    Mutation("body: the camera does not roll with the body", QUAD,
             "        up = [2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)]\n",
             "        up = [0.0, 0.0, 1.0]\n",
             (BODY + "test_the_camera_rolls_with_the_body",)),
    Mutation("body: rotor tips do not collide", QUAD,
             "        radii = [0.0] * 3 + [cfg.propeller_diameter / 2] * 4\n",
             "        radii = [0.0] * 3 + [0.001] * 4\n",
             (BODY + "test_a_passage_the_sphere_clears_but_the_arms_hit",)),
    Mutation("body: the env drops the gust", "passnav/envs/passage_nav.py",
             "        return (None, self._gust) if d.gust_speed > 0 else (self._gust, None)\n",
             "        return (None, None) if d.gust_speed > 0 else (self._gust, None)\n",
             ("tests/test_bodies.py::test_gusts_in_m_s_draw_as_the_push_does_and_cost_the_"
              "quadrotor_more_when_stronger",)),
    Mutation("body: an action lasts as long at any K", "passnav/sim/drone.py",
             "        return max(1, round(self.action_period * self.sim_hz))\n",
             "        return max(1, round(self.action_duration * self.sim_hz))\n",
             ("tests/test_speed_scale.py::test_k_scales_the_speeds_and_the_action_period_"
              "together",)),
]

#: Seeds that stop reaching what they seed (tests/test_seeds_reach.py).
SEEDS = "tests/test_seeds_reach.py::"
MUTATIONS += [
    Mutation("seeds: sb3 unseeded", "passnav/algorithms/sb3/learner.py",
             "        seed=seed, device=device,", "        seed=0, device=device,",
             (SEEDS + "test_the_offpolicy_seed_reaches_sb3",)),
    Mutation("seeds: corridors unseeded", "passnav/algorithms/dagger/corridors.py",
             '"seed": base.seed + cfg.run.seed}', '"seed": base.seed}',
             (SEEDS + "test_the_dagger_seed_reaches_its_corridors_and_check_flights_in_a_real_run",)),
    Mutation("seeds: check flights unseeded", "passnav/algorithms/dagger/corridors.py",
             "fly_scripted(env, cfg.run.seed + i, lvl, teacher)",
             "fly_scripted(env, i, lvl, teacher)",
             (SEEDS + "test_the_dagger_seed_reaches_its_corridors_and_check_flights_in_a_real_run",)),
    Mutation("seeds: stochastic evaluation generator fixed", "passnav/evaluation/policies.py",
             "    return torch.Generator().manual_seed(seed)\n",
             "    return torch.Generator().manual_seed(0)\n",
             (SEEDS + "test_the_stochastic_evaluation_seed_changes_and_reproduces_its_actions",)),
]

#: One mutation per row of the seed map (docs/training.md, "Seed map"), each making that
#: random choice ignore its seed, and the test that must see it (tests/test_seed_map.py, or
#: tests/test_seeds_reach.py above). ``seeds:`` runs them with the four above.
MAP = "tests/test_seed_map.py::"
SEED_MAP = [
    # (name, file, old, new, test)
    ("evaluation levels unseeded", "passnav/levels/generator.py",
     "if training else [cfg.seed, index]", "if training else [0, index]",
     MAP + "test_passnav_generate_draws_its_levels_from_the_seed"),
    ("training stream unseeded", "passnav/levels/generator.py",
     "entropy = [cfg.seed, index, TRAINING_STREAM]", "entropy = [0, index, TRAINING_STREAM]",
     MAP + "test_the_run_seed_reaches_each_curriculums_levels[random]"),
    ("random curriculum at its own seed", "passnav/curriculum/schedulers.py",
     'return UniformScheduler(cfg.model_copy(update={"seed": cfg.seed + seed}))',
     "return UniformScheduler(cfg)",
     MAP + "test_the_run_seed_reaches_each_curriculums_levels[random]"),
    ("ladder at its own seed", "passnav/curriculum/schedulers.py",
     'return LadderScheduler(cfg.model_copy(update={"seed": cfg.seed + seed}))',
     "return LadderScheduler(cfg)",
     MAP + "test_the_run_seed_reaches_each_curriculums_levels[ladder]"),
    ("ladder stages at their own seed", "passnav/curriculum/schedulers.py",
     'return st.generator.model_copy(update={"seed": self.config.seed})',
     "return st.generator",
     MAP + "test_the_run_seed_reaches_each_curriculums_levels[ladder]"),
    ("plr at its own seed", "passnav/curriculum/schedulers.py",
     'return PLRScheduler(cfg.model_copy(update={"seed": cfg.seed + seed}))',
     "return PLRScheduler(cfg)",
     MAP + "test_the_run_seed_reaches_each_curriculums_levels[plr]"),
    ("plr levels at the generator's own seed", "passnav/curriculum/schedulers.py",
     'self.gen = config.generator.model_copy(update={"seed": config.seed})',
     "self.gen = config.generator",
     MAP + "test_the_run_seed_reaches_each_curriculums_levels[plr]"),
    ("plr replay generator fixed", "passnav/curriculum/schedulers.py",
     "self.rng = np.random.default_rng(config.seed)", "self.rng = np.random.default_rng(0)",
     MAP + "test_the_run_seed_reaches_plrs_replay_draws"),
    ("curricula at run seed 0", "passnav/algorithms/ppo/runner.py",
     "make_scheduler(cfg.curriculum, seed)", "make_scheduler(cfg.curriculum, 0)",
     MAP + "test_the_run_seed_reaches_each_curriculums_levels[random]"),
    ("dagger rounds at run seed 0", "passnav/algorithms/dagger/collect.py",
     "default_rng([cfg.run.seed, round_index, 0xDA66E4])", "default_rng([0, round_index, 0xDA66E4])",
     SEEDS + "test_the_dagger_seed_changes_and_reproduces_its_collection"),
    ("dagger corridor draw fixed", "passnav/algorithms/dagger/collect.py",
     "path = train_dirs[int(rng.integers(len(train_dirs))",
     "path = train_dirs[int(np.random.default_rng(k).integers(len(train_dirs))",
     MAP + "test_the_run_seed_reaches_each_dagger_round_draw[corridor]"),
    ("dagger beta draw fixed", "passnav/envs/rollout.py",
     "        if self.rng.random() < self.beta:\n",
     "        if np.random.default_rng(len(self.labels)).random() < self.beta:\n",
     MAP + "test_the_run_seed_reaches_each_dagger_round_draw[beta]"),
    ("dagger noise draw fixed", "passnav/algorithms/dagger/collect.py",
     '"noise": float(rng.uniform(0, d.noise_max))',
     '"noise": float(np.random.default_rng(k).uniform(0, d.noise_max))',
     MAP + "test_the_run_seed_reaches_each_dagger_round_draw[noise]"),
    ("dagger wind draw fixed", "passnav/algorithms/dagger/collect.py",
     '"wind": float(rng.uniform(d.wind_min, d.wind_max))',
     '"wind": float(np.random.default_rng(k).uniform(d.wind_min, d.wind_max))',
     MAP + "test_the_run_seed_reaches_each_dagger_round_draw[wind]"),
    ("dagger tilt draw fixed", "passnav/algorithms/dagger/collect.py",
     '"tilt": float(rng.uniform(0, d.tilt_max))',
     '"tilt": float(np.random.default_rng(k).uniform(0, d.tilt_max))',
     MAP + "test_the_run_seed_reaches_each_dagger_round_draw[tilt]"),
    ("dagger episode seed fixed", "passnav/algorithms/dagger/collect.py",
     "yield Start(k, seed=int(rng.integers(2**31)))",
     "yield Start(k, seed=k)",
     MAP + "test_the_run_seed_reaches_each_dagger_round_draw[start]"),
    ("lazy check flights unseeded", "passnav/algorithms/dagger/corridors.py",
     "fly_scripted(self._env, self.seed + i, level, self.teacher)",
     "fly_scripted(self._env, i, level, self.teacher)",
     MAP + "test_the_run_seed_reaches_the_lazy_corridors_check_flights"),
    ("dagger init fixed", "passnav/algorithms/dagger/learner.py",
     "        self.policy = actor_critic_for(obs_shape, d.log_std_init)",
     "        torch.manual_seed(0)\n"
     "        self.policy = actor_critic_for(obs_shape, d.log_std_init)",
     MAP + "test_the_run_seed_draws_the_dagger_students_initial_weights"),
    ("dagger fit generator fixed", "passnav/algorithms/dagger/learner.py",
     "fit_gen = torch.Generator().manual_seed(cfg.run.seed)",
     "fit_gen = torch.Generator().manual_seed(0)",
     MAP + "test_the_run_seed_orders_the_dagger_minibatches"),
    ("global RNGs at seed 0", "passnav/training/train.py",
     "    seed_everything(run.seed)\n", "    seed_everything(0)\n",
     MAP + "test_the_run_seed_draws_the_ppo_networks_initial_weights"),
    ("ppo init fixed", "passnav/algorithms/ppo/learner.py",
     "            policy = actor_critic_for(self.obs_shape, config.log_std_init,",
     "            torch.manual_seed(0)\n"
     "            policy = actor_critic_for(self.obs_shape, config.log_std_init,",
     MAP + "test_the_run_seed_draws_the_ppo_networks_initial_weights"),
    ("ppo minibatch order fixed", "passnav/algorithms/ppo/learner.py",
     "order = torch.randperm(size, device=self.device)",
     "order = torch.randperm(size, generator=torch.Generator().manual_seed(epoch))",
     MAP + "test_the_run_seed_orders_the_ppo_minibatches"),
    ("ppo action sampling fixed", "passnav/rl/networks.py",
     "        action = torch.normal(mean, std)\n",
     "        action = torch.normal(mean, std, generator=torch.Generator().manual_seed(0))\n",
     MAP + "test_the_run_seed_draws_the_ppo_exploration"),
    ("ppo training envs unseeded", "passnav/algorithms/ppo/learner.py",
     "self.vec_env.reset(seed=self.config.seed + self.update * self.n_envs)",
     "self.vec_env.reset(seed=self.update * self.n_envs)",
     MAP + "test_the_run_seed_seeds_the_ppo_training_episodes"),
    ("dagger gust draw fixed", "passnav/algorithms/dagger/collect.py",
     'env.pending_level["gust"] = float(rng.uniform(d.gust_min, d.gust_max))',
     'env.pending_level["gust"] = float(np.random.default_rng(0).uniform(d.gust_min, '
     'd.gust_max))',
     MAP + "test_the_run_seed_draws_each_dagger_episodes_gust_peak"),
    ("start position unseeded", "passnav/envs/passage_nav.py",
     "            y = float(self.np_random.uniform(*start.y))\n"
     "            z = float(self.np_random.uniform(*start.z))\n",
     "            y = float(np.random.default_rng(0).uniform(*start.y))\n"
     "            z = float(np.random.default_rng(1).uniform(*start.z))\n",
     MAP + "test_the_reset_seed_draws_the_start_position"),
    ("level choice unseeded", "passnav/envs/passage_nav.py",
     "return self.levels[int(self.np_random.integers(len(self.levels)))]",
     "return self.levels[int(np.random.default_rng(0).integers(len(self.levels)))]",
     MAP + "test_the_reset_seed_draws_the_level_of_a_level_set"),
    ("image noise unseeded", "passnav/envs/passage_nav.py",
     "img = apply_noise(img.transpose(1, 2, 0), cfg.noise, self.np_random)",
     "img = apply_noise(img.transpose(1, 2, 0), cfg.noise, np.random.default_rng(self._steps))",
     MAP + "test_the_reset_seed_draws_the_image_noise"),
    ("gusts unseeded", "passnav/envs/passage_nav.py",
     "            if self.np_random.random() < self._gust_chance:\n"
     "                ang = self.np_random.uniform(0, 2 * np.pi)\n"
     "                mag = self.np_random.uniform(0.3, 1.0) * peak\n",
     "            rng = np.random.default_rng(self._steps)\n"
     "            if rng.random() < self._gust_chance:\n"
     "                ang = rng.uniform(0, 2 * np.pi)\n"
     "                mag = rng.uniform(0.3, 1.0) * peak\n",
     MAP + "test_the_reset_seed_draws_the_gusts"),
    ("replay augmentation unseeded", "passnav/algorithms/sb3/learner.py",
     "augment_seed=seed + AUGMENT_SEED_OFFSET)", "augment_seed=AUGMENT_SEED_OFFSET)",
     MAP + "test_the_run_seed_seeds_the_replay_augmentation"),
    ("td3 exploration noise fixed", "passnav/rl/sb3_offpolicy.py",
     "return np.random.normal(0.0, std, self.n_actions)",
     "return np.random.default_rng(self.step).normal(0.0, std, self.n_actions)",
     MAP + "test_the_run_seed_draws_the_td3_exploration_noise"),
    ("evaluation episodes at k", "passnav/envs/rollout.py",
     "return [Start(int(k), seed + k) for k in ks]", "return [Start(int(k), k) for k in ks]",
     SEEDS + "test_the_evaluation_seed_changes_and_reproduces_its_episodes"),
    ("periodic evaluation at a fixed seed", "passnav/training/periodic_eval.py",
     "return cfg.run.seed + EVAL_SEED_OFFSET", "return EVAL_SEED_OFFSET",
     SEEDS + "test_the_run_seed_reaches_the_evaluation_seed"),
    ("random policy generator fixed", "passnav/evaluation/policies.py",
     "        return np.random.default_rng(seed)\n", "        return np.random.default_rng(0)\n",
     MAP + "test_the_evaluation_seed_draws_the_random_policys_actions"),
    ("sweep runs at its first seed", "passnav/studies/grid.py",
     'overrides["run.seed"] = seed', 'overrides["run.seed"] = cfg.seeds[0]',
     MAP + "test_a_sweeps_seeds_are_its_runs_seeds"),
]
MUTATIONS += [Mutation(f"seeds: {name}", file, old, new, (test,))
              for name, file, old, new, test in SEED_MAP]


def _copy_repo(dst: Path) -> None:
    for name in COPY:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, dst / name, ignore=IGNORE)
        elif src.exists():
            shutil.copy2(src, dst / name)


def _apply(copy: Path, m: Mutation) -> None:
    path = copy / m.file
    text = path.read_text()
    n = text.count(m.old)
    if n != 1:
        raise SystemExit(f"mutation {m.name!r}: target text found {n} times in {m.file} "
                         "(expected once); update scripts/mutation_check.py")
    path.write_text(text.replace(m.old, m.new))


def run(m: Mutation) -> str:
    """``caught`` when a test failed on an assertion, ``BROKE`` when the tests failed on
    another error, ``SURVIVED`` when they passed."""
    with tempfile.TemporaryDirectory(prefix="passnav-mut-") as tmp:
        copy = Path(tmp)
        _copy_repo(copy)
        _apply(copy, m)
        env = {**os.environ, "PYTHONPATH": str(copy), "OMP_NUM_THREADS": "1",
               "MKL_NUM_THREADS": "1"}
        which = subprocess.run([sys.executable, "-c", "import passnav; print(passnav.__file__)"],
                               cwd=copy, env=env, capture_output=True, text=True)
        imported = which.stdout.strip()
        print(f"  [{m.name}] passnav imported from {imported}", flush=True)
        if not imported.startswith(str(copy)):
            raise SystemExit(f"the copy's passnav is not the one imported: {imported}")
        r = subprocess.run([sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider",
                            *m.tests], cwd=copy, env=env, capture_output=True, text=True)
        tail = [ln for ln in r.stdout.splitlines() if ln.strip()][-1:]
        print(f"  [{m.name}] pytest rc {r.returncode}: {tail[0] if tail else ''}", flush=True)
        if r.returncode == 0:
            return "SURVIVED"
        # the first error line: an assertion, not a mutation that broke the run
        why = next((ln for ln in r.stdout.splitlines() if ln.startswith("E ")), "")
        print(f"  [{m.name}] {why[:150]}", flush=True)
        return "caught" if "assert" in why.lower() or "DID NOT RAISE" in why else "BROKE"


def main(argv: list[str]) -> int:
    """Run the mutations named in ``argv`` (a name, or the start of names: ``dagger:``),
    all without one."""
    chosen = [m for m in MUTATIONS if not argv or any(m.name.startswith(a) for a in argv)]
    missed = 0
    lines = []
    for m in chosen:
        status = run(m)
        missed += status != "caught"
        lines.append(f"{status}  {m.name}  ({' '.join(m.tests)})")
        print(lines[-1], flush=True)
    print("\n".join(["", "summary:", *lines]))
    return 1 if missed else 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
