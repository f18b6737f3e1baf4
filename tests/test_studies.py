"""Studies as data (issue 25): every study in experiments/ is a sweep YAML that loads, and a
study that publishes to docs/data resolves, run by run, to the config its committed runs had."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from passnav.studies.grid import expand
from passnav.studies.schema import load_sweep_config
from passnav.training.config import resolve_config, resolve_resume_config

ROOT = Path(__file__).resolve().parents[1]
STUDIES = sorted(p for p in (ROOT / "experiments").rglob("*.yaml")
                 if {"rows", "seeds"} & set(yaml.safe_load(p.read_text()) or {}))
#: Keys a run's algorithm never reads, and the thread count (the old runs set it by
#: OMP_NUM_THREADS=1, the study by run.torch_threads: 1).
UNUSED = {"ppo": ("offpolicy.", "dagger."), "dagger": ("offpolicy.", "ppo."),
          "sac": ("dagger.",), "td3": ("dagger.",), "ddpg": ("dagger.",)}


#: Keys whose value is a path the study moved: the fine-tuned student is the DAgger screen
#: study's run (runs/dagger/runs/blend_s2024), the shell script's was runs/dagger/blend_s2024.
MOVED = {"dagger/finetune_study.yaml": ("run.init",)}


def _flat(d: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in d.items():
        if isinstance(v, dict):
            out.update(_flat(v, f"{prefix}{k}."))
        else:
            out[prefix + k] = v
    return out


def test_every_study_loads_and_expands(tmp_path):
    assert len(STUDIES) >= 10, STUDIES
    for path in STUDIES:
        specs = expand(load_sweep_config(path), tmp_path)
        assert specs, path


@pytest.mark.parametrize("study", ["screen/study.yaml", "dagger/screen.yaml",
                                   "ablation/study.yaml", "recipe/study.yaml",
                                   "plr_reward1/study.yaml", "dagger/confirm.yaml",
                                   "dagger/finetune_study.yaml", "table2/paper.yaml",
                                   "table2/pilot_ppo.yaml", "table2/offpolicy.yaml",
                                   "table2/offpolicy_sac.yaml", "table2/offpolicy_sac_ratio2.yaml",
                                   "table2/offpolicy_td3_ddpg_preact.yaml",
                                   "table2/offpolicy_sac_heads_screen.yaml",
                                   "table2/offpolicy_td3_ddpg_lr_screen.yaml"])
def test_a_published_study_resolves_to_its_committed_runs(study, monkeypatch):
    monkeypatch.chdir(ROOT)
    cfg = load_sweep_config(ROOT / "experiments" / study)
    checked = 0
    for spec in expand(cfg, "runs/x"):
        committed = ROOT / cfg.publish / spec.name / "config.yaml"
        if not committed.exists():
            continue  # a row without committed data (e.g. dagger's blend: results.md's run)
        now = resolve_config(spec.preset, spec.config, spec.overrides)
        then = resolve_resume_config(committed.parent)
        # run.snapshots keeps checkpoint copies (the old runs' copies were taken by a script):
        # it changes no training
        skip = ("run.torch_threads", "run.snapshots", *UNUSED[now.algo], *MOVED.get(study, ()))
        a, b = _flat(now.model_dump(mode="json")), _flat(then.model_dump(mode="json"))
        diff = {k: (a.get(k), b.get(k)) for k in set(a) | set(b)
                if a.get(k) != b.get(k) and not k.startswith(skip)}
        assert not diff, f"{spec.name}: {diff}"
        checked += 1
    assert checked >= 1
