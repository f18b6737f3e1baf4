"""The evaluation commands' choices (enums, so ``--help`` lists them) and their rich tables."""

from __future__ import annotations

from enum import Enum

from rich.markup import escape
from rich.table import Table

Flight = Enum("Flight", {name: name for name in ("trained", "current")}, type=str)
Precision = Enum("Precision", {name: name for name in ("float32", "float64")}, type=str)
Measure = Enum("Measure", {name: name for name in ("passage", "spacing", "walls", "offset")},
               type=str)


def eval_table(policy: str, sets: int, episodes: int, stochastic: bool, noise: float,
               wind: float, tilt: float, flight: str, precision: str,
               summaries: list[dict], body: str = "", gust: float = 0.0) -> Table:
    """``passnav eval``'s table: a row per level set (mean ± std over sets); ``body`` names
    the drone when it is not the sphere or not the policy's own."""
    from passnav.evaluation.evaluate import fmt

    table = Table(title=f"{policy} · {sets}×{episodes} episodes · "
                        + (f"{body} · " if body else "")
                        +
                        f"{'stochastic' if stochastic else 'deterministic'}"
                        + (f" · noise {noise:g}" if noise else "")
                        + (f" · wind {wind:g}" if wind else "")
                        + (f" · gusts {gust:g} m/s" if gust else "")
                        + (f" · tilt {tilt:g}" if tilt else "")
                        + (" · current flight" if flight == "current" else "")
                        + (" · float64" if precision == "float64" else ""))
    for col in ("levels", "avg length", "avg reward", "success", "collision", "timeout"):
        table.add_column(col)
    for s in summaries:
        table.add_row(s["levels"], fmt(s["length"], 1), fmt(s["reward"], 1), fmt(s["success"]),
                      fmt(s["collision"]), fmt(s["timeout"]))
    return table


def difficulty_table(measure: str, summaries: list[dict]) -> Table:
    """Success per bin of ``measure`` (rows), one column per evaluated level set."""
    from passnav.evaluation.difficulty import TITLES, bin_labels

    table = Table(title=f"success by {TITLES[measure]} (corridors in brackets)")
    table.add_column(measure)
    for s in summaries:
        table.add_column(escape(s["levels"]))
    for b in bin_labels([s["by_difficulty"] for s in summaries], measure):
        cells = []
        for s in summaries:
            row = next((r for r in s["by_difficulty"][measure] if r["bin"] == b), None)
            cells.append("–" if row is None else f"{row['success']:.3f} ({row['corridors']})")
        table.add_row(b, *cells)
    return table


def noise_table(title: str, summaries: list[dict]) -> Table:
    """``passnav robustness``'s table: a row per noise strength."""
    from passnav.evaluation.evaluate import fmt

    table = Table(title=title)
    for col in ("noise", "avg length", "avg reward", "success", "collision"):
        table.add_column(col)
    for s in summaries:
        table.add_row(f"{s['noise']:.0%}", fmt(s["length"], 1), fmt(s["reward"], 1),
                      fmt(s["success"]), fmt(s["collision"]))
    return table


def bench_table(rows: list[dict], device: str, calls: int) -> Table:
    """``passnav bench``'s table: a row per stack size, beside the paper's parameter counts."""
    from passnav.evaluation.bench import PAPER

    table = Table(title=f"cost per stack size on {device} (median of {calls} calls, batch 1)")
    for col in ("stack", "params", "paper params", "torch ms", "ONNX ms", "decisions/s",
                "memory MB"):
        table.add_column(col)
    for r in rows:
        table.add_row(str(r["stack"]), f"{r['params']:,}", f"{PAPER[r['stack']]['params']:,}",
                      f"{r['inference_ms']:.3f}", f"{r.get('onnx_ms', float('nan')):.3f}",
                      f"{r['decisions_per_s']:.1f}", f"{r['memory_mb']:.2f}")
    return table
