"""Every planner setting is a keyword argument (the one list, mpc_py.PLANNER_SETTINGS, is
mpc-core's PlannerSettings), it changes what the planner runs with, and the stub names it."""

import re
from pathlib import Path

import mpc_py

TASK = mpc_py.Task("cartpole")

# a name other than the chapter's, for the settings chosen by name
OTHER_NAME = {
    "method": "ps",
    "preset": "icem",
    "std_scale": "ctrl-range",
    "noise": "colored",
    "interp": "zero",
    "derivatives": "mujoco",
}


def off_default(name, chapter):
    """A valid value of `name` that is not the chapter's."""
    if isinstance(chapter, bool):
        return not chapter
    if isinstance(chapter, int):
        return chapter + 3
    if isinstance(chapter, float):
        return chapter / 2 + 0.25
    assert name in OTHER_NAME, f"{name}: add a name other than {chapter!r} to OTHER_NAME"
    return OTHER_NAME[name]


def test_every_setting_is_a_keyword_argument():
    chapter = mpc_py.Planner(TASK).settings
    names = list(mpc_py.PLANNER_SETTINGS)
    assert names[:2] == ["method", "preset"] and "derivative_skip" in names, names
    for name in names:
        value = off_default(name, chapter[name])
        settings = mpc_py.Planner(TASK, **{name: value}).settings
        if name == "preset":
            assert settings["preset"] == value and settings["samples"] == 3, settings
        else:
            assert settings[name] == value, (name, value, settings[name])


def test_the_stub_names_every_setting():
    stub = (Path(mpc_py.__file__).parent / "_native.pyi").read_text()
    planner = stub[stub.index("class Planner") :]
    init = planner[planner.index("def __init__") : planner.index(") -> None")]
    given = re.findall(r"^\s+(\w+): ", init, re.M)
    for name in mpc_py.PLANNER_SETTINGS:
        assert name in given, f"{name} is missing from Planner.__init__ in _native.pyi"
