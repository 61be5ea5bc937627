#!/usr/bin/env python3
"""Which plates go into the box, and how deep? A design study on the bundled box scene.

Plate thickness (0.2, 0.3, 0.5 mm) x how far the goal lies beyond the bundled one, away from the
slot wall (0, 2, 4 cm), one seed each, 25 s budget per run: nine runs, a few minutes on two
cores. Writes box-study/study.csv (one row per run, resumable), the solved runs' path files, and
box-study/feasibility.png, the map of which combinations found a certified path.

    PYTHONPATH=build/python python3 examples/box_study.py [--out DIR] [--scheduler tcp://HOST:8786]
"""

import argparse
import os

import fprm.study

HERE = os.path.dirname(os.path.abspath(__file__))
BOX = os.path.join(HERE, "..", "meshes", "box", "scene.json")
BUNDLED_GOAL_X = 0.039  # m, goal.translation[0] of meshes/box/scene.json


def report(row):
    verdict = "solved" if row["solved"] else "not solved"
    print(row["plate.thickness"], row["goal.translation.0"], verdict, row["error"],
          f"{row['seconds']} s", flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="box-study", help="output directory")
    parser.add_argument("--scheduler", help="Dask scheduler address instead of local processes")
    parser.add_argument("--max-time", type=float, default=25.0, help="budget per run, s")
    args = parser.parse_args()

    os.makedirs(args.out, exist_ok=True)
    table = os.path.join(args.out, "study.csv")
    grid = {
        "plate.thickness": [0.0002, 0.0003, 0.0005],
        "goal.translation.0": [round(BUNDLED_GOAL_X + d, 6) for d in (0.0, 0.02, 0.04)],
    }
    rows = fprm.study.run([BOX], grid, seeds=[1], table=table,
                          paths_dir=os.path.join(args.out, "paths"), max_time=args.max_time,
                          scheduler=args.scheduler, progress=report)
    picture = fprm.study.plot(table, "plate.thickness", "goal.translation.0",
                              os.path.join(args.out, "feasibility.png"),
                              title="box: certified path found (solved/runs, median time)")
    print(f"{len(rows)} new runs in {table}; map {picture}")


# Dask and the local runner may start worker processes by importing this file again: the study
# runs only here.
if __name__ == "__main__":
    main()
