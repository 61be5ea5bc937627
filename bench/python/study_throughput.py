#!/usr/bin/env python3
"""Study throughput (runs per minute) with the local runner and with a Dask LocalCluster.

The same study (one scene x a grid of goal offsets x seeds) is run into a fresh table with the
local runner on --workers processes, then on a LocalCluster of --workers single-threaded worker
processes on 127.0.0.1. Prints CSV rows: runner, workers, runs, solved, wall seconds, runs/min.

    PYTHONPATH=build/python python3 bench/python/study_throughput.py SCENE [--workers 2] [--seeds 6]
"""

import argparse
import os
import tempfile
import time

import fprm.study

def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scene")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--seeds", type=int, default=6, help="seeds per grid point")
    parser.add_argument("--max-time", type=float, default=60.0)
    args = parser.parse_args()

    grid = {"goal.translation.0": [0.1, 0.12]}
    seeds = list(range(1, args.seeds + 1))
    print("runner,workers,runs,solved,wall_seconds,runs_per_minute")

    def measure(runner, **where):
        with tempfile.TemporaryDirectory() as scratch:
            started = time.perf_counter()
            rows = fprm.study.run([args.scene], grid, seeds, os.path.join(scratch, "study.csv"),
                                  max_time=args.max_time, **where)
            wall = time.perf_counter() - started
        solved = sum(bool(row["solved"]) for row in rows)
        print(f"{runner},{args.workers},{len(rows)},{solved},{wall:.2f},{60 * len(rows) / wall:.1f}",
              flush=True)


    measure("local", workers=args.workers)
    from distributed import LocalCluster  # only the second runner needs Dask

    with LocalCluster(n_workers=args.workers, threads_per_worker=1, host="127.0.0.1",
                      dashboard_address=None, processes=True) as cluster:
        measure("dask", scheduler=cluster.scheduler_address)


# Dask starts its worker processes by importing this file again: the study runs only here.
if __name__ == "__main__":
    main()
