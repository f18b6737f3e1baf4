"""The old home of the run folder, documented before 2026-12-25: it is
:mod:`passnav.storage.run_folder` now (the ``storage`` layer, which imports only ``core``).
This name re-exports it so code outside the repository that imports ``passnav.rl.run_folder``
still runs; passnav itself imports the new path."""

from passnav.storage.run_folder import *  # noqa: F401,F403
from passnav.storage.run_folder import RecordedConfig, RunFolder, RunState  # noqa: F401
