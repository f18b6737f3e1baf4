"""The DAgger runner's request path, measured (issue 46's bar: "the DAgger runner's request
crosses at most 10 modules below the runner, and no module is entered more than twice").

A tiny real ``train`` of ``--algo dagger`` (2 rounds of 100 steps, 3 training corridors checked
by the teacher, 1 validation corridor) runs under ``sys.setprofile``. Every Python call below
:func:`passnav.training.dagger_runner.train_dagger` whose function lives in a passnav module
other than its nearest passnav caller's is a *crossing*; a module is *entered* once per
distinct crossing edge ``(caller module, caller function) -> callee function`` (so the count
does not grow with the steps flown). Module-level code (imports) does not count. Three views:

* ``below``: every passnav module the runner's call tree enters, however deep;
* ``direct``: the modules the runner itself enters (the callee functions, per module);
* ``carried``: the modules entered with the run's config or request (a ``TrainConfig`` or
  ``RunRequest`` among the arguments).

Measured on 2026-12-25 (after the run folder moved to ``passnav.storage``):

==================  ======================================  ==================================
view                eager corridors (the default)           lazy corridors (a CorridorPool)
==================  ======================================  ==================================
below               30 modules; ``sim.drone`` 20 edges,     30 modules; the same, and
                    ``storage.run_folder`` 13,              ``training.corridors`` 4 edges
                    ``training.corridors`` 1
direct              14 modules; ``training.loop`` 8         14 modules; ``training.loop`` 8,
                    functions, ``rl.imitation`` 5,          ``training.corridors`` 4
                    ``envs.rollout`` 4                      (prepare_corridors; the pool's
                                                            draw, save, close)
carried             5 modules, each entered once            the same
==================  ======================================  ==================================

The bar is not met in any view that counts the modules the runner reaches (14 > 10 direct;
``training.loop`` entered 8 times), so the test holds today's numbers as a ceiling: a change
may lower them, not raise them. The lazy pool's ``draw`` is the collection loop reaching into
level writing and the teacher's check flights (``levels.writers``, ``teachers.flyable``).
"""

from __future__ import annotations

import sys
from collections import defaultdict
from dataclasses import dataclass, field

import passnav.training.dagger_runner as runner
import pytest

from passnav.training.config import TrainConfig, resolve_run
from passnav.training.registry import RunRequest
from passnav.training.train import train

pytestmark = pytest.mark.slow  # two profiled runs of ~6 s each

RUNNER = runner.__name__
CORRIDORS = "passnav.training.corridors"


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
#: directly, most functions of one module the runner enters, entries of training/corridors.py
#: (all callers), modules the config or request is carried into).
CEILING = {False: (30, 14, 8, 1, 5), True: (30, 14, 8, 4, 5)}


@pytest.mark.parametrize("lazy", [False, True], ids=["eager", "lazy"])
def test_the_dagger_request_path_crosses_no_more_modules_than_today(tmp_path, lazy):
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
    # the layers the runner's collection must reach, and the storage layer is entered
    assert {"passnav.envs.rollout", "passnav.rl.imitation", "passnav.storage.run_folder",
            CORRIDORS} <= set(direct), report
    assert all(len(entries) == 1 for entries in seen.carried.values()), report
