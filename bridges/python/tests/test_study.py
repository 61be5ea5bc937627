"""fprm.study: one row per run, resumable, failures recorded, local processes and Dask."""

import csv
import json
import os

import pytest

import fprm.study
from conftest import OPEN_SCENE


def rows(table):
    with open(table, newline="") as file:
        return list(csv.DictReader(file))


def test_a_grid_times_seeds_gives_one_row_per_run_and_resumes(tmp_path):
    table = str(tmp_path / "study.csv")
    grid = {"goal.translation.0": [0.1, 0.12]}
    first = fprm.study.run([OPEN_SCENE], grid, seeds=[1, 2], table=table, workers=2,
                           paths_dir=str(tmp_path / "paths"), max_time=60)
    assert len(first) == 4
    written = rows(table)
    assert len(written) == 4 and len({row["run"] for row in written}) == 4
    assert {row["goal.translation.0"] for row in written} == {"0.1", "0.12"}
    for row in written:
        assert row["solved"] == "True" and not row["error"]
        assert int(row["nodes"]) > 0 and int(row["equilibria"]) > 0
        assert float(row["certified_clearance"]) > 0 and os.path.exists(row["path"])
    # Resuming: every run is in the table already.
    assert fprm.study.run([OPEN_SCENE], grid, seeds=[1, 2], table=table) == []
    # A new seed adds only its own runs.
    assert len(fprm.study.run([OPEN_SCENE], grid, seeds=[1, 2, 3], table=table,
                              workers=2)) == 2
    assert len(rows(table)) == 6


def test_a_failing_run_is_recorded_and_the_others_kept(tmp_path):
    table = str(tmp_path / "study.csv")
    bad = tmp_path / "bad.json"
    with open(OPEN_SCENE) as file:
        document = json.load(file)
    document["plate"]["thickness"] = -1
    document["obstacles"][0]["mesh"] = os.path.join(os.path.dirname(OPEN_SCENE), "cube.off")
    bad.write_text(json.dumps(document))
    fprm.study.run([OPEN_SCENE, str(bad)], seeds=[1], table=table, workers=2)
    by_scene = {row["scene"]: row for row in rows(table)}
    assert by_scene[OPEN_SCENE]["solved"] == "True"
    assert "ValueError" in by_scene[str(bad)]["error"] and "thickness" in by_scene[str(bad)]["error"]


def test_a_key_path_the_scene_lacks_fails_that_run_with_its_name(tmp_path):
    task = fprm.study.runs([OPEN_SCENE], {"plate.nothing.deeper": [1]})[0]
    row = fprm.study.run_one(task)
    assert not row["solved"] and "plate.nothing" in row["error"]


def test_runs_on_a_dask_local_cluster(tmp_path):
    distributed = pytest.importorskip("distributed")
    table = str(tmp_path / "study.csv")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, host="127.0.0.1",
                                  dashboard_address=None, processes=True) as cluster:
        fprm.study.run([OPEN_SCENE], seeds=[1, 2], table=table, scheduler=cluster.scheduler_address)
    written = rows(table)
    assert len(written) == 2 and all(row["solved"] == "True" for row in written)


def test_the_feasibility_map_is_a_png(tmp_path):
    table = str(tmp_path / "study.csv")
    fprm.study.run([OPEN_SCENE], {"plate.thickness": [0.0005, 0.0004]}, seeds=[1], table=table,
                   workers=2)
    picture = fprm.study.plot(table, "plate.thickness", "seed", str(tmp_path / "map.png"))
    with open(picture, "rb") as file:
        assert file.read(4) == b"\x89PNG"
    with pytest.raises(ValueError, match="no column"):
        fprm.study.plot(table, "plate.width", "seed", str(tmp_path / "other.png"))


def test_the_command_line_runs_and_reports_bad_arguments(tmp_path, capsys):
    table = str(tmp_path / "study.csv")
    assert fprm.study.main(["run", OPEN_SCENE, "--seeds", "1", "--out", table, "--quiet",
                            "--workers", "1"]) == 0
    assert "1 runs (1 solved)" in capsys.readouterr().out
    with pytest.raises(SystemExit):
        fprm.study.main(["run", OPEN_SCENE, "--grid", "nothing"])
    assert fprm.study.main(["run", OPEN_SCENE, "--out", table, "--workers", "0"]) == 2
