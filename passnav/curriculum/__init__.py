"""Curricula: schedulers that choose training levels, the level cache and the vector-env feed.

The schedulers are pure objects (``sample()`` / ``update()``), separate from
:class:`~passnav.curriculum.vec_feed.CurriculumVecEnv`, which plays their levels.
"""
