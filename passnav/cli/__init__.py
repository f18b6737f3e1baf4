"""The ``passnav`` command line: thin Typer commands over the library, one module per group.

* :mod:`passnav.cli.levels`: generate, levels validate|build|show;
* :mod:`passnav.cli.training`: train, sweep, compare, plot;
* :mod:`passnav.cli.evaluation`: eval, robustness / noise-test, bench, export, demo.

Each command parses its options, calls a library function and renders the result with rich.
A :class:`~passnav.core.errors.PassnavError` (bad input) is printed as one line and exits with 2.
"""

from __future__ import annotations

import sys

from passnav.cli import evaluation, levels, training  # noqa: F401  (they register the commands)
from passnav.cli.common import DEFAULT_POLICY, PAPER_POLICY, app, print_error
from passnav.cli.training import RECOMMENDED_CURRICULUM
from passnav.core.errors import PassnavError
from passnav.evaluation.evaluate import disturbance_overrides

__all__ = ["DEFAULT_POLICY", "PAPER_POLICY", "RECOMMENDED_CURRICULUM", "app", "main",
           "disturbance_overrides"]


def main() -> None:
    try:
        app()
    except PassnavError as exc:
        print_error(exc)
        sys.exit(2)


if __name__ == "__main__":
    main()
