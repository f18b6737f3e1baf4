"""Analyses of how pilots and teachers fly: the ``passnav analyze`` commands' library.

Each module flies its episodes through the rollout layer
(:func:`passnav.envs.rollout.fly_episodes`) and returns plain rows and summaries; the CLI
(:mod:`passnav.cli.analyze`) parses the options, shows progress and writes the files.

* :mod:`passnav.analysis.failures`: where and how a pilot (or its teacher) fails on a body,
  per failed episode (``passnav analyze failures``);
* :mod:`passnav.analysis.bearings`: the failure rate per passage transition by the bearing
  to the next passage, set beside set (``passnav analyze bearings``);
* :mod:`passnav.analysis.student`: a DAgger student's action against its teacher's label,
  by flight phase (``passnav analyze student``);
* :mod:`passnav.analysis.speed`: the teacher's flyability at speed scale K and the cause of
  each failure (``passnav analyze speed``);
* :mod:`passnav.analysis.envelope`: where the teacher flies every corridor, over a grid of
  passage opening x wall spacing (``passnav analyze envelope``);
* :mod:`passnav.analysis.track`: :class:`~passnav.analysis.track.InfoTrack`, the hook that
  keeps every episode's step infos (body state) for the analyses above.

The layer sits beside :mod:`passnav.studies`, above ``training`` and ``evaluation``: an
analysis reads a run's training config (a DAgger student's teacher) and flies a policy in
the env it was evaluated in.
"""
