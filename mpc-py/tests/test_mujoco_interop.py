"""The state taken from a mujoco.MjData the user steps in their own loop: the loop the
README shows (examples/own_mjdata.py, run as it is written) swings the cartpole up and
balances it in the user's own MjData."""

import re

import numpy as np
import pytest

import mpc_py
from conftest import REPO

mujoco = pytest.importorskip("mujoco")

EXAMPLE = REPO / "mpc-py" / "examples" / "own_mjdata.py"


def own_loop_source() -> str:
    """The example's `own-loop` region."""
    text = EXAMPLE.read_text()
    return re.search(r"# region: own-loop\n(.*?)# endregion: own-loop\n", text, re.S).group(1)


@pytest.mark.parametrize("doc", ["README.md", "docs/python.md"])
def test_the_docs_show_the_example_as_it_is(doc):
    text = (REPO / doc).read_text()
    assert f"```python\n{own_loop_source()}```" in text, f"{doc}'s loop differs from examples/own_mjdata.py"


def test_the_loop_balances_the_cartpole_in_the_users_mjdata(capsys):
    scope: dict = {}
    exec(compile(own_loop_source(), str(EXAMPLE), "exec"), scope)
    data = scope["data"]
    assert isinstance(data, mujoco.MjData)
    assert data.time == pytest.approx(3.0)
    assert np.cos(data.qpos[1]) > 0.95, "upright at the end"
    assert abs(data.qvel[1]) < 1.0, "the swing settled"
    assert "upright cos +0.9" in capsys.readouterr().out


def test_one_plan_from_an_mjdata_is_one_plan_from_the_same_numbers():
    """Arrays copied out of MjData (views, not copies) plan exactly as the same values do."""
    task = mpc_py.Task("cartpole")
    model = mujoco.MjModel.from_xml_string(task.mjcf)
    data = mujoco.MjData(model)
    data.qpos[:] = [0.1, 3.0]
    data.qvel[:] = [0.2, -0.5]
    a = mpc_py.Planner(task, seed=5).plan(data.qpos, data.qvel, time=0.3)
    b = mpc_py.Planner(task, seed=5).plan(np.array([0.1, 3.0]), np.array([0.2, -0.5]), time=0.3)
    assert np.array_equal(a, b)


def test_on_the_wheels_own_libmujoco_the_loop_is_the_episode():
    """Built with MUJOCO_DIR on this very mujoco wheel, the user's MjData and the package's
    world are one engine: the user's loop is the episode, bit for bit."""
    if mpc_py.MUJOCO_VERSION != mujoco.__version__:
        pytest.skip(f"mpc_py runs MuJoCo {mpc_py.MUJOCO_VERSION}, the mujoco package {mujoco.__version__}")
    task = mpc_py.Task("cartpole")
    model = mujoco.MjModel.from_xml_string(task.mjcf)
    data = mujoco.MjData(model)
    data.qpos[:] = [0.0, np.pi]
    mujoco.mj_forward(model, data)
    planner = mpc_py.Planner(task, seed=0, method="mppi")
    actions = []
    for _ in range(40):
        action = planner.plan(data.qpos, data.qvel, time=data.time, qacc_warmstart=data.qacc_warmstart)
        data.ctrl[:] = action
        mujoco.mj_step(model, data, nstep=task.frame_skip)
        actions.append(action)
    episode = mpc_py.episode(task, seed=0, method="mppi", steps=40, trajectory=True)
    assert np.array_equal(np.array(actions), episode["trajectory"]["action"])
