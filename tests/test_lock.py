"""The installed versions are the locked ones, and the lock sits inside pyproject's ranges.

``requirements-lock.txt`` lists the versions that the committed levels (byte for byte) and the
committed evaluations reproduce with; ``scripts/setup.sh`` and ``.ci/run`` install from it.
A package at another version can change those outputs (manifold3d 4.0 changed every wall
mesh), so a mismatch fails here first, naming the package, before the byte and reproduction
tests fail with less telling messages. ``scripts/check_latest.sh`` deselects this test on
purpose: it runs the suite against the newest releases.
"""

from __future__ import annotations

import re
from importlib import metadata

import pytest
from helpers import ROOT
from packaging.requirements import Requirement
from packaging.specifiers import SpecifierSet
from packaging.utils import canonicalize_name

LOCK = ROOT / "requirements-lock.txt"


def locked() -> dict[str, str]:
    """{canonical package name: version} of every ``name==version`` line of the lock."""
    out = {}
    for line in LOCK.read_text().splitlines():
        m = re.match(r"^([A-Za-z0-9_.\-]+)==(\S+)\s*$", line)
        if m:
            out[canonicalize_name(m[1])] = m[2]
    return out


def mismatches(lock: dict[str, str], installed: dict[str, str]) -> list[str]:
    """One line per locked package installed at another version (torch's ``+cpu`` local
    label counts as the same version)."""
    return [f"{name}: installed {installed[name]}, requirements-lock.txt has {want}"
            for name, want in sorted(lock.items())
            if name in installed
            and not SpecifierSet(f"=={want}").contains(installed[name], prereleases=True)]


def installed_versions() -> dict[str, str]:
    return {canonicalize_name(d.metadata["Name"]): d.version for d in metadata.distributions()}


def test_installed_versions_are_the_locked_ones():
    bad = mismatches(locked(), installed_versions())
    assert not bad, ("installed versions differ from the lock (bash scripts/setup.sh --all "
                     "--fresh installs from it):\n  " + "\n  ".join(bad))


def test_a_mismatch_is_named():
    lock = {"manifold3d": "3.5.4", "torch": "2.13.0", "numpy": "2.4.6"}
    got = mismatches(lock, {"manifold3d": "4.0.0", "torch": "2.13.0+cpu", "numpy": "2.4.6"})
    assert got == ["manifold3d: installed 4.0.0, requirements-lock.txt has 3.5.4"]


def test_the_lock_covers_and_satisfies_every_dependency():
    tomllib = pytest.importorskip("tomllib")  # Python 3.11+
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    reqs = [Requirement(r) for r in project["dependencies"]]
    for extra in ("dev", "baselines", "export", "ray"):
        reqs += [Requirement(r) for r in project["optional-dependencies"][extra]]
    lock = locked()
    for req in reqs:
        name = canonicalize_name(req.name)
        assert name in lock, f"{req.name} is a dependency but not in requirements-lock.txt"
        assert req.specifier.contains(lock[name], prereleases=True), \
            f"requirements-lock.txt has {req.name}=={lock[name]}, outside pyproject's {req}"
    # the release known to change outputs is bounded for library users too
    (manifold,) = [r for r in reqs if r.name == "manifold3d"]
    assert not manifold.specifier.contains("4.0.0")
