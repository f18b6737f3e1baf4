"""What every command module of the CLI shares: the app, the consoles, one-line errors,
the shipped defaults (pilot, level sets) and small renderers.

The consoles print text literally (``markup=False``): a path or hint such as
``pip install "passnav[export]"`` is never read as rich markup; colour comes from
:class:`rich.text.Text` styles only. Help is plain Click text (``rich_markup_mode=None``):
one line per option, wrapped at the terminal's width.
"""

from __future__ import annotations

import os
import sys
from importlib import resources
from pathlib import Path
from typing import Optional

import typer
from rich.console import Console
from rich.markup import escape
from rich.table import Table
from rich.text import Text
from typer.core import TyperCommand

from passnav.sim.bodies import body_class, body_names
from passnav.sim.bodies.base import DEFAULT_BODY

app = typer.Typer(
    add_completion=False,
    rich_markup_mode=None,  # plain Click help: one line per option, wraps at the terminal
    pretty_exceptions_enable=False,
    no_args_is_help=True,
    help="passnav: train and test a vision-only drone pilot that flies narrow passages.",
)
levels_app = typer.Typer(no_args_is_help=True, rich_markup_mode=None,
                         help="Inspect and validate level directories.")
app.add_typer(levels_app, name="levels")
analyze_app = typer.Typer(no_args_is_help=True, rich_markup_mode=None,
                          help="Analyses of how a pilot or its teacher flies and fails.")
app.add_typer(analyze_app, name="analyze")
# Tables stay readable when output goes to a file or pipe (rich would assume 80 columns).
_WIDTH = None if sys.stdout.isatty() else int(os.environ.get("COLUMNS", 120))
# markup=False: user text (paths, error hints like passnav[export]) prints as it is.
console = Console(width=_WIDTH, markup=False)
err_console = Console(stderr=True, width=_WIDTH, markup=False)


def styled(*parts: str | tuple[str, str]) -> Text:
    """Literal text with styled pieces: ``styled(("done", "green"), f": {path}")``."""
    return Text.assemble(*parts)


def print_error(message: object) -> None:
    """``error: MESSAGE`` on stderr, one line, the message printed literally."""
    err_console.print(styled(("error:", "bold red"), " ", str(message)), soft_wrap=True)


def fail(message: str, code: int = 2) -> None:
    print_error(message)
    raise typer.Exit(code)


def check_body(name: str, option: str = "--drone") -> None:
    """Stop with one line unless ``name`` is a registered body."""
    if name not in body_names():
        fail(f"{option}: expected one of {', '.join(body_names())}, got {name!r}")


def command_line() -> str:
    """The command as a report records it: ``passnav ARGS``, an absolute path among the
    arguments as :func:`passnav.core.files.shown_path` names it (no path of this machine)."""
    from passnav.core.files import shown_path

    return " ".join(["passnav", *map(shown_path, sys.argv[1:])])


def refuse_existing_reports(out: Optional[Path], force: bool) -> None:
    """Before any work: stop if ``--out OUT`` would replace OUT.json, OUT.csv or
    OUT_difficulty.png (no --force)."""
    from passnav.core.files import report_path

    if out is None or force:
        return
    for suffix in (".json", ".csv", "_difficulty.png"):
        if report_path(out, suffix).exists():
            fail(f"--out {out}: {report_path(out, suffix)} exists; pass --force to replace it")


def ensure_levels(paths) -> None:
    """Generate the shipped level sets among ``paths`` that are missing (first use outside a
    checkout), with a status line; the library would do it silently on first access."""
    from passnav.levels.shipped import cache_root, ensure_shipped, missing_shipped_set

    for p in paths:
        name = missing_shipped_set(p)
        if name is None:
            continue
        with err_console.status(f"first use: generating the shipped level set {name} into "
                                f"{escape(str(cache_root()))}"):
            where = ensure_shipped(name)
        err_console.print(f"generated the shipped level set {name}: {where}", highlight=False)


class OptionalValueCommand(TyperCommand):
    """A command whose options in ``optional_values`` may also be given without a value.

    ``--curriculum`` alone (at the end, or followed by another option) means
    ``--curriculum RECOMMENDED``; Typer's parser has no optional option values, so the default
    is filled in before parsing.
    """

    optional_values: dict[str, str] = {}

    def parse_args(self, ctx, args: list[str]) -> list[str]:
        filled: list[str] = []
        for i, arg in enumerate(args):
            if arg == "--":
                filled.extend(args[i:])
                break
            filled.append(arg)
            if arg in self.optional_values:
                nxt = args[i + 1] if i + 1 < len(args) else None
                if nxt is None or (nxt.startswith("-") and nxt != "-"):
                    filled.append(self.optional_values[arg])
        return super().parse_args(ctx, filled)


def level_table(levels, title: str) -> Table:
    table = Table(title=title)
    for col in ("level", "walls", "shapes", "passage size (m)", "y range (m)", "z range (m)",
                "exit x (m)"):
        table.add_column(col)
    for lvl in levels:
        ps = [w.passage for w in lvl.walls]
        table.add_row(
            lvl.name, str(len(lvl.walls)), "/".join(sorted(lvl.shapes)),
            f"{min(p.size for p in ps):.2f}-{max(p.size for p in ps):.2f}",
            f"{min(p.y for p in ps):+.2f}..{max(p.y for p in ps):+.2f}",
            f"{min(p.z for p in ps):.2f}..{max(p.z for p in ps):.2f}",
            f"{lvl.exit_x:.2f}",
        )
    return table


#: The default pilot of demo, eval, robustness / noise-test and export: the default body's
#: (the quadrotor's) shipped pilot, the `dagger_quad` preset's seed picked by the seed rule
#: (docs/results.md, "The quadrotor pilot on the faithful body"). Each body flies its own
#: shipped pilot (:attr:`passnav.sim.bodies.Body.shipped_pilot`: the sphere's is the
#: `dagger_pilot` preset's dagger_s2025) unless --policy says otherwise. The paper preset's
#: pilot ships beside them; the earlier PPO pilot (plr_reward1_s2024) stays in the package.
DEFAULT_POLICY_NAME = body_class(DEFAULT_BODY).shipped_pilot
PAPER_POLICY_NAME = "paper_s2024"


def shipped_policy(name: str = DEFAULT_POLICY_NAME) -> Path:
    """A shipped pilot's policy file, package data inside the installed package."""
    return Path(str(resources.files("passnav") / "data" / "policies" / name / "policy.pt"))


def body_pilot(drone: str | None) -> Path:
    """The shipped pilot of the body ``drone`` (None: the default body; a body that ships
    none: the default body's), for a command given no --policy."""
    if drone is None:
        return DEFAULT_POLICY
    try:
        name = body_class(drone).shipped_pilot
    except ValueError as err:
        fail(f"--drone: {err}")
    return shipped_policy(name) if name else DEFAULT_POLICY


DEFAULT_POLICY = shipped_policy()
PAPER_POLICY = shipped_policy(PAPER_POLICY_NAME)
POLICY_HELP = ("Checkpoint or policy file (default: the body's shipped pilot, "
               f"{DEFAULT_POLICY_NAME} on the default {DEFAULT_BODY}, "
               f"{body_class('sphere').shipped_pilot} with --drone sphere; the paper "
               f"preset's: policies/{PAPER_POLICY_NAME}).")
#: The shipped level sets: the checkout's levels/NAME, else generated into the user cache on
#: first use (passnav.levels.shipped).
SHIPPED_SETS = ("levels/main", "levels/gen1", "levels/gen2")
WIND_HELP = ("Legacy wind: gusts as a peak push in m/s^2 on any body (0: off; 1.0 in the "
             "older pilots' tests; on the quadrotor about 12 m/s of wind). See --gust.")
GUST_HELP = ("Wind gusts: peak air speed in m/s, felt through the body's drag (0: calm; "
             "5 gentle, 8 fresh, 12 strong breeze).")
TILT_HELP = ("Camera roll per lateral acceleration, rad per m/s^2 (0: off; 0.1 is about a "
             "quadrotor's small-angle roll a/g). Sphere only.")
SPEED_HELP = ("Speed scale K: speeds times K, each action 0.5/K s (the same path per "
              "action, K^2 the accelerations). Default: the policy's own (1).")
DRONE_HELP = ("The body, one of the registered bodies (passnav.sim.bodies: "
              f"{', '.join(body_names())}); the quadrotor's camera tilts with it. "
              "Default: the policy's own body; without --policy, the "
              f"{DEFAULT_BODY}. Each body flies its own shipped pilot.")
