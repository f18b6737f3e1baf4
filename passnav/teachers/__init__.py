"""Privileged teachers: controllers that read the env's true state (never the camera).

They sit below ``training`` and ``evaluation`` (both use them): a DAgger run labels the
student's states with a teacher's actions, and a feasibility check flies a teacher on every
layout before anyone learns from it.

* :mod:`passnav.teachers.config`: :class:`TeacherConfig` (no simulator import);
* :mod:`passnav.teachers.scripted`: :class:`ScriptedTeacher`, :func:`scripted_action`;
* :mod:`passnav.teachers.flyable`: :func:`fly_scripted`, :func:`check_flyable`.

The names below are imported lazily, so ``import passnav.teachers.config`` stays light.
"""

from __future__ import annotations

from importlib import import_module

from passnav.teachers.config import TeacherConfig

_LAZY = {"ScriptedTeacher": "scripted", "scripted_action": "scripted", "FlightResult": "flyable",
         "check_flyable": "flyable", "fly_scripted": "flyable"}
__all__ = ["TeacherConfig", *_LAZY]


def __getattr__(name: str):
    if name in _LAZY:
        return getattr(import_module(f"passnav.teachers.{_LAZY[name]}"), name)
    raise AttributeError(f"module 'passnav.teachers' has no attribute {name!r}")
