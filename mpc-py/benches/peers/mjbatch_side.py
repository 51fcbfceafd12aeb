"""mjbatch's side of the peers benchmark: plan calls of a CEM planner written on
`mjbatch.Batch` (mjbatch steps batches of simulations in C; it ships no planner, so this
file holds the one a user would write: numpy for the sampling, the cost and the refit),
on this project's cartpole MJCF, from the hanging-at-rest start each time. Makes WARMUP
untimed calls, then serves timed batches (serve.py).

The same work per call as `mpc_py.Planner(Task("cartpole"))`: a batch of N 64 simulations
on THREADS threads; each of 2 iterations writes the start state to every row, then for
each of H 25 control steps sets the controls and calls `step(nstep=2)`, adding mpc's
cartpole cost after each: 64 x 25 x 2 x 2 = 6,400 mj_steps. The 6 best (mpc's 10%) refit
the mean and std (init std 1, controls clipped to the actuator's [-1, 1]); the mean is
then shifted one step for the next call. mj_steps are counted in the warm-up calls from
the simulations' own clocks (the time in each state row).

    python mjbatch_side.py THREADS WARMUP
"""

import importlib.metadata
import sys
from pathlib import Path

import mujoco
import numpy as np

import mjbatch
from serve import serve

MJCF = Path(__file__).resolve().parents[3] / "mpc-core/models/cartpole.xml"
N, H, ITERS, FRAME_SKIP, ELITES = 64, 25, 2, 2, 6


class Planner:
    """CEM over per-control-step actions, its rollouts stepped by one mjbatch.Batch."""

    def __init__(self, model, threads, seed=0):
        self.batch = mjbatch.Batch(model, N, threads)
        self.qpos, self.qvel = self.batch.bind("qpos"), self.batch.bind("qvel")
        self.ctrl, self.state = self.batch.bind("ctrl"), self.batch.bind("state")
        self.rng = np.random.default_rng(seed)
        self.mean = np.zeros(H)
        self.counting, self.mj_steps, self.timestep = False, 0, model.opt.timestep

    def cost(self, u):
        theta = np.mod(self.qpos[:, 1] + np.pi, 2 * np.pi) - np.pi
        x, v, w = self.qpos[:, 0], self.qvel[:, 0], self.qvel[:, 1]
        return 1 - np.cos(theta) + 0.1 * x * x + 0.01 * w * w + 0.005 * v * v + 0.001 * u * u

    def plan(self, start_row):
        mean, std = self.mean, np.ones(H)
        for _ in range(ITERS):
            u = np.clip(mean + std * self.rng.standard_normal((N, H)), -1.0, 1.0)
            self.state[:] = start_row
            total = np.zeros(N)
            for t in range(H):
                self.ctrl[:, 0] = u[:, t]
                self.batch.step(nstep=FRAME_SKIP)
                total += self.cost(u[:, t])
            if self.counting:
                self.mj_steps += int(np.rint((self.state[:, 0] - start_row[0]) / self.timestep).sum())
            elite = u[np.argsort(total)[:ELITES]]
            mean, std = elite.mean(0), elite.std(0)
        self.mean = np.append(mean[1:], mean[-1])
        return mean[0]


def main():
    threads, warmup = map(int, sys.argv[1:3])
    model = mujoco.MjModel.from_xml_path(str(MJCF))
    planner = Planner(model, threads)
    planner.batch.reset()
    planner.qpos[:] = [0.0, np.pi]
    planner.qvel[:] = 0.0
    planner.batch.forward()
    start_row = planner.state[0].copy()
    planner.counting = True
    for _ in range(warmup):
        planner.plan(start_row)
    planner.counting = False
    mj_steps = planner.mj_steps // warmup
    versions = {"mjbatch": importlib.metadata.version("mjbatch"), "mujoco": mujoco.__version__}
    serve("mjbatch", threads, versions, lambda: planner.plan(start_row), mj_steps)


if __name__ == "__main__":
    main()
