#!/usr/bin/env bash
# Would a fresh install with today's releases still pass? Installs the newest versions that
# pyproject.toml allows (no requirements-lock.txt; torch stays at the CPU build 2.13.0, as
# the README's install does) into a temporary virtual environment, lists
# every package whose version differs from the lock, and runs the fast tests (-m "not slow")
# there. Run it now and then (a stand-in for a weekly "latest versions" CI job): a failure
# names a release that changes passnav's outputs before a user meets it. Then pin or bound it
# in pyproject.toml, or regenerate the lock (its header says how).
#   bash scripts/check_latest.sh [pytest args]
# Exit status: pytest's.
set -uo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp -d -t passnav-latest.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
VENV="$tmp/venv" bash scripts/setup.sh --all --latest || exit 1
echo "---- versions that differ from requirements-lock.txt ----"
"$tmp/venv/bin/python" - <<'PY'
import re
from importlib import metadata
from pathlib import Path

from packaging.specifiers import SpecifierSet

same = 0
for line in Path("requirements-lock.txt").read_text().splitlines():
    m = re.match(r"^([A-Za-z0-9_.\-]+)==(\S+)", line)
    if not m:
        continue
    try:
        got = metadata.version(m[1])
    except metadata.PackageNotFoundError:
        print(f"  {m[1]}: not installed (lock {m[2]})")
        continue
    if SpecifierSet(f"=={m[2]}").contains(got, prereleases=True):
        same += 1
    else:
        print(f"  {m[1]}: {got} (lock {m[2]})")
print(f"  ({same} packages as in the lock)")
PY
echo "---- fast tests with the newest versions ----"
PY="$tmp/venv/bin/python"
"$PY" -m pytest -p no:cacheprovider -m "not slow" --deselect tests/test_lock.py -q "$@"
