"""Check that the tests notice deliberate bugs (mutations). Not part of CI.

    .venv/bin/python scripts/mutation_check.py [NAME ...]   # NAME: a name or its start (dagger:)

For each mutation: copy passnav/, tests/, levels/, examples/ and pyproject.toml to a temp
dir, apply the bug by an exact string replacement (the script fails loudly if the target
text is gone, i.e. the code moved and this script needs updating), run the named tests there
with this python (``-m pytest -x -q``, cwd and PYTHONPATH = the copy, so the copy's passnav is
imported, which the run prints), and print one line per mutation: ``caught`` (the tests
failed) or ``SURVIVED``. Exits 1 if any mutation survived.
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
COPY = ("passnav", "tests", "levels", "examples", "pyproject.toml")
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
        "ppo: no ratio clipping", "passnav/rl/ppo.py",
        "                pg_loss = torch.max(\n"
        "                    -mb_adv * ratio, -mb_adv * ratio.clamp(1 - clip_range, 1 + clip_range)\n"
        "                ).mean()\n",
        "                pg_loss = (-mb_adv * ratio).mean()\n",
        ("tests/test_rl_ppo.py",)),
    Mutation(
        "world: contacts once per action", "passnav/sim/world.py",
        "            if contacts(bodyA=drone, **cid):\n"
        "                collided = True\n"
        "                break\n"
        "        pos, _ = pb.getBasePositionAndOrientation(self.drone, **self._cid)\n",
        "        if contacts(bodyA=drone, **cid):\n"
        "            collided = True\n"
        "        pos, _ = pb.getBasePositionAndOrientation(self.drone, **self._cid)\n",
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
    "behaviour cloning": ("            if rng.random() < beta:\n", "            if True:\n"),
    "student labels": ("            label_batch.append(label)\n",
                       "            label_batch.append(action)\n"),
}
MUTATIONS += [
    Mutation(f"dagger: {fault} ({test.split('_', 2)[2]})", "passnav/training/dagger_runner.py",
             old, new, (f"tests/test_dagger_runner.py::{test}",))
    for fault, (old, new) in DAGGER_FAULTS.items()
    for test in ("test_the_student_flies_a_share_of_the_later_rounds",
                 "test_the_stored_labels_are_the_teachers_actions_on_the_stored_states")
]

#: Seeds that stop reaching what they seed (tests/test_seeds_reach.py).
SEEDS = "tests/test_seeds_reach.py::"
MUTATIONS += [
    Mutation("seeds: sb3 unseeded", "passnav/rl/baselines.py",
             "        seed=seed, device=device,", "        seed=0, device=device,",
             (SEEDS + "test_the_offpolicy_seed_reaches_sb3",)),
    Mutation("seeds: corridors unseeded", "passnav/training/corridors.py",
             '"seed": base.seed + cfg.run.seed}', '"seed": base.seed}',
             (SEEDS + "test_the_dagger_seed_reaches_its_corridors_and_check_flights_in_a_real_run",)),
    Mutation("seeds: check flights unseeded", "passnav/training/corridors.py",
             "fly_scripted(env, cfg.run.seed + i, lvl, teacher)",
             "fly_scripted(env, i, lvl, teacher)",
             (SEEDS + "test_the_dagger_seed_reaches_its_corridors_and_check_flights_in_a_real_run",)),
    Mutation("seeds: stochastic evaluation generator fixed", "passnav/evaluation/policies.py",
             "    return torch.Generator().manual_seed(seed)\n",
             "    return torch.Generator().manual_seed(0)\n",
             (SEEDS + "test_the_stochastic_evaluation_seed_changes_and_reproduces_its_actions",)),
]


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


def run(m: Mutation) -> bool:
    """True when the mutation was caught (the tests failed)."""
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
        return r.returncode != 0


def main(argv: list[str]) -> int:
    """Run the mutations named in ``argv`` (a name, or the start of names: ``dagger:``),
    all without one."""
    chosen = [m for m in MUTATIONS if not argv or any(m.name.startswith(a) for a in argv)]
    survived = 0
    lines = []
    for m in chosen:
        caught = run(m)
        survived += not caught
        lines.append(f"{'caught' if caught else 'SURVIVED'}  {m.name}  ({' '.join(m.tests)})")
        print(lines[-1], flush=True)
    print("\n".join(["", "summary:", *lines]))
    return 1 if survived else 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
