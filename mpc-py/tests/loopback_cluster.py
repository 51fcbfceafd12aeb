"""A real two-node Ray cluster on loopback (head on 127.0.0.2, a worker node on 127.0.0.3),
each node with its own ports and a custom resource naming it, stopped by pid.

127.0.0.1 does not work (Ray rewrites it, and `ray.init` then retries forever): every
step here runs under a hard time limit. `ray stop` would kill every Ray process on the
host, so only the processes started here are stopped: the `ray start --block` parents,
their descendants, and anything whose command line names this cluster's temp dir.
"""

import json
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import List, Set

HEAD_IP, WORKER_IP = "127.0.0.2", "127.0.0.3"


def free_port(ip: str) -> int:
    with socket.socket() as s:
        s.bind((ip, 0))
        return s.getsockname()[1]


def free_range(ip: str, size: int) -> int:
    """The first port of `size` consecutive free ports on `ip`."""
    for _ in range(50):
        base = free_port(ip)
        if base + size >= 65535:
            continue
        try:
            socks = []
            for port in range(base, base + size):
                s = socket.socket()
                socks.append(s)
                s.bind((ip, port))
            return base
        except OSError:
            continue
        finally:
            for s in socks:
                s.close()
    raise RuntimeError(f"no {size} consecutive free ports on {ip}")


def node_ports(ip: str) -> List[str]:
    """This node's own ports, as `ray start` flags."""
    workers = free_range(ip, 24)
    ports = {
        "--node-manager-port": free_port(ip),
        "--object-manager-port": free_port(ip),
        "--runtime-env-agent-port": free_port(ip),
        "--dashboard-agent-grpc-port": free_port(ip),
        "--dashboard-agent-listen-port": free_port(ip),
        "--metrics-export-port": free_port(ip),
        "--min-worker-port": workers,
        "--max-worker-port": workers + 23,
    }
    return [f"{flag}={port}" for flag, port in ports.items()]


def children(pid: int) -> Set[int]:
    """Every descendant of `pid` now."""
    parents = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
                parents[int(entry.name)] = int(stat.rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                pass
    found, frontier = set(), {pid}
    while frontier:
        frontier = {p for p, parent in parents.items() if parent in frontier} - found
        found |= frontier
    return found


def naming(text: str) -> Set[int]:
    """Every process whose command line holds `text`, this one excepted."""
    found = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit() and int(entry.name) != os.getpid():
            try:
                if text.encode() in (entry / "cmdline").read_bytes():
                    found.add(int(entry.name))
            except OSError:
                pass
    return found


class LoopbackCluster:
    """`with LoopbackCluster(ray_bin) as cluster:` starts both nodes; leaving stops them."""

    def __init__(self, ray_bin: str, start_timeout: float = 90):
        self.ray_bin, self.start_timeout = ray_bin, start_timeout
        # Short: Ray's socket paths live under it, and a Unix socket path has 107 bytes at most.
        self.temp_dir = tempfile.mkdtemp(prefix="mpcray", dir="/tmp")
        self.port = free_port(HEAD_IP)
        self.address = f"{HEAD_IP}:{self.port}"
        self.starters: List[subprocess.Popen] = []
        # Its own token, for every process of it and every driver (`env`): nothing read
        # from or written to ~/.ray, whatever another Ray on the host left there.
        self.env = dict(os.environ, RAY_AUTH_MODE="token", RAY_AUTH_TOKEN=secrets.token_hex(32))
        self.logs: List[Path] = []
        self.last_probe = ""

    def _start(self, name: str, args: List[str]) -> None:
        log = Path(self.temp_dir) / f"{name}.log"
        self.logs.append(log)
        cmd = [self.ray_bin, "start", "--block", "--disable-usage-stats", "--num-cpus=1", "--num-gpus=0"]
        cmd += ["--object-store-memory=100000000", f"--temp-dir={self.temp_dir}", *args]
        with open(log, "w") as out:
            self.starters.append(
                subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, env=self.env, start_new_session=True)
            )

    def __enter__(self) -> "LoopbackCluster":
        try:
            self._start("head", ["--head", f"--node-ip-address={HEAD_IP}", f"--port={self.port}",
                                 "--include-dashboard=false",
                                 f"--resources={json.dumps({'node_a': 100})}", *node_ports(HEAD_IP)])
            self.wait_for_nodes(1)
            self._start("worker", [f"--address={self.address}", f"--node-ip-address={WORKER_IP}",
                                   f"--resources={json.dumps({'node_b': 100})}", *node_ports(WORKER_IP)])
            self.wait_for_nodes(2)
        except BaseException:
            self.stop()
            raise
        return self

    def wait_for_nodes(self, count: int) -> None:
        """Until `count` nodes are alive, under the start time limit (a driver in a subprocess, so it can be killed)."""
        probe = (
            "import ray, sys; ray.init(address=sys.argv[1], _node_ip_address=sys.argv[2], log_to_driver=False); "
            "print(sum(n['Alive'] for n in ray.nodes()))"
        )
        deadline = time.monotonic() + self.start_timeout
        while time.monotonic() < deadline:
            for starter, log in zip(self.starters, self.logs):
                if starter.poll() is not None:
                    raise RuntimeError(f"`ray start` exited with {starter.returncode}:\n{log.read_text()[-3000:]}")
            try:
                out = subprocess.run([sys.executable, "-c", probe, self.address, HEAD_IP], capture_output=True,
                                     text=True, env=self.env,
                                     timeout=max(1.0, min(30.0, deadline - time.monotonic())))
                self.last_probe = out.stderr[-1500:]
                if out.returncode == 0 and int(out.stdout.split()[-1]) >= count:
                    return
            except (subprocess.TimeoutExpired, ValueError, IndexError):
                pass
            time.sleep(1)
        logs = "\n".join(log.read_text()[-2000:] for log in self.logs) + "\nthe last probe:\n" + self.last_probe
        raise TimeoutError(f"the cluster did not reach {count} nodes in {self.start_timeout} s:\n{logs}")

    def processes(self) -> Set[int]:
        """Every process this cluster started that is still there."""
        found = naming(self.temp_dir)
        for starter in self.starters:
            if starter.poll() is None:
                found.add(starter.pid)
            found |= children(starter.pid)
        return found

    def stop(self, timeout: float = 30) -> None:
        """SIGTERM to every process it started, SIGKILL to what is left after `timeout`."""
        for sig, wait in ((signal.SIGTERM, timeout), (signal.SIGKILL, 10)):
            for pid in self.processes():
                try:
                    os.kill(pid, sig)
                except ProcessLookupError:
                    pass
            deadline = time.monotonic() + wait
            while time.monotonic() < deadline:
                for starter in self.starters:
                    starter.poll()  # reaps them
                if not self.processes():
                    shutil.rmtree(self.temp_dir, ignore_errors=True)
                    return
                time.sleep(0.2)

    def __exit__(self, *exc) -> None:
        self.stop()
