#!/usr/bin/env bash
# Set up passnav in ./.venv from nothing but Python 3.10+.
#   bash scripts/setup.sh          the package
#   bash scripts/setup.sh --dev    the package and the test tools (pytest, hypothesis, ruff)
#   bash scripts/setup.sh --all    also the baselines (SB3), export (ONNX) and ray extras
#   --fresh                        remove .venv first (CI: never reuse what a machine has)
#   --latest                       ignore requirements-lock.txt: the newest releases that
#                                  pyproject.toml allows (scripts/check_latest.sh uses it)
# Every dependency is installed at the version in requirements-lock.txt (pip constraints):
# the versions the committed levels and results reproduce with. torch is installed FIRST and
# pinned: `torch==2.13.0` is a CPU build on these machines, while an unpinned torch would pull
# a CUDA build of several GB.
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3}
VENV=${VENV:-.venv}
extras=""
fresh=0
lock=(-c requirements-lock.txt)
for arg in "$@"; do
  case "$arg" in
    --dev) extras="[dev]" ;;
    --all) extras="[dev,baselines,export,ray]" ;;
    --fresh) fresh=1 ;;
    --latest) lock=() ;;
    *) echo "setup.sh: unknown option $arg (use --dev, --all, --fresh or --latest)" >&2; exit 2 ;;
  esac
done
if [ "$fresh" -eq 1 ]; then
  rm -rf "$VENV"
fi
if [ ! -x "$VENV/bin/python" ]; then
  "$PYTHON" -m venv "$VENV"
fi
# pip compiles every installed module to bytecode one file at a time (about 70 s of a 2-minute
# setup here); install without that, then compile the venv's packages on every core at once
pip=("$VENV/bin/python" -m pip install --quiet --disable-pip-version-check --no-compile)
"${pip[@]}" "torch==2.13.0"
if [ ${#lock[@]} -eq 0 ]; then  # the newest of everything but torch, which stays the CPU build
  "${pip[@]}" --upgrade --upgrade-strategy eager -e ".${extras}" "torch==2.13.0"
else
  "${pip[@]}" "${lock[@]}" -e ".${extras}"
fi
site=$("$VENV/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
# as pip does, a file that does not compile (a package's Python 2 test data) is skipped
"$VENV/bin/python" -m compileall -q -j 0 "$site" > /dev/null 2>&1 || true
echo "passnav is set up in $VENV ($("$VENV/bin/python" -c 'import passnav, torch; print("passnav", passnav.__version__, "torch", torch.__version__)'); $([ ${#lock[@]} -eq 0 ] && echo "newest allowed versions" || echo "versions from requirements-lock.txt"))"
