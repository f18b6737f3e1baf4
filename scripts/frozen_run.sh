#!/usr/bin/env bash
# Run a long passnav command in the background from a git worktree frozen at the current
# commit, so that later edits of the checkout never reach it (a study of several hours):
#   bash scripts/frozen_run.sh NAME passnav ARGS...
# e.g. bash scripts/frozen_run.sh table2_paper passnav compare \
#        --config experiments/table2/paper.yaml --out runs/table2_paper --workers 1
# The command runs in the worktree runs/worktrees/COMMIT with this checkout's .venv: its
# sources, configs and levels are the commit's. Only --out (-o) is taken from this checkout's
# root, so the run directory and the log (runs/NAME.log) stay in this checkout's runs/. One
# torch thread (OMP_NUM_THREADS=1 unless set). `passnav sweep` and `compare` skip finished
# runs and resume the others: after an interruption the same line continues where it stopped
# (from the same commit's worktree, while HEAD has not moved; else name the old worktree's
# runs in a new one).
set -euo pipefail
cd "$(dirname "$0")/.."
name=${1:?usage: frozen_run.sh NAME passnav ARGS...}; shift
[ "${1:-}" = passnav ] || { echo "frozen_run.sh: the command must start with passnav" >&2; exit 2; }
shift
ROOT=$(pwd)
COMMIT=$(git rev-parse --short HEAD)
TREE="$ROOT/runs/worktrees/$COMMIT"
[ -d "$TREE" ] || git worktree add --detach "$TREE" "$COMMIT" > /dev/null
args=()
while [ $# -gt 0 ]; do
  case $1 in
    --out|-o) args+=("$1" "$(cd "$ROOT" && realpath -m "$2")"); shift 2 ;;
    --out=*) args+=("--out=$(cd "$ROOT" && realpath -m "${1#--out=}")"); shift ;;
    *) args+=("$1"); shift ;;
  esac
done
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
(cd "$TREE" && PYTHONPATH="$TREE" nohup "$ROOT/.venv/bin/python" -m passnav "${args[@]}" \
   > "$ROOT/runs/$name.log" 2>&1 &)
echo "started $name from $COMMIT (worktree $TREE); log runs/$name.log"
