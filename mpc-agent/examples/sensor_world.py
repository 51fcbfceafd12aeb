"""The world in another process, sending only its sensor readings.

A robot stand-in: pip's `mujoco` steps the model in real time (one physics step per
timestep of wall clock) and reads its MJCF `<sensor>`s with seeded noise (each sensor's
`noise` attribute times --sensor-noise). Over gRPC, the server's state estimator
(`StateEstimation.Update`) turns the controls and readings into a state; a planning
thread sends the newest estimate to the agent (`SetState`) and plans from it
(`PlannerStep`) over and over; the robot applies the newest plan's action for the time
it is now (`GetAction(time)`). Prints one JSON line: the plan rate, the age of the plan
each tick acted on (control steps, p50 and p99), ticks that started late, and whether the
task was done (its progress readout at or above its threshold over the last quarter:
the cartpole's pole upright, the Go1's trunk up).

    python mpc-agent/examples/sensor_world.py --server target/release/mpc-agent-server \\
        --model assets/cartpole-sensors.xml --task cartpole --seconds 2.4 --seed 0

Needs grpcio, grpcio-tools, mujoco and numpy; the stubs are generated from
mpc-agent/proto on the fly."""

import argparse
import importlib
import json
import math
import re
import socket
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import grpc
import mujoco
import numpy as np
from grpc_tools import protoc

PROTO = Path(__file__).resolve().parents[1] / "proto"

# Each task's progress readout and threshold, as `mpc tasks` gives them: done when the
# readout is at or above it over the last quarter of the episode (its settle window).
PROGRESS = {
    "cartpole": (lambda m, d: math.cos(d.qpos[1]), 0.9),  # the pole's upright cos
    "go1-stand": (lambda m, d: float(d.xpos[m.body("trunk").id][2]), 0.22),  # the trunk's height, m
}


def stubs():
    """`agent_pb2`, `agent_pb2_grpc`, `filter_pb2` and `filter_pb2_grpc`, generated."""
    out = tempfile.mkdtemp()
    args = ["protoc", f"-I{PROTO}", f"--python_out={out}", f"--grpc_python_out={out}", "agent.proto", "filter.proto"]
    assert protoc.main(args) == 0, "grpc_tools.protoc failed"
    sys.path.insert(0, out)
    return [importlib.import_module(name) for name in ("agent_pb2", "agent_pb2_grpc", "filter_pb2", "filter_pb2_grpc")]


def standalone_xml(path: Path) -> str:
    """The MJCF as one text: each `<include file="F"/>` replaced by F's contents inside
    its `<mujoco>` root (the server compiles text that names no other file)."""
    text = path.read_text()

    def inline(match):
        inner = (path.parent / match.group(1)).resolve().read_text()
        body = re.search(r"<mujoco[^>]*>(.*)</mujoco>", inner, re.S)
        return body.group(1)

    return re.sub(r'<include\s+file="([^"]+)"\s*/>', inline, text)


def start_server(binary: str):
    with socket.socket(family=socket.AF_INET6) as s:
        s.bind(("", 0))
        port = s.getsockname()[1]
    server = subprocess.Popen([binary, f"--mjpc_port={port}", "--mjpc_workers=2"], stdout=subprocess.PIPE)
    assert server.stdout.readline().decode().startswith("listening on"), "the server did not come up"
    return server, f"localhost:{port}"


def run(address: str, task: str, model_path: Path, seconds: float, seed: int, sensor_noise: float, frame_skip: int):
    agent_pb2, agent_grpc, filter_pb2, filter_grpc = stubs()
    credentials = grpc.local_channel_credentials(grpc.LocalConnectionType.LOCAL_TCP)
    channels = [grpc.secure_channel(address, credentials) for _ in range(2)]  # the robot's and the planner's
    for channel in channels:
        grpc.channel_ready_future(channel).result(timeout=30)
    agent, planner = (agent_grpc.AgentStub(c) for c in channels)
    estimator = filter_grpc.StateEstimationStub(channels[0])

    model = mujoco.MjModel.from_xml_path(str(model_path))
    data = mujoco.MjData(model)
    agent.Init(agent_pb2.InitRequest(task_id=task, model=agent_pb2.MjModel(xml=standalone_xml(model_path))))
    estimator.Init(filter_pb2.InitRequest(model=filter_pb2.MjModel(xml=standalone_xml(model_path))))
    start = agent.GetState(agent_pb2.GetStateRequest()).state  # the task's start, known to both sides
    data.qpos[:], data.qvel[:], data.time = start.qpos, start.qvel, start.time
    mujoco.mj_forward(model, data)
    estimator.State(filter_pb2.StateRequest(state=filter_pb2.State(state=list(start.qpos) + list(start.qvel), time=start.time)))

    progress, threshold = PROGRESS[task]
    rng = np.random.default_rng(seed)
    std = np.concatenate([np.full(model.sensor_dim[i], model.sensor_noise[i]) for i in range(model.nsensor)])
    period = model.opt.timestep * frame_skip
    newest = {"estimate": start, "plan_from": None, "plans": 0, "stop": False}
    lock = threading.Lock()

    def plan_forever():
        while not newest["stop"]:
            with lock:
                state = newest["estimate"]
            planner.SetState(agent_pb2.SetStateRequest(state=state))
            planner.PlannerStep(agent_pb2.PlannerStepRequest())
            with lock:
                newest["plan_from"], newest["plans"] = state.time, newest["plans"] + 1

    thread = threading.Thread(target=plan_forever, daemon=True)
    thread.start()
    while newest["plan_from"] is None:  # the first plan, before the clock starts
        time.sleep(0.001)
    ticks = int(round(seconds / period))
    ages, late, upright = [], 0, []
    t0 = time.perf_counter()
    for tick in range(ticks):
        deadline = t0 + tick * period
        wait = deadline - time.perf_counter()
        if wait > 0:
            time.sleep(wait)
        elif wait < -period:
            late += 1
        with lock:
            plan_from = newest["plan_from"]
        ages.append(int(round((data.time - plan_from) / period)))
        action = agent.GetAction(agent_pb2.GetActionRequest(time=data.time)).action
        data.ctrl[:] = action
        for _ in range(frame_skip):
            mujoco.mj_step(model, data)
            mujoco.mj_forward(model, data)  # the readings of the state it is in now
            readings = data.sensordata + sensor_noise * std * rng.standard_normal(std.shape)
            estimator.Update(filter_pb2.UpdateRequest(ctrl=data.ctrl, sensor=readings))
        estimate = estimator.State(filter_pb2.StateRequest()).state
        nq, nv = model.nq, model.nv
        with lock:
            newest["estimate"] = agent_pb2.State(
                time=estimate.time, qpos=estimate.state[:nq], qvel=estimate.state[nq : nq + nv]
            )
        upright.append(progress(model, data))
    wall = time.perf_counter() - t0
    newest["stop"] = True
    thread.join()
    for channel in channels:
        channel.close()
    settle = upright[3 * len(upright) // 4 :]
    return {
        "task": task,
        "seed": seed,
        "sensor_noise": sensor_noise,
        "ticks": ticks,
        "plans_per_s": round(newest["plans"] / wall, 1),
        "plan_age_p50": int(np.percentile(ages, 50)),
        "plan_age_p99": int(np.percentile(ages, 99)),
        "late_ticks": late,
        "success": bool(settle) and min(settle) >= threshold,
        "client_mujoco": mujoco.__version__,
    }


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--server", help="the server binary to start (mpc-agent-server)")
    parser.add_argument("--connect", help="or the address of a running one, host:port")
    parser.add_argument("--task", default="cartpole", choices=sorted(PROGRESS))
    parser.add_argument("--model", default="assets/cartpole-sensors.xml")
    parser.add_argument("--frame-skip", type=int, default=2, help="physics steps a control step (the task's)")
    parser.add_argument("--seconds", type=float, default=2.4)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--sensor-noise", type=float, default=1.0)
    args = parser.parse_args()
    if not (args.server or args.connect):
        parser.error("give --server BINARY or --connect HOST:PORT")
    server, address = start_server(args.server) if args.server else (None, args.connect)
    try:
        line = run(address, args.task, Path(args.model), args.seconds, args.seed, args.sensor_noise, args.frame_skip)
        print(json.dumps(line), flush=True)
    finally:
        if server is not None:
            server.kill()
            server.wait()


if __name__ == "__main__":
    main()
