"""PyBullet simulation: the world built from a level, the drone's dynamics, the camera.

Imports only :mod:`passnav.levels` and :mod:`passnav.core`; it never sees the trainer.
"""
