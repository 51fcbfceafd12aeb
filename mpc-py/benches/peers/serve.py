"""The loop every side of the peers benchmark runs (stdlib only, imported by each side in
its own interpreter): for each line CALLS read from stdin, times CALLS calls of `plan()`
and prints one JSON line: wall and process-CPU microseconds per plan call and per mj_step.
It first prints one line saying the side is ready (its warm-up calls made).
The driver keeps the three sides' processes alive and asks them in turn, so that calls
of different sides run within a second of each other."""

import json
import sys
import time


def serve(side, threads, versions, plan, mj_steps_per_call):
    print(json.dumps({"ready": side}), flush=True)  # warm-up done: the driver waits for every side's
    for line in sys.stdin:
        calls = int(line)
        t0, c0 = time.perf_counter(), time.process_time()
        for _ in range(calls):
            plan()
        us = (time.perf_counter() - t0) * 1e6 / calls
        cpu_us = (time.process_time() - c0) * 1e6 / calls
        print(json.dumps({
            "side": side, "threads": threads, "calls": calls, "us_per_call": us,
            "mj_steps_per_call": mj_steps_per_call, "us_per_mj_step": us / mj_steps_per_call,
            "cpu_us_per_mj_step": cpu_us / mj_steps_per_call, "versions": versions,
        }), flush=True)
