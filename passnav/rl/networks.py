"""The paper's actor-critic: a shared Nature-CNN trunk, tanh MLP heads, a Normal policy.

Observation: the last ``stack`` grayscale frames concatenated along the WIDTH, shape
``(B, 1, height, width_per_frame * stack)``, float32 in [-1, 1], or uint8 in [0, 255] (the
env's ``obs_dtype="uint8"``), which the CNN maps to ``x / 127.5 - 1`` first (see
:func:`image_to_float`). With the paper's 50x50
frames the parameter counts (without ``log_std``) are 277,603 / 736,355 / 1,129,571 /
1,522,787 / 1,916,003 for stacks 1..5 (paper Table 3).
"""

from __future__ import annotations

import copy
import math

import torch
from torch import nn
from torch.distributions import Normal

ACTION_DIM = 2
FEATURES_DIM = 512
HIDDEN_DIM = 64
LOG_STD_INIT = 0.0  # sigma = 1 at the start, as in Stable-Baselines3
LOG_SQRT_2PI = math.log(math.sqrt(2 * math.pi))  # as torch.distributions.Normal.log_prob has it


def layer_init(layer: nn.Module, gain: float) -> nn.Module:
    """Orthogonal weights with ``gain``, zero bias (the paper's "constant bias init")."""
    nn.init.orthogonal_(layer.weight, gain)
    nn.init.constant_(layer.bias, 0.0)
    return layer


def _conv_out(size: int, kernel: int, stride: int) -> int:
    return (size - kernel) // stride + 1


def flat_features(height: int, width: int) -> int:
    """Size of the flattened conv output for a (1, height, width) input."""
    for kernel, stride in ((8, 4), (4, 2), (3, 1)):
        height, width = _conv_out(height, kernel, stride), _conv_out(width, kernel, stride)
    if height < 1 or width < 1:
        raise ValueError("input too small for the 8x8/4, 4x4/2, 3x3/1 conv stack")
    return 64 * height * width


def image_to_float(obs: torch.Tensor, dtype: torch.dtype = torch.float32) -> torch.Tensor:
    """A uint8 image (any shape) in [0, 255] -> ``obs / 127.5 - 1`` in [-1, 1], of ``dtype``.

    Any other dtype is returned as it is (the float observation is already in [-1, 1]), so
    the float path does no extra arithmetic. 0 -> -1, 255 -> +1; the env's uint8 frame
    ``round(255 * img)`` comes back within 1/255 of its float frame ``2 * img - 1``.
    """
    if obs.dtype == torch.uint8:
        return obs.to(dtype) / 127.5 - 1.0
    return obs


class CnnTrunk(nn.Sequential):
    """:class:`torch.nn.Sequential` that first maps uint8 input through :func:`image_to_float`.

    Its parameters and state-dict keys are those of the plain Sequential.
    """

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return super().forward(image_to_float(obs))


def cnn_trunk(channels: int, height: int, width: int) -> CnnTrunk:
    """The paper's feature CNN: 3 convolutions and a 512-unit layer, orthogonally initialised.

    Input (B, channels, height, width), float32 in [-1, 1] or uint8 in [0, 255] (mapped by
    :func:`image_to_float`) -> features (B, 512). Shared by :class:`ActorCritic` and the
    Stable-Baselines3 feature extractor of :mod:`passnav.rl.sb3_features`.
    """
    relu_gain = math.sqrt(2)
    return CnnTrunk(
        layer_init(nn.Conv2d(channels, 32, kernel_size=8, stride=4), relu_gain),
        nn.ReLU(),
        layer_init(nn.Conv2d(32, 64, kernel_size=4, stride=2), relu_gain),
        nn.ReLU(),
        layer_init(nn.Conv2d(64, 64, kernel_size=3, stride=1), relu_gain),
        nn.ReLU(),
        nn.Flatten(),
        layer_init(nn.Linear(flat_features(height, width), FEATURES_DIM), relu_gain),
        nn.ReLU(),
    )


class ActorCritic(nn.Module):
    """Shared CNN features, a tanh actor head (Normal mean) and a tanh critic head.

    Every ``obs`` argument is (B, C, H, W*stack), float32 in [-1, 1] or uint8 in [0, 255]
    (mapped to ``obs / 127.5 - 1`` inside ``features``), so a policy trained on float
    observations acts the same, up to the quantisation, on the env's uint8 ones.

    Args:
        stack: number of frames concatenated along the width.
        height: frame height in pixels (50 in the paper).
        width_per_frame: frame width in pixels (50 in the paper).
        log_std_init: initial log standard deviation of the action distribution.
        channels: image channels (1 for gray and depth, the paper's; 3 for rgb).
        separate_critic: give the critic its own CNN (``critic_features``) instead of the
            shared trunk, so value gradients never reach the actor's features (DAAC/IDAAC
            found shared value gradients hurt generalisation on Procgen). Not the paper's;
            doubles the CNN's parameters.
    """

    def __init__(self, stack: int, height: int = 50, width_per_frame: int = 50,
                 log_std_init: float = LOG_STD_INIT, channels: int = 1,
                 separate_critic: bool = False) -> None:
        super().__init__()
        if stack < 1:
            raise ValueError(f"stack must be >= 1, got {stack}")
        self.stack, self.height, self.width_per_frame = stack, height, width_per_frame
        self.channels = channels
        relu_gain = math.sqrt(2)
        self.features = cnn_trunk(channels, height, width_per_frame * stack)
        self.actor_mean = nn.Sequential(
            layer_init(nn.Linear(FEATURES_DIM, HIDDEN_DIM), relu_gain),
            nn.Tanh(),
            layer_init(nn.Linear(HIDDEN_DIM, HIDDEN_DIM), relu_gain),
            nn.Tanh(),
            layer_init(nn.Linear(HIDDEN_DIM, ACTION_DIM), 0.01),
        )
        self.critic = nn.Sequential(
            layer_init(nn.Linear(FEATURES_DIM, HIDDEN_DIM), relu_gain),
            nn.Tanh(),
            layer_init(nn.Linear(HIDDEN_DIM, HIDDEN_DIM), relu_gain),
            nn.Tanh(),
            layer_init(nn.Linear(HIDDEN_DIM, 1), 1.0),
        )
        self.log_std = nn.Parameter(torch.full((ACTION_DIM,), float(log_std_init)))
        self.separate_critic = separate_critic
        # built last, so the shared network's initialisation does not depend on the option
        self.critic_features = (cnn_trunk(channels, height, width_per_frame * stack)
                                if separate_critic else None)

    def value_features(self, obs: torch.Tensor, features: torch.Tensor | None = None
                       ) -> torch.Tensor:
        """The critic's input (B, 512): the shared ``features`` or its own CNN's."""
        if self.critic_features is not None:
            return self.critic_features(obs)
        return self.features(obs) if features is None else features

    @property
    def obs_shape(self) -> tuple[int, int, int]:
        """The expected observation shape (channels, height, width_per_frame * stack)."""
        return (self.channels, self.height, self.width_per_frame * self.stack)

    def get_value(self, obs: torch.Tensor) -> torch.Tensor:
        """obs (B, C, H, W*stack), float32 or uint8 -> value (B,)."""
        return self.critic(self.value_features(obs)).squeeze(-1)

    def distribution(self, features: torch.Tensor) -> Normal:
        """features (B, 512) -> Normal over actions with batch shape (B, 2)."""
        mean = self.actor_mean(features)
        return Normal(mean, self.log_std.exp().expand_as(mean))

    def get_action_and_value(
        self, obs: torch.Tensor, action: torch.Tensor | None = None
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]:
        """Sample (or score a given) action.

        Args:
            obs: (B, C, H, W*stack), float32 in [-1, 1] or uint8 in [0, 255].
            action: optional (B, 2); sampled when None.

        Returns:
            action (B, 2), log_prob (B,), entropy (B,), value (B,).
        """
        features = self.features(obs)
        dist = self.distribution(features)
        if action is None:
            action = dist.sample()
        value = self.critic(self.value_features(obs, features)).squeeze(-1)
        return action, dist.log_prob(action).sum(-1), dist.entropy().sum(-1), value

    @torch.no_grad()
    def sample(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """A rollout step: obs (B, C, H, W*stack) -> action (B, 2), log_prob (B,), value (B,).

        The numbers of :meth:`get_action_and_value` (the same random draw, the same
        log-density formula as :class:`~torch.distributions.Normal`), without building a
        distribution object or the entropy: about a quarter less time at batch 1.
        """
        features = self.features(obs)
        action, log_prob = self.draw(self.actor_mean(features))
        value = self.critic(self.value_features(obs, features)).squeeze(-1)
        return action, log_prob, value

    @torch.no_grad()
    def draw(self, mean: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Sample around an action mean (B, 2): action (B, 2) and its log-density (B,).

        The rollout half of :meth:`sample`, for a mean computed elsewhere (an ONNX Runtime
        forward, :mod:`passnav.rl.onnx_rollout`); one ``torch.normal`` draw either way.
        """
        std = self.log_std.exp().expand_as(mean)
        action = torch.normal(mean, std)
        log_prob = -((action - mean) ** 2) / (2 * std**2) - std.log() - LOG_SQRT_2PI
        return action, log_prob.sum(-1)

    @torch.no_grad()
    def act(self, obs: torch.Tensor, deterministic: bool = True) -> torch.Tensor:
        """Evaluation action: obs (B, C, H, W*stack), float32 or uint8 -> action (B, 2), unclipped.

        Deterministic returns the Normal mean; otherwise a sample.
        """
        dist = self.distribution(self.features(obs))
        return dist.mean if deterministic else dist.sample()


def actor_critic_for(obs_shape: tuple[int, ...], log_std_init: float = LOG_STD_INIT,
                     separate_critic: bool = False) -> ActorCritic:
    """The :class:`ActorCritic` for observations of ``obs_shape`` (C, H, W*stack); frames are
    assumed square, so stack = W // H (what PPO and DAgger build from the env's space)."""
    channels, height, width = obs_shape
    return ActorCritic(stack=width // height, height=height, width_per_frame=height,
                       log_std_init=log_std_init, channels=channels,
                       separate_critic=separate_critic)


def count_parameters(model: nn.Module, include_log_std: bool = False) -> int:
    """Number of trainable parameters, by default without the ``log_std`` vector."""
    return sum(
        p.numel()
        for name, p in model.named_parameters()
        if p.requires_grad and (include_log_std or name != "log_std")
    )


def policy_actor(policy: ActorCritic, device: str | torch.device = "cpu",
                 dtype: torch.dtype = torch.float32):
    """``act(obs, generator) -> action`` for :func:`passnav.rl.episodes.evaluate_policy`.

    ``obs`` is one observation (C, H, W), float (cast to float32) or uint8 (passed as it is;
    the CNN maps it); with ``generator`` None the action is the policy mean, else it is
    sampled from the policy's Normal with that ``torch.Generator``. Returns a (2,) numpy array.

    ``dtype`` float64 runs the forward pass (and the uint8 mapping) in float64 on a float64
    copy of the policy: slower by about a fifth a forward, and measured to give the same
    episodes, bit for bit, whichever CPU kernels torch picks (docs/results.md,
    "Reproducibility"), which float32 does not.
    """
    if dtype != torch.float32:
        policy = copy.deepcopy(policy).to(dtype)

    def act(obs, generator):
        with torch.no_grad():
            x = torch.as_tensor(obs, device=device)
            if dtype == torch.float32:  # a uint8 obs goes in as it is: the CNN maps it
                x = (x if x.dtype == torch.uint8 else x.float())[None]
            else:
                x = image_to_float(x, dtype).to(dtype)[None]
            if generator is None:
                return policy.act(x, deterministic=True)[0].float().cpu().numpy()
            dist = policy.distribution(policy.features(x))
            return torch.normal(dist.mean, dist.stddev, generator=generator)[0].float().cpu().numpy()

    return act
