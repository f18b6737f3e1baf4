"""Augmentation of stacked frames: photometric, for the DrAC regulariser (``ppo.drac_coef``)
and the DAgger fit (``dagger.augment``); a small random shift, for the off-policy baselines'
replay (DrQ; ``offpolicy.augment``); and the left-right mirror of a labelled sample, for the
DAgger fit.

Every sample of a batch gets one random transform, the same for all the frames of its stack
(they were seen under the same light, from the same place).

:func:`photometric`: brightness, contrast, gamma and one cutout rectangle at the same place in
every frame. No shifts or crops: where the passage sits in the image is the steering signal.
:func:`random_shift` moves the image by at most a few pixels, for the replay of the
off-policy baselines, where DrQ found a shift to be what lets a pixel critic learn.

The photometric ranges (documented choice, after DrAC's colour-jitter and cutout-color): brightness
``+U(-0.15, 0.15)``, contrast ``x U(0.7, 1.3)`` around the sample's mean gray, gamma
``U(0.7, 1.4)``, a cutout of ``U(0.1, 0.3)`` of the frame's height and width filled with a
random gray, on [0, 1] images.

:func:`mirror` flips a sample left-right and negates its lateral label: the corridor, its walls
and passages, the wind and the camera-tilt disturbance are the same under the mirror, so the
mirrored image with the mirrored action is (nearly) a sample of the same task. Not exactly: the
light comes a little from one side (``passnav.sim.world.LIGHTING``, y 0.3 of a 0.2 diffuse
term), so mirrored side walls are a few gray levels off their real shade, and the stripe
textures run the other way.
"""

from __future__ import annotations

import torch

from passnav.rl.networks import image_to_float


def photometric(obs: torch.Tensor, frame_width: int) -> torch.Tensor:
    """Augment a batch of observations.

    Args:
        obs: (B, C, H, W) with W = frames * ``frame_width``, float32 in [-1, 1] or uint8.
        frame_width: width of one frame, px.

    Returns:
        (B, C, H, W) float32 in [-1, 1]. Uses torch's global RNG (seeded and checkpointed
        with the run).
    """
    x = (image_to_float(obs) + 1.0) / 2.0
    b, _, h, w = x.shape
    dev = x.device

    def u(lo: float, hi: float) -> torch.Tensor:
        return (torch.rand(b, 1, 1, 1, device=dev) * (hi - lo) + lo)

    x = x + u(-0.15, 0.15)
    mean = x.mean(dim=(1, 2, 3), keepdim=True)
    x = ((x - mean) * u(0.7, 1.3) + mean).clamp(0.0, 1.0)
    x = x.pow(u(0.7, 1.4))
    # one cutout per sample, at the same place in every frame of its stack
    ch = (u(0.1, 0.3).view(b) * h).long().clamp(min=1)
    cw = (u(0.1, 0.3).view(b) * frame_width).long().clamp(min=1)
    y0 = (torch.rand(b, device=dev) * (h - ch + 1)).long()
    x0 = (torch.rand(b, device=dev) * (frame_width - cw + 1)).long()
    rows = torch.arange(h, device=dev).view(1, h, 1)
    cols = (torch.arange(w, device=dev) % frame_width).view(1, 1, w)
    inside = ((rows >= y0.view(b, 1, 1)) & (rows < (y0 + ch).view(b, 1, 1))
              & (cols >= x0.view(b, 1, 1)) & (cols < (x0 + cw).view(b, 1, 1)))
    fill = torch.rand(b, 1, 1, device=dev).expand(b, h, w)
    x = torch.where(inside.unsqueeze(1), fill.unsqueeze(1), x)
    return x * 2.0 - 1.0


def random_shift(obs: torch.Tensor, frame_width: int, pad: int,
                 generator: torch.Generator) -> torch.Tensor:
    """Shift every observation of a batch by a few pixels (DrQ's random shift, edge-padded).

    Each observation gets one shift ``(dy, dx)``, integers drawn uniformly from
    ``[-pad, pad]``, the same for every frame of its stack (the frames sit side by side along
    the width, ``frame_width`` px each): the image moves as if the camera had moved, and the
    stack's motion cue is kept. Pixels shifted in from outside repeat the frame's edge. A
    small ``pad`` keeps the passage's position, the steering signal, almost where it was.

    Args:
        obs: (B, C, H, W) with W = frames * ``frame_width``, any dtype (uint8 replay kept).
        frame_width: width of one frame, px.
        pad: the largest shift, px (0: ``obs`` is returned as it is).
        generator: the torch generator the shifts are drawn from (seeded by the caller).

    Returns:
        (B, C, H, W), the dtype of ``obs``.
    """
    if pad <= 0:
        return obs
    b, _, h, w = obs.shape
    shift = torch.randint(-pad, pad + 1, (b, 2), generator=generator).to(obs.device)
    rows = (torch.arange(h, device=obs.device).view(1, h) + shift[:, :1]).clamp(0, h - 1)
    col = torch.arange(w, device=obs.device)
    frame, within = col // frame_width, col % frame_width
    within = (within.view(1, w) + shift[:, 1:]).clamp(0, frame_width - 1)
    cols = frame.view(1, w) * frame_width + within  # (B, W): never crosses into the next frame
    batch = torch.arange(b, device=obs.device).view(b, 1, 1)
    out = obs.permute(0, 2, 3, 1)[batch, rows.view(b, h, 1), cols.view(b, 1, w)]  # (B, H, W, C)
    return out.permute(0, 3, 1, 2).contiguous()


def mirror(obs: torch.Tensor, labels: torch.Tensor, frame_width: int,
           generator: torch.Generator, p: float = 0.5) -> tuple[torch.Tensor, torch.Tensor]:
    """Mirror a random share ``p`` of a labelled batch left-right.

    Each chosen observation has every frame of its stack flipped in place (the frames keep
    their order along the width), and its label's lateral component (index 0) negated; the
    vertical one is kept.

    Args:
        obs: (B, C, H, W) with W = frames * ``frame_width``, any dtype.
        labels: (B, 2) actions (lateral, vertical) in [-1, 1].
        frame_width: width of one frame, px.
        generator: the torch generator (on the CPU) the choice is drawn from.
        p: probability that a sample is mirrored.

    Returns:
        ``(obs, labels)``, new tensors of the input shapes and dtypes.
    """
    b, c, h, w = obs.shape
    if w % frame_width:
        raise ValueError(f"width {w} is not a whole number of {frame_width}-px frames")
    chosen = (torch.rand(b, generator=generator) < p).to(obs.device)
    frames = obs.reshape(b, c, h, w // frame_width, frame_width)
    flipped = torch.where(chosen.view(b, 1, 1, 1, 1), frames.flip(-1), frames).reshape(b, c, h, w)
    sign = torch.ones_like(labels)
    sign[:, 0] = torch.where(chosen, -1.0, 1.0).to(labels.dtype)
    return flipped, labels * sign
