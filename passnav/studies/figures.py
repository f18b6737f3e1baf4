"""A study table's figures: every run's success per test against the bars
(:func:`figure`), and the runs' training curves (:func:`curves`); PNG bytes, drawn by
:mod:`passnav.core.figures` from the table's rows."""

from __future__ import annotations

from pathlib import Path

from passnav.core.figures import RunCurves, dots_png, group_colour, training_curves_png
from passnav.storage.run_record import RunRecord
from passnav.studies.schema import ReportSpec


def several_rows(table: list[dict]) -> bool:
    return len({r.get("name", "") for r in table}) > 1


def row_label(r: dict, multi: bool) -> str:
    if r["seed"] is None:
        return r["name"]
    return f"{r['name']} s{r['seed']}" if multi else f"seed {r['seed']}"


def figure(spec: ReportSpec, table: list[dict], summary: dict[str, dict]) -> bytes:
    """Every run's success per test (one dot per run) and each test's bar; many runs
    (``sources``): a colour per row, its seeds side by side."""
    multi = several_rows(table)
    tests = [t for t in spec.tests if any(f"{t.name}_success" in r for r in table)]
    runs = [(r["name"], row_label(r, multi),
             {t.name: r[f"{t.name}_success"] for t in tests if f"{t.name}_success" in r})
            for r in table]
    against = "against the issue's bars" if any(t.bar is not None for t in tests) else "per test"
    return dots_png([(t.name, t.label or t.name, t.bar) for t in tests], runs,
                    [(ref.row, ref.values) for ref in spec.references],
                    f"{spec.title}, every {'run' if multi else 'seed'} {against}",
                    grouped=bool(spec.sources))


def curves(spec: ReportSpec, data: Path, table: list[dict]) -> bytes:
    """Per run: rollout success, the periodic evaluation, the ``over_training`` test, and
    with ``training`` rollout success against the minutes of its logged throughput."""
    names = list(dict.fromkeys(r["name"] for r in table))
    labelled: set[str] = set()
    runs = []
    for i, r in enumerate(table):
        folder = f"{r['name']}_s{r['seed']}" if r["name"] else f"s{r['seed']}"
        record = RunRecord.read(Path(r["folder"]) if "folder" in r else data / folder)
        m = record.metrics
        if not m:
            continue
        steps = [float(x["global_step"]) for x in m]
        who, colour = row_label(r, several_rows(table)), f"C{i}"
        if spec.sources:  # many runs: a colour per row, one legend entry
            k, who = names.index(r["name"]), (None if r["name"] in labelled else r["name"])
            colour = group_colour(k, len(names))
            labelled.add(r["name"])
        minutes = record.throughput_minutes() if spec.training else None
        key = "val_success_rate" if "val_success_rate" in m[0] else "eval_success_rate"
        runs.append(RunCurves(
            who, colour, steps, [float(x["success_rate"] or "nan") for x in m], minutes,
            [(float(x["global_step"]), float(x[key])) for x in m
             if x.get(key) and x[key] != "nan"],
            r.get(f"{spec.over_training}_over_training") or []))
    titles = ("rollout success (training levels)", spec.eval_title,
              spec.over_training_title if spec.over_training is not None else None)
    return training_curves_png(runs, titles, spec.training, legend_beside=bool(spec.sources))
