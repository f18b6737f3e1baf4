"""The run config (:class:`TrainConfig`) and its resolution: preset < YAML < overrides.

A run config is ``run:`` (seed, steps, threads, envs, ``init``) and the keys every algorithm
shares (levels, env, curriculum, evaluation), plus the section of the chosen
runner (``ppo:``, ``offpolicy:``, ``dagger:`` or a user runner's), whose settings model,
checks and dated conversions the runner declares in :mod:`passnav.training.registry`.

``config.yaml`` in a run directory is ``TrainConfig.model_dump(mode="json")``: every field,
fully resolved (env, curriculum and generator sections included), so
``passnav train --config RUN/config.yaml --out NEW`` repeats RUN's settings exactly and a
changed default never changes a rerun or a resumed run.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    field_validator,
    model_serializer,
    model_validator,
)

from passnav.core.errors import CheckpointError, ConfigError, PassnavError
from passnav.core.files import read_yaml
from passnav.core.models import merge_nested
from passnav.curriculum.config import CurriculumSettings
from passnav.envs.config import EnvConfig
from passnav.rl.migrations import (  # noqa: F401  (canonical_key: re-exported)
    canonical_key,
    recorded_env,
    renamed_preset,
    shared_to_run,
)
from passnav.sim.bodies import BODIES
from passnav.sim.bodies.base import DEFAULT_BODY
from passnav.storage.run_folder import RunFolder
from passnav.training.registry import RUNNERS, TRAIN_PRESETS, migrate_config, runner_sections

#: The sphere's env, pinned in the presets whose figures were made on it (the default body is
#: the quadrotor since 2026-12-25: :data:`passnav.sim.bodies.base.DEFAULT_BODY`): every preset
#: but ``dagger_quad``; ``--drone quadrotor`` trains any of them on the quadrotor.
SPHERE = {"drone": {"model": "sphere"}}
# Whole-run presets, the base layer of :func:`resolve_config`, are the registered runners'
# (:attr:`passnav.training.registry.Runner.presets`), one dict:
# :data:`passnav.training.registry.TRAIN_PRESETS`: PPO's ``paper``, ``fast``, ``ppo_plr`` and
# ``finetune`` (:mod:`passnav.algorithms.ppo.presets`), the off-policy
# ``offpolicy_shared_cnn`` (:mod:`passnav.algorithms.sb3.presets`) and the DAgger recipes
# ``dagger_pilot`` and ``dagger_quad`` (:mod:`passnav.algorithms.dagger.presets`).
#: The preset of ``passnav train --curriculum`` alone or ``--curriculum random`` (when no
#: --preset is given): the default body's DAgger recipe; PPO_CURRICULUM_PRESET is that of
#: ``--curriculum plr|ladder``, whose schedulers drive PPO.
CURRICULUM_PRESET = BODIES[DEFAULT_BODY].dagger_preset
PPO_CURRICULUM_PRESET = "ppo_plr"
#: The DAgger recipe's preset per body (``--drone``): a named body picks its own recipe
#: (``Body.dagger_preset``; a body without one gets the default body's).
DAGGER_PRESETS = {name: body.dagger_preset for name, body in BODIES.items()
                  if body.dagger_preset}


def default_preset(curriculum: str | None, algo: str | None, init: str | None = None,
                   drone: str | None = None) -> str:
    """The preset of ``passnav train`` when none is named: ``paper`` on fixed levels, the
    DAgger recipe (:data:`CURRICULUM_PRESET`; with ``--drone``, that body's own of
    :data:`DAGGER_PRESETS`) with ``--algo dagger`` or ``--curriculum random`` (or alone),
    ``ppo_plr`` with a scheduler that drives PPO (``ladder``, ``plr``, or ``random`` with
    ``--algo ppo``), and ``finetune`` with ``--init`` (PPO from a student)."""
    dagger_preset = DAGGER_PRESETS.get(drone or "", CURRICULUM_PRESET)
    if init is not None:
        return "finetune"
    if curriculum is None:
        return dagger_preset if algo == "dagger" else "paper"
    dagger = curriculum == "random" and algo in (None, "dagger")
    return dagger_preset if dagger else PPO_CURRICULUM_PRESET


def resolve_run(preset: str | None, yaml_path: str | Path | None,
                overrides: Mapping[str, Any]) -> TrainConfig:
    """What ``passnav train`` trains: ``preset`` (None: :func:`default_preset` of the
    ``curriculum.kind`` and ``algo`` overrides) < the YAML < ``overrides`` (dotted keys).

    ``--algo dagger`` is the pilot recipe's DAgger: on the whole space's random corridors by
    default, on the given levels (``curriculum.kind`` none) when ``levels`` is overridden.
    So bare ``--curriculum``, ``--preset dagger_pilot`` and ``--algo dagger`` are the same run.
    ``--init STUDENT`` alone is the ``finetune`` preset's PPO (small std, critic warm-up,
    anchor) on the whole space's random corridors.
    """
    overrides = {canonical_key(k): v for k, v in overrides.items()}
    curriculum, algo = overrides.get("curriculum.kind"), overrides.get("algo")
    if preset is None and (algo == "dagger" or overrides.get("run.init")) and curriculum is None \
            and "levels" in overrides:
        overrides["curriculum.kind"] = "none"
    return resolve_config(preset or default_preset(curriculum, algo, overrides.get("run.init"),
                                                   overrides.get("env.drone.model")),
                          yaml_path, overrides)


class RunSettings(BaseModel):
    """What every algorithm shares: the ``run:`` section of a run config (``n_envs`` and
    ``init`` were top-level keys before 2026-12-24: :func:`passnav.rl.migrations.shared_to_run`)."""

    model_config = ConfigDict(extra="forbid")

    seed: int = Field(2024, description="Seed of torch, numpy, python and the envs; every "
                      "other seed of the run (evaluation, corridors, rounds) is offset from it.")
    total_timesteps: int = Field(
        100_000, ge=1, description="Env steps of training, the budget of every algorithm "
        "(each runner counts its updates in its own section: PPO's rollouts, DAgger's "
        "rounds).")
    torch_threads: int | None = Field(
        None, ge=1, description="torch.set_num_threads; None keeps torch's default.")
    device: str = Field("cpu", description="torch device of the networks (cpu, cuda, cuda:1).")
    precision: Literal["fp32", "bf16"] = Field(
        "fp32", description="Arithmetic of the training updates: fp32, or bf16 (the forward "
        "and loss under bfloat16 autocast; fast on CPUs with AVX512-BF16 or AMX, emulated and "
        "slow elsewhere, with a notice). Rollouts and evaluation are fp32 either way. A config "
        "recorded without it trained in fp32 (passnav.rl.precision).")
    n_envs: int = Field(1, ge=1, description="Parallel envs (subprocesses when > 1).")
    init: str | None = Field(
        None, description="PPO fine-tuning: a checkpoint or policy file (e.g. a DAgger student) "
        "whose CNN, actor and critic weights start the run; the PPO section's log_std_init "
        "resets log_std, and it is the anchor of its anchor_coef. None: a fresh network.")
    snapshots: list[int] = Field(
        default_factory=list, description="Updates (PPO updates, off-policy rows, DAgger "
        "rounds) after which a copy of the checkpoint is kept as checkpoints/update_NNNN.pt "
        "(.zip): success over training, or an ensemble of one run's checkpoints. A sweep "
        "evaluates one with eval.conditions[].checkpoint.")

    @field_validator("snapshots")
    @classmethod
    def _snapshots_positive(cls, value: list[int]) -> list[int]:
        if any(u < 1 for u in value):
            raise ValueError(f"updates are counted from 1, got {value}")
        return sorted(set(value))


class TrainConfig(BaseModel):
    """Everything ``passnav train`` needs besides the output directory: the keys every
    algorithm shares and, as an extra key, the chosen runner's section (``cfg.<section>``,
    :attr:`settings`), validated by the settings model its registry entry declares."""

    model_config = ConfigDict(extra="allow")  # the runner's section; other keys fail

    run: RunSettings = Field(default_factory=RunSettings,
                             description="Seed, step budget, threads, device, envs and init: "
                             "every algo's.")
    levels: list[str] = Field(
        default_factory=lambda: ["levels/main"], description="Level dirs to train on."
    )
    env: EnvConfig = Field(default_factory=EnvConfig,
                           description="The env of training and of its evaluations.")
    eval_every_updates: int = Field(
        5, ge=0, description="Deterministic evaluation every k updates (0: never)."
    )
    eval_episodes: int = Field(10, ge=1, description="Episodes per evaluation.")
    checkpoint_every_updates: int = Field(1, ge=1, description="Write last.pt every k updates.")
    algo: str = Field(
        "ppo", description="ppo (ours, the paper's), an SB3 off-policy baseline (sac, td3, "
        "ddpg), dagger (imitation of a privileged teacher, learns from no reward), or any "
        "runner registered in passnav.training.registry.RUNNERS; every algo takes its "
        "budget and seed from run:, its own settings from its section.")
    curriculum: CurriculumSettings = Field(
        default_factory=CurriculumSettings,
        description="Training levels from a scheduler (ladder | plr | random); `levels` is then "
        "the evaluation set only.",
    )

    @model_validator(mode="before")
    @classmethod
    def _sections(cls, data: Any) -> Any:
        """Every dated conversion (:func:`migrated`), then the runners' sections
        (:func:`~passnav.training.registry.runner_sections`: the chosen one's is kept)."""
        data = migrated(data)
        if not isinstance(data, dict):
            return data
        return runner_sections(data, set(cls.model_fields), cls.model_fields["algo"].default)

    @field_validator("algo")
    @classmethod
    def _registered(cls, value: str) -> str:
        if value not in RUNNERS:
            raise ValueError(f"unknown algorithm {value!r} (registered: "
                             f"{', '.join(RUNNERS)})")
        return value

    @model_validator(mode="after")
    def _runner_checks(self) -> TrainConfig:
        runner, kind = RUNNERS[self.algo], self.curriculum.kind
        if kind not in runner.curricula:
            takers = [name for name, r in RUNNERS.items() if kind in r.curricula]
            raise ValueError(f"curriculum.kind {kind!r}: algo {self.algo!r} takes "
                             f"{' | '.join(runner.curricula)} ({kind} drives "
                             f"{' | '.join(takers) or 'no registered runner'})")
        if runner.obs_dtype is not None and self.env.obs_dtype != runner.obs_dtype:
            # e.g. the DAgger aggregate and the replay buffer store the env's frames: uint8
            # keeps a 100k-transition replay at 1.5 GB (float32: 6 GB)
            self.env = self.env.model_copy(update={"obs_dtype": runner.obs_dtype})
        if runner.check is not None:
            runner.check(self)
        return self

    @model_serializer(mode="wrap")
    def _section_second(self, handler: Any) -> Any:
        """config.yaml lists ``run:``, then the runner's section, then the rest."""
        data = handler(self)
        first = [k for k in ("run", *(self.__pydantic_extra__ or {})) if k in data]
        return {**{k: data[k] for k in first}, **data}

    @property
    def settings(self) -> BaseModel | None:
        """The chosen runner's section (None: a runner without settings)."""
        return (self.__pydantic_extra__ or {}).get(RUNNERS[self.algo].section)


# ------------------------------------------------------------------ resolution


def migrated(data: Any, source: str = "config") -> Any:
    """A raw config (or one layer of it) in today's layout: the shared keys' dated conversion
    (:func:`~passnav.rl.migrations.shared_to_run`), then every runner's."""
    return migrate_config(shared_to_run(data, source), source)


def _read_yaml(path: Path) -> dict[str, Any]:
    try:
        data = read_yaml(path)  # safe_load; one-line errors naming the file
    except PassnavError as exc:
        raise ConfigError(str(exc)) from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: expected a mapping of settings, got {type(data).__name__}")
    return data


def _nest(overrides: Mapping[str, Any]) -> dict[str, Any]:
    """{"env.reward.scale": 0.1} -> {"env": {"reward": {"scale": 0.1}}}."""
    nested: dict[str, Any] = {}
    for dotted, value in overrides.items():
        *parents, leaf = dotted.split(".")
        node = nested
        for key in parents:
            node = node.setdefault(key, {})
        node[leaf] = value
    return nested


def _lookup(tree: Any, loc: tuple) -> tuple[bool, Any]:
    for key in loc:
        if not isinstance(tree, Mapping) or key not in tree:
            return False, None
        tree = tree[key]
    return True, tree


def _describe(exc: ValidationError, layers: list[tuple[str, dict]]) -> str:
    """One line per pydantic error, joined: '<source>: <field> = <value>: <message>'."""
    parts = []
    for error in exc.errors():
        loc = tuple(error["loc"])
        field = ".".join(str(p) for p in loc) or "config"
        source = next(
            (name for name, layer in reversed(layers) if _lookup(layer, loc)[0]), layers[-1][0]
        )
        found, value = _lookup(_merged(layers), loc)
        shown = f" = {value!r}" if found and not isinstance(value, Mapping) else ""
        parts.append(f"{source}: {field}{shown}: {error['msg']}")
    return "; ".join(parts)


def _merged(layers: list[tuple[str, dict]]) -> dict[str, Any]:
    merged: dict[str, Any] = {}
    for _, layer in layers:
        merged = merge_nested(merged, layer)
    return merged


def resolve_config(
    preset: str = "paper",
    yaml_path: str | Path | None = None,
    overrides: Mapping[str, Any] | None = None,
) -> TrainConfig:
    """Preset < YAML file < overrides (dotted keys such as ``"env.reward.scale"``).

    The YAML mirrors TrainConfig: ``{run: {n_envs: 4}, ppo: {...}, levels: [...], env: {...}}``.

    Raises:
        ConfigError: unknown preset, unreadable YAML, or invalid values; one line naming
            where the bad value came from, the field and the value.
    """
    preset = renamed_preset(preset)
    if preset not in TRAIN_PRESETS:
        raise ConfigError(f"unknown preset {preset!r} (choose from {', '.join(TRAIN_PRESETS)})")
    return _resolve([(f"preset {preset!r}", TRAIN_PRESETS[preset])], yaml_path, overrides)


def resolve_resume_config(
    out_dir: str | Path,
    yaml_path: str | Path | None = None,
    overrides: Mapping[str, Any] | None = None,
) -> TrainConfig:
    """The config of ``--resume`` with options: the run's own config.yaml < YAML < overrides.

    So ``passnav train --out RUN --resume --steps 300000`` extends RUN with its own settings
    (the preset is not applied again); ``train`` then refuses any change but the step budget.
    """
    path = RunFolder(out_dir).config
    if not path.exists():
        raise CheckpointError(f"{path}: nothing to resume (no run config in {out_dir})")
    data = recorded_env(_read_yaml(path))  # a run of before 2026-12-15 resumes in its flight
    return _resolve([(str(path), data)], yaml_path, overrides)


def _resolve(layers: list[tuple[str, dict]], yaml_path, overrides) -> TrainConfig:
    if yaml_path is not None:
        layers.append((str(yaml_path), _read_yaml(Path(yaml_path))))
    if overrides:
        layers.append(("command line", _nest(overrides)))
    # each layer in today's layout first: e.g. a layer's old (PPO-section) seed wins over an
    # earlier layer's run.seed, as it did before it moved
    layers = [(name, migrated(layer, name)) for name, layer in layers]
    try:
        return TrainConfig.model_validate(_merged(layers))
    except ValidationError as exc:
        raise ConfigError(_describe(exc, layers)) from None


def resume_config(saved: TrainConfig, requested: TrainConfig | None) -> TrainConfig:
    """The run's own config; a requested one may only change run.total_timesteps (and
    run.device: where a run goes on is not what it learns)."""
    if requested is None:
        return saved
    a, b = saved.model_dump(mode="json"), requested.model_dump(mode="json")
    for key in ("total_timesteps", "device"):
        a["run"][key] = b["run"][key]
    if a != b:
        changed = sorted(_diff(a, b))
        raise ConfigError(
            f"resume: the config differs from the run's ({', '.join(changed)}); only "
            "run.total_timesteps (and run.device) may change on resume"
        )
    return requested


def _diff(a: dict, b: dict, prefix: str = "") -> list[str]:
    keys = []
    for key in a.keys() | b.keys():
        if isinstance(a.get(key), dict) and isinstance(b.get(key), dict):
            keys += _diff(a[key], b[key], f"{prefix}{key}.")
        elif a.get(key) != b.get(key):
            keys.append(f"{prefix}{key}")
    return keys


def update_work(config: dict[str, Any]) -> float | None:
    """Samples updated per env step of a run's config.yaml (a study table's ``update_work``
    column), as its runner counts it (:attr:`Runner.update_work`); None for a
    runner that does not (DAgger)."""
    runner = RUNNERS.get(config.get("algo", TrainConfig.model_fields["algo"].default))
    work = runner.update_work if runner is not None else None
    return work(config) if work is not None else None
