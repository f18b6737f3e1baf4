"""Regenerate the shipped level sets from their spec (and the example levels).

The spec is package data, passnav/data/level_sets.yaml (the root levels.yaml links to it).

    .venv/bin/python scripts/make_levels.py
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
SPEC = ROOT / "passnav" / "data" / "level_sets.yaml"


def run(*args: str) -> None:
    subprocess.run([sys.executable, "-m", "passnav", *args], cwd=ROOT, check=True,
                   stdout=subprocess.DEVNULL)


def main() -> None:
    for name, spec in yaml.safe_load(SPEC.read_text()).items():
        run("generate", *spec["args"], "--out", f"levels/{name}", "--force")
    run("generate", "--walls", "1", "--seed", "1", "--lateral-offset", "0", "0",
        "--vertical-offset", "0", "0", "--out", "examples/levels/one_wall", "--force")
    run("generate", "--shape", "mixed", "--count", "2", "--seed", "5", "--out",
        "examples/levels/mixed", "--force")
    run("levels", "build", "examples/levels/hand_written")


if __name__ == "__main__":
    main()
