"""A DAgger run's corridors: generated from the training stream (or split from given levels),
checked by the teacher, weighted (``dagger.mixture``: difficulty or bearing), and (lazily)
prepared when first drawn.

:func:`corridors` writes the training and validation corridors of ``curriculum.random``
(``RUN/levels/train/``, ``RUN/levels/val/``) or splits the given levels (kind none);
:func:`check_teacher` flies the teacher on every training corridor with the run's largest
disturbances and keeps those it flies; :func:`corridor_weights` is ``dagger.mixture``.

With ``dagger.lazy_corridors`` a run does not write and check all ``train_levels`` corridors
before its first round: a corridor is written (``RUN/levels/train/train_NNNNN``) and flown
by the teacher (blind, with the run's largest wind and tilt) the first time a round draws
it; one the teacher fails is never taught on, and the draw is repeated. Generation is a pure
function of (seed, index) and each check flight is seeded by the corridor's index, so a
resumed run prepares the same corridors with the same verdicts. With 1,000 corridors and
about 500 episodes a run draws roughly 400 of them, and pays for those only.

``RUN/teacher_check.json`` records every corridor flown so far (rewritten after each new
verdict, and when the pool closes).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from passnav.core.errors import notice
from passnav.core.files import atomic_write_bytes
from passnav.envs.passage_nav import PassageNavEnv
from passnav.levels.generator import GeneratorConfig, layout
from passnav.levels.model import LEVEL_FILE, Level, discover_all, load_level
from passnav.levels.writers import write_level
from passnav.storage.run_folder import RunFolder
from passnav.teachers.flyable import fly_scripted
from passnav.teachers.scripted import ScriptedTeacher
from passnav.training.config import TrainConfig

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
                           "settings (passnav levels check --teacher)")

    def _ready(self, i: int) -> bool:
        path = self.paths[i]
        if not (path / LEVEL_FILE).exists():
            write_level(layout(self.gen, i, name=path.name, training=True), path, force=True,
                        with_map=False, sphere_subdivisions=self.gen.sphere_subdivisions)
        if self.teacher is None:
            return True
        if i not in self.verdict:
            level = load_level(path)
            if self._env is None:
                self._env = PassageNavEnv(level=[level], config=self.check_env)
            self.verdict[i] = fly_scripted(self._env, self.seed + i, level, self.teacher).success
            self.save()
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
        """Write ``teacher_check.json`` and close the check env (idempotent)."""
        self.save()
        if self._env is not None:
            self._env.close()
            self._env = None


#: At most this share of the given corridors is held back for validation (kind none).
VAL_SHARE = 0.2


def split_validation(dirs: list[Path], val_levels: int) -> tuple[list[Path], list[Path]]:
    """Training and validation corridors of a given level set: the last ``val_levels`` (at
    most :data:`VAL_SHARE` of them) are held back and never trained on. Fewer than 5
    corridors cannot spare one: the student is then validated on its training corridors,
    and the run says so."""
    n_val = min(val_levels, int(len(dirs) * VAL_SHARE))
    if n_val == 0:
        notice(f"{len(dirs)} training corridor(s): too few to hold validation corridors back; "
               "validating on the training corridors")
        return dirs, dirs
    return dirs[:-n_val], dirs[-n_val:]


def generator(cfg: TrainConfig) -> GeneratorConfig:
    """The run's corridor generator: curriculum.random with its seed + run.seed."""
    base = cfg.curriculum.random
    return base.model_copy(update={"seed": base.seed + cfg.run.seed})


def corridors(cfg: TrainConfig, root: Path, train: bool = True
               ) -> tuple[list[Path], list[Path]]:
    """The training and validation level directories (generated once, reused on resume);
    ``train=False`` writes the validation corridors only (lazy training corridors)."""
    d = cfg.dagger
    if cfg.curriculum.kind == "none":
        return split_validation(discover_all(cfg.levels), d.val_levels)
    gen = generator(cfg)
    paths = []
    for index in range(d.train_levels + d.val_levels):
        kind = "train" if index < d.train_levels else "val"
        out = root / kind / f"{kind}_{index:05d}"
        if kind == "val" or train:
            paths.append(out)
        if (kind == "val" or train) and not (out / LEVEL_FILE).exists():
            level = layout(gen, index, name=out.name, training=True)
            write_level(level, out, force=True, with_map=False,
                        sphere_subdivisions=gen.sphere_subdivisions)
    n_train = d.train_levels if train else 0
    return paths[:n_train], paths[n_train:]


def check_env(cfg: TrainConfig) -> dict:
    """The env of the teacher check: the run's, with its largest wind (push or gust) and
    tilt."""
    env_cfg = cfg.env.model_dump(mode="json")
    dist = env_cfg["disturbances"]
    dist["wind_accel"] = max(cfg.dagger.wind_max, dist["wind_accel"])
    if cfg.dagger.gust_max > 0:
        dist["gust_speed"] = max(cfg.dagger.gust_max, dist["gust_speed"])
        dist["wind_accel"] = 0.0
    dist["camera_tilt_gain"] = max(cfg.dagger.tilt_max, dist["camera_tilt_gain"])
    return env_cfg


def check_teacher(cfg: TrainConfig, teacher: ScriptedTeacher, train_dirs: list[Path],
                   folder: RunFolder) -> list[Path]:
    """Fly the teacher once per training corridor (wind_max and tilt_max on); keep those it
    flies (the verdicts: the run ``folder``'s ``teacher_check.json``)."""
    report = folder.teacher_check
    if report.exists():
        kept = set(json.loads(report.read_text())["kept"])
        return [p for p in train_dirs if p.name in kept]
    env_cfg = check_env(cfg)
    dist = env_cfg["disturbances"]
    levels = [load_level(p) for p in train_dirs]
    env = PassageNavEnv(level=levels, config=env_cfg)
    try:
        flights = [fly_scripted(env, cfg.run.seed + i, lvl, teacher)
                   for i, lvl in enumerate(levels)]
    finally:
        env.close()
    kept = [p for p, f in zip(train_dirs, flights, strict=True) if f.success]
    atomic_write_bytes(report, json.dumps({
        "teacher": cfg.dagger.teacher.model_dump(), "disturbances": dist,
        "flown": len(flights), "succeeded": len(kept),
        "failed": [p.name for p, f in zip(train_dirs, flights, strict=True) if not f.success],
        "kept": [p.name for p in kept]}, indent=1).encode())
    return kept


#: ``dagger.mixture: bearing``: a passage-to-passage bearing (:meth:`Level.bearings`) at or
#: above this many degrees is a large one, and each large one adds BEARING_WEIGHT to its
#: corridor's draw weight (1 without any). 25 degrees is where the wide pilot's failures per
#: transition start to climb (issue 38's per-bearing table, docs/data/wide_space/bearing/).
LARGE_BEARING_DEG = 25.0
BEARING_WEIGHT = 3.0


def corridor_weights(levels: list[Level], mixture: str) -> np.ndarray | None:
    """The draw probabilities of ``dagger.mixture`` over the training corridors (None:
    uniform). ``difficulty``: ``1 + z_walls + z_narrow + z_close``, normalised, each z the
    corridor's place between the easiest and the hardest training corridor on that measure.
    ``bearing``: ``1 + BEARING_WEIGHT * k``, normalised, k the corridor's passage-to-passage
    bearings of at least LARGE_BEARING_DEG (a corridor with two is drawn 7 times as often as
    one with none)."""
    if mixture == "uniform":
        return None
    if mixture == "bearing":
        k = np.array([sum(b >= LARGE_BEARING_DEG for b in level.bearings()) for level in levels],
                     float)
        w = 1.0 + BEARING_WEIGHT * k
        return w / w.sum()
    m = [level.difficulty() for level in levels]

    def z(values: list[float], harder_is_larger: bool) -> np.ndarray:
        v = np.array(values, float)
        lo, hi = np.nanmin(v), np.nanmax(v)
        if not np.isfinite(lo) or hi <= lo:
            return np.zeros(len(v))
        out = (v - lo) / (hi - lo)
        return np.nan_to_num(out if harder_is_larger else 1.0 - out, nan=0.0)

    w = (1.0 + z([x["walls"] for x in m], True) + z([x["passage"] for x in m], False)
         + z([x["spacing"] for x in m], False))
    return w / w.sum()


def prepare_corridors(cfg: TrainConfig, folder: RunFolder, teacher: ScriptedTeacher
                      ) -> tuple[list[Path] | CorridorPool, list[Path], np.ndarray | None]:
    """A DAgger run's corridors, ready to draw: ``(train, val_dirs, weights)``. ``train`` is
    the list of training corridors (checked by ``teacher`` with ``dagger.check_teacher``) or,
    with ``dagger.lazy_corridors``, a :class:`CorridorPool` that prepares each when first
    drawn (the caller closes it); ``weights`` their draw probabilities (None: uniform)."""
    d = cfg.dagger
    lazy = d.lazy_corridors and cfg.curriculum.kind == "random"
    train_dirs, val_dirs = corridors(cfg, folder.levels, train=not lazy)
    if lazy:
        pool = CorridorPool(generator(cfg), d.train_levels, folder.levels / "train",
                            teacher if d.check_teacher else None, check_env(cfg),
                            cfg.run.seed, folder.teacher_check)
        return pool, val_dirs, (corridor_weights(pool.layouts(), d.mixture)
                                if d.mixture != "uniform" else None)
    if d.check_teacher:
        train_dirs = check_teacher(cfg, teacher, train_dirs, folder)
    weights = None  # uniform: no corridor needs laying out or loading for its weight
    if d.mixture != "uniform":
        weights = corridor_weights([load_level(p, check_files=False) for p in train_dirs],
                                   d.mixture)
    return train_dirs, val_dirs, weights
