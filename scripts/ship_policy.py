"""Package a finished run as a shipped policy: policy.pt (weights, config, meta; no optimiser),
config.yaml, metrics.csv, training_curves.png and run.json (command, machine, wall-clock).

    .venv/bin/python scripts/ship_policy.py runs/paper_s2024 policies/paper_s2024 \
        --command "passnav train --out runs/paper_s2024 --envs 2"
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import platform
import shutil
import time
from pathlib import Path

from passnav.rl.checkpoint import write_policy


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("out", type=Path)
    ap.add_argument("--command", required=True, help="the exact command that made the run")
    args = ap.parse_args()
    final = args.run / "checkpoints" / "final.pt"
    args.out.mkdir(parents=True, exist_ok=True)
    write_policy(final, args.out / "policy.pt")
    for name in ("config.yaml", "metrics.csv", "training_curves.png"):
        shutil.copy2(args.run / name, args.out / name)
    with (args.run / "metrics.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    started = (args.run / "config.yaml").stat().st_mtime
    info = {
        "command": args.command,
        "machine": f"{platform.platform()}, {os.cpu_count()} cores, CPU only",
        "date": time.strftime("%Y-%m-%d", time.gmtime(final.stat().st_mtime)),
        "wall_clock_min": round((final.stat().st_mtime - started) / 60, 1),
        "global_step": int(rows[-1]["global_step"]),
        "updates": len(rows),
        "final_rollout_success": float(rows[-1]["success_rate"]),
        "final_rollout_collision": float(rows[-1]["collision_rate"]),
    }
    (args.out / "run.json").write_text(json.dumps(info, indent=2) + "\n")
    print(json.dumps(info, indent=2))


if __name__ == "__main__":
    main()
