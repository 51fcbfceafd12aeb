#!/usr/bin/env python3
"""Request latency of `mpc serve` over loopback: starts the server with the given flags,
sends N requests (the cartpole hanging down, time advancing 20 ms a request) from one
client as fast as it is answered, and prints p50 and p99 round-trip times and the plan
age in ticks (0 for the lock-step agents; with --async, how far the planner lags). Usage:
    tools/serve-bench.py MPC_BINARY [N] [-- server flags...]"""
import json, socket, subprocess, sys, time

mpc = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 and sys.argv[2] != "--" else 1000
flags = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
server = subprocess.Popen([mpc, "serve", "--listen", "127.0.0.1:0", *flags], stdout=subprocess.PIPE, text=True)
try:
    port = int(server.stdout.readline().strip().rsplit(":", 1)[1])
    sock = socket.create_connection(("127.0.0.1", port))
    sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    f = sock.makefile("rw")
    rtts, ages = [], []
    for i in range(n):
        line = json.dumps({"time": 0.02 * i, "qpos": [0.0, 3.14159], "qvel": [0.0, 0.0]})
        t0 = time.perf_counter()
        f.write(line + "\n"); f.flush()
        reply = json.loads(f.readline())
        rtts.append(time.perf_counter() - t0)
        assert "action" in reply, reply
        ages.append(round(reply["plan_age_s"] / 0.02))
    rtts.sort()
    p = lambda q: 1e3 * rtts[min(len(rtts) - 1, round(q * (len(rtts) - 1)))]
    ages.sort()
    a = lambda q: ages[min(len(ages) - 1, round(q * (len(ages) - 1)))]
    print(f"{' '.join(flags) or 'defaults'}: {n} requests, p50 {p(0.5):.3f} ms, p99 {p(0.99):.3f} ms,"
          f" plan age p50 {a(0.5)} p99 {a(0.99)} ticks")
finally:
    server.terminate(); server.wait()
