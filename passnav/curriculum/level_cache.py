"""LevelCache: level directories for a scheduler's choices, generated on a background thread."""

from __future__ import annotations

import hashlib
import json
import shutil
import time
from collections import OrderedDict
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from passnav.curriculum.schedulers import LevelChoice
from passnav.levels.generator import GeneratorConfig, layout
from passnav.levels.model import LEVEL_FILE
from passnav.levels.writers import write_level


def _config_key(config: GeneratorConfig) -> str:
    text = json.dumps({"stream": "training", **config.model_dump(mode="json")}, sort_keys=True)
    return hashlib.sha1(text.encode()).hexdigest()[:10]


@dataclass
class GeneratedLevel:
    path: Path
    sphere_frac: float
    seconds: float  # 0 when the directory was already on disk


class LevelCache:
    """Level directories for LevelChoices, generated on a background thread.

    Args:
        root: cache directory (created); ``root/<config hash>-<index>/`` per level.
        capacity: level directories kept; the least recently used unprotected ones go.
    """

    def __init__(self, root: str | Path, capacity: int = 256) -> None:
        self.root = Path(root)
        self.root.mkdir(parents=True, exist_ok=True)
        self.capacity = capacity
        self._lru: OrderedDict[str, None] = OrderedDict()
        existing = sorted(
            (p for p in self.root.iterdir() if (p / LEVEL_FILE).exists()),
            key=lambda p: p.stat().st_mtime,
        )
        for p in existing:
            self._lru[p.name] = None
        for p in self.root.glob(".*.tmp-*"):  # a generation interrupted by a kill
            shutil.rmtree(p, ignore_errors=True)
        self._pool = ThreadPoolExecutor(1, thread_name_prefix="passnav-levels")
        self.generated = 0

    def key(self, choice: LevelChoice) -> str:
        return f"{_config_key(choice.config)}-{choice.index:06d}"

    def _make(self, choice: LevelChoice) -> GeneratedLevel:
        out = self.root / self.key(choice)
        level = layout(choice.config, choice.index, name=out.name, training=True)
        sphere = float(np.mean([w.passage.shape == "sphere" for w in level.walls]))
        if (out / LEVEL_FILE).exists():
            return GeneratedLevel(out, sphere, 0.0)
        t0 = time.perf_counter()
        write_level(level, out, force=True, with_map=False,
                    sphere_subdivisions=choice.config.sphere_subdivisions)
        return GeneratedLevel(out, sphere, time.perf_counter() - t0)

    def submit(self, choice: LevelChoice) -> Future:
        """Start generating ``choice``; the future gives a ``GeneratedLevel``."""
        return self._pool.submit(self._make, choice)

    def register(self, generated: GeneratedLevel, protected: set[str]) -> None:
        """Mark a level as used now, then evict beyond ``capacity`` (sparing ``protected``)."""
        name = generated.path.name
        if name not in self._lru and generated.seconds > 0:
            self.generated += 1
        self._lru[name] = None
        self._lru.move_to_end(name)
        for old in list(self._lru):
            if len(self._lru) <= self.capacity:
                break
            if old not in protected:
                del self._lru[old]
                shutil.rmtree(self.root / old, ignore_errors=True)

    def close(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)


