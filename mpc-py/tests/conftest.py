"""What the tests share: the CLI binary `mpc` (built on the same libmujoco as the
package) and the repository's files."""

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

import mpc_py

REPO = Path(__file__).resolve().parents[2]

# Keys of the CLI's JSON that are not results: the wall clock, and the thread count
# (which gives the same bits whatever it is).
NOT_RESULTS = {"wall_s", "threads"}


def mpc_binary() -> str:
    """The `mpc` the tests compare against: MPC_BIN, else `mpc` on PATH."""
    path = os.environ.get("MPC_BIN") or shutil.which("mpc")
    if not path:
        pytest.fail("no `mpc` binary: set MPC_BIN to the CLI built on the same libmujoco (target/release/mpc)")
    return path


def run_cli(*args: str, timeout: float = 300) -> str:
    """`mpc ARGS --no-rrd`'s standard output; a non-zero exit fails the test with its stderr."""
    out = subprocess.run(
        [mpc_binary(), *args, "--no-rrd"], capture_output=True, text=True, timeout=timeout, cwd=REPO
    )
    assert out.returncode == 0, out.stderr
    return out.stdout


def cli_json(*args: str):
    """`mpc --json ARGS` parsed: one object, or a list of them for `mpc sweep --json`."""
    lines = [json.loads(line) for line in run_cli(*args, "--json").splitlines() if line.strip()]
    return lines[0] if len(lines) == 1 and args[:1] != ("sweep",) else lines


def results(report: dict) -> dict:
    """A report without the keys that are not results."""
    return {k: v for k, v in report.items() if k not in NOT_RESULTS and k != "trajectory"}


@pytest.fixture(scope="session", autouse=True)
def same_mujoco():
    """The CLI and the package run on one MuJoCo release, or no comparison means anything."""
    version = cli_json("--steps", "1", "--samples", "2")["mujoco"]
    assert version == mpc_py.MUJOCO_VERSION, f"mpc runs MuJoCo {version}, mpc_py {mpc_py.MUJOCO_VERSION}"
