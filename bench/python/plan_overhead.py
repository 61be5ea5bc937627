#!/usr/bin/env python3
"""fprm.plan from Python against the fprm plan command on the same scenes and seeds.

Prints CSV rows: scene, way (command or python), run, wall seconds (the whole call: process
start, reading, planning, smoothing, certifying and writing the path for the command; the call
of fprm.plan plus write_path for Python, the interpreter already running), planner seconds
(stats.seconds), nodes; then one median row per scene and way.

    PYTHONPATH=build/python python3 bench/python/plan_overhead.py build/apps/fprm SCENE... [--runs 3]
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import fprm

parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("fprm", help="the fprm executable")
parser.add_argument("scenes", nargs="+")
parser.add_argument("--runs", type=int, default=3)
parser.add_argument("--seed", type=int, default=1)
parser.add_argument("--threads", type=int, default=0, help="planner threads (0: all cores)")
args = parser.parse_args()

print("scene,way,run,wall_seconds,planner_seconds,nodes")
with tempfile.TemporaryDirectory() as scratch:
    path_file = os.path.join(scratch, "path.json")
    for scene_file in args.scenes:
        walls = {"command": [], "python": []}
        for run in range(args.runs):
            started = time.perf_counter()
            done = subprocess.run([args.fprm, "plan", scene_file, "--out", path_file, "--quiet",
                                   "--json-stats", "--seed", str(args.seed), "--threads",
                                   str(args.threads)], capture_output=True, text=True, check=True)
            wall = time.perf_counter() - started
            stats = json.loads(done.stdout)
            walls["command"].append(wall)
            print(f"{scene_file},command,{run},{wall:.3f},{stats['seconds']:.3f},{stats['nodes']}")

            started = time.perf_counter()
            path = fprm.plan(fprm.read_scene(scene_file), seed=args.seed, threads=args.threads)
            fprm.write_path(path, path_file)
            wall = time.perf_counter() - started
            walls["python"].append(wall)
            print(f"{scene_file},python,{run},{wall:.3f},{path.stats['seconds']:.3f},"
                  f"{path.stats['nodes']}")
            sys.stdout.flush()
        for way, values in walls.items():
            print(f"{scene_file},{way},median,{statistics.median(values):.3f},,")
