"""The built wheel is the whole product: installed into a clean venv, its defaults work anywhere.

Builds a wheel from a copy of the checkout, checks what it ships, installs it (torch pinned
first, then the wheel with its dependencies from the registry) into a fresh venv that cannot
see the checkout, and runs ``passnav demo``, ``passnav eval`` and ``passnav train --curriculum
ladder`` from a directory outside the checkout, with ``PASSNAV_CACHE`` in tmp: the shipped
pilot, ladder and level-set spec are package data, the level sets are generated on first use.

Slow (a few minutes: installing torch and the dependencies dominates, then the demo). Whatever
pip downloads from the registry is cached under the system temp directory
(``passnav-test-pip-cache``, never the user's pip cache) so a rerun does not fetch it again;
wheels that pip finds on local disk (``find-links``, ``file://`` indexes) are not copied.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import pytest
from helpers import ROOT

pytestmark = pytest.mark.slow

TORCH = "torch==2.13.0"  # a CPU build here; an unpinned torch would pull a CUDA build of GBs
PIP_CACHE = Path(tempfile.gettempdir()) / "passnav-test-pip-cache"
#: Copied to build from: the checkout minus what is never part of a build.
IGNORE = shutil.ignore_patterns(".git", ".venv", "build", "dist", "*.egg-info", "__pycache__",
                                "runs", ".pytest_cache", ".ruff_cache", ".hypothesis")
DATA = ("passnav/data/curriculum/ladder.yaml", "passnav/data/curriculum/whole_space.yaml",
        "passnav/data/curriculum/wide_space.yaml",
        "passnav/data/level_sets.yaml", "passnav/data/policies/paper_s2024/policy.pt",
        "passnav/data/policies/plr_reward1_s2024/policy.pt",
        "passnav/data/policies/dagger_s2025/policy.pt")


def clean_env(**extra: str) -> dict[str, str]:
    """The environment minus anything that could reach the checkout or its venv."""
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV", "PYTHONSTARTUP",
                        "PYTHONDONTWRITEBYTECODE")}
    # the venv is installed --no-compile: its first commands compile what they import and
    # keep it (in the tmp venv), instead of pip compiling every module of every package
    env.update(PIP_CACHE_DIR=str(PIP_CACHE), PIP_DISABLE_PIP_VERSION_CHECK="1",
               COLUMNS="120", **extra)
    return env


def run(cmd: list, cwd: Path, timeout: float, **env: str) -> subprocess.CompletedProcess:
    r = subprocess.run([str(c) for c in cmd], cwd=cwd, env=clean_env(**env), capture_output=True,
                       text=True, timeout=timeout)
    assert r.returncode == 0, (f"{' '.join(map(str, cmd))} exited {r.returncode}\n"
                               f"--- stdout\n{r.stdout[-3000:]}\n--- stderr\n{r.stderr[-3000:]}")
    return r


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    base = tmp_path_factory.mktemp("wheel")
    src = base / "src"
    shutil.copytree(ROOT, src, symlinks=True, ignore=IGNORE)
    run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
         "-w", base / "dist", src], cwd=base, timeout=300)
    (found,) = (base / "dist").glob("passnav-*.whl")
    return found


@pytest.fixture(scope="module")
def installed(wheel, tmp_path_factory) -> dict:
    """A fresh venv (no system site-packages) with the wheel; a work dir outside the checkout."""
    base = tmp_path_factory.mktemp("venv")
    venv = base / "venv"
    run([sys.executable, "-m", "venv", venv], cwd=base, timeout=300)
    py = venv / "bin" / "python"
    run([py, "-m", "pip", "install", "-q", "--no-compile", TORCH], cwd=base, timeout=900)
    run([py, "-m", "pip", "install", "-q", "--no-compile", wheel], cwd=base, timeout=900)
    work = base / "work"
    work.mkdir()
    return {"python": py, "passnav": venv / "bin" / "passnav", "work": work,
            "env": {"PASSNAV_CACHE": str(base / "cache")}, "cache": base / "cache"}


def test_the_wheel_ships_the_package_data_and_nothing_outside_the_package(wheel):
    names = zipfile.ZipFile(wheel).namelist()
    for path in DATA:
        assert path in names, f"{path} missing from {wheel.name}"
    outside = [n for n in names if not n.startswith(("passnav/", "passnav-"))]
    assert not outside, f"files outside the package: {outside[:10]}"
    assert not [n for n in names if n.startswith(("passnav/tests", "passnav/levels/main"))]
    assert all(not n.endswith(".pyc") for n in names)


def test_the_venv_runs_the_installed_package_not_the_checkout(installed):
    r = run([installed["python"], "-c", "import passnav; print(passnav.__file__)"],
            cwd=installed["work"], timeout=120)
    where = Path(r.stdout.splitlines()[0]).resolve()
    assert "site-packages" in where.parts and ROOT not in where.parents, where


def test_demo_from_the_wheel(installed):
    work, out = installed["work"], installed["work"] / "demo"
    r = run([installed["passnav"], "demo", "--out", out, "--episodes", "5"], cwd=work, timeout=900,
            **installed["env"])
    print(r.stdout[-2000:], r.stderr[-1000:])
    assert (out / "demo.gif").stat().st_size > 0
    assert (out / "levels" / "level_000" / "map.png").is_file()
    assert "all 63 levels valid" in r.stdout
    assert "shipped policy dagger_quad_s2024: 1 set of 5" in r.stdout
    assert "body: quadrotor" in r.stdout  # the default body, said
    sets = sorted(p.name.split("-")[0] for p in (installed["cache"] / "levels").iterdir())
    assert sets == ["gen1", "gen2", "main"], sets  # generated once, no temp dirs left behind
    assert not (work / "levels").exists()  # the cache, not the working directory


def test_eval_from_the_wheel(installed):
    work = installed["work"]
    r = run([installed["passnav"], "eval", "--sets", "1", "--episodes", "2", "--out",
             work / "eval"], cwd=work, timeout=900, **installed["env"])
    print(r.stdout[-2000:])
    assert (work / "eval.json").is_file() and (work / "eval.csv").is_file()
    for name in ("levels/main", "levels/gen1", "levels/gen2"):
        assert name in r.stdout


def test_train_with_the_shipped_ladder_from_the_wheel(installed):
    work, out = installed["work"], installed["work"] / "run"
    tiny = work / "tiny.yaml"  # 64 steps in one short update; the final evaluation flies main
    tiny.write_text("ppo: {n_steps: 64, batch_size: 32, n_epochs: 1}\neval_episodes: 2\n"
                    "env: {max_steps: 40}\n")
    r = run([installed["passnav"], "train", "--curriculum", "ladder", "--steps", "64", "--out",
             out, "--config", tiny, "--no-progress"], cwd=work, timeout=900, **installed["env"])
    print(r.stdout[-2000:])
    assert "done: 64 steps" in r.stdout
    assert (out / "checkpoints" / "final.pt").is_file() and (out / "metrics.csv").is_file()
    assert (out / "curriculum_state.json").is_file()
