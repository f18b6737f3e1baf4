"""PyBullet simulation: the world built from a level, the drone's dynamics, the camera.

Imports only :mod:`passnav.level` and :mod:`passnav.config`; it never sees the trainer.
"""
