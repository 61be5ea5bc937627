"""Design studies: many scenes x seeds planned, one table row per run (docs/study.md).

A study is a list of scene files, each optionally varied over a parameter grid (dotted key paths
into the scene document, e.g. ``plate.thickness`` or ``goal.translation.0``), times a list of
seeds. Every run plans one scene with one seed and becomes one CSV row: its parameters, whether
it was solved, the wall time, roadmap nodes, equilibria, the certified clearance, the path file
and, for a run that failed, its error. Rows already in the table are skipped, so an interrupted
study resumes where it stopped. Runs go to local processes (all cores by default) or to a Dask
cluster (``scheduler="tcp://HOST:8786"``); scene and mesh files and the paths directory must
then be on a filesystem every worker sees.

    python3 -m fprm.study run meshes/box/scene.json --grid plate.thickness=2e-4,3e-4 \\
        --seeds 1,2 --out study.csv --paths study-paths
    python3 -m fprm.study plot study.csv --x plate.thickness --y seed --out map.png
"""

import argparse
import concurrent.futures
import copy
import csv
import hashlib
import itertools
import json
import os
import sys
import time

#: Columns every table has, after the run's id, scene and parameters.
RESULT_COLUMNS = ["seed", "solved", "status", "seconds", "nodes", "equilibria",
                  "certified_clearance", "path", "error"]


def _set_key(document, key, value):
    """Sets the dotted key path ``key`` (list indices as numbers) of ``document`` to ``value``."""
    parts = key.split(".")
    node = document
    for depth, part in enumerate(parts):
        last = depth == len(parts) - 1
        if isinstance(node, list):
            if not part.isdigit() or int(part) >= len(node):
                raise ValueError(f"parameter {key}: {part} is not an index of a list of "
                                 f"{len(node)}")
            part = int(part)
        elif not isinstance(node, dict):
            raise ValueError(f"parameter {key}: {'.'.join(parts[:depth])} is not an object")
        elif not last and part not in node:
            raise ValueError(f"parameter {key}: the scene has no {'.'.join(parts[:depth + 1])}")
        if last:
            node[part] = value
        else:
            node = node[part]


def _run_id(scene, parameters, seed):
    text = json.dumps([os.path.abspath(scene), parameters, seed], sort_keys=True)
    return hashlib.sha1(text.encode()).hexdigest()[:12]


def runs(scenes, grid=None, seeds=(1,)):
    """Every run of a study: each scene file x each point of ``grid`` (a dict of key path ->
    list of values, varied together as a Cartesian product) x each seed, as dicts with keys
    run, scene, parameters and seed."""
    grid = dict(grid or {})
    keys = sorted(grid)
    points = [dict(zip(keys, values)) for values in itertools.product(*(grid[k] for k in keys))]
    return [{"run": _run_id(scene, point, seed), "scene": scene, "parameters": point,
             "seed": int(seed)}
            for scene in scenes for point in points for seed in seeds]


def _empty_row(task, error=""):
    return {"run": task["run"], "scene": task["scene"], **task["parameters"],
            "seed": task["seed"], "solved": False, "status": "", "seconds": "", "nodes": "",
            "equilibria": "", "certified_clearance": "", "path": "", "error": error}


def run_one(task, max_time=None, paths_dir=None, threads=1):
    """Plans one run and returns its row (a dict of RESULT_COLUMNS and the parameters). Never
    raises for a failing run: the error is the row's ``error``."""
    row = _empty_row(task)
    started = time.perf_counter()
    try:
        import fprm
        with open(task["scene"], encoding="utf-8") as file:
            document = json.load(file)
        for key, value in task["parameters"].items():
            _set_key(document, key, value)
        # Named after the original file, so that its relative mesh paths still resolve.
        scene = fprm.make_scene(document, task["scene"])
        path = fprm.plan(scene, max_time=max_time, seed=task["seed"], threads=threads)
        stats = path.stats
        row.update(solved=path.solved, status=path.status, nodes=stats.get("nodes", ""),
                   equilibria=stats.get("equilibria", ""))
        if path.solved:
            row["certified_clearance"] = stats.get("certified_clearance", "")
            if paths_dir:
                file = os.path.join(paths_dir, task["run"] + ".json")
                fprm.write_path(path, file)
                row["path"] = file
    except Exception as error:  # a failing run is recorded, never lost
        row["error"] = f"{type(error).__name__}: {error}"
    row["seconds"] = round(time.perf_counter() - started, 3)
    return row


def _done_runs(table):
    if not os.path.exists(table):
        return set()
    with open(table, newline="", encoding="utf-8") as file:
        return {row["run"] for row in csv.DictReader(file)}


class _Table:
    """The CSV on disk, appended one row at a time (flushed, so an interrupted study keeps every
    finished row)."""

    def __init__(self, table, columns):
        exists = os.path.exists(table) and os.path.getsize(table) > 0
        if exists:
            with open(table, newline="", encoding="utf-8") as file:
                header = next(csv.reader(file), [])
            if header != columns:
                raise ValueError(f"{table}: its columns {header} are not this study's {columns}")
        self.file = open(table, "a", newline="", encoding="utf-8")
        self.writer = csv.DictWriter(self.file, fieldnames=columns)
        if not exists:
            self.writer.writeheader()

    def add(self, row):
        self.writer.writerow(row)
        self.file.flush()

    def close(self):
        self.file.close()


def _local(tasks, workers, options, add):
    """Runs on local processes; a worker process that dies takes only its own run with it: the
    runs it shared a pool with are retried one per pool until the culprit is known."""
    pending = list(tasks)
    pool_size = workers
    while pending:
        retry = []
        with concurrent.futures.ProcessPoolExecutor(max_workers=pool_size) as pool:
            futures = {pool.submit(run_one, task, **options): task for task in pending}
            for future in concurrent.futures.as_completed(futures):
                try:
                    add(future.result())
                except concurrent.futures.process.BrokenProcessPool:
                    if pool_size == 1:
                        add(_empty_row(futures[future], "the worker process died"))
                    else:
                        retry.append(futures[future])
        pending, pool_size = retry, 1


def _dask(tasks, scheduler, options, add):
    from distributed import Client, as_completed
    with Client(scheduler) as client:
        futures = client.map(run_one, tasks, pure=False, **options)
        by_key = {future.key: task for future, task in zip(futures, tasks)}
        for future in as_completed(futures):
            try:
                add(future.result())
            except Exception as error:  # a worker lost with the run on it
                add(_empty_row(by_key[future.key], f"{type(error).__name__}: {error}"))


def run(scenes, grid=None, seeds=(1,), table="study.csv", paths_dir=None, max_time=None,
        workers=None, scheduler=None, threads=1, progress=None):
    """Runs a study and appends one row per run to ``table`` (CSV), skipping runs already in it.

    scenes: scene files; grid: dict of dotted key path -> values (all combinations); seeds: the
    planner seeds; paths_dir: where each solved run's path file is written (none if None);
    max_time: each run's budget (s; default the scene's); workers: local processes (default all
    cores); scheduler: a Dask scheduler address (tcp://HOST:8786, or a distributed.Client's
    cluster) instead of local processes; threads: planner threads per run; progress(row): called
    for every finished row. Returns the rows run now.
    """
    tasks = runs(scenes, grid, seeds)
    done = _done_runs(table)
    tasks = [task for task in tasks if task["run"] not in done]
    columns = ["run", "scene"] + sorted(dict(grid or {})) + RESULT_COLUMNS
    if paths_dir:
        os.makedirs(paths_dir, exist_ok=True)
    out = _Table(table, columns)
    finished = []

    def add(row):
        out.add(row)
        finished.append(row)
        if progress:
            progress(row)

    options = {"max_time": max_time, "paths_dir": paths_dir, "threads": threads}
    try:
        if scheduler is not None:
            _dask(tasks, scheduler, options, add)
        elif tasks:
            _local(tasks, workers or os.cpu_count() or 1, options, add)
    finally:
        out.close()
    return finished


def read_table(table):
    """The table's rows as dicts of strings (csv.DictReader)."""
    with open(table, newline="", encoding="utf-8") as file:
        return list(csv.DictReader(file))


def plot(table, x, y, out="feasibility.png", title=None):
    """A feasibility map of the table: one cell per (x, y) pair of parameter values, coloured by
    the share of its runs (over seeds and any other parameter) that found a certified path, and
    labelled with solved/runs and the median time. Writes a PNG; returns its path."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = read_table(table)
    if not rows:
        raise ValueError(f"{table}: no rows to plot")
    for column in (x, y):
        if column not in rows[0]:
            raise ValueError(f"{table}: no column {column} (columns: {', '.join(rows[0])})")

    def value(text):
        try:
            return float(text)
        except ValueError:
            return text

    xs = sorted({value(row[x]) for row in rows}, key=lambda v: (isinstance(v, str), v))
    ys = sorted({value(row[y]) for row in rows}, key=lambda v: (isinstance(v, str), v))
    cells = {}
    for row in rows:
        cells.setdefault((value(row[x]), value(row[y])), []).append(row)
    share = [[float("nan")] * len(xs) for _ in ys]
    fig, axes = plt.subplots(figsize=(1.6 + 1.3 * len(xs), 1.2 + 0.9 * len(ys)))
    for j, yv in enumerate(ys):
        for i, xv in enumerate(xs):
            cell = cells.get((xv, yv), [])
            if not cell:
                continue
            solved = sum(row["solved"] == "True" for row in cell)
            share[j][i] = solved / len(cell)
            times = sorted(float(row["seconds"]) for row in cell if row["seconds"])
            median = times[len(times) // 2] if times else float("nan")
            errors = sum(bool(row["error"]) for row in cell)
            label = f"{solved}/{len(cell)}\n{median:.1f} s" + (f"\n{errors} err" if errors else "")
            axes.text(i, j, label, ha="center", va="center", fontsize=9)
    image = axes.imshow(share, cmap="RdYlGn", vmin=0.0, vmax=1.0, origin="lower", aspect="auto")
    axes.set_xticks(range(len(xs)), [f"{v:g}" if isinstance(v, float) else v for v in xs])
    axes.set_yticks(range(len(ys)), [f"{v:g}" if isinstance(v, float) else v for v in ys])
    axes.set_xlabel(x)
    axes.set_ylabel(y)
    axes.set_title(title or "share of runs with a certified path (solved/runs, median time)")
    fig.colorbar(image, ax=axes, label="solved share")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def _grid_argument(text):
    key, sep, values = text.partition("=")
    if not sep or not key or not values:
        raise argparse.ArgumentTypeError(f"--grid {text!r}: must be KEY=V1,V2,...")
    try:
        return key, [json.loads(v) for v in values.split(",")]
    except json.JSONDecodeError:
        raise argparse.ArgumentTypeError(f"--grid {text!r}: values must be JSON numbers or "
                                         "strings in double quotes") from None


def _seeds_argument(text):
    try:
        seeds = [int(v) for v in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"--seeds {text!r}: must be whole numbers") from None
    if any(s < 0 for s in seeds):
        raise argparse.ArgumentTypeError(f"--seeds {text!r}: seeds are 0 or more")
    return seeds


def main(argv=None):
    parser = argparse.ArgumentParser(prog="fprm study", description=__doc__.split("\n\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    run_parser = commands.add_parser("run", help="run a study (resumes an existing table)")
    run_parser.add_argument("scenes", nargs="+", help="scene files (fprm-scene JSON)")
    run_parser.add_argument("--grid", action="append", type=_grid_argument, default=[],
                            metavar="KEY=V1,V2,...",
                            help="vary a key path of the scene, e.g. plate.thickness=2e-4,3e-4 "
                                 "(repeat for a grid)")
    run_parser.add_argument("--seeds", type=_seeds_argument, default=[1], help="e.g. 1,2,3")
    run_parser.add_argument("--out", default="study.csv", help="the table (CSV)")
    run_parser.add_argument("--paths", help="directory for the solved runs' path files")
    run_parser.add_argument("--max-time", type=float, help="each run's budget, s")
    run_parser.add_argument("--workers", type=int, help="local processes (default: all cores)")
    run_parser.add_argument("--threads", type=int, default=1, help="planner threads per run")
    run_parser.add_argument("--scheduler", help="Dask scheduler, e.g. tcp://HOST:8786")
    run_parser.add_argument("--quiet", action="store_true", help="no line per finished run")
    plot_parser = commands.add_parser("plot", help="draw a feasibility map of a table")
    plot_parser.add_argument("table")
    plot_parser.add_argument("--x", required=True, help="column along x")
    plot_parser.add_argument("--y", required=True, help="column along y")
    plot_parser.add_argument("--out", default="feasibility.png")
    args = parser.parse_args(argv)

    try:
        if args.command == "plot":
            print(f"wrote {plot(args.table, args.x, args.y, args.out)}")
            return 0
        if args.workers is not None and args.workers < 1:
            raise ValueError("--workers must be at least 1")

        def report(row):
            if not args.quiet:
                verdict = "error: " + row["error"] if row["error"] else (
                    "solved" if row["solved"] else "not solved")
                print(f"{row['run']} seed {row['seed']}: {verdict} ({row['seconds']} s)",
                      flush=True)

        started = time.perf_counter()
        rows = run(args.scenes, dict(args.grid), args.seeds, args.out, args.paths, args.max_time,
                   args.workers, args.scheduler, args.threads, report)
        minutes = (time.perf_counter() - started) / 60
        solved = sum(bool(row["solved"]) for row in rows)
        rate = f", {len(rows) / minutes:.1f} runs/min" if rows and minutes > 0 else ""
        print(f"fprm study: {len(rows)} runs ({solved} solved) added to {args.out}{rate}")
        return 0
    except (ValueError, OSError) as error:
        print(f"fprm study: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
