"""A DAgger run's training corridors, prepared when a round first draws them.

With ``dagger.lazy_corridors`` a run does not write and check all ``train_levels`` corridors
before its first round: a corridor is written (``RUN/levels/train/train_NNNNN``) and flown
by the teacher (blind, with the run's largest wind and tilt) the first time a round draws
it; one the teacher fails is never taught on, and the draw is repeated. Generation is a pure
function of (seed, index) and each check flight is seeded by the corridor's index, so a
resumed run prepares the same corridors with the same verdicts. With 1,000 corridors and
about 500 episodes a run draws roughly 400 of them, and pays for those only.

``RUN/teacher_check.json`` records every corridor flown so far (rewritten after each round).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from passnav.core.files import atomic_write_bytes
from passnav.envs.passage_nav import PassageNavEnv
from passnav.levels.generator import GeneratorConfig, layout
from passnav.levels.model import LEVEL_FILE, Level, load_level
from passnav.levels.writers import write_level
from passnav.teachers.flyable import fly_scripted
from passnav.teachers.scripted import ScriptedTeacher

#: Draws of a failed corridor before a round gives up (a teacher that fails everything).
MAX_REDRAWS = 1000


class CorridorPool:
    """The training corridors ``train_00000 .. train_{n-1}`` of a run, prepared on first draw.

    Args:
        gen: the generator (its seed already the run's).
        n: how many corridors the run may draw from.
        root: ``RUN/levels/train``.
        teacher: the scripted teacher to check, or None for no check.
        check_env: the env config of the check (the run's env with its largest disturbances).
        seed: the run's seed (check flight of corridor i: ``seed + i``).
        report: ``RUN/teacher_check.json``.
    """

    def __init__(self, gen: GeneratorConfig, n: int, root: Path,
                 teacher: ScriptedTeacher | None, check_env: dict, seed: int,
                 report: Path) -> None:
        self.gen, self.n, self.root, self.teacher = gen, n, Path(root), teacher
        self.check_env, self.seed, self.report = check_env, seed, Path(report)
        self.paths = [self.root / f"train_{i:05d}" for i in range(n)]
        self.verdict: dict[int, bool] = {}
        if self.report.exists():
            data = json.loads(self.report.read_text())
            self.verdict = {int(k): bool(v) for k, v in data.get("verdicts", {}).items()}
        self._env: PassageNavEnv | None = None

    def layouts(self) -> list[Level]:
        """Every corridor's layout (no files): what a difficulty mixture weighs."""
        return [layout(self.gen, i, name=p.name, training=True) for i, p in enumerate(self.paths)]

    def draw(self, rng: np.random.Generator, weights: np.ndarray | None = None) -> Path:
        """A corridor the teacher flies, prepared if this is its first draw."""
        for _ in range(MAX_REDRAWS):
            i = int(rng.integers(self.n) if weights is None else rng.choice(self.n, p=weights))
            if self._ready(i):
                return self.paths[i]
        raise RuntimeError(f"the teacher failed {MAX_REDRAWS} draws in a row: check its "
                           "settings (scripts/check_flyable.py)")

    def _ready(self, i: int) -> bool:
        path = self.paths[i]
        if not (path / LEVEL_FILE).exists():
            write_level(layout(self.gen, i, name=path.name, training=True), path, force=True,
                        with_map=False, sphere_subdivisions=self.gen.sphere_subdivisions)
        if self.teacher is None:
            return True
        if i not in self.verdict:
            if self._env is None:
                self._env = PassageNavEnv(level=[load_level(path)], config=self.check_env)
            self.verdict[i] = fly_scripted(self._env, self.seed + i, load_level(path),
                                           self.teacher).success
        return self.verdict[i]

    def save(self) -> None:
        """Rewrite ``teacher_check.json`` with every verdict so far."""
        failed = sorted(i for i, ok in self.verdict.items() if not ok)
        atomic_write_bytes(self.report, json.dumps({
            "teacher": None if self.teacher is None else self.teacher.config.model_dump(),
            "disturbances": self.check_env.get("disturbances"), "lazy": True,
            "corridors": self.n, "flown": len(self.verdict),
            "succeeded": len(self.verdict) - len(failed),
            "failed": [self.paths[i].name for i in failed],
            "verdicts": {str(i): ok for i, ok in sorted(self.verdict.items())}},
            indent=1).encode())

    def close(self) -> None:
        if self._env is not None:
            self._env.close()
            self._env = None
