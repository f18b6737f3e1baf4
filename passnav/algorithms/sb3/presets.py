"""The off-policy runners' whole-run preset, registered with them (:data:`PRESETS`):

* ``offpolicy_shared_cnn``: the paper preset with the off-policy settings of the first
  Table 2 rows (one CNN trained by the actor's loss, a gradient step of 64 per 16 env steps,
  SAC's temperature from 1.0, TD3/DDPG noise 0.1,
  :data:`passnav.algorithms.sb3.settings.SHARED_CNN_SETTINGS`), which did not learn; kept so that those
  rows reproduce (``--algo sac --preset offpolicy_shared_cnn``). It pins the sphere
  (:data:`passnav.training.config.SPHERE`) and the paper's ``ppo:`` and ``run:`` sections
  (:func:`passnav.algorithms.ppo.presets.ppo_preset`), so its config is what it was.
"""

from __future__ import annotations

from typing import Any

from passnav.algorithms.ppo.presets import ppo_preset
from passnav.algorithms.sb3.settings import SHARED_CNN_SETTINGS
from passnav.training.config import SPHERE

PRESETS: dict[str, dict[str, Any]] = {
    "offpolicy_shared_cnn": {**ppo_preset("paper"), "offpolicy": dict(SHARED_CNN_SETTINGS),
                             "env": SPHERE},
}
