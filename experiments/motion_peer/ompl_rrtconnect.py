#!/usr/bin/env python3
"""Plan fhrc's single-arm MotionPlan queries with OMPL's RRTConnect and compare with ours.

Reads the JSON that `fhrc experiment motion-peer --export FILE` writes (the queries and the
settings), plans every query with OMPL's RRTConnect (PyPI `ompl`) in the left arm's joint space,
with a state validity checker that calls fhrc_core's own collision checker through the C shim in
ffi/ (libfhrc_peer_ffi.so), and with ours (fhrc_core's rrt_connect through the same shim, timed in
Rust), interleaved query by query, and prints one table: success rates, median times, the median
per-query time ratio OMPL / ours, and validity checks per query.

Fairness: the same queries, joint limits, extension step (OMPL's range = our step_size), time
budget and collision checker. Differences, measured and printed: (1) OMPL calls a Python function
for every state (the ompl package's only way to take a checker written outside C++), which costs
a fixed overhead per call; the script measures it with a no-op through the same path and also
reports OMPL's time with that overhead subtracted; (2) OMPL checks edges at an L2 step of
`resolution` (its DiscreteMotionValidator), ours at an L-infinity step of `resolution` per joint,
so OMPL checks somewhat more states per edge; the validity-check counts show it.

Usage: ompl_rrtconnect.py QUERIES.json LIBFHRC_PEER_FFI.so [--json]
"""

import argparse
import ctypes
import importlib.metadata
import json
import os
import random
import statistics
import sys
import time

from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou


def load_checker(path):
    lib = ctypes.CDLL(path)
    lib.fhrc_peer_init.restype = ctypes.c_int
    lib.fhrc_peer_dof.restype = ctypes.c_int
    for name in ("fhrc_peer_is_valid", "fhrc_peer_noop"):
        fn = getattr(lib, name)
        fn.argtypes = [ctypes.POINTER(ctypes.c_double)]
        fn.restype = ctypes.c_bool
    d = ctypes.POINTER(ctypes.c_double)
    lib.fhrc_peer_plan_ours.argtypes = [d, d, d, ctypes.c_uint64, d]
    lib.fhrc_peer_plan_ours.restype = ctypes.c_bool
    if lib.fhrc_peer_init() != 0:
        sys.exit("the fhrc scene did not load")
    return lib


class Checker:
    """OMPL's state validity callback over a C function of the shim, counting its calls."""

    def __init__(self, fn, dof):
        self.fn = fn
        self.dof = dof
        self.buf = (ctypes.c_double * dof)()
        self.calls = 0

    def __call__(self, state):
        self.calls += 1
        buf = self.buf
        for i in range(self.dof):
            buf[i] = state[i]
        return self.fn(buf)


def setup(export, dof, checker):
    space = ob.RealVectorStateSpace(dof)
    bounds = ob.RealVectorBounds(dof)
    for i in range(dof):
        bounds.setLow(i, export["lower"][i])
        bounds.setHigh(i, export["upper"][i])
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(checker)
    rrt = export["settings"]["rrt"]
    # DiscreteMotionValidator: edges checked every resolution (L2) in joint space.
    si.setStateValidityCheckingResolution(rrt["resolution"] / space.getMaximumExtent())
    si.setup()
    return space, si


def plan(space, si, query, rrt):
    dof = len(query["start"])
    start, goal = space.allocState(), space.allocState()
    for i in range(dof):
        start[i] = query["start"][i]
        goal[i] = query["goal"][i]
    pdef = ob.ProblemDefinition(si)
    pdef.setStartAndGoalStates(start, goal)
    planner = og.RRTConnect(si)
    planner.setRange(rrt["step_size"])
    planner.setProblemDefinition(pdef)
    planner.setup()
    started = time.perf_counter()
    planner.solve(rrt["time_budget"])
    elapsed = time.perf_counter() - started
    return pdef.hasExactSolution(), elapsed


def plan_ours(lib, query, settings, seed):
    """Ours on `query` through the shim (timed inside Rust)."""
    start = (ctypes.c_double * len(query["start"]))(*query["start"])
    goal = (ctypes.c_double * len(query["goal"]))(*query["goal"])
    out = (ctypes.c_double * 3)()
    ok = lib.fhrc_peer_plan_ours(start, goal, settings, ctypes.c_uint64(seed), out)
    return {"success": bool(ok), "time": out[0], "checks": int(out[1])}


def per_call_cost(fn, dof, lower, upper, n=20000):
    """Mean seconds per call of the Python callback over `fn`, on random states."""
    checker = Checker(fn, dof)
    rng = random.Random(0)
    states = [[rng.uniform(lower[i], upper[i]) for i in range(dof)] for _ in range(200)]
    started = time.perf_counter()
    for k in range(n):
        checker(states[k % len(states)])
    return (time.perf_counter() - started) / n


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("queries", help="JSON from `fhrc experiment motion-peer --export`")
    parser.add_argument("library", help="libfhrc_peer_ffi.so (experiments/motion_peer/ffi)")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    args = parser.parse_args()
    with open(args.queries) as f:
        export = json.load(f)
    lib = load_checker(args.library)
    dof = lib.fhrc_peer_dof()
    ou.setLogLevel(ou.LogLevel.LOG_WARN)
    ou.RNG.setSeed(export["settings"]["seed"] + 2)
    rrt = export["settings"]["rrt"]

    settings = (ctypes.c_double * 4)(
        rrt["step_size"], rrt["resolution"], rrt["time_budget"], float(rrt["max_iterations"])
    )
    results, ours = [], []
    for i, query in enumerate(export["queries"]):
        # Interleaved, alternating which planner goes first, so that both see the same machine.
        order = ("ours", "ompl") if i % 2 == 0 else ("ompl", "ours")
        for which in order:
            if which == "ours":
                ours.append(plan_ours(lib, query, settings, export["settings"]["seed"] + 1 + i))
                continue
            checker = Checker(lib.fhrc_peer_is_valid, dof)
            space, si = setup(export, dof, checker)
            ok, elapsed = plan(space, si, query, rrt)
            results.append({"success": bool(ok), "time": elapsed, "checks": checker.calls})

    overhead = per_call_cost(lib.fhrc_peer_noop, dof, export["lower"], export["upper"])
    full = per_call_cost(lib.fhrc_peer_is_valid, dof, export["lower"], export["upper"])
    n = len(results)
    ratios, ratios_corrected = [], []
    for o, r in zip(ours, results):
        if o["success"] and r["success"] and o["time"] > 0:
            ratios.append(r["time"] / o["time"])
            corrected = max(r["time"] - r["checks"] * overhead, 0.0)
            ratios_corrected.append(corrected / o["time"])

    def med(values):
        return statistics.median(values) if values else float("nan")

    summary = {
        "queries": n,
        "time_budget": rrt["time_budget"],
        "ompl_success": sum(r["success"] for r in results),
        "ours_success": sum(o["success"] for o in ours),
        "ompl_median_time": med([r["time"] for r in results]),
        "ours_median_time": med([o["time"] for o in ours]),
        "ompl_median_checks": med([r["checks"] for r in results]),
        "ours_median_checks": med([o["checks"] for o in ours]),
        "median_ratio": med(ratios),
        "median_ratio_without_python_overhead": med(ratios_corrected),
        "python_callback_overhead_s": overhead,
        "validity_call_from_python_s": full,
        "ratio_queries": len(ratios),
        "in_process_check_s": export.get("check_time"),
        "ompl": results,
        "ours": ours,
    }
    if args.json:
        print(json.dumps(summary, indent=2))
        return
    print(f"MotionPlan peer comparison: {n} single-arm queries (Baxter left arm, table, board), "
          f"budget {rrt['time_budget']} s, range {rrt['step_size']} rad, resolution {rrt['resolution']} rad")
    print("| planner | solved | median time (s) | median validity checks |")
    print("|---|---:|---:|---:|")
    version = importlib.metadata.version("ompl")
    print(f"| OMPL RRTConnect (ompl {version}, Python checker) | "
          f"{summary['ompl_success']}/{n} | {summary['ompl_median_time']:.4f} | {summary['ompl_median_checks']:.0f} |")
    print(f"| fhrc_core rrt_connect | {summary['ours_success']}/{n} | "
          f"{summary['ours_median_time']:.4f} | {summary['ours_median_checks']:.0f} |")
    print(f"median time ratio OMPL/ours over the {len(ratios)} queries both solved: "
          f"{summary['median_ratio']:.2f} (raw), "
          f"{summary['median_ratio_without_python_overhead']:.2f} with OMPL's Python callback overhead "
          f"({overhead * 1e6:.2f} us of {full * 1e6:.2f} us per validity call) subtracted")
    sys.stdout.flush()


if __name__ == "__main__":
    main()
    sys.stdout.flush()
    # nanobind reports OMPL's module-level objects as leaked at interpreter exit; skip that noise.
    os._exit(0)
