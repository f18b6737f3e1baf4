"""Photometric augmentation of stacked frames, for the DrAC regulariser (``ppo.drac_coef``).

Every sample of a batch gets one random transform, the same for all the frames of its stack
(they were seen under the same light): brightness, contrast, gamma and one cutout
rectangle at the same place in every frame. No shifts or crops: where the passage sits in
the image is the steering signal.

Ranges (documented choice, after DrAC's colour-jitter and cutout-color): brightness
``+U(-0.15, 0.15)``, contrast ``x U(0.7, 1.3)`` around the sample's mean gray, gamma
``U(0.7, 1.4)``, a cutout of ``U(0.1, 0.3)`` of the frame's height and width filled with a
random gray, on [0, 1] images.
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
