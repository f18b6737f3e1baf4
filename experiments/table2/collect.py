"""Copy the finished Table 2 runs into docs/data/table2_100k/ and tabulate them.

``passnav compare`` writes its table only when every row of its config has run; the 100k
rows take several sessions, and ``runs/`` is not committed. This copies each finished run's
``config.yaml``, ``metrics.csv``, ``result.json`` and ``training_curves.png`` (never a
checkpoint) to ``docs/data/table2_100k/per_run/<arm>/<run>/`` as soon as it exists, and writes
the table of everything copied so far (``per_run``, not ``runs``: the repository ignores
every ``runs/`` folder) (``compare.{json,csv,md}``, ``compare_curves.png``,
via :mod:`passnav.studies.compare`), one arm per compare output directory.

    python experiments/table2/collect.py runs/table2_paper runs/table2_offpolicy ...
"""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

from passnav.studies.compare import aggregate, plot_curves, write_table

DEST = Path("docs/data/table2_100k")
FILES = ("config.yaml", "metrics.csv", "result.json", "training_curves.png")


def committed_results() -> list[dict]:
    """The copied runs' results, rows named ``<arm>: <row>``, ``out`` at the copy (curves)."""
    results = []
    for result in sorted((DEST / "per_run").glob("*/*/result.json")):
        r = json.loads(result.read_text())
        r["row"] = f"{result.parent.parent.name}: {r['row']}"
        r["out"] = str(result.parent)
        results.append(r)
    return results


def collect(compare_dirs: list[Path]) -> list[dict]:
    for compare_dir in compare_dirs:
        arm = compare_dir.name.removeprefix("table2_")
        for run in sorted((compare_dir / "runs").glob("*")):
            result = run / "result.json"
            if not result.exists():
                continue  # still training (or never started)
            dest = DEST / "per_run" / arm / run.name
            dest.mkdir(parents=True, exist_ok=True)
            for name in FILES:
                if (run / name).exists():
                    shutil.copy2(run / name, dest / name)
    return committed_results()


def main() -> None:
    dirs = [Path(p) for p in sys.argv[1:]]
    if not dirs:
        raise SystemExit(__doc__)
    results = collect(dirs)
    if not results:
        raise SystemExit("no finished run yet")
    write_table(aggregate(results), DEST / "compare")
    plot_curves(results, DEST / "compare_curves.png")
    for r in results:
        ev = ", ".join(f"{Path(k).name} {v['success_rate']:.3f}" for k, v in r["eval"].items())
        print(f"{r['row']:24s} seed {r['seed']}  steps {r['steps']:>6}  {ev}")


if __name__ == "__main__":
    main()
