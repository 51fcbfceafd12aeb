"""judo's side of the peers benchmark: plan calls (`Controller.update_action`) of judo's
own CEM controller on this project's cartpole MJCF, from the hanging-at-rest start each
time. Makes WARMUP untimed calls, then serves timed batches (serve.py).

The same work per call as `mpc_py.Planner(Task("cartpole"))`: 64 rollouts, a 0.5 s
horizon at the model's 10 ms step (judo rolls out one mj_step per control row: 50 mj_steps,
the same as mpc's 25 control steps x 2), 2 optimizer iterations (`max_opt_iters`):
64 x 50 x 2 = 6,400 mj_steps. judo's own parts are kept: its 4-knot linear spline, its
CEM (elites 6 here, as mpc's 10% of 64), its cartpole reward, its `mujoco.rollout.Rollout`.

Two changes, both outside the timed work: judo's `Task` downloads meshes from GitHub
when it is made (the cartpole uses none), so that download is replaced by a no-op; and
the rollout pool gets THREADS threads (judo starts one per rollout, 64 on 2 cores),
with one MjData per thread as `mujoco.rollout` asks. mj_steps are counted in the warm-up
calls from the rollouts' own clocks (the time column of the states judo drops).

    python judo_side.py THREADS WARMUP
"""

import importlib.metadata
import sys
from pathlib import Path

import mujoco
import numpy as np
from mujoco.rollout import Rollout

import judo.tasks.base

judo.tasks.base.download_and_extract_meshes = lambda **_: None  # offline: the cartpole needs no meshes

from judo.controller.controller import Controller, ControllerConfig  # noqa: E402
from judo.optimizers.cem import CrossEntropyMethod, CrossEntropyMethodConfig  # noqa: E402
from judo.tasks.cartpole import Cartpole  # noqa: E402
from serve import serve  # noqa: E402

MJCF = Path(__file__).resolve().parents[3] / "mpc-core/models/cartpole.xml"


class PoolRollout:
    """judo's Rollout call on a pool of THREADS threads: hands it one MjData per thread
    (judo keeps one per rollout) and, while `counting`, adds up the mj_steps each rollout
    made, from its time column."""

    def __init__(self, threads, timestep):
        self.pool, self.threads, self.timestep = Rollout(nthread=threads), threads, timestep
        self.counting, self.mj_steps = False, 0

    def rollout(self, models, datas, initial_state, control):
        states, sensors = self.pool.rollout(models, list(datas)[: self.threads], initial_state, control)
        if self.counting:
            steps = (np.asarray(states)[:, -1, 0] - np.asarray(initial_state)[:, 0]) / self.timestep
            self.mj_steps += int(np.rint(steps).sum())
        return states, sensors


def main():
    threads, warmup = map(int, sys.argv[1:3])
    np.random.seed(0)
    task = Cartpole(model_path=str(MJCF))
    optimizer = CrossEntropyMethod(CrossEntropyMethodConfig(num_rollouts=64, num_elites=6), task.nu)
    controller = Controller(ControllerConfig(horizon=0.5, max_opt_iters=2), task, optimizer)
    backend = controller.rollout_backend
    backend._rollout_obj.close()
    backend._rollout_obj = pool = PoolRollout(threads, task.model.opt.timestep)

    start = np.array([0.0, np.pi, 0.0, 0.0])

    def plan():
        controller.current_state = start.copy()
        controller.update_action()
        return controller.action(controller.time)

    pool.counting = True
    for _ in range(warmup):
        plan()
    pool.counting = False
    mj_steps = pool.mj_steps // warmup

    versions = {"judo-rai": importlib.metadata.version("judo-rai"), "mujoco": mujoco.__version__}
    serve("judo", threads, versions, plan, mj_steps)


if __name__ == "__main__":
    main()
