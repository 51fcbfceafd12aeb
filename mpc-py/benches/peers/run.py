"""The peers benchmark's driver (stdlib only): the same cartpole plan calls, 6,400 mj_steps
each, through this project's `mpc_py` and through judo and mjbatch, each side in its own
interpreter (they link different MuJoCo builds). For each thread count it starts the three
sides (each makes its warm-up calls), then asks them in turn, A B C A B C ..., for a batch
of CALLS timed calls, ROUNDS times (the machine is shared and drifts: a round's three
batches run within a second or two of each other), then prints, per side, the median
(min-max) over rounds of the time per plan call and per mj_step (wall, and the process's
CPU over the same calls), and of its time per mj_step over mpc_py's in the same round.

    python run.py [--rounds 40] [--calls 20] [--warmup 10] [--threads 1 2]
                  [--mpc-python py/bin/python] [--judo-python /var/tmp/mpc-judo-venv/bin/python]
                  [--mjbatch-python /var/tmp/mpc-peers-venv/bin/python]
"""

import argparse
import json
import statistics
import subprocess
from pathlib import Path

HERE = Path(__file__).resolve().parent
SIDES = {"mpc_py": "mpc_side.py", "judo": "judo_side.py", "mjbatch": "mjbatch_side.py"}


def start_side(python, script, threads, warmup):
    cmd = [python, str(HERE / script), str(threads), str(warmup)]
    return subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)


def timed_batch(process, calls):
    process.stdin.write(f"{calls}\n")
    process.stdin.flush()
    line = process.stdout.readline()
    if not line:
        raise SystemExit(f"a side exited early: {process.args}")
    return json.loads(line)


def spread(values, fmt):
    return f"{fmt.format(statistics.median(values))} ({fmt.format(min(values))}-{fmt.format(max(values))})"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=40)
    ap.add_argument("--calls", type=int, default=20)
    ap.add_argument("--warmup", type=int, default=10)
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--mpc-python", default="py/bin/python")
    ap.add_argument("--judo-python", default="/var/tmp/mpc-judo-venv/bin/python")
    ap.add_argument("--mjbatch-python", default="/var/tmp/mpc-peers-venv/bin/python")
    args = ap.parse_args()
    pythons = {"mpc_py": args.mpc_python, "judo": args.judo_python, "mjbatch": args.mjbatch_python}

    for threads in args.threads:
        sides = {side: start_side(pythons[side], script, threads, args.warmup) for side, script in SIDES.items()}
        for process in sides.values():  # no batch is timed while another side still starts
            if "ready" not in json.loads(process.stdout.readline() or "{}"):
                raise SystemExit(f"a side did not start: {process.args}")
        rounds = []
        for r in range(args.rounds):
            row = {side: timed_batch(process, args.calls) for side, process in sides.items()}
            rounds.append(row)
            per_call = {side: round(row[side]["us_per_call"]) for side in SIDES}
            print(json.dumps({"round": r, "threads": threads, "us_per_call": per_call}), flush=True)
        for process in sides.values():
            process.stdin.close()
            process.wait(timeout=60)
        print(f"\n{threads} thread(s), {args.rounds} rounds of {args.calls} calls (after {args.warmup} warm-up calls),")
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
