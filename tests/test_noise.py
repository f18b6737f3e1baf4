"""The image-noise model (passnav/envs/noise.py) against its documented behaviour.

docs/environment.md and the module docstring: at strength s each row is distorted with
probability s (shifted by an integer in [-m, m], m = ceil(max_shift * s * W), then blended
``(1 - s) * row + s * U(0, 1)``); with probability ``blob_probability`` a frame gets 1-3
Gaussian blobs of +-s; a fresh draw every frame from the generator passed in; strength 0 is
the identity; values stay in [0, 1].
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from passnav.envs.noise import NoiseConfig, apply_noise


def stripe(h=200, w=100, lo=40, hi=60):
    """A dark image with one bright vertical band (columns lo..hi-1)."""
    img = np.zeros((h, w), dtype=np.float32)
    img[:, lo:hi] = 1.0
    return img


def distorted_rows(rng: np.random.Generator, h: int, s: float) -> np.ndarray:
    """The rows apply_noise will distort, read from a copy of ``rng`` (its first draw)."""
    return np.nonzero(copy.deepcopy(rng).random(h) < s)[0]


def test_strength_zero_is_the_identity():
    img = np.random.default_rng(0).random((50, 50, 3)).astype(np.float32)
    rng = np.random.default_rng(1)
    state = copy.deepcopy(rng.bit_generator.state)
    out = apply_noise(img, NoiseConfig(strength=0.0, blob_probability=1.0), rng)
    assert np.array_equal(out, img)
    assert rng.bit_generator.state == state  # no draw either: training stays reproducible


@pytest.mark.parametrize("shape", [(50, 50), (50, 50, 3)])
@pytest.mark.parametrize("s", [0.05, 0.15, 0.6, 1.0])
def test_output_keeps_shape_and_stays_in_range(shape, s):
    rng = np.random.default_rng(2)
    for img in (np.zeros(shape, np.float32), np.ones(shape, np.float32),
                rng.random(shape).astype(np.float32)):
        for _ in range(5):
            out = apply_noise(img, NoiseConfig(strength=s, blob_probability=1.0), rng)
            assert out.shape == img.shape and np.isfinite(out).all()
            assert out.min() >= 0.0 and out.max() <= 1.0


def test_input_is_not_modified():
    img = stripe()
    before = img.copy()
    apply_noise(img, NoiseConfig(strength=0.5, blob_probability=1.0), np.random.default_rng(3))
    assert np.array_equal(img, before)


def test_higher_strength_changes_more():
    img = stripe()
    change = []
    for s in (0.05, 0.1, 0.15, 0.3, 0.6):
        rng = np.random.default_rng(4)
        change.append(np.mean([np.abs(apply_noise(img, NoiseConfig(strength=s), rng) - img).mean()
                               for _ in range(20)]))
    assert all(a < b for a, b in zip(change, change[1:])), change


@pytest.mark.parametrize("s", [0.1, 0.3])
def test_a_fraction_s_of_rows_is_distorted_and_the_rest_untouched(s):
    img = stripe(h=2000)
    rng = np.random.default_rng(5)
    expected = distorted_rows(rng, img.shape[0], s)
    out = apply_noise(img, NoiseConfig(strength=s, blob_probability=0.0), rng)
    changed = np.nonzero(np.any(out != img, axis=1))[0]
    assert np.array_equal(changed, expected)
    assert len(changed) / img.shape[0] == pytest.approx(s, abs=0.03)


@pytest.mark.parametrize("s", [0.1, 0.2])
def test_rows_waver_by_up_to_ceil_max_shift_s_w_pixels(s):
    """Each distorted row is shifted sideways (the band moves) by an integer in [-m, m],
    then blended with noise; undistorted rows keep the band where it was."""
    h, w = 3000, 100
    img = stripe(h, w)
    m = math.ceil(0.5 * s * w)
    rng = np.random.default_rng(6)
    rows = distorted_rows(rng, h, s)
    out = apply_noise(img, NoiseConfig(strength=s, blob_probability=0.0), rng)
    bright = out > 0.5  # blending keeps 0 below s and 1 above 1 - s
    left = np.argmax(bright, axis=1)
    assert np.all(bright.sum(axis=1) == 20)  # the band keeps its width
    shifts = left[rows] - 40
    assert np.all(np.delete(left, rows) == 40)
    assert np.abs(shifts).max() <= m
    assert set(shifts.tolist()) == set(range(-m, m + 1))  # uniform over the whole range
    assert abs(np.mean(shifts)) < 1.0
    # the blend: a distorted row is (1 - s) * shifted row + s * U(0, 1)
    r = rows[0]
    shifted = np.roll(img[r], shifts[0])
    noise = (out[r] - (1 - s) * shifted) / s
    assert noise.min() >= 0 and noise.max() <= 1 and noise.std() > 0.2


def test_blobs_come_with_the_documented_probability_and_size():
    img = np.full((30, 30), 0.5, dtype=np.float32)
    s = 0.1
    rng = np.random.default_rng(7)
    frames, with_blob = 600, 0
    for _ in range(frames):
        rows = distorted_rows(rng, img.shape[0], s)
        out = apply_noise(img, NoiseConfig(strength=s), rng)
        clean = np.delete(out - img, rows, axis=0)  # rows untouched by line distortion
        if np.abs(clean).max() > 0:
            with_blob += 1
            assert np.abs(clean).max() <= 3 * s + 1e-6  # at most 3 blobs of peak s
    assert with_blob / frames == pytest.approx(0.2, abs=0.05)


def test_every_frame_gets_a_fresh_draw_and_a_seed_repeats_it():
    img = stripe()
    cfg = NoiseConfig(strength=0.15)
    rng = np.random.default_rng(8)
    a, b = apply_noise(img, cfg, rng), apply_noise(img, cfg, rng)
    assert not np.array_equal(a, b)
    again = np.random.default_rng(8)
    assert np.array_equal(apply_noise(img, cfg, again), a)
    assert np.array_equal(apply_noise(img, cfg, again), b)
