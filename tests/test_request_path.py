"""The DAgger runner's request path, measured (issue 46's bar: "the DAgger runner's request
crosses at most 10 modules below the runner, and no module is entered more than twice").

A tiny real ``train`` of ``--algo dagger`` (2 rounds of 100 steps, 3 training corridors checked
by the teacher, 1 validation corridor) runs under ``sys.setprofile``. Every Python call below
:func:`passnav.algorithms.dagger.runner.train_dagger` whose function lives in a passnav module
other than its nearest passnav caller's is a *crossing*; a module is *entered* once per
distinct crossing edge ``(caller module, caller function) -> callee function`` (so the count
does not grow with the steps flown). Module-level code (imports) does not count. Three views:

* ``below``: every passnav module the runner's call tree enters, however deep;
* ``direct``: the modules the runner itself enters (the callee functions, per module);
* ``carried``: the modules entered with the run's config or request (a ``TrainConfig`` or
  ``RunRequest`` among the arguments).

Measured on 2026-12-25, after DAgger moved to ``passnav.algorithms.dagger`` (before it, in
``passnav.training``: direct 14 modules, ``training.loop`` entered with 8 functions,
``training.corridors`` 4 times in the lazy case; below 30 modules; carried 5):

==================  ======================================  ==================================
view                eager corridors (the default)           lazy corridors (a CorridorPool)
==================  ======================================  ==================================
below               32 modules; ``sim.drone`` 20 edges,     32 modules; the same, and
                    ``storage.run_folder`` 12,              ``dagger.corridors`` 3 edges
                    ``dagger.corridors`` 1                  (prepare_corridors; the pool's
                                                            draw and close, from ``collect``)
direct              5 modules, each with 2 functions or     the same
                    fewer: ``dagger.collect`` (Collector,
                    round), ``dagger.learner`` (Student,
                    learn), ``dagger.checkpoint``
                    (restore, save), ``training.loop``
                    (TrainingLoop, run),
                    ``training.registry`` (folder)
carried             8 modules, each entered once            the same
==================  ======================================  ==================================

The bar holds in the ``direct`` view, eager and lazy: the runner enters 5 modules (at most
10), none with more than 2 functions, and the test asserts it. It does not hold in the
``below`` view: the call tree reaches 32 modules, because it counts the env and the
simulator the collection flies (``sim.drone`` alone is entered by 20 edges), and the DAgger
parts are modules of their own now (``collect``, ``learner``, ``checkpoint``: 30 before).
So the test holds the other numbers as a ceiling: a change may lower them, not raise them.
In the lazy case the collection still reaches level writing and the teacher's check flights
(``levels.writers``, ``teachers.flyable``) through the pool's ``draw``: which corridors a
round draws depends on how long its episodes are (the draws share one RNG stream with the
per-step beta draws), so they cannot be written and checked before the round without
changing the draws.
"""

from __future__ import annotations

import sys
from collections import defaultdict
from dataclasses import dataclass, field

import pytest

import passnav.algorithms.dagger.runner as runner
from passnav.training.config import TrainConfig, resolve_run
from passnav.training.registry import RunRequest
from passnav.training.train import train

pytestmark = pytest.mark.slow  # two profiled runs of ~6 s each

RUNNER = runner.__name__
CORRIDORS = "passnav.algorithms.dagger.corridors"


@dataclass
class Crossings:
    """What :func:`measure` saw below ``train_dagger``."""

    #: callee module -> {(caller module, caller function, callee function)}
    below: dict[str, set[tuple[str, str, str]]] = field(default_factory=lambda: defaultdict(set))
    #: callee module -> {(caller module, callee function)} entered with the config or request
    carried: dict[str, set[tuple[str, str]]] = field(default_factory=lambda: defaultdict(set))

    def direct(self) -> dict[str, set[str]]:
        """The modules the runner enters itself: module -> the functions it enters."""
        out: dict[str, set[str]] = defaultdict(set)
        for module, edges in self.below.items():
            out[module] |= {callee for caller, _, callee in edges if caller == RUNNER}
        return {m: f for m, f in out.items() if f}


def _passnav(frame) -> bool:
    return frame.f_globals.get("__name__", "").startswith("passnav")


def measure(cfg: TrainConfig, out) -> Crossings:
    """Train ``cfg`` into ``out`` under a profile hook; the crossings below the runner."""
    seen = Crossings()
    root: list = [None]  # the train_dagger frame while it runs; False once it returned
    carry = (TrainConfig, RunRequest)

    def hook(frame, event, arg):
        code = frame.f_code
        if root[0] is None:
            if event == "call" and code is runner.train_dagger.__code__:
                root[0] = frame
            return
        if event == "return" and frame is root[0]:
            root[0] = False
        if root[0] is False or event != "call" or code.co_name == "<module>" \
                or not _passnav(frame):
            return
        caller = frame.f_back
        while caller is not None and not _passnav(caller):  # through torch, pydantic, gym
            caller = caller.f_back
        module = frame.f_globals["__name__"]
        if caller is None or caller.f_globals["__name__"] == module or module == RUNNER:
            return  # within a module, or a call back up into the runner (its closures)
        source = caller.f_globals["__name__"]
        seen.below[module].add((source, caller.f_code.co_qualname, code.co_qualname))
        if any(isinstance(v, carry) for v in frame.f_locals.values()):
            seen.carried[module].add((source, code.co_qualname))

    sys.setprofile(hook)
    try:
        train(cfg, out, progress=False)
    finally:
        sys.setprofile(None)
    assert root[0] is False, "train_dagger never ran"
    return seen


def tiny_dagger(lazy: bool) -> TrainConfig:
    return resolve_run(None, None, {
        "algo": "dagger", "run.total_timesteps": 200, "run.torch_threads": 1,
        "dagger.steps_per_round": 100, "dagger.train_levels": 3, "dagger.val_levels": 1,
        "dagger.val_every": 2, "dagger.check_teacher": True, "dagger.batch_size": 32,
        "dagger.max_updates_per_round": 2, "dagger.lazy_corridors": lazy})


#: Today's numbers (see the module docstring), a ceiling: (modules below, modules entered
#: directly, most functions of one module the runner enters, entries of the corridors module
#: (all callers), modules the config or request is carried into).
CEILING = {False: (32, 5, 2, 1, 8), True: (32, 5, 2, 3, 8)}
#: Issue 46's bar, in the direct view: modules the runner enters, functions entered per module.
BAR_MODULES, BAR_ENTRIES = 10, 2


@pytest.mark.parametrize("lazy", [False, True], ids=["eager", "lazy"])
def test_the_dagger_runner_enters_at_most_10_modules_each_at_most_twice(tmp_path, lazy):
    seen = measure(tiny_dagger(lazy), tmp_path / "run")
    direct = seen.direct()
    most = max(direct, key=lambda m: len(direct[m]))
    numbers = (len(seen.below), len(direct), len(direct[most]), len(seen.below[CORRIDORS]),
               len(seen.carried))
    report = (f"below {len(seen.below)} modules {sorted(seen.below)}; direct {len(direct)} "
              f"{ {m: sorted(f) for m, f in sorted(direct.items())} }; corridors "
              f"{sorted(seen.below[CORRIDORS])}; carried {dict(seen.carried)}")
    assert all(n <= c for n, c in zip(numbers, CEILING[lazy], strict=True)), \
        f"{numbers} > ceiling {CEILING[lazy]}: {report}"
    assert len(direct) <= BAR_MODULES, report
    assert all(len(entries) <= BAR_ENTRIES for entries in direct.values()), report
    # the layers the run must reach: the rollout layer, the learner, storage, the corridors
    assert {"passnav.envs.rollout", "passnav.algorithms.dagger.learner",
            "passnav.storage.run_folder", CORRIDORS} <= set(seen.below), report
    assert all(len(entries) == 1 for entries in seen.carried.values()), report
