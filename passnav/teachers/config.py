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
    lookahead: Literal["next", "blend", "corner"] = Field(
        "next", description="After a wall is passed: steer to the next passage at once (next); "
        "once clear of the slab, sliding over blend_distance (blend); or from the moment the "
        "drone enters a wall's slab, toward the next passage as far as the current passage's "
        "opening allows with corner_margin to spare, then straight to it once clear (corner).")
    angle_gain: float | None = Field(
        None, gt=0, description="None: the offset law. A number c: far from the next wall the "
        "closing time grows with the distance d to its entry face, max(closing_time, d / (c * "
        "forward speed)), so the action is c * forward speed * tan(bearing) / speed limit: a "
        "function of the bearing the camera sees, not of the metric offset it cannot (the "
        "offset would need d); the offset then closes like d^c. Within c * speed * "
        "closing_time of the wall, the offset law.")
    blend_distance: float = Field(
        1.0, gt=0, description="Metres over which the blended target slides to the next "
        "passage (lookahead blend).")
    corner_margin: float = Field(
        0.1, ge=0, description="Metres kept between the drone and a passage's edge while it "
        "cuts toward the next passage inside a slab (lookahead corner).")
