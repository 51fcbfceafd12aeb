"""What a call to the gRPC agent costs, as MuJoCo MPC's Python client makes it: starts
`mpc-agent-server --mjpc_port=P --mjpc_workers=W`, connects with
`grpc.local_channel_credentials(LOCAL_TCP)`, and plays a lock-step episode whose world is
pip's `mujoco` in this process: every control step SetState, PlannerStep, GetAction,
then the world's physics steps. Prints one JSON line per task: the median and p99 of
each call's round trip, an empty call's (GetMode), plan calls a second, and the world's
last progress (the cartpole's upright cos; the Go1 trunk's height).

    python tools/agent-bench.py target/release/mpc-agent-server [--workers 2] [--out FILE]

Needs grpcio, grpcio-tools, mujoco and numpy."""

import argparse
import importlib
import json
import math
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import grpc
import mujoco
import numpy as np
from grpc_tools import protoc

REPO = Path(__file__).resolve().parents[1]

# task, its MJCF, control steps, physics steps a control step, progress readout
TASKS = [
    ("cartpole", "assets/cartpole.xml", 120, 2, lambda m, d: math.cos(d.qpos[1])),
    ("go1-stand", "assets/go1.xml", 100, 10, lambda m, d: float(d.xpos[m.body("trunk").id][2])),
]


def stubs():
    out = tempfile.mkdtemp()
    proto = REPO / "mpc-agent" / "proto"
    assert protoc.main(["protoc", f"-I{proto}", f"--python_out={out}", f"--grpc_python_out={out}", "agent.proto"]) == 0
    sys.path.insert(0, out)
    return importlib.import_module("agent_pb2"), importlib.import_module("agent_pb2_grpc")


def timed(samples, name, call, request):
    t0 = time.perf_counter()
    reply = call(request)
    samples.setdefault(name, []).append(time.perf_counter() - t0)
    return reply


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("server")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out")
    args = parser.parse_args()
    pb, rpc = stubs()
    with socket.socket(family=socket.AF_INET6) as s:
        s.bind(("", 0))
        port = s.getsockname()[1]
    server = subprocess.Popen([args.server, f"--mjpc_port={port}", f"--mjpc_workers={args.workers}"], stdout=subprocess.PIPE)
    assert server.stdout.readline().decode().startswith("listening on")
    channel = grpc.secure_channel(f"localhost:{port}", grpc.local_channel_credentials(grpc.LocalConnectionType.LOCAL_TCP))
    grpc.channel_ready_future(channel).result(timeout=30)
    stub = rpc.AgentStub(channel)
    lines = []
    try:
        for task, mjcf, steps, frame_skip, progress in TASKS:
            stub.Init(pb.InitRequest(task_id=task))
            model = mujoco.MjModel.from_xml_path(str(REPO / mjcf))
            data = mujoco.MjData(model)
            start = stub.GetState(pb.GetStateRequest()).state
            data.qpos[:], data.qvel[:] = start.qpos, start.qvel
            mujoco.mj_forward(model, data)
            samples = {}
            t0 = time.perf_counter()
            for _ in range(steps):
                state = pb.State(time=data.time, qpos=data.qpos, qvel=data.qvel)
                timed(samples, "SetState", stub.SetState, pb.SetStateRequest(state=state))
                timed(samples, "PlannerStep", stub.PlannerStep, pb.PlannerStepRequest())
                data.ctrl[:] = timed(samples, "GetAction", stub.GetAction, pb.GetActionRequest()).action
                timed(samples, "GetMode", stub.GetMode, pb.GetModeRequest())
                for _ in range(frame_skip):
                    mujoco.mj_step(model, data)
            wall = time.perf_counter() - t0
            line = {
                "task": task,
                "steps": steps,
                "workers": args.workers,
                "plans_per_s": round(steps / wall, 1),
                "ms": {
                    name: {"p50": round(float(np.median(v)) * 1e3, 3), "p99": round(float(np.quantile(v, 0.99)) * 1e3, 3)}
                    for name, v in samples.items()
                },
                "last_progress": round(progress(model, data), 4),
                "client_mujoco": mujoco.__version__,
                "command": f"python tools/agent-bench.py {args.server} --workers {args.workers}",
            }
            print(json.dumps(line), flush=True)
            lines.append(line)
    finally:
        channel.close()
        server.kill()
        server.wait()
    if args.out:
        with open(args.out, "a") as f:
            for line in lines:
                f.write(json.dumps(line) + "\n")


if __name__ == "__main__":
    main()
