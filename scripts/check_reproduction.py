"""Does this machine reproduce the committed evaluations? Re-run their first sets and compare.

Every shipped policy's committed evaluation (``policies/*/eval_*.json``) holds per-set figures
made on the machine that trained it. This script evaluates the first ``--sets`` sets of each
again here (same seeds, deterministic actions) and reports, per set, the committed and the new
success, collision and timeout rates, mean length and mean reward, and their largest
differences. With ``--episodes-out`` it also writes every episode's outcome, so that two runs
(say, two CPUs, or two kernel ISAs on one CPU) can be compared episode by episode with
``--compare A.json B.json``.

    .venv/bin/python scripts/check_reproduction.py --sets 2 --out runs/repro/here.json
    ATEN_CPU_CAPABILITY=default ONEDNN_MAX_CPU_ISA=SSE41 \\
        .venv/bin/python scripts/check_reproduction.py --episodes-out runs/repro/sse.json
    .venv/bin/python scripts/check_reproduction.py --compare runs/repro/a.json runs/repro/b.json

``ATEN_CPU_CAPABILITY`` and ``ONEDNN_MAX_CPU_ISA`` make torch pick the kernels of an older CPU:
a cheap stand-in for a second machine. ``--precision float64`` evaluates as
``passnav eval --precision float64`` does. docs/results.md ("Reproducibility") quotes the runs.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

#: (policy, committed evaluation, level sets to re-run): every shipped policy once.
CASES = [
    ("policies/dagger_s2025/policy.pt", "policies/dagger_s2025/eval_10x100.json",
     ["levels/main", "levels/gen1", "levels/gen2", "levels/heldout"]),
    ("policies/paper_s2024/policy.pt", "policies/paper_s2024/eval_25x100.json",
     ["levels/main", "levels/gen1", "levels/gen2"]),
    ("policies/plr_reward1_s2024/policy.pt", "policies/plr_reward1_s2024/eval_10x100.json",
     ["levels/main", "levels/gen1", "levels/gen2"]),
    ("policies/tuned_s2024/policy.pt", "policies/tuned_s2024/eval_10x100.json",
     ["levels/main", "levels/gen1", "levels/gen2"]),
    ("policies/fast_tuned_s2024/policy.pt", "policies/fast_tuned_s2024/eval_sets.json",
     ["levels/main", "levels/gen1", "levels/gen2"]),
]
RATES = ("success", "collision", "timeout")


def machine() -> dict:
    import torch

    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "torch": torch.__version__,
            "torch_cpu_capability": torch.backends.cpu.get_cpu_capability(),
            "ATEN_CPU_CAPABILITY": os.environ.get("ATEN_CPU_CAPABILITY"),
            "ONEDNN_MAX_CPU_ISA": os.environ.get("ONEDNN_MAX_CPU_ISA"),
            "date": time.strftime("%Y-%m-%d")}


def run(sets: int, workers: int, only: list[str] | None, only_levels: list[str] | None,
        precision: str = "float32") -> tuple[list[dict], list[dict]]:
    from passnav.evaluation.evaluate import EvalRequest, evaluate
    from passnav.evaluation.policies import PolicySpec

    rows, episodes = [], []
    for policy, committed, level_sets in CASES:
        if only and not any(o in policy for o in only):
            continue
        data = json.loads((ROOT / committed).read_text())
        assert data["meta"]["stochastic"] is False and data["meta"]["noise"] == 0.0
        for levels in level_sets:
            if only_levels and levels not in only_levels:
                continue
            result = next(r for r in data["results"] if r["levels"] == levels)
            n = min(sets, result["sets"])
            t0 = time.perf_counter()
            summary, eps = evaluate(EvalRequest(
                PolicySpec(checkpoint=str(ROOT / policy), precision=precision),
                str(ROOT / levels), sets=n,
                episodes=result["episodes_per_set"], seed=result["seed"], workers=workers))
            for k in range(n):
                want, got = result["per_set"][k], summary["per_set"][k]
                rows.append({"policy": policy, "levels": levels, "set": k,
                             "committed": want, "here": got,
                             "diff": {m: got[m] - want[m] for m in want}})
            episodes += [{"policy": policy, "levels": levels, "index": e.index,
                          "success": e.success, "collision": e.collision, "reward": e.reward,
                          "length": e.length} for e in eps]
            print(f"{policy} {levels}: {n} sets in {time.perf_counter() - t0:.0f} s; "
                  + " ".join(f"{m} {summary[m]['mean']:.4f}" for m in ("success", "reward")),
                  flush=True)
    return rows, episodes


def set_report(rows: list[dict]) -> dict:
    """The largest differences over all sets, and how many sets differ in any rate."""
    return {
        "sets": len(rows),
        "sets_with_a_rate_changed": sum(any(r["diff"][m] != 0 for m in RATES) for r in rows),
        "max_abs_rate_diff": {m: max(abs(r["diff"][m]) for r in rows) for m in RATES},
        "max_abs_reward_diff": max(abs(r["diff"]["reward"]) for r in rows),
        "max_rel_reward_diff": max(abs(r["diff"]["reward"]) / max(abs(r["committed"]["reward"]),
                                                                   1e-9) for r in rows),
        "max_abs_length_diff": max(abs(r["diff"]["length"]) for r in rows),
        "level_sets": len({(r["policy"], r["levels"]) for r in rows}),
    }


def compare(a_path: Path, b_path: Path) -> dict:
    """Episode by episode: how many outcomes (success, collision) and rewards differ."""
    a = json.loads(a_path.read_text())["episodes"]
    b = json.loads(b_path.read_text())["episodes"]
    key = {(e["policy"], e["levels"], e["index"]): e for e in b}
    pairs = [(e, key[(e["policy"], e["levels"], e["index"])]) for e in a
             if (e["policy"], e["levels"], e["index"]) in key]
    outcome = sum(x["success"] != y["success"] or x["collision"] != y["collision"]
                  for x, y in pairs)
    reward = [abs(x["reward"] - y["reward"]) for x, y in pairs]
    return {"a": str(a_path), "b": str(b_path), "episodes": len(pairs),
            "outcome_differs": outcome, "outcome_differs_fraction": outcome / max(len(pairs), 1),
            "reward_identical": sum(r == 0 for r in reward),
            "max_abs_reward_diff": max(reward, default=0.0),
            "length_differs": sum(x["length"] != y["length"] for x, y in pairs)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sets", type=int, default=1, help="first N sets of each evaluation")
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--only", nargs="*", help="policies whose path contains one of these")
    ap.add_argument("--precision", choices=("float32", "float64"), default="float32",
                    help="the policies' forward pass (passnav eval --precision)")
    ap.add_argument("--levels", nargs="*", help="only these level sets (levels/NAME)")
    ap.add_argument("--out", type=Path, help="per-set report (JSON)")
    ap.add_argument("--episodes-out", type=Path, help="every episode's outcome (JSON)")
    ap.add_argument("--compare", nargs=2, type=Path, metavar=("A", "B"),
                    help="compare two --episodes-out files episode by episode")
    args = ap.parse_args(argv)
    if args.compare:
        print(json.dumps(compare(*args.compare), indent=2))
        return 0
    for p in (args.out, args.episodes_out):
        if p is not None and p.exists():
            print(f"{p}: exists; not replaced", file=sys.stderr)
            return 2
    rows, episodes = run(args.sets, args.workers, args.only, args.levels, args.precision)
    here = {**machine(), "forward": args.precision}
    report = {"machine": here, "command": " ".join(sys.argv), "summary": set_report(rows),
              "sets": rows}
    print(json.dumps(report["summary"], indent=2))
    for path, data in ((args.out, report),
                       (args.episodes_out, {"machine": report["machine"], "episodes": episodes})):
        if path is not None:
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_name(path.name + ".tmp")
            tmp.write_text(json.dumps(data, indent=1))
            os.replace(tmp, path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
