"""Runs a grid of episodes on a Ray cluster, each cell pinned to a node by its custom
resource (alternately node_a and node_b), and prints one JSON line per cell with the node
that ran it. Usage: python ray_grid_driver.py ADDRESS DRIVER_IP STEPS SAMPLES METHOD,... SEED,..."""

import json
import sys

import ray

address, driver_ip, steps, samples, methods, seeds = sys.argv[1:7]
ray.init(address=address, _node_ip_address=driver_ip, log_to_driver=False)


@ray.remote(num_cpus=1)
def cell(method: str, seed: int, steps: int, samples: int) -> dict:
    import mpc_py

    report = mpc_py.episode("cartpole", seed=seed, method=method, steps=steps, samples=samples, threads=1)
    report["node_ip"] = ray.util.get_node_ip_address()
    return report


grid = [(m, int(s)) for m in methods.split(",") for s in seeds.split(",")]
futures = [
    cell.options(resources={("node_a" if i % 2 == 0 else "node_b"): 1}).remote(m, s, int(steps), int(samples))
    for i, (m, s) in enumerate(grid)
]
for report in ray.get(futures, timeout=300):
    print(json.dumps(report))
ray.shutdown()
