"""Image noise: the paper's "horizontal line distortion" plus random noise blobs.

The paper describes the noise only loosely (rows blended with noise that waver; at 15 % the
perceived passage positions move; 20 % random noise blobs; a new draw every frame). Our model,
at strength ``s`` in [0, 1], applied to an image with values in [0, 1], per frame:

1. **Line distortion.** Each row is, with probability ``s``, *distorted*: it is shifted
   horizontally by an integer drawn uniformly from ``[-m, m]`` with
   ``m = ceil(max_shift * s * W)`` pixels (rows waver; at larger ``s`` the passage edges move),
   then blended with uniform noise: ``row = (1 - s) * row + s * U(0, 1)``.
2. **Blobs.** With probability ``blob_probability`` (0.2) the frame gets 1-3 Gaussian blobs of
   radius 2-6 px at random places, each adding ``+-s`` (peak) of brightness.

All randomness comes from the generator passed in (the env's ``np_random``).
"""

from __future__ import annotations

import math

import numpy as np
from pydantic import Field

from passnav.core.models import StrictModel


class NoiseConfig(StrictModel):
    """Image-noise parameters; strength 0 disables it."""

    strength: float = Field(0.0, ge=0, le=1, description="Noise strength s (0.05, 0.1, 0.15 in the paper).")
    max_shift: float = Field(0.5, ge=0, le=1, description="Row shift bound as a fraction of s*W.")
    blob_probability: float = Field(0.2, ge=0, le=1, description="Chance of blobs per frame.")


def apply_noise(img: np.ndarray, cfg: NoiseConfig, rng: np.random.Generator) -> np.ndarray:
    """Return a noisy copy of ``img`` (H, W) or (H, W, C), float in [0, 1]."""
    s = cfg.strength
    if s <= 0:
        return img
    out = np.array(img, dtype=np.float32, copy=True)
    h, w = out.shape[:2]
    rows = np.nonzero(rng.random(h) < s)[0]
    m = math.ceil(cfg.max_shift * s * w)
    for r in rows:
        shift = int(rng.integers(-m, m + 1)) if m > 0 else 0
        row = np.roll(out[r], shift, axis=0)
        out[r] = (1 - s) * row + s * rng.random(row.shape, dtype=np.float32)
    if rng.random() < cfg.blob_probability:
        yy, xx = np.mgrid[0:h, 0:w]
        for _ in range(int(rng.integers(1, 4))):
            cy, cx = rng.uniform(0, h), rng.uniform(0, w)
            rad = rng.uniform(2, 6)
            sign = 1.0 if rng.random() < 0.5 else -1.0
            blob = sign * s * np.exp(-((yy - cy) ** 2 + (xx - cx) ** 2) / (2 * rad * rad))
            out += blob[..., None] if out.ndim == 3 else blob
    return np.clip(out, 0.0, 1.0)
