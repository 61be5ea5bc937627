#!/usr/bin/python3
"""A picture of an `fprm bench` comparison without Planner Arena.

    bench/scenes/plot_benchmark.py BENCH.db OUT.png

BENCH.db is what `ompl_benchmark_statistics FILE.log ... -d BENCH.db` made of fprm bench logs.
One row of two panels per experiment (scene): on the left, the share of runs solved (with a path
that `fprm validate` accepts) within t seconds, against t; on the right, every run's time per
planner (solved runs as dots, unsolved ones as crosses at the time they gave up) with the median
of the solved runs as a bar. Prints the same as a Markdown table on stdout: per scene and planner,
runs solved with a valid path out of runs, and their median time.
"""

import sqlite3
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# Both time axes are logarithmic from here (s): runs of fprm on easy scenes take tens of ms.
SHORTEST = 0.01


def median(values):
    values = sorted(values)
    n = len(values)
    return values[n // 2] if n % 2 else 0.5 * (values[n // 2 - 1] + values[n // 2])


def main(db_file, png_file):
    db = sqlite3.connect(db_file)
    experiments = db.execute("SELECT id, name, timelimit FROM experiments ORDER BY id").fetchall()
    planners = [row[0] for row in db.execute(
        "SELECT DISTINCT plannerConfigs.name FROM plannerConfigs ORDER BY plannerConfigs.id")]
    colors = {name: plt.cm.tab10(i % 10) for i, name in enumerate(planners)}
    fig, axes = plt.subplots(len(experiments), 2, figsize=(12, 3.2 * len(experiments)),
                             squeeze=False)
    print("| scene | " + " | ".join(planners) + " |")
    print("| --- |" + " --- |" * len(planners))
    for row, (experiment, name, limit) in enumerate(experiments):
        success, times = axes[row]
        cells = []
        for column, planner in enumerate(planners):
            runs = db.execute(
                "SELECT runs.time, runs.solved, runs.correct_solution FROM runs JOIN plannerConfigs "
                "ON runs.plannerid = plannerConfigs.id WHERE runs.experimentid = ? AND "
                "plannerConfigs.name = ?", (experiment, planner)).fetchall()
            if not runs:
                cells.append("")
                continue
            good = sorted(max(t, SHORTEST) for t, solved, correct in runs
                          if solved == 1 and correct == 1)
            xs, ys = [SHORTEST], [0.0]
            for k, t in enumerate(good, 1):
                xs += [t, t]
                ys += [ys[-1], k / len(runs)]
            xs.append(limit)
            ys.append(ys[-1])
            success.plot(xs, ys, color=colors[planner], label=planner)
            failed = [max(t, SHORTEST) for t, solved, correct in runs
                      if not (solved == 1 and correct == 1)]
            times.scatter([column] * len(good), good, color=colors[planner], s=14)
            times.scatter([column] * len(failed), failed, color=colors[planner], marker="x", s=14)
            cells.append(f"{len(good)}/{len(runs)}" +
                         (f", {median(good):.2g} s" if good else ""))
            if good:
                times.hlines(median(good), column - 0.3, column + 0.3, color=colors[planner])
        print(f"| {name} | " + " | ".join(cells) + " |")
        success.set_title(f"{name}: share solved within t")
        success.set_xlabel("t (s)")
        success.set_ylim(-0.02, 1.02)
        success.set_xscale("log")
        success.set_xlim(SHORTEST, 2.0 * limit)
        success.legend(fontsize=7, loc="lower right")
        times.set_title(f"{name}: time per run (x: not solved)")
        times.set_xticks(range(len(planners)))
        times.set_xticklabels([p.replace("ompl:", "") for p in planners], rotation=30,
                              fontsize=7)
        times.set_yscale("log")
        times.set_ylim(SHORTEST, 4.0 * limit)
        times.set_ylabel("s")
    fig.tight_layout()
    fig.savefig(png_file, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
