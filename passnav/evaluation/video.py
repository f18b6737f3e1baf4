"""A GIF of deterministic episodes: what the camera sees beside a chase view."""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any

from passnav.core.errors import PassnavError
from passnav.core.files import atomic_write_bytes
from passnav.envs.rollout import FrameRecorder, fly_episodes, seeded
from passnav.evaluation.policies import PolicySpec, load_actor


def record_video(spec: PolicySpec, levels: str, env_kwargs: dict, out: str | Path,
                 episodes: int = 1, seed: int = 0, fps: int = 8) -> dict[str, Any]:
    """Fly ``episodes`` deterministic episodes and write an animated GIF of ``env.render()``.

    Each frame (H, W, 3) is the camera view as the agent sees it (noise included), enlarged,
    beside a chase view: one at each reset and one after each action. Returns ``video`` (the
    path), ``frames`` (their count, the episodes' steps plus one each) and ``episodes``: per
    episode its ``level``, ``success``, ``collision`` and ``steps`` (the actions flown).
    """
    from PIL import Image

    from passnav.envs.passage_nav import PassageNavEnv

    out = Path(out)
    if out.suffix.lower() != ".gif":
        raise PassnavError(f"--video {out}: only .gif is supported")
    act = load_actor(spec)
    env = PassageNavEnv(level=levels, render_mode="rgb_array", **env_kwargs)
    recorder = FrameRecorder()
    try:
        flown = fly_episodes(act, env, seeded(episodes, seed), hooks=[recorder])
    finally:
        env.close()
    frames = recorder.frames
    results = [{"level": e.level, "success": e.success, "collision": e.collision,
                "steps": e.length} for e in flown]
    images = [Image.fromarray(f).quantize(colors=128) for f in frames]

    buf = io.BytesIO()
    images[0].save(buf, format="GIF", save_all=True, append_images=images[1:],
                   duration=int(1000 / fps), loop=0)
    atomic_write_bytes(out, buf.getvalue())
    return {"video": str(out), "frames": len(frames), "episodes": results}
