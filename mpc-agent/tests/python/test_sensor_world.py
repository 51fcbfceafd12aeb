"""The world in another process, sending only sensor readings (the example
mpc-agent/examples/sensor_world.py): the cartpole swings up in real time through the
server's state estimator and agent, and a world killed mid-episode leaves the server
serving the next one. Needs MPC_AGENT_SERVER_BIN; `.ci/run` runs it."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[3]
EXAMPLE = REPO / "mpc-agent" / "examples" / "sensor_world.py"
sys.path.insert(0, str(EXAMPLE.parent))

import sensor_world  # noqa: E402


@pytest.fixture()
def server():
    binary = os.environ.get("MPC_AGENT_SERVER_BIN")
    if not binary:
        pytest.fail("set MPC_AGENT_SERVER_BIN to the built mpc-agent-server (target/release/mpc-agent-server)")
    process, address = sensor_world.start_server(binary)
    yield address
    process.kill()
    process.wait()


def play(address, seconds=2.4, seed=0):
    model = REPO / "assets" / "cartpole-sensors.xml"
    return sensor_world.run(address, "cartpole", model, seconds, seed, sensor_noise=1.0, frame_skip=2)


def test_the_cartpole_swings_up_in_real_time_from_its_sensors_alone(server):
    line = play(server)
    assert line["success"], line
    assert line["plans_per_s"] > 0 and line["ticks"] == 120, line


def test_a_world_killed_mid_episode_leaves_the_server_serving_the_next(server):
    world = subprocess.Popen(
        [sys.executable, str(EXAMPLE), "--connect", server, "--seconds", "30"], stdout=subprocess.PIPE, cwd=REPO
    )
    time.sleep(3.0)  # initialised and some seconds into its episode
    assert world.poll() is None, "the world was still running"
    world.send_signal(signal.SIGKILL)
    world.wait()
    line = play(server, seed=1)
    assert line["success"], json.dumps(line)
