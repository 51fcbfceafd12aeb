#!/usr/bin/env python3
"""How close to the top must the acrobot be for its elbow motor to hold it there?

A discrete LQR controller, linearised at the top through MuJoCo's own finite differences
(mjd_transitionFD), with its control clipped to the motor's [-1, 1] (2 N m), started at
rest with the shoulder a little off upright, run for 10 s on the project's own model.
The smallest deviation it cannot catch bounds what a planner has to arrive within (an
optimal bounded controller may do somewhat better; a sampling planner, worse).

Then a bound that holds for every controller, not only LQR: in the linearisation at the
top, each unstable mode z = w.x (w a left eigenvector, eigenvalue lam > 0) obeys
z' = lam z + (w.b) u, so with |u| <= 1 it can be brought back only while
|z| < |w.b| / lam. Past that, no control in [-1, 1] stops it growing. The tool prints
that limit for each unstable mode and, for the start it tests (shoulder off upright,
elbow straight, at rest), the largest shoulder deviation inside every mode's limit.

    python3 -m venv v && v/bin/pip install mujoco==3.17.0 scipy
    v/bin/python tools/acrobot-basin.py [mpc-core/models/acrobot.xml]
"""
import sys

import mujoco
import numpy as np
import scipy.linalg

model_path = sys.argv[1] if len(sys.argv) > 1 else "mpc-core/models/acrobot.xml"
m = mujoco.MjModel.from_xml_path(model_path)
d = mujoco.MjData(m)


def linearised(frame_skip):
    """(A, B) of one control step of `frame_skip` physics steps, at the top, at rest."""
    mujoco.mj_resetData(m, d)
    mujoco.mj_forward(m, d)
    a, b = np.zeros((2 * m.nv, 2 * m.nv)), np.zeros((2 * m.nv, m.nu))
    mujoco.mjd_transitionFD(m, d, 1e-6, True, a, b, None, None)
    return np.linalg.matrix_power(a, frame_skip), sum(np.linalg.matrix_power(a, k) @ b for k in range(frame_skip))


def tip_error(q):
    return np.hypot(np.sin(q[0]) + np.sin(q[0] + q[1]), 2 - np.cos(q[0]) - np.cos(q[0] + q[1]))


def holds(gain, frame_skip, deviation, seconds=10.0):
    mujoco.mj_resetData(m, d)
    d.qpos[:] = [deviation, 0.0]
    mujoco.mj_forward(m, d)
    for _ in range(int(seconds / (m.opt.timestep * frame_skip))):
        d.ctrl[:] = np.clip(-gain @ np.r_[d.qpos, d.qvel], -1, 1)
        mujoco.mj_step(m, d, frame_skip)
    return tip_error(d.qpos) < 0.2


deviations = [0.005, 0.01, 0.015, 0.02, 0.03, 0.05]
print(f"MuJoCo {mujoco.__version__}, {model_path}: held for 10 s from a shoulder deviation of (rad)")
print("control rate  R       " + "  ".join(f"{x:6}" for x in deviations) + "   |u| asked at 0.01 rad")
for frame_skip in [1, 2, 4]:
    a, b = linearised(frame_skip)
    for r in [0.01, 1.0, 100.0]:
        q, rr = np.diag([1.0, 1.0, 0.1, 0.1]), np.array([[r]])
        p = scipy.linalg.solve_discrete_are(a, b, q, rr)
        gain = np.linalg.solve(rr + b.T @ p @ b, b.T @ p @ a)
        row = [all(holds(gain, frame_skip, s * x) for s in (1, -1)) for x in deviations]
        rate = 1 / (m.opt.timestep * frame_skip)
        asked = abs(gain[0, 0]) * 0.01
        print(f"{rate:5.0f} Hz     {r:<7}" + "  ".join(f"{'yes' if h else 'no':>6}" for h in row) + f"   {asked:.2f}")


# Every controller: the unstable modes of the continuous-time linearisation at the top.
a, b = linearised(1)
a_c, b_c = (a - np.eye(2 * m.nv)) / m.opt.timestep, b / m.opt.timestep
eigenvalues, left = scipy.linalg.eig(a_c, left=True, right=False)
print("\nany controller, linearised at the top: each unstable mode z = w.x must stay under |w.b| / lam")
print("   lam (1/s)   |w.b| / lam   largest shoulder deviation at rest inside it (rad)")
largest = np.inf
for lam, w in zip(eigenvalues, left.T):
    if lam.real <= 0:
        continue
    w = w.real
    limit = abs(w @ b_c[:, 0]) / lam.real
    shoulder = limit / abs(w[0])
    largest = min(largest, shoulder)
    print(f"   {lam.real:9.2f}   {limit:11.4f}   {shoulder:.4f}")
print(f"no controller in [-1, 1] holds the top from a shoulder deviation past {largest:.3f} rad at rest")
