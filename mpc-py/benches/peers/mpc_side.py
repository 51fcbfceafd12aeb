"""This project's side of the peers benchmark: times CALLS `mpc_py.Planner.plan()` calls
on the built-in cartpole at its defaults (CEM, N 64, H 25, iters 2, 2 mj_steps per control
step: 6,400 mj_steps a call), from the hanging-at-rest start each time, after WARMUP
untimed calls, and prints one JSON line (wall and process CPU time). mj_steps are the
planner's own counter's delta.

    python mpc_side.py THREADS CALLS WARMUP
"""

import importlib.metadata
import json
import sys
import time

import mpc_py


def main():
    threads, calls, warmup = map(int, sys.argv[1:4])
    task = mpc_py.Task("cartpole")
    start = mpc_py.World(task).state()
    planner = mpc_py.Planner(task, seed=0, threads=threads)
    for _ in range(warmup):
        planner.plan(**start)
    before = planner.mj_steps
    t0, c0 = time.perf_counter(), time.process_time()
    for _ in range(calls):
        planner.plan(**start)
    us = (time.perf_counter() - t0) * 1e6 / calls
    cpu_us = (time.process_time() - c0) * 1e6 / calls
    mj_steps = (planner.mj_steps - before) // calls
    print(json.dumps({
        "side": "mpc_py", "threads": threads, "calls": calls, "us_per_call": us,
        "mj_steps_per_call": mj_steps, "us_per_mj_step": us / mj_steps,
        "cpu_us_per_mj_step": cpu_us / mj_steps,
        "versions": {"mpc-py": importlib.metadata.version("mpc-py"), "mujoco": mpc_py.MUJOCO_VERSION},
    }))


if __name__ == "__main__":
    main()
