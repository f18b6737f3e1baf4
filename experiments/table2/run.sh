#!/usr/bin/env bash
# Run or resume Table 2 sweeps at 100k steps (issue 18), each from a git worktree frozen at
# the current commit (later edits never reach a running sweep), one sweep per core, in the
# background; then collect finished runs into docs/data/table2_100k/ with collect.py.
#   bash experiments/table2/run.sh paper offpolicy      # two sweeps, one core each
#   bash experiments/table2/run.sh pilot_ppo
#   python experiments/table2/collect.py runs/table2_paper runs/table2_offpolicy runs/table2_pilot_ppo
# `passnav compare` skips finished runs and resumes unfinished ones from their last
# checkpoint, so rerunning this after an interruption continues where it stopped.
set -euo pipefail
cd "$(dirname "$0")/../.."
ROOT=$(pwd)
PY="$ROOT/.venv/bin/python"
COMMIT=$(git rev-parse --short HEAD)
TREE="$ROOT/runs/worktrees/table2-$COMMIT"
[ -d "$TREE" ] || git worktree add --detach "$TREE" "$COMMIT" > /dev/null
for arm in "$@"; do
  config="experiments/table2/$arm.yaml"
  [ -f "$config" ] || { echo "no such arm: $config" >&2; exit 2; }
  (cd "$TREE" && PYTHONPATH="$TREE" nohup "$PY" -m passnav compare --config "$config" \
     --out "$ROOT/runs/table2_$arm" --workers 1 > "$ROOT/runs/table2_$arm.log" 2>&1 &)
  echo "started $arm from $COMMIT: runs/table2_$arm (log runs/table2_$arm.log)"
done
