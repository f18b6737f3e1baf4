"""The run folder (passnav/storage/run_folder.py) owns the names of a run directory's files: the
resume record round-trips, older run folders still resume, the recorded config is typed, and
no other module of passnav spells a run-folder file name in its code."""

from __future__ import annotations

import ast
import json
from pathlib import Path

import pytest

from passnav.core.errors import CheckpointError
from passnav.rl.migrations import legacy_run_state
from passnav.storage import run_folder as rf
from passnav.storage.run_folder import RecordedConfig, RunFolder, RunState

PACKAGE = Path(__file__).resolve().parent.parent / "passnav"
#: A string constant naming a file or folder inside a run folder.
RUN_FILE_NAMES = {rf.CONFIG, rf.METRICS, rf.CURVES, rf.TRAIN_TIME, rf.RESULT, rf.TEACHER_CHECK,
                  rf.CURRICULUM_STATE, rf.CHECKPOINTS, rf.RUN_STATE, rf.REPLAY_BUFFER,
                  rf.LEVEL_CACHE, rf.TENSORBOARD, rf.LEGACY_DATASET, rf.LEGACY_SB3_UPDATE,
                  rf.LEGACY_SB3_BEST, "final.pt", "last.pt", "best.pt",
                  "final.zip", "last.zip", "best.zip", rf.LAST, rf.BEST, rf.FINAL,
                  rf.EVAL_PREFIX}
#: The module that owns them.
OWNERS = {"passnav/storage/run_folder.py"}


def _code_strings(path: Path) -> list[tuple[int, str]]:
    """The string constants of a module's code: docstrings and help texts (a ``description=``
    or ``help=`` argument) left out, as prose may name the files."""
    tree = ast.parse(path.read_text(), str(path))
    prose = {id(n.body[0].value) for n in ast.walk(tree)
             if isinstance(n, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef))
             and n.body and isinstance(n.body[0], ast.Expr)
             and isinstance(n.body[0].value, ast.Constant)}
    prose |= {id(c) for k in ast.walk(tree) if isinstance(k, ast.keyword)
              and k.arg in ("description", "help") for c in ast.walk(k.value)}
    return [(n.lineno, n.value) for n in ast.walk(tree) if isinstance(n, ast.Constant)
            and isinstance(n.value, str) and id(n) not in prose]


def test_no_module_but_the_run_folder_spells_a_run_file_name():
    found = []
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE.parent).as_posix()
        if rel in OWNERS:
            continue
        for lineno, text in _code_strings(path):
            words = {text, text.strip("/"), Path(text).name if "/" not in text else ""}
            if words & RUN_FILE_NAMES or (text.startswith(rf.EVAL_PREFIX)
                                          and text.endswith((".json", ".csv", "*"))):
                found.append(f"{rel}:{lineno}: {text!r}")
    assert not found, "run-folder file names outside passnav/storage/run_folder.py:\n" + "\n".join(
        found)


def test_the_resume_record_round_trips(tmp_path):
    folder = RunFolder(tmp_path)
    folder.checkpoints.mkdir()
    state = RunState(3, 300, {"eval_success_rate": 0.5, "update": 2})
    folder.write_run_state(state, "ppo", folder.checkpoint(rf.LAST, ".pt"))
    data = json.loads(folder.run_state.read_text())
    assert data == {"format": rf.RUN_STATE_FORMAT, "algo": "ppo", "checkpoint": "last.pt",
                    "update": 3, "global_step": 300,
                    "best_eval": {"eval_success_rate": 0.5, "update": 2}}
    assert folder.read_run_state(".pt") == state
    folder.run_state.write_text(json.dumps({**data, "format": "other"}))
    with pytest.raises(CheckpointError, match="not a run state"):
        folder.read_run_state(".pt")


def test_an_sb3_run_of_before_2026_12_17_resumes_from_its_own_files(tmp_path):
    """No last.json: last_update.txt and best_eval.json (the dated legacy reader)."""
    folder = RunFolder(tmp_path)
    folder.checkpoints.mkdir()
    with pytest.raises(CheckpointError, match="no run state"):
        folder.read_run_state(".zip")  # no dated reader given: the run folder reads no torch
    assert folder.read_run_state(".zip", legacy_run_state) == RunState(0, 0, None)
    (folder.checkpoints / "last_update.txt").write_text("7")
    (folder.checkpoints / "best_eval.json").write_text('{"eval_success_rate": 0.25}')
    assert folder.read_run_state(".zip", legacy_run_state) == RunState(
        7, 0, {"eval_success_rate": 0.25})


def test_a_ppo_run_of_before_2026_12_17_resumes_from_its_checkpoint(tmp_path, monkeypatch):
    """No last.json: the .pt checkpoint's counters and extra["best_eval"]."""
    import passnav.rl.checkpoint as checkpoint

    folder = RunFolder(tmp_path)
    seen = []

    def fake_load(path):
        seen.append(Path(path))
        return {"update": 4, "global_step": 8192, "extra": {"best_eval": {"update": 4}}}

    monkeypatch.setattr(checkpoint, "load_checkpoint", fake_load)
    assert folder.read_run_state(".pt", legacy_run_state) == RunState(4, 8192, {"update": 4})
    assert seen == [tmp_path / "checkpoints" / "last.pt"]


def test_the_recorded_config_is_typed(tmp_path):
    folder = RunFolder(tmp_path)
    folder.write_config({"algo": "sac", "env": {"frame_stack": 4}})
    assert folder.config.read_text() == "algo: sac\nenv:\n  frame_stack: 4\n"
    recorded = folder.recorded_config()
    assert (recorded.algo, recorded.env, recorded.frame_stack) == ("sac", {"frame_stack": 4}, 4)
    assert RecordedConfig({}).frame_stack == 3 and RecordedConfig({}).algo is None
    assert RunFolder.of_checkpoint(folder.final_policy(".zip")) == RunFolder(tmp_path.resolve())


def test_train_time_adds_up_over_sessions(tmp_path):
    folder = RunFolder(tmp_path)
    folder.add_train_time((0.0, 1.0), (1.0, 1.5), (10.0, 12.0), False)
    folder.add_train_time((1.0, 3.0), (1.5, 2.0), (12.0, 15.0), True)
    assert folder.read_train_time() == {"train_cpu_s": 3.0, "train_sys_s": 1.0,
                                        "train_wall_s": 5.0, "sessions": 2, "finished": True}
    RunFolder(tmp_path / "absent").add_train_time((0, 1), (0, 1), (0, 1), True)  # no folder: nothing
    assert not (tmp_path / "absent").exists()


def test_published_files_and_snapshots(tmp_path):
    folder = RunFolder(tmp_path)
    for name in ("config.yaml", "metrics.csv", "eval_noise.json", "eval_noise.csv", "x.json"):
        (tmp_path / name).write_text("")
    folder.checkpoints.mkdir()
    assert [p.name for p in folder.published_files()] == [
        "config.yaml", "metrics.csv", "eval_noise.csv", "eval_noise.json"]
    assert rf.snapshot_name(12) == "update_0012" and rf.snapshot_update("update_0012") == 12
    assert rf.snapshot_update(rf.FINAL) is None
    assert folder.eval_files() == {"noise": tmp_path / "eval_noise.json"}


def test_the_old_import_path_still_names_the_run_folder():
    """``passnav.rl.run_folder`` (documented before 2026-12-25) re-exports the storage layer's."""
    from passnav.rl import run_folder as old

    assert old.RunFolder is RunFolder and old.RunState is RunState and old.LAST == rf.LAST
