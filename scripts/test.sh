#!/usr/bin/env bash
# Run the whole test suite in .venv (after `bash scripts/setup.sh --all`).
# Two pytest runs side by side, one core each: the wheel test (tests/test_wheel.py: build,
# install into a fresh venv, run the CLI there; mostly pip and subprocesses) with the
# slow, self-contained files of BESIDE_TESTS, and the rest of the suite. The side run's output
# follows the suite's. Extra arguments go to the main pytest run.
# Exit status: non-zero if either run fails (pytest's 5, "no tests collected", included).
set -uo pipefail
cd "$(dirname "$0")/.."
PY=${PY:-.venv/bin/python}  # scripts/check_latest.sh points it at its own venv
# one thread per run (and per CLI subprocess): two runs of two threads each on two cores
# oversubscribe them, and every torch step then waits for a descheduled thread
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} MKL_NUM_THREADS=${MKL_NUM_THREADS:-1}
log=$(mktemp -t passnav-wheel-test.XXXXXX)
tmp=$(mktemp -d -t passnav-wheel-tmp.XXXXXX)  # its own pytest basetemp: no clash with the suite's
trap 'rm -rf "$log" "$tmp"' EXIT
BESIDE_TESTS=(tests/test_wheel.py tests/test_committed_results.py tests/test_train_smoke.py
              tests/test_default_policy.py tests/test_dagger.py tests/test_sweep.py)
start=$SECONDS
( "$PY" -m pytest -p no:cacheprovider --basetemp "$tmp" "${BESIDE_TESTS[@]}" > "$log" 2>&1
  code=$?; echo "side run: $((SECONDS - start)) s" >> "$log"; exit $code ) &
wheel_pid=$!
"$PY" -m pytest "${BESIDE_TESTS[@]/#/--ignore=}" "$@"
main=$?
echo "suite: $((SECONDS - start)) s"  # with the side run's time below: how to balance the two
wait "$wheel_pid"
wheel=$?
echo "---- ${BESIDE_TESTS[*]} (ran beside the suite) ----"
cat "$log"
if [ "$main" -ne 0 ] || [ "$wheel" -ne 0 ]; then
  echo "tests failed: suite exit $main, side run (wheel test ...) exit $wheel" >&2
  exit 1
fi
