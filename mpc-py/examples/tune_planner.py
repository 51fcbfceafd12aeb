"""Ray Tune over the planner's settings: the fewest rollouts per control step (N x iters)
that still solve a task on every one of seeds 0-9.

Each trial samples N, H, the MPPI temperature and the init std, plays the task on all
seeds through mpc_py (one sweep, the GIL released, one CPU), and reports how many seeds it
solved and its rollouts. A trial that misses a seed scores its rollouts plus a penalty
per miss, so the search ranks every full solve above every partial one.

    pip install "ray[tune]==2.60.0"
    python tune_planner.py --task cartpole --method mppi --trials 24          # a local Ray
    python tune_planner.py --address 127.0.0.2:6379 --trials 200              # a cluster

With `--out FILE`, every trial is also written to FILE as a JSON line (its settings, the
seeds it solved, its rollouts), in the order the search drew them: what docs/python.md's
table is rendered from.
"""

import argparse
import json

import ray
from ray import tune
from ray.tune.search.basic_variant import BasicVariantGenerator

import mpc_py

PENALTY = 10_000  # per seed missed: more than any trial's rollouts


def trial(config: dict) -> dict:
    settings = {k: config[k] for k in ("samples", "horizon", "init_std", "temperature")}
    runs = mpc_py.sweep(config["task"], seeds=config["seeds"], methods=[config["method"]], threads=1, **settings)
    solved = sum(r["success"] for r in runs)
    rollouts = settings["samples"] * runs[0]["iters"]
    score = rollouts + PENALTY * (len(runs) - solved)
    return {"score": score, "solved": solved, "rollouts": rollouts, "mj_steps": sum(r["mj_steps"] for r in runs)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--address", help="a running Ray cluster (HOST:PORT); default: start a local one")
    ap.add_argument("--task", default="cartpole")
    ap.add_argument("--method", default="mppi", choices=["cem", "mppi", "ps"])
    ap.add_argument("--seeds", type=int, default=10, help="seeds 0..SEEDS-1 [10]")
    ap.add_argument("--trials", type=int, default=24)
    ap.add_argument("--search-seed", type=int, default=0, help="seed of the search's own draws [0]")
    ap.add_argument("--results", default="/tmp/mpc-tune", help="where Tune keeps its trials [/tmp/mpc-tune]")
    ap.add_argument("--out", help="write every trial to this file, a JSON line each")
    args = ap.parse_args()
    ray.init(address=args.address, log_to_driver=False)
    space = {
        "task": args.task,
        "method": args.method,
        "seeds": list(range(args.seeds)),
        "samples": tune.qlograndint(4, 128, 1),
        "horizon": tune.randint(10, 41),
        "temperature": tune.loguniform(0.02, 2.0),
        "init_std": tune.uniform(0.2, 1.5),
    }
    tuner = tune.Tuner(
        tune.with_resources(trial, {"cpu": 1}),
        param_space=space,
        tune_config=tune.TuneConfig(
            metric="score",
            mode="min",
            num_samples=args.trials,
            search_alg=BasicVariantGenerator(random_state=args.search_seed),  # the same trials every run
        ),
        run_config=tune.RunConfig(storage_path=args.results, name=f"{args.task}-{args.method}"),
    )
    grid = tuner.fit()
    best = grid.get_best_result()
    keys = ("samples", "horizon", "temperature", "init_std")
    if args.out:
        with open(args.out, "w") as out:
            # in the order the search drew them: Tune's trial ids end in a running count
            results = sorted((grid[i] for i in range(len(grid))), key=lambda r: r.metrics["trial_id"])
            for index, result in enumerate(results):
                line = {"trial": index, "task": args.task, "method": args.method, "search_seed": args.search_seed}
                line.update({k: result.config[k] for k in keys})
                line.update({k: result.metrics[k] for k in ("solved", "rollouts", "mj_steps")})
                out.write(json.dumps(line) + "\n")
    print(json.dumps({"best": {k: best.config[k] for k in keys}, **{k: best.metrics[k] for k in ("solved", "rollouts")}}))
    cmd = " ".join(f"--{k.replace('_', '-')} {best.config[k]}" for k in keys)
    print(f"check it: mpc sweep --task {args.task} --methods {args.method} --seeds 0..{args.seeds} {cmd}")


if __name__ == "__main__":
    main()
