"""DAgger through its runner: one short real ``passnav train --algo dagger`` run (the CLI,
in-process, on the pilot recipe's random corridors: 3 rounds of 300 steps, 4 training and 2
validation corridors), read back from its run folder: the student flies a share of the later
rounds, and every stored label is the teacher's action on the stored state.

The run's training env and its teacher are the runner's own classes with a recorder on top
(what the env returned and was told to fly, what the teacher said and on which observation);
nothing in the runner is replaced.
"""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

import passnav.algorithms.dagger.collect as collect
from passnav.algorithms.dagger.checkpoint import round_files
from passnav.cli import app
from passnav.storage.run_folder import ROUNDS_DIR
from passnav.training.curves import read_metrics

pytestmark = pytest.mark.slow  # one run of ~11 s for the file

ROUNDS, STEPS = 3, 300
SETTINGS = {
    "run": {"total_timesteps": ROUNDS * STEPS, "torch_threads": 1},
    "dagger": {"steps_per_round": STEPS, "train_levels": 4, "val_levels": 2,
               "val_every": ROUNDS, "check_teacher": False, "batch_size": 64,
               "max_updates_per_round": 10},
}


class _Recorder:
    """What the training env saw and flew, and what the teacher said, in order."""

    def __init__(self):
        self.obs, self.flown, self.said, self.said_on = [], [], [], []


def dagger_run(tmp_path, monkeypatch, seed=5):
    """The run folder of ``passnav train --algo dagger --seed SEED`` with :data:`SETTINGS`
    and its :class:`_Recorder`."""
    rec = _Recorder()

    class RecordingEnv(collect.PassageNavEnv):
        def reset(self, **kwargs):
            obs, info = super().reset(**kwargs)
            self.last_obs = obs
            return obs, info

        def step(self, action):
            rec.flown.append(np.array(action, np.float32))
            obs, *rest = super().step(action)
            self.last_obs = obs
            return (obs, *rest)

    class RecordingTeacher(collect.ScriptedTeacher):
        def __call__(self, env):
            label = super().__call__(env)
            if isinstance(env, RecordingEnv):  # a collection step (not a check flight)
                rec.said.append(np.array(label, np.float32))
                rec.said_on.append(env.last_obs.copy())
            return label

    monkeypatch.setattr(collect, "PassageNavEnv", RecordingEnv)
    monkeypatch.setattr(collect, "ScriptedTeacher", RecordingTeacher)
    config = tmp_path / "dagger.yaml"
    config.write_text(yaml.safe_dump(SETTINGS))
    out = tmp_path / f"run{seed}"
    result = CliRunner().invoke(app, ["train", "--algo", "dagger", "--seed", str(seed),
                                      "-c", str(config), "--out", str(out), "--no-progress"])
    assert result.exit_code == 0, result.output
    return out, rec


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    with pytest.MonkeyPatch.context() as monkeypatch:
        yield dagger_run(tmp_path_factory.mktemp("dagger"), monkeypatch)


def _rounds(run_dir):
    """[(obs, labels)] of the run's stored rounds, in order."""
    files = round_files(run_dir / "checkpoints" / ROUNDS_DIR)
    assert sorted(files) == list(range(1, ROUNDS + 1))
    out = []
    for k in sorted(files):
        with np.load(files[k]) as data:
            out.append((data["obs"], data["labels"]))
    return out


def _student_steps(flown, labels):
    """Per step: the drone flew something else than the stored label."""
    return ~np.all(np.isclose(flown, labels, atol=1e-6), axis=1)


def test_the_student_flies_a_share_of_the_later_rounds(run):
    """metrics.csv's student share is 0 in round 1 (beta 1) and about 1 - beta after it, and
    it is the share of the round's steps where the drone flew another action than the
    stored label. Checked to fail under behaviour cloning (``collect.beta_at``
    monkeypatched to 1, or the teacher flying every step: every share 0) and with the
    student's own actions as labels (``label_batch.append(action)`` in ``collect_round``: no
    step differs from its label); ``scripts/mutation_check.py dagger:`` applies both faults
    to each test of this file."""
    run_dir, rec = run
    rows = read_metrics(run_dir / "metrics.csv")
    assert [int(r["update"]) for r in rows] == list(range(1, ROUNDS + 1))
    assert [r["beta"] for r in rows] == [1.0, 0.5, 0.25]
    assert rows[0]["student_share"] == 0
    for row in rows[1:]:
        assert row["student_share"] > 0
        assert abs(row["student_share"] - (1 - row["beta"])) < 0.15
    flown = np.stack(rec.flown).reshape(ROUNDS, STEPS, 2)
    for row, (_, labels), actions in zip(rows, _rounds(run_dir), flown, strict=True):
        assert _student_steps(actions, labels).mean() == pytest.approx(row["student_share"],
                                                                       abs=0.01)


def test_the_stored_labels_are_the_teachers_actions_on_the_stored_states(run):
    """Each round file holds, in order, the observations the training env gave and the
    teacher's action on each, also where the student flew (a share of rounds 2 and 3).
    Checked to fail (as above) with the student's own actions as labels (the labels then
    differ from the teacher's) and under behaviour cloning (no stored state is one the
    student flew)."""
    run_dir, rec = run
    stored = _rounds(run_dir)
    said = np.stack(rec.said).reshape(ROUNDS, STEPS, 2)
    said_on = np.stack(rec.said_on).reshape(ROUNDS, STEPS, *stored[0][0].shape[1:])
    flown = np.stack(rec.flown).reshape(ROUNDS, STEPS, 2)
    for k, (obs, labels) in enumerate(stored):
        assert obs.shape == (STEPS, *said_on.shape[2:]) and obs.dtype == np.uint8
        assert np.array_equal(obs, said_on[k])
        assert np.array_equal(labels, said[k])
        if k > 0:
            assert _student_steps(flown[k], labels).sum() > STEPS // 10
