"""A bad name or value is one Python exception that says what is wrong; never an abort."""

import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import pytest

import mpc_py

TASK = mpc_py.Task("cartpole")


@pytest.mark.parametrize(
    "settings, error, says",
    [
        (dict(sample=3), TypeError, "unknown setting `sample`"),
        (dict(samples=0), ValueError, "samples must be at least 1"),
        (dict(samples=-3), ValueError, "samples: a whole number >= 0, got -3"),
        (dict(horizon=2.5), ValueError, "horizon: a whole number >= 0, got 2.5"),
        (dict(temperature=0.0), ValueError, "temperature must be finite and > 0"),
        (dict(init_std=float("nan")), ValueError, "init_std must be finite"),
        (dict(elite_frac=1.5), ValueError, "elite_frac must be in (0, 1]"),
        (dict(method="ilqr"), ValueError, "unknown method `ilqr` (expected cem, mppi or ps)"),
        (dict(preset="fast"), ValueError, "unknown preset `fast`"),
        (dict(noise="pink"), ValueError, "pink"),
        (dict(nominal="yes"), ValueError, "nominal: true or false, got \"yes\""),
        (dict(threads=0), ValueError, "threads must be in 1..=256"),
        (dict(samples=1 << 40, horizon=1 << 30), ValueError, "too large"),
    ],
)
def test_a_bad_setting_is_named(settings, error, says):
    with pytest.raises(error, match=None) as raised:
        mpc_py.Planner(TASK, **settings)
    assert says in str(raised.value)
    with pytest.raises(error):
        mpc_py.episode(TASK, steps=1, **settings)


def test_bad_tasks_and_files():
    with pytest.raises(ValueError, match="unknown task `cartpol`.*expected one of cartpole"):
        mpc_py.Task("cartpol")
    with pytest.raises(FileNotFoundError, match="no-such.xml"):
        mpc_py.Task("cartpole", model="no-such.xml")
    with pytest.raises(FileNotFoundError, match="no-such.toml:0: \\(file\\): cannot read it"):
        mpc_py.Task(file="no-such.toml")
    with tempfile.NamedTemporaryFile("w", suffix=".xml") as f:
        f.write("<mujoco><worldbody><body></mujoco>")
        f.flush()
        with pytest.raises(ValueError, match="cannot load model"):
            mpc_py.Task("cartpole", model=f.name)
    with tempfile.NamedTemporaryFile("w", suffix=".toml") as f:
        f.write('name = "x"\nmodel = "nowhere.xml"\n')
        f.flush()
        with pytest.raises((ValueError, FileNotFoundError)):
            mpc_py.Task(file=f.name)
    with pytest.raises(ValueError, match="steps must be at least 1"):
        mpc_py.episode("cartpole", steps=0)
    with pytest.raises(TypeError, match="methods="):
        mpc_py.sweep("cartpole", method="cem")


def test_bad_states():
    planner = mpc_py.Planner(TASK, samples=4, horizon=3)
    with pytest.raises(ValueError, match="qpos has 3 values, but the model needs 2"):
        planner.plan(np.zeros(3), np.zeros(2))
    with pytest.raises(ValueError, match="qvel holds a NaN"):
        planner.plan(np.zeros(2), np.array([0.0, np.nan]))
    with pytest.raises(ValueError, match="time must be finite"):
        planner.plan(np.zeros(2), np.zeros(2), time=float("inf"))
    with pytest.raises(TypeError):
        planner.plan(np.zeros(2, dtype=np.float32), np.zeros(2))
    with pytest.raises(ValueError, match="action has 2 values"):
        mpc_py.World(TASK).step(np.zeros(2))


def test_another_mujoco_at_run_time_is_one_import_error():
    """The loader finding another release under this build's file name: an ImportError, not a crash."""
    mujoco = pytest.importorskip("mujoco")
    other = next(Path(mujoco.__file__).parent.glob("libmujoco.so.*.*.*"))
    if other.name.endswith(mpc_py.MUJOCO_VERSION):
        pytest.skip("the package is built on the mujoco wheel's own library")
    with tempfile.TemporaryDirectory() as swapped:
        os.symlink(other, os.path.join(swapped, f"libmujoco.so.{mpc_py.MUJOCO_VERSION}"))
        env = dict(os.environ, LD_LIBRARY_PATH=swapped)
        out = subprocess.run([sys.executable, "-c", "import mpc_py"], env=env, capture_output=True, text=True)
    assert out.returncode == 1, out.stderr
    last = out.stderr.strip().splitlines()[-1]
    assert last.startswith("ImportError: mpc_py: the MuJoCo library loaded at run time is"), out.stderr
    assert f"built against {mpc_py.MUJOCO_VERSION}" in last
