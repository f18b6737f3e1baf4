"""``TrainConfig.dagger``: the settings of ``passnav train --algo dagger`` and the DAgger
runner's checks of a run config (imports no simulator, no torch: the registration reads it).
The generator spaces its presets draw from live in :mod:`passnav.curriculum.config`
(:func:`~passnav.curriculum.config.whole_space`, :func:`~passnav.curriculum.config.wide_space`)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field, model_validator

from passnav.core.errors import notice
from passnav.core.models import StrictModel
from passnav.teachers.config import TeacherConfig


class DaggerConfig(StrictModel):
    """DAgger (Ross et al. 2011) from a privileged teacher into the camera actor.

    Each round collects ``steps_per_round`` env steps. At every step the teacher labels the
    state; the action flown is the teacher's with probability ``beta_k = beta_start *
    beta_decay ** k`` (round k, from 0), else the student's deterministic action. The labels
    join an aggregate dataset (uint8 observations, at most ``max_dataset_mb``; the oldest
    samples go first), then the actor is fitted on the aggregate. The budget is
    ``run.total_timesteps`` (rounds = ceil(total / steps_per_round)); the seed is ``run.seed``.
    The corridors come from ``curriculum.random`` (``curriculum.kind`` random; its seed +
    run.seed seeds the training stream), or are ``levels`` (``curriculum.kind`` none).
    """

    steps_per_round: int = Field(5000, ge=1, description="Env steps collected per round.")
    beta_start: float = Field(1.0, ge=0, le=1, description="Teacher share of round 0 (1: plain "
                              "behaviour cloning data).")
    beta_decay: float = Field(0.5, ge=0, le=1, description="beta_k = beta_start * beta_decay^k.")
    epochs: int = Field(4, ge=1, description="Passes over the aggregate per round.")
    max_updates_per_round: int | None = Field(
        None, ge=1, description="Cap on gradient steps per round (None: epochs decide), so a "
        "round's cost stops growing with the aggregate.")
    batch_size: int = Field(256, ge=1, description="Minibatch size of the supervised fit.")
    learning_rate: float = Field(3e-4, gt=0, description="Adam learning rate of the fit.")
    loss: Literal["mse", "nll"] = Field(
        "mse", description="mse: squared error of the actor's mean to the teacher's action (the "
        "deterministic pilot flies the mean; log_std is left alone). nll: Gaussian negative "
        "log-likelihood, which also fits log_std (the mean's gradient is scaled by 1/sigma^2, "
        "so it speeds up as sigma shrinks).")
    max_dataset_mb: float = Field(2048.0, gt=0, description="Memory cap of the aggregate "
                                  "(observations and labels), MiB; FIFO beyond it.")
    train_levels: int = Field(300, ge=1, description="Training corridors drawn from the "
                              "training seed stream of curriculum.random (indices 0..n-1).")
    val_every: int = Field(1, ge=1, description="Rounds between validations (the last round "
                           "is always validated): a validation flies every validation corridor, "
                           "which in long corridors costs as much as a round's collection.")
    val_levels: int = Field(20, ge=1, description="Validation corridors, flown once each by "
                            "the student after every round: the same stream's next indices, "
                            "or (curriculum.kind none) the last of the given levels, at most "
                            "a fifth, held back from training.")
    augment: list[Literal["flip", "photometric"]] = Field(
        default_factory=list, description="Augmentations of every fit minibatch (none by "
        "default): flip mirrors half the samples left-right (each frame of the stack) and "
        "negates their lateral label, a symmetry of the corridor; photometric draws "
        "brightness, contrast, gamma and a cutout (passnav.rl.augment). Both are applied "
        "afresh at every gradient step, on run.device.")
    mixture: Literal["uniform", "difficulty", "bearing"] = Field(
        "uniform", description="How a round draws its training corridors: uniform; "
        "difficulty, weighted toward the long, narrow and close ones: weight 1 + z_walls + "
        "z_narrow + z_close, each z in [0, 1] from the corridor's rank between the training "
        "corridors' easiest and hardest (so the hardest corridor is drawn 4x as often as the "
        "easiest); or bearing, toward the corridors with large turns: weight 1 + 3k, k its "
        "passage-to-passage bearings of 25 degrees or more (Level.bearings; "
        "passnav.algorithms.dagger.corridors.corridor_weights).")
    focus_updates: int = Field(
        0, ge=0, description="A longer fit at the large-bearing states only (0: off): after "
        "each round's fit, up to this many more gradient steps on minibatches of the "
        "aggregate's states whose transition's bearing is at least focus_bearing, at most "
        "epochs passes over them (passnav.algorithms.dagger.learner.Student.learn). A state's "
        "bearing is its transition's, read at the previous slab's exit as passnav analyze "
        "bearings reads it; the metrics gain a focus_steps column.")
    focus_bearing: float = Field(25.0, ge=0, le=90, description="The bearing, degrees, from "
                                 "which a state counts as a large-bearing state "
                                 "(focus_updates).")
    lazy_corridors: bool = Field(
        False, description="Write and check a training corridor when a round first draws it "
        "(passnav.algorithms.dagger.corridors), not all train_levels before round 1: a run pays only "
        "for the corridors it flies (curriculum.kind random).")
    teacher: TeacherConfig = Field(default_factory=TeacherConfig,
                                   description="The scripted teacher's settings.")
    check_teacher: bool = Field(True, description="Fly the teacher once on every training "
                                "corridor first (with wind_max or gust_max) and drop those it "
                                "fails.")
    noise_max: float = Field(0.0, ge=0, le=1, description="Image-noise strength drawn per "
                             "episode from U(0, noise_max) (0: the env's own).")
    wind_max: float = Field(0.0, ge=0, description="Wind gust peak drawn per episode from "
                            "U(wind_min, wind_max), m/s^2 (0: the env's own).")
    wind_min: float = Field(0.0, ge=0, description="The lower end of that draw, m/s^2 (at most "
                            "wind_max; wind_max for every episode at the same peak).")
    gust_max: float = Field(0.0, ge=0, le=40, description="Gusts as air speed: the peak drawn "
                            "per episode from U(gust_min, gust_max), m/s (0: the env's own; "
                            "disturbances.gust_speed). One wind model: not with wind_max.")
    gust_min: float = Field(0.0, ge=0, description="The lower end of that draw, m/s (at most "
                            "gust_max).")
    log_std_init: float = Field(
        0.0, ge=-5, le=2, description="Initial log-std of the student's action Normal (0: "
        "sigma 1); loss mse leaves it there (the pilot flies the mean), nll fits it. A config "
        "written before 2026-12-24 took it from the PPO section (its log_std_init).")
    tilt_max: float = Field(0.0, ge=0, description="Camera tilt gain drawn per episode from "
                            "U(0, tilt_max), rad per m/s^2 (0: the env's own). Training "
                            "disturbances live here, not in `env`, so the pilot's own env (what "
                            "`passnav eval` flies by default) stays undisturbed.")

    @model_validator(mode="after")
    def _batch(self) -> DaggerConfig:
        if self.wind_min > self.wind_max:
            raise ValueError(f"wind_min ({self.wind_min}) must be <= wind_max ({self.wind_max})")
        if self.gust_min > self.gust_max:
            raise ValueError(f"gust_min ({self.gust_min}) must be <= gust_max ({self.gust_max})")
        if self.gust_max > 0 and self.wind_max > 0:
            raise ValueError(f"gust_max: {self.gust_max:g} m/s and wind_max {self.wind_max:g} "
                             "m/s^2 are two wind models; give one")
        if self.batch_size > self.steps_per_round:
            raise ValueError(f"batch_size ({self.batch_size}) must be <= steps_per_round "
                             f"({self.steps_per_round})")
        return self


def check_device(device: str) -> None:
    """Refuse, in one line, a ``run.device`` torch cannot parse or does not have here."""
    import torch

    try:
        kind = torch.device(device).type
    except (RuntimeError, ValueError) as exc:
        raise ValueError(f"run.device = {device!r}: not a torch device ({exc})") from None
    if kind == "cuda" and not torch.cuda.is_available():
        raise ValueError(f"run.device = {device!r}: no CUDA device is available here")
    if kind not in ("cpu", "cuda"):
        raise ValueError(f"run.device = {device!r}: dagger trains on cpu or cuda")


def check_dagger_run(cfg: Any) -> None:
    """The DAgger runner's checks of a whole run config: a device torch has here, a fresh
    network, and no camera-tilt stand-in on a body whose camera tilts with it (set to 0, with
    a notice)."""
    check_device(cfg.run.device)
    if cfg.run.init is not None:
        raise ValueError("run.init: a DAgger run starts from a fresh network (init is for PPO "
                         "fine-tuning)")
    if not cfg.env.drone.body.tilt_stand_in and cfg.dagger.tilt_max > 0:
        # the sphere's camera-tilt randomisation: the quadrotor's body tilts its camera
        notice(f"dagger.tilt_max {cfg.dagger.tilt_max:g} is the sphere's camera-tilt "
               f"randomisation; on the {cfg.env.drone.model} the body tilts the camera: set "
               "to 0")
        cfg.dagger = cfg.dagger.model_copy(update={"tilt_max": 0.0})
