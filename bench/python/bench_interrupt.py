#!/usr/bin/env python3
"""How soon Ctrl-C stops catena.trace: SIGINT is sent at several moments of a trace of the default
MARIONET-CRANE slice (extremal search, continuation, verify), and the time from the signal to the
KeyboardInterrupt is measured, against the time of the whole trace run in the same process.

    PYTHONPATH=build/release/python build/venv/bin/python bench/python/bench_interrupt.py
"""
import os
import signal
import threading
import time

import catena


def interrupted_after(delay):
    sent = {}

    def fire():
        sent["t"] = time.perf_counter()
        os.kill(os.getpid(), signal.SIGINT)

    stage = []
    timer = threading.Timer(delay, fire)
    timer.start()
    try:
        catena.trace("marionet-crane", progress=lambda s, m: stage.append(s))
    except KeyboardInterrupt:
        return time.perf_counter() - sent["t"], stage[-1] if stage else "(start)"
    timer.cancel()
    return None, "finished"


t0 = time.perf_counter()
catena.trace("marionet-crane")
whole = time.perf_counter() - t0
print(f"whole trace (certified, verified): {whole:.2f} s")
worst = 0.0
for f in (0.05, 0.15, 0.3, 0.5, 0.7, 0.9):
    latency, stage = interrupted_after(f * whole)
    if latency is None:
        print(f"SIGINT at {f * whole:5.2f} s: the trace had finished")
        continue
    worst = max(worst, latency)
    print(f"SIGINT at {f * whole:5.2f} s (last stage {stage:14s}): stopped {latency * 1000:7.1f} ms later "
          f"({latency / whole:.4f} of the whole trace)")
print(f"worst: {worst * 1000:.1f} ms")
