"""TeacherConfig: the scripted teacher's settings (imports no simulator, so run configs can
hold it)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from passnav.core.models import StrictModel


class TeacherConfig(StrictModel):
    """Settings of :class:`ScriptedTeacher`."""

    closing_time: float = Field(
        1.5, gt=0, description="Seconds in which the command would close the offset to the "
        "target at full speed; 0.5 saturates off-centre (near bang-bang), 1.5 is proportional "
        "over +-0.9 m.")
    lookahead: Literal["next", "blend"] = Field(
        "next", description="After a wall is passed: steer to the next passage at once (next), "
        "or once clear of the slab, sliding over blend_distance (blend).")
    blend_distance: float = Field(
        1.0, gt=0, description="Metres over which the blended target slides to the next "
        "passage (lookahead blend).")
