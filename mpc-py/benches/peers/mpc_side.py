"""This project's side of the peers benchmark: `mpc_py.Planner.plan()` on the built-in
cartpole at its defaults (CEM, N 64, H 25, iters 2, 2 mj_steps per control step: 6,400
mj_steps a call), from the hanging-at-rest start each time. Makes WARMUP untimed calls,
counting their mj_steps with the planner's own counter, then serves timed batches
(serve.py).

    python mpc_side.py THREADS WARMUP
"""

import importlib.metadata
import sys

import mpc_py
from serve import serve


def main():
    threads, warmup = map(int, sys.argv[1:3])
    task = mpc_py.Task("cartpole")
    start = mpc_py.World(task).state()
    planner = mpc_py.Planner(task, seed=0, threads=threads)
    for _ in range(warmup):
        planner.plan(**start)
    mj_steps = planner.mj_steps // warmup
    versions = {"mpc-py": importlib.metadata.version("mpc-py"), "mujoco": mpc_py.MUJOCO_VERSION}
    serve("mpc_py", threads, versions, lambda: planner.plan(**start), mj_steps)


if __name__ == "__main__":
    main()
