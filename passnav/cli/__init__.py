"""The ``passnav`` command line: thin Typer commands over the library, one module per group.

* :mod:`passnav.cli.levels`: generate, levels validate|check|build|show;
* :mod:`passnav.cli.training`: train, sweep, report, compare, plot, ship;
* :mod:`passnav.cli.evaluation`: eval, robustness / noise-test, bench, export, demo;
* :mod:`passnav.cli.analyze`: analyze failures|bearings|student|speed|envelope.

Each command parses its options, calls a library function and renders the result with rich.
A :class:`~passnav.core.errors.PassnavError` (bad input) and a usage error (an unknown option,
a value outside its choices) are printed as one line and exit with 2.
"""

from __future__ import annotations

import sys

import typer

try:  # typer >= 0.2x carries its own click
    from typer._click.exceptions import NoArgsIsHelpError, UsageError
except ImportError:  # pragma: no cover - an older typer on the public click
    from click.exceptions import NoArgsIsHelpError, UsageError

from passnav.cli import analyze, evaluation, levels, training  # noqa: F401  (they register the commands)
from passnav.cli.common import DEFAULT_POLICY, PAPER_POLICY, app, print_error
from passnav.cli.training import RECOMMENDED_CURRICULUM
from passnav.core.errors import PassnavError

__all__ = ["DEFAULT_POLICY", "PAPER_POLICY", "RECOMMENDED_CURRICULUM", "app", "main",
           "disturbance_overrides"]


def __getattr__(name: str):
    """``disturbance_overrides`` (the ``--wind``/``--tilt`` mapping, re-exported here), imported
    on first use: the evaluation module pulls in torch, and ``passnav generate``, ``--help``
    and every option error must not wait seconds for it."""
    if name == "disturbance_overrides":
        from passnav.evaluation.evaluate import disturbance_overrides

        return disturbance_overrides
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def main() -> None:
    try:
        code = app(standalone_mode=False)  # returns a typer.Exit's code instead of exiting
    except NoArgsIsHelpError as exc:  # bare `passnav` (or a group): its help
        print(exc.format_message())
        sys.exit(0)
    except UsageError as exc:  # click would print usage, a hint and the error: four lines
        where = exc.ctx.command_path if exc.ctx is not None else "passnav"
        print_error(f"{exc.format_message()} (see {where} --help)")
        sys.exit(2)
    except typer.Abort:
        print_error("aborted")
        sys.exit(1)
    except PassnavError as exc:
        print_error(exc)
        sys.exit(2)
    sys.exit(code if isinstance(code, int) else 0)


if __name__ == "__main__":
    main()
