"""The DAgger fit's augmentations (``dagger.augment``) and its device (``run.device``)."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from helpers import mirrored_set
from test_dagger import dagger_config

from passnav.algorithms.dagger.learner import AggregateDataset, augment_batch, fit_actor
from passnav.envs.passage_nav import PassageNavEnv
from passnav.levels.model import load_level
from passnav.rl.augment import mirror
from passnav.rl.checkpoint import load_checkpoint
from passnav.rl.networks import ActorCritic
from passnav.training.config import ConfigError
from passnav.training.train import train


def test_mirror_flips_every_frame_in_place_and_negates_only_the_lateral_label():
    b, h, fw, stack = 6, 4, 5, 3
    obs = torch.arange(b * h * fw * stack, dtype=torch.int64).reshape(b, 1, h, fw * stack)
    labels = torch.tensor([[0.5, -0.25]] * b)
    out, y = mirror(obs, labels, fw, torch.Generator().manual_seed(1), p=1.0)
    for f in range(stack):  # each frame reversed, the frames in their order
        cols = slice(f * fw, (f + 1) * fw)
        assert torch.equal(out[..., cols], obs[..., cols].flip(-1))
    assert torch.equal(y, torch.tensor([[-0.5, -0.25]] * b))
    same, y0 = mirror(obs, labels, fw, torch.Generator().manual_seed(1), p=0.0)
    assert torch.equal(same, obs) and torch.equal(y0, labels)
    some, ys = mirror(obs, labels, fw, torch.Generator().manual_seed(2), p=0.5)
    flipped = ys[:, 0] < 0  # the samples whose label was negated are the flipped ones
    assert torch.equal(some[flipped], out[flipped]) and torch.equal(some[~flipped], obs[~flipped])
    twice, y2 = mirror(*mirror(obs, labels, fw, torch.Generator().manual_seed(3), p=1.0), fw,
                       torch.Generator().manual_seed(3), p=1.0)
    assert torch.equal(twice, obs) and torch.equal(y2, labels)
    with pytest.raises(ValueError, match="whole number"):
        mirror(obs, labels, 4, torch.Generator())


def test_a_mirrored_image_is_what_the_mirrored_corridor_looks_like(tmp_path):
    """The physics of the augmentation: the camera's image of the corridor with its passage at
    y = +1.2, each frame flipped, against the image of the same corridor with the passage at
    y = -1.2, both flown straight from the centre line for 3 actions."""
    out = mirrored_set(tmp_path)
    levels = [load_level(out / f"level_{i:03d}") for i in (0, 1)]
    env = PassageNavEnv(level=levels, config={"obs_dtype": "uint8", "randomize_start": False})
    frames = []
    for i in (0, 1):
        obs, _ = env.reset(seed=5, options={"level": i})
        for _ in range(3):
            obs, *_ = env.step(np.zeros(2))
        frames.append(torch.as_tensor(obs)[None])
    env.close()
    fw = frames[0].shape[-1] // env.config.frame_stack
    flipped, _ = mirror(frames[0], torch.zeros(1, 2), fw, torch.Generator(), p=1.0)
    mirrored = (flipped.float() - frames[1].float()).abs()
    unflipped = (frames[0].float() - frames[1].float()).abs()
    # measured: 3.3 gray levels mean, 2 % of pixels > 8 off (the side light and the stripe
    # textures), against 38 unflipped
    assert mirrored.mean() < 5.0 and (mirrored > 8).float().mean() < 0.05
    assert unflipped.mean() > 5 * mirrored.mean()


def test_unknown_augmentations_fail_in_one_line(tmp_path):
    with pytest.raises(ConfigError, match="dagger.augment"):
        dagger_config(tmp_path, 400, **{"dagger.augment": ["rotate"]})
    with pytest.raises(ValueError, match="unknown augmentation 'rotate'"):
        augment_batch(torch.zeros(1, 1, 2, 4), torch.zeros(1, 2), ("rotate",), 2,
                      torch.Generator())


def test_photometric_changes_pixels_not_labels_and_flip_draws_from_the_fit_generator():
    x = torch.full((8, 1, 6, 12), 100, dtype=torch.uint8)
    y = torch.rand(8, 2)
    torch.manual_seed(0)
    xp, yp = augment_batch(x, y, ("photometric",), 4, torch.Generator().manual_seed(0))
    assert xp.dtype == torch.float32 and not torch.allclose(xp, x.float() / 127.5 - 1)
    assert torch.equal(yp, y)
    a = augment_batch(x, y, ("flip",), 4, torch.Generator().manual_seed(9))[1]
    b = augment_batch(x, y, ("flip",), 4, torch.Generator().manual_seed(9))[1]
    assert torch.equal(a, b) and torch.equal(a.abs(), y.abs())


def _fit(device: str, augment: tuple[str, ...]) -> dict[str, torch.Tensor]:
    torch.manual_seed(0)
    policy = ActorCritic(stack=3).to(device)
    data = AggregateDataset((1, 50, 150), 16)
    rng = np.random.default_rng(0)
    data.add(rng.integers(0, 255, (64, 1, 50, 150), dtype=np.uint8),
             rng.uniform(-1, 1, (64, 2)))
    opt = torch.optim.Adam(policy.parameters(), lr=1e-3)
    fit = fit_actor(policy, opt, data, 2, 16, torch.Generator().manual_seed(4), device=device,
                    augment=augment)
    assert fit["gradient_steps"] == 8 and np.isfinite(fit["loss"])
    return {k: v.cpu() for k, v in policy.state_dict().items()}


def test_an_augmented_fit_is_deterministic_by_its_generators():
    a, b = _fit("cpu", ("flip", "photometric")), _fit("cpu", ("flip", "photometric"))
    assert all(torch.equal(a[k], b[k]) for k in a)
    c = _fit("cpu", ())
    assert not all(torch.equal(a[k], c[k]) for k in a)


@pytest.mark.skipif(not torch.cuda.is_available(), reason="no CUDA device here")
def test_the_fit_runs_on_cuda_and_lands_near_the_cpu_fit():
    a, g = _fit("cpu", ("flip",)), _fit("cuda", ("flip",))
    assert all(torch.allclose(a[k], g[k], atol=1e-3) for k in a)


def test_an_augmented_run_resumes_to_the_same_weights(tmp_path):
    out = mirrored_set(tmp_path / "levels")
    extra = {"dagger.val_every": 2, "dagger.augment": ["flip", "photometric"]}
    whole = train(dagger_config(out, 800, **extra), tmp_path / "whole", progress=False)
    train(dagger_config(out, 400, **extra), tmp_path / "split", progress=False)
    resumed = train(dagger_config(out, 800, **extra), tmp_path / "split", resume=True,
                    progress=False)
    a, b = (load_checkpoint(r.final_checkpoint)["model"] for r in (whole, resumed))
    assert all(torch.equal(a[k], b[k]) for k in a)
    assert load_checkpoint(whole.final_checkpoint)["config"]["dagger"]["augment"] == [
        "flip", "photometric"]
