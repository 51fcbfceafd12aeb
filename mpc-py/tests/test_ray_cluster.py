"""A small grid on a real two-node Ray cluster on loopback, cells pinned alternately to
both nodes: the results are the CLI's sweep of the same grid, bit for bit, and no
process of the cluster is left behind."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import cli_json, results
from loopback_cluster import HEAD_IP, WORKER_IP, LoopbackCluster

pytestmark = pytest.mark.ray

if os.environ.get("MPC_PY_REQUIRE_RAY") != "1":
    pytest.importorskip("ray")

HERE = Path(__file__).parent


def test_a_grid_on_two_nodes_is_the_clis_sweep():
    ray_bin = shutil.which("ray", path=os.path.dirname(sys.executable)) or shutil.which("ray")
    assert ray_bin, "no `ray` command next to this Python"
    methods, seeds, steps, samples = "cem,mppi", "0,1,2", "30", "24"
    cluster = LoopbackCluster(ray_bin)
    with cluster:
        driver = [sys.executable, str(HERE / "ray_grid_driver.py"), cluster.address, HEAD_IP, steps, samples,
                  methods, seeds]
        out = subprocess.run(driver, capture_output=True, text=True, env=cluster.env, timeout=300)
        assert out.returncode == 0, out.stderr[-3000:]
        assert cluster.processes(), "the cluster runs while the grid does"
    left = cluster.processes()
    assert not left, f"processes left behind: {sorted(left)}"
    ours = [json.loads(line) for line in out.stdout.splitlines() if line.startswith("{")]
    assert [r["node_ip"] for r in ours] == [HEAD_IP, WORKER_IP] * 3, "cells alternate between the two nodes"
    theirs = cli_json("sweep", "--methods", methods, "--seeds", seeds, "--steps", steps, "--samples", samples)
    assert [(r["method"], r["seed"]) for r in ours] == [(r["method"], r["seed"]) for r in theirs]
    assert [results({k: v for k, v in r.items() if k != "node_ip"}) for r in ours] == [results(r) for r in theirs]
