#!/usr/bin/env python3
"""A gradient planner on the acrobot: iLQR model-predictive control through MuJoCo.

The project's planners sample; MJPC moved its hard tasks to iLQG. This is a small iLQR
(finite differences through mj_step, controls clamped to the motor's [-1, 1], one
backward pass and a line search per control step, warm-started by shifting) at the
task's own 25 Hz and 2 s horizon, optionally after a CEM search like the project's
(N samples on linear knots, 2 iterations), to see what a gradient step adds:

    python3 -m venv v && v/bin/pip install mujoco==3.17.0 scipy
    v/bin/python tools/acrobot-ilqr.py --start 0.3            # from rest, 0.3 rad off the top
    v/bin/python tools/acrobot-ilqr.py --samples 64 --steps 500 --energy 1   # from hanging

It prints the share of the last quarter with the tip within 0.2 m of the top and the
first step that gets there. Research only: not part of the library or its tests.
"""
import argparse

import mujoco
import numpy as np

p = argparse.ArgumentParser()
p.add_argument("--model", default="mpc-core/models/acrobot.xml")
p.add_argument("--start", type=float, default=np.pi, help="shoulder angle at rest (0: the top, pi: hanging)")
p.add_argument("--steps", type=int, default=250)
p.add_argument("--horizon", type=int, default=50)
p.add_argument("--frame-skip", type=int, default=4)
p.add_argument("--iters", type=int, default=1, help="iLQR iterations per control step (0: sampling only)")
p.add_argument("--samples", type=int, default=0, help="CEM samples before iLQR (0: iLQR alone)")
p.add_argument("--knots", type=int, default=10)
p.add_argument("--velocity", type=float, default=0.02, help="weight of |joint velocity|^2 (tip distance: 1)")
p.add_argument("--energy", type=float, default=0.0, help="weight of the energy short of the top, in m of lift")
p.add_argument("--seed", type=int, default=0)
a = p.parse_args()

m = mujoco.MjModel.from_xml_path(a.model)
d, scratch = mujoco.MjData(m), mujoco.MjData(m)
CONTROL = 0.001
rng = np.random.default_rng(a.seed)


def step(x, u):
    d.qpos[:], d.qvel[:], d.ctrl[0] = x[:2], x[2:], np.clip(u, -1, 1)
    mujoco.mj_step(m, d, a.frame_skip)
    return np.r_[d.qpos, d.qvel]


def tip_error(x):
    return np.hypot(np.sin(x[0]) + np.sin(x[0] + x[1]), 2 - np.cos(x[0]) - np.cos(x[0] + x[1]))


def energy(x):
    scratch.qpos[:], scratch.qvel[:] = x[:2], x[2:]
    mujoco.mj_forward(m, scratch)
    return scratch.energy.sum()


TOP = energy(np.zeros(4))
LIFT = (TOP - energy(np.array([np.pi, 0, 0, 0]))) / 4  # m g: energy per metre of lift


def state_cost(x):
    cost = tip_error(x) ** 2 + a.velocity * x[2:] @ x[2:]
    return cost + (a.energy * ((energy(x) - TOP) / LIFT) ** 2 if a.energy else 0.0)


def gradient(f, x, eps):
    return np.array([(f(x + eps * e) - f(x - eps * e)) / (2 * eps) for e in np.eye(len(x))])


def rollout(x0, us, reference=None, ks=None, gains=None, alpha=1.0):
    xs, applied, total = [x0], [], 0.0
    for t, u in enumerate(us):
        if ks is not None:
            u = u + alpha * ks[t] + gains[t] @ (xs[-1] - reference[t])
        u = float(np.clip(u, -1, 1))
        xs.append(step(xs[-1], u))
        applied.append(u)
        total += state_cost(xs[-1]) + CONTROL * u * u
    return np.array(xs), np.array(applied), total


def ilqr(x0, us, iters, mu=1e-2):
    xs, us, total = rollout(x0, us)
    for _ in range(iters):
        vx, vxx = np.zeros(4), np.zeros((4, 4))
        ks, gains = np.zeros(len(us)), np.zeros((len(us), 4))
        for t in reversed(range(len(us))):
            fx = gradient(lambda y: step(y, us[t]), xs[t], 1e-6).T
            fu = (step(xs[t], us[t] + 1e-6) - step(xs[t], us[t] - 1e-6)) / 2e-6
            lx = gradient(state_cost, xs[t + 1], 1e-5)
            lxx = np.array([gradient(state_cost, xs[t + 1] + 1e-4 * e, 1e-5) for e in np.eye(4)])
            lxx -= np.array([gradient(state_cost, xs[t + 1] - 1e-4 * e, 1e-5) for e in np.eye(4)])
            w, v = np.linalg.eigh(0.5 * (lxx + lxx.T) / 2e-4)
            lxx = v @ np.diag(np.maximum(w, 0)) @ v.T  # the cost's curvature, made convex
            gx, gxx = vx + lx, vxx + lxx
            qx, qu = fx.T @ gx, 2 * CONTROL * us[t] + fu @ gx
            qxx, quu, qux = fx.T @ gxx @ fx, 2 * CONTROL + fu @ gxx @ fu + mu, fu @ gxx @ fx
            k, gain = -qu / quu, -qux / quu
            if abs(us[t] + k) >= 1:  # saturated: clamp the step, no feedback
                k, gain = np.clip(us[t] + k, -1, 1) - us[t], np.zeros(4)
            ks[t], gains[t] = k, gain
            vx = qx + gain * quu * k + gain * qu + qux * k
            vxx = qxx + quu * np.outer(gain, gain) + np.outer(gain, qux) + np.outer(qux, gain)
            vxx = 0.5 * (vxx + vxx.T)
        for alpha in [1, 0.5, 0.25, 0.1, 0.03, 0.01]:
            nxs, nus, ntotal = rollout(x0, us, xs, ks, gains, alpha)
            if ntotal < total:
                xs, us, total = nxs, nus, ntotal
                break
    return us


def cem(x0, mean, iters=2, std=1.0, elites=6):
    at, knots = np.arange(a.horizon), np.linspace(0, a.horizon - 1, a.knots)
    for _ in range(iters):
        centre = np.interp(knots, at, mean)
        drawn = centre + std * rng.normal(size=(a.samples, a.knots))
        samples = np.clip([np.interp(at, knots, k) for k in drawn], -1, 1)
        costs = [rollout(x0, u)[2] for u in samples]
        mean = samples[np.argsort(costs)[:elites]].mean(0)
    return mean


x, us, errors = np.array([a.start, 0, 0, 0]), np.zeros(a.horizon), []
for s in range(a.steps):
    if a.samples:
        us = cem(x, us)
    us = ilqr(x, us, a.iters)
    x = step(x, us[0])
    us = np.r_[us[1:], 0.0]
    errors.append(tip_error(x))
settle = np.array(errors[a.steps - a.steps // 4:])
first = next((i for i, e in enumerate(errors) if e < 0.2), None)
print(f"MuJoCo {mujoco.__version__}, start {a.start:.3f} rad, {a.steps} steps: "
      f"tip within 0.2 m over the last quarter {np.mean(settle < 0.2):.2f}, first at step {first}")
