#!/usr/bin/env bash
# Set up passnav in ./.venv from nothing but Python 3.10+.
#   bash scripts/setup.sh          the package
#   bash scripts/setup.sh --dev    the package and the test tools (pytest, hypothesis, ruff)
#   bash scripts/setup.sh --all    also the baselines (SB3), export (ONNX) and ray extras
# torch is installed FIRST and pinned: `torch==2.13.0` is a CPU build on these machines,
# while an unpinned torch would pull a CUDA build of several GB.
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3}
extras=""
for arg in "$@"; do
  case "$arg" in
    --dev) extras="[dev]" ;;
    --all) extras="[dev,baselines,export,ray]" ;;
    *) echo "setup.sh: unknown option $arg (use --dev or --all)" >&2; exit 2 ;;
  esac
done
if [ ! -x .venv/bin/python ]; then
  "$PYTHON" -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check "torch==2.13.0"
.venv/bin/python -m pip install --quiet --disable-pip-version-check -e ".${extras}"
echo "passnav is set up in .venv ($(.venv/bin/python -c 'import passnav, torch; print("passnav", passnav.__version__, "torch", torch.__version__)'))"
