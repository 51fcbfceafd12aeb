"""episode() and sweep() give the CLI's numbers, bit for bit: same seed, same bits."""

import csv
import io

import pytest

import mpc_py
from conftest import REPO, cli_json, results, run_cli


@pytest.mark.parametrize("method", ["cem", "mppi", "ps"])
def test_episode_is_the_clis_json(method):
    ours = mpc_py.episode("cartpole", seed=1, method=method)
    theirs = cli_json("--seed", "1", "--method", method)
    assert list(ours) == list(theirs), "the same keys, in the same order"
    assert results(ours) == results(theirs)
    assert ours["success"] is True and ours["mpc"]["upright_frac"] == 1.0


def test_settings_are_the_clis_flags():
    settings = dict(samples=24, horizon=18, iters=3, init_std=0.7, temperature=0.4, elite_frac=0.2, knots=6)
    ours = mpc_py.episode("cartpole", seed=3, method="mppi", steps=60, threads=1, **settings)
    flags = [f"--{k.replace('_', '-')}={v}" for k, v in settings.items()]
    theirs = cli_json("--seed", "3", "--method", "mppi", "--steps", "60", "--threads", "1", *flags)
    assert results(ours) == results(theirs)
    assert ours["samples"] == 24 and ours["knots"] == 6


def test_a_preset_yields_to_the_settings_given():
    ours = mpc_py.episode("cartpole", seed=0, preset="icem", samples=8, steps=40)
    theirs = cli_json("--preset", "icem", "--samples", "8", "--steps", "40")
    assert results(ours) == results(theirs)
    assert ours["preset"] == "icem" and ours["samples"] == 8


def test_the_trajectory_is_the_clis_csv(tmp_path):
    ours = mpc_py.episode("cartpole", seed=2, method="cem", trajectory=True)["trajectory"]
    run_cli("--seed", "2", "--method", "cem", "--trajectory", str(tmp_path / "t.csv"))
    rows = list(csv.DictReader(io.StringIO((tmp_path / "t.csv").read_text())))
    assert len(rows) == len(ours["action"]) == 120
    for t, row in enumerate(rows):
        assert float(row["action"]) == ours["action"][t, 0]
        assert float(row["x"]) == ours["qpos"][t, 0]
        assert float(row["xdot"]) == ours["qvel"][t, 0]
        assert float(row["thetadot"]) == ours["qvel"][t, 1]
        assert float(row["cost"]) == ours["cost"][t]
        assert float(row["upright_cos"]) == ours["progress"][t]


def test_sweep_is_the_clis_sweep():
    ours = mpc_py.sweep("acrobot", seeds=[0, 1], methods=["mppi", "cem"], steps=30, samples=16)
    theirs = cli_json("sweep", "--task", "acrobot", "--seeds", "0,1", "--methods", "mppi,cem", "--steps", "30",
                      "--samples", "16")
    assert [(r["method"], r["seed"]) for r in ours] == [("mppi", 0), ("mppi", 1), ("cem", 0), ("cem", 1)]
    assert [results(r) for r in ours] == [results(r) for r in theirs]


def test_a_shipped_task_file_a_task_file_and_a_model_file():
    ours = mpc_py.episode(mpc_py.Task("go1-stand"), seed=0, method="ps", steps=3, samples=4, horizon=5)
    theirs = cli_json("--task", "go1-stand", "--method", "ps", "--steps", "3", "--samples", "4", "--horizon", "5")
    assert results(ours) == results(theirs)
    walker = REPO / "mpc-core" / "tasks" / "walker.toml"
    ours = mpc_py.episode(mpc_py.Task(file=walker), seed=1, steps=5, samples=8)
    theirs = cli_json("--task-file", str(walker), "--seed", "1", "--steps", "5", "--samples", "8")
    assert results(ours) == results(theirs)
    model = REPO / "assets" / "cartpole.xml"
    task = mpc_py.Task("cartpole", model=model)
    assert task.model_source == str(model) and task.mjcf is None
    ours = mpc_py.episode(task, seed=0, steps=20)
    theirs = cli_json("--model", str(model), "--steps", "20")
    assert results(ours) == results(theirs)


def test_any_thread_count_gives_the_same_bits():
    one = mpc_py.episode("cartpole", seed=0, method="mppi", steps=40, threads=1, trajectory=True)
    three = mpc_py.episode("cartpole", seed=0, method="mppi", steps=40, threads=3, trajectory=True)
    assert results(one) == results(three)
    assert (one["trajectory"]["action"] == three["trajectory"]["action"]).all()


def test_std_scale_is_the_clis_flag_on_a_robot():
    # the Go1's position servos span 1.7 to 5.2 rad: ctrl-range samples each in proportion
    settings = dict(samples=4, horizon=3, init_std=0.2, std_scale="ctrl-range")
    ours = mpc_py.episode("go1-stand", seed=1, method="mppi", steps=2, threads=1, **settings)
    flags = [f"--{k.replace('_', '-')}={v}" for k, v in settings.items()]
    theirs = cli_json("--task", "go1-stand", "--seed", "1", "--method", "mppi", "--steps", "2", "--threads", "1", *flags)
    assert list(ours) == list(theirs), "the same keys, in the same order"
    assert results(ours) == results(theirs)
    assert ours["std_scale"] == "ctrl-range"
    plain = mpc_py.episode("go1-stand", seed=1, method="mppi", steps=2, threads=1, samples=4, horizon=3, init_std=0.2)
    assert "std_scale" not in plain and results(plain) != results(ours)


def test_a_task_files_own_method_is_the_default():
    assert mpc_py.Planner(mpc_py.Task("h1-balance")).settings["method"] == "ps"
    assert mpc_py.Planner(mpc_py.Task("go1-stand")).settings["method"] == "ps"
    assert mpc_py.Planner(mpc_py.Task("walker-file")).settings["method"] == "cem"
    assert mpc_py.Planner(mpc_py.Task("h1-balance"), method="mppi").settings["method"] == "mppi"


def test_a_task_file_with_a_planning_physics_of_its_own_plans_as_the_cli(tmp_path):
    # go1-stand's planner steps a coarser, cheaper copy of the model (its [planner] sets
    # plan-timestep, plan-cone and plan-impratio), as the CLI's does; with its gradient
    # step, whose derivatives fan out over the threads
    text = (REPO / "mpc-core/tasks/go1-stand.toml").read_text()
    text = text.replace('model = "../models/go1.xml"', f'model = "{REPO / "mpc-core/models/go1.xml"}"')
    assert "plan-timestep = 0.01" in text
    path = tmp_path / "stand.toml"
    path.write_text(text)
    settings = dict(steps=3, samples=4, horizon=5)
    ours = mpc_py.episode(mpc_py.Task(file=str(path)), seed=0, threads=2, **settings)
    flags = [f"--{k.replace('_', '-')}={v}" for k, v in settings.items()]
    theirs = cli_json("--task-file", str(path), "--threads", "1", *flags)
    assert list(ours) == list(theirs), "the same keys, in the same order"
    assert results(ours) == results(theirs)
    assert ours["plan_physics"] == {"timestep": 0.01, "cone": "pyramidal", "impratio": 1.0}
    assert ours["gradient_iters"] == 1 and ours["derivatives"] == "mujoco"
    shipped = results(mpc_py.episode("go1-stand", seed=0, threads=1, **settings))
    assert shipped.pop("model") == "built-in go1.xml", "the shipped file names its built-in model"
    assert shipped == {k: v for k, v in results(ours).items() if k != "model"}, "the shipped file"
    world = tmp_path / "world.toml"
    world.write_text("".join(line for line in text.splitlines(True) if not line.startswith("plan-")))
    at_worlds = mpc_py.episode(mpc_py.Task(file=str(world)), seed=0, threads=1, **settings)
    assert "plan_physics" not in at_worlds
    assert at_worlds["sim_mj_steps"] > ours["sim_mj_steps"], "the coarse planner takes fewer physics steps"
