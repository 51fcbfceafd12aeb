"""Sampling-based MPC (CEM, MPPI, predictive sampling) that plans through real MuJoCo.

The library is the Rust crate ``mpc-core``; this package is a thin layer over it, as the
``mpc`` command is: the same tasks, the same settings under the same names, the same
numbers (same seed, same bits).

>>> import numpy as np, mpc_py
>>> task = mpc_py.Task("cartpole")
>>> planner = mpc_py.Planner(task, seed=0, samples=64, horizon=25)
>>> action = planner.plan(np.zeros(task.nq), np.zeros(task.nv))
>>> report = mpc_py.episode("cartpole", seed=0, method="mppi")   # mpc --json --method mppi
>>> report["success"]
True
"""

try:
    from ._native import (
        MUJOCO_VERSION,
        PLANNER_SETTINGS,
        TASKS,
        Planner,
        Task,
        World,
        episode,
        sweep,
    )
except ImportError as error:  # another MuJoCo release than the one it was built against
    from ._load import mismatch

    raise mismatch(error) from None

__all__ = ["MUJOCO_VERSION", "PLANNER_SETTINGS", "TASKS", "Planner", "Task", "World", "episode", "sweep"]
