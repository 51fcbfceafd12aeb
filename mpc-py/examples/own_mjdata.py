"""The real-robot pattern: the world is yours (a mujoco.MjData you step), the plan is ours.
Swings the cartpole up from hanging and balances it, in your own MjData."""
# region: own-loop
import mujoco, numpy as np, mpc_py

task = mpc_py.Task("cartpole")
model = mujoco.MjModel.from_xml_string(task.mjcf)  # your world: pip's mujoco
data = mujoco.MjData(model)
data.qpos[:] = [0.0, np.pi]  # the pole hanging straight down
planner = mpc_py.Planner(task, seed=0, method="mppi")

for step in range(150):  # 3 s at 50 Hz
    state = dict(time=data.time, qacc_warmstart=data.qacc_warmstart)
    data.ctrl[:] = planner.plan(data.qpos, data.qvel, **state)  # numpy in, action out
    mujoco.mj_step(model, data, nstep=task.frame_skip)  # you step your world

print(f"upright cos {np.cos(data.qpos[1]):+.3f} at t = {data.time:.2f} s")
# endregion: own-loop
