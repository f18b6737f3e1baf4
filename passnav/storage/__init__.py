"""Run and checkpoint-folder persistence: the run folder (:mod:`passnav.storage.run_folder`,
every file name of a run directory and its formats) and the run record
(:mod:`passnav.storage.run_record`, a run's results, typed, as the studies read them).

Layer: ``storage``, just above ``core``; it imports only ``core`` (no torch, no networks:
what reads a checkpoint's tensors back stays in :mod:`passnav.rl.checkpoint` and
:mod:`passnav.rl.formats`). Training, evaluation, the studies and the algorithms import it.
"""
