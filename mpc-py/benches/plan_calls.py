"""The package's overhead per plan() call: CALLS plan calls of one Planner from Python,
from the cartpole's start each time, at N samples and H steps (iters 2). Prints the mean
time per call and a checksum of the actions; `mpc-core/examples/plan_calls.rs` does the
same calls through the Rust API, and must print the same checksum.

    python plan_calls.py CALLS N H THREADS
"""

import sys
import time

import mpc_py

calls, samples, horizon, threads = map(int, sys.argv[1:5])
task = mpc_py.Task("cartpole")
state = mpc_py.World(task).state()
planner = mpc_py.Planner(task, seed=0, samples=samples, horizon=horizon, threads=threads)
checksum = 0.0
t0 = time.perf_counter()
for _ in range(calls):
    checksum += planner.plan(**state)[0]
us = (time.perf_counter() - t0) * 1e6 / calls
print(f"python: {us:.2f} us per plan call (N {samples}, H {horizon}, {threads} threads), checksum {checksum!r}")
