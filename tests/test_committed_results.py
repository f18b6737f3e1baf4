"""The committed evaluation figures are reproduced by re-running part of them.

`docs/results.md` quotes deterministic evaluations of the shipped policies. An evaluation is
deterministic by seed (episode k uses seed + k): on the machine and versions that made it, the
first set of 100 episodes of each committed JSON comes out identical, on any number of
workers. The committed files were made on another CPU than the one a test may run on, so the
test asserts the cross-machine claim (``helpers.CROSS_MACHINE_RATE`` and its neighbours:
success and collision within 0.03, reward and length close where they agree). One
100-episode set of the shortest-episode corridor set per policy of docs/results.md keeps this
cheap.
"""

from __future__ import annotations

import pytest
from helpers import reproduce_first_set

pytestmark = pytest.mark.slow  # ~15-30 s per shipped policy

#: The shipped policies whose figures docs/results.md quotes (Table 3's paper pilot). The
#: history's pilots (e.g. policies/fast_tuned_s2024, checked here until 2026-12-17) are not
#: re-flown: one more 100-episode set cost ~45 s of the 10-minute CI.
CASES = [
    ("policies/paper_s2024/policy.pt", "policies/paper_s2024/eval_25x100.json", "levels/gen2"),
]
# The default pilot (passnav.cli.DEFAULT_POLICY) is checked the same way, on levels/main, in
# tests/test_default_policy.py: one evaluation there serves both checks.


@pytest.mark.parametrize(("policy", "committed", "levels"), CASES)
def test_first_committed_set_is_reproduced(policy, committed, levels):
    reproduce_first_set(policy, committed, levels)
