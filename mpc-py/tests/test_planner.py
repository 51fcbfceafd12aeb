"""Planner.plan in the user's own loop: numpy in, action out, the same bits as an episode;
the GIL released while it plans."""

import threading
import time

import numpy as np
import pytest

import mpc_py


def own_loop(task, steps, **settings):
    """The receding-horizon loop written in Python: the task's world, one plan per step."""
    world, planner = mpc_py.World(task), mpc_py.Planner(task, **settings)
    actions = []
    for _ in range(steps):
        action = planner.plan(**world.state())
        world.step(action)
        actions.append(action)
    return np.array(actions), world


@pytest.mark.parametrize("name", ["cartpole", "particle"])
def test_a_loop_of_plan_calls_is_the_episode(name):
    task = mpc_py.Task(name)
    steps = 30
    actions, _ = own_loop(task, steps, seed=4, method="mppi", samples=32)
    episode = mpc_py.episode(task, seed=4, method="mppi", samples=32, steps=steps, trajectory=True)
    assert np.array_equal(actions, episode["trajectory"]["action"])


def test_the_whole_plan_on_request():
    task = mpc_py.Task("cartpole")
    planner = mpc_py.Planner(task, samples=16, horizon=10, iters=2, keep_elites=0.5)
    assert planner.last_plan() is None
    action = planner.plan(np.zeros(2), np.zeros(2), time=0.0)
    plan = planner.last_plan()
    assert plan["mean"].shape == (10, 1) and plan["first_samples"].shape == (16, 10, 1)
    assert plan["elites"].shape[1:] == (10, 1) and plan["diverged"] == 0
    assert action.shape == (1,) and action[0] == np.clip(plan["mean"][0, 0], -1, 1)
    assert np.array_equal(planner.mean()[:-1], plan["mean"][1:]), "the warm start is the plan, shifted"
    assert planner.mj_steps == 2 * 16 * 10 * task.frame_skip
    planner.reset()
    assert np.array_equal(planner.plan(np.zeros(2), np.zeros(2)), action), "reset starts over from the seed"


def test_two_threads_plan_side_by_side_and_agree_with_one():
    task = mpc_py.Task("cartpole")
    states = [(np.array([0.0, np.pi - 0.1 * k]), np.array([0.1 * k, 0.0])) for k in range(4)]

    def plans(seed):
        planner = mpc_py.Planner(task, seed=seed, samples=256, horizon=40, threads=1)
        return [planner.plan(q, v) for q, v in states]

    sequential = [plans(0), plans(1)]
    concurrent = [None, None]
    threads = [threading.Thread(target=lambda i=i: concurrent.__setitem__(i, plans(i))) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for ours, theirs in zip(concurrent, sequential):
        assert all(np.array_equal(a, b) for a, b in zip(ours, theirs))


def test_the_gil_is_released_while_planning():
    """While another thread is inside one long plan() call, this thread keeps running."""
    task = mpc_py.Task("cartpole")
    planner = mpc_py.Planner(task, samples=4096, horizon=100, iters=1, threads=1)
    inside = threading.Event()
    done = threading.Event()

    def plan_once():
        inside.set()
        planner.plan(np.zeros(2), np.zeros(2))
        done.set()

    worker = threading.Thread(target=plan_once)
    worker.start()
    inside.wait()
    ticks, last, longest = 0, time.perf_counter(), 0.0
    start = last
    while not done.is_set():
        now = time.perf_counter()
        longest, last, ticks = max(longest, now - last), now, ticks + 1
    worker.join()
    spent = last - start
    # Held, this loop would stall for the whole call (one gap as long as the call itself).
    assert spent > 0.05, f"the call took {spent:.3f} s: too short to tell"
    assert longest < spent / 4, f"this thread stalled {longest:.3f} s of a {spent:.3f} s plan call"
