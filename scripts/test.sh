#!/usr/bin/env bash
# Run the whole test suite in .venv (after `bash scripts/setup.sh --all`).
# The wheel test (tests/test_wheel.py: build, install into a fresh venv, run the CLI there)
# is mostly pip and subprocesses, so it runs beside the rest of the suite, one core each;
# its output follows the suite's. Extra arguments go to the main pytest run.
# Exit status: non-zero if either run fails (pytest's 5, "no tests collected", included).
set -uo pipefail
cd "$(dirname "$0")/.."
PY=.venv/bin/python
log=$(mktemp -t passnav-wheel-test.XXXXXX)
tmp=$(mktemp -d -t passnav-wheel-tmp.XXXXXX)  # its own pytest basetemp: no clash with the suite's
trap 'rm -rf "$log" "$tmp"' EXIT
"$PY" -m pytest -p no:cacheprovider --basetemp "$tmp" tests/test_wheel.py > "$log" 2>&1 &
wheel_pid=$!
"$PY" -m pytest --ignore=tests/test_wheel.py "$@"
main=$?
wait "$wheel_pid"
wheel=$?
echo "---- tests/test_wheel.py (ran beside the suite) ----"
cat "$log"
if [ "$main" -ne 0 ] || [ "$wheel" -ne 0 ]; then
  echo "tests failed: suite exit $main, wheel test exit $wheel" >&2
  exit 1
fi
