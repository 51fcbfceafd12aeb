"""The peers benchmark's driver (stdlib only): the same cartpole plan calls, 6,400 mj_steps
each, through this project's `mpc_py` and through judo and mjbatch, each side in its own
interpreter (they link different MuJoCo builds). For each thread count it runs the sides
in turn, A B C A B C ..., for ROUNDS rounds (the machine is shared and drifts: a round's
sides run within seconds of each other), then prints, per side, the min/median/max of
the time per plan call and per mj_step (wall, and the process's CPU over the same calls),
and the median over rounds of each peer's time per mj_step divided by mpc_py's in the
same round.

    python run.py [--rounds 5] [--calls 100] [--warmup 10] [--threads 1 2]
                  [--mpc-python P] [--judo-python P] [--mjbatch-python P]
"""

import argparse
import json
import statistics
import subprocess
from pathlib import Path

HERE = Path(__file__).resolve().parent
SIDES = {"mpc_py": "mpc_side.py", "judo": "judo_side.py", "mjbatch": "mjbatch_side.py"}


def run_side(python, script, threads, calls, warmup):
    cmd = [python, str(HERE / script), str(threads), str(calls), str(warmup)]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True, timeout=600).stdout
    return json.loads(out.strip().splitlines()[-1])


def spread(values, fmt):
    return f"{fmt.format(statistics.median(values))} ({fmt.format(min(values))}-{fmt.format(max(values))})"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--calls", type=int, default=100)
    ap.add_argument("--warmup", type=int, default=10)
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--mpc-python", default="/var/tmp/mpc-py-venv/bin/python")
    ap.add_argument("--judo-python", default="/var/tmp/mpc-judo-venv/bin/python")
    ap.add_argument("--mjbatch-python", default="/var/tmp/mpc-peers-venv/bin/python")
    args = ap.parse_args()
    pythons = {"mpc_py": args.mpc_python, "judo": args.judo_python, "mjbatch": args.mjbatch_python}

    for threads in args.threads:
        rounds = []
        for r in range(args.rounds):
            row = {side: run_side(pythons[side], script, threads, args.calls, args.warmup)
                   for side, script in SIDES.items()}
            rounds.append(row)
            per_call = {side: round(row[side]["us_per_call"]) for side in SIDES}
            print(json.dumps({"round": r, "threads": threads, "us_per_call": per_call}), flush=True)
        print(f"\n{threads} thread(s), {args.rounds} rounds of {args.calls} calls after {args.warmup} warm-up calls,")
        print("each cell the median over rounds (min-max):")
        print("| side | versions | mj_steps per call | ms per plan call | us per mj_step | CPU us per mj_step "
              "| x mpc_py per mj_step, same round |")
        print("|---|---|---|---|---|---|---|")
        for side in SIDES:
            results = [row[side] for row in rounds]
            ms = [x["us_per_call"] / 1000 for x in results]
            us = [x["us_per_mj_step"] for x in results]
            cpu = [x["cpu_us_per_mj_step"] for x in results]
            ratios = [row[side]["us_per_mj_step"] / row["mpc_py"]["us_per_mj_step"] for row in rounds]
            versions = ", ".join(f"{k} {v}" for k, v in results[0]["versions"].items())
            steps = sorted({x["mj_steps_per_call"] for x in results})
            cells = [side, versions, ", ".join(map(str, steps))]
            cells += [spread(ms, "{:.2f}"), spread(us, "{:.2f}"), spread(cpu, "{:.2f}"), spread(ratios, "{:.2f}")]
            print("| " + " | ".join(cells) + " |")
        print()


if __name__ == "__main__":
    main()
