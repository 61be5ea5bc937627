"""Scenes, check, plan, path files, validate, sweep and render through the bindings: the cases
of the command tests on the open test scene."""

import _thread
import json
import threading

import numpy as np
import pytest

import fprm
from conftest import OPEN_SCENE


def test_read_scene_gives_its_values(scene):
    assert scene.path == OPEN_SCENE and scene.plate.length == 0.5
    assert scene.start["grasp"] == (0.5, 0.0, 0.0) and scene.planner["seed"] == 3
    low, high = scene.workspace
    np.testing.assert_array_equal(low, [-1, -1, -1])
    vertices, faces = scene.obstacle_mesh()
    assert vertices.shape == (8, 3) and faces.shape == (12, 3)


def test_make_scene_is_checked_like_a_file_and_resolves_meshes_beside_its_path():
    with open(OPEN_SCENE) as file:
        document = json.load(file)
    scene = fprm.make_scene(document, OPEN_SCENE)
    assert scene.obstacles[0].endswith("cube.off")
    document["clearance"] = -1
    with pytest.raises(ValueError, match="clearance"):
        fprm.make_scene(document, OPEN_SCENE)
    with pytest.raises(ValueError, match="cube.off"):
        fprm.make_scene(dict(document, clearance=0), "elsewhere/scene.json")


def test_check_gives_a_truthy_report_for_the_start_and_a_falsy_one_in_the_cube(scene):
    start = (scene.start["grasp"], scene.start["translation"], scene.start["rotation"])
    report = fprm.check(scene, start)
    assert report and report.valid and report.clearance > 0 and report.in_workspace
    vertices = scene.obstacle_mesh()[0]
    centre = (vertices.min(axis=0) + vertices.max(axis=0)) / 2
    inside = fprm.check(scene, fprm.Configuration(scene.start["grasp"],
                                                   centre - [0.25, 0, 0]))
    assert not inside and inside.in_collision


def test_plan_returns_a_path_that_validates(scene, planned):
    assert planned and planned.solved and planned.status == "solved"
    assert len(planned) == len(planned.waypoints) >= 2
    np.testing.assert_allclose(planned.grasps[0], scene.start["grasp"])
    np.testing.assert_allclose(planned.translations[-1], scene.goal["translation"], atol=1e-12)
    assert planned.stats["certified_clearance"] > 0 and planned.stats["seed"] == 3
    report = fprm.validate(scene, planned)
    assert report and not report.problems
    assert report.certified_clearance == pytest.approx(planned.stats["certified_clearance"],
                                                       rel=0.5)


def test_validate_gives_one_report_whatever_the_threads(scene, planned):
    every_core = fprm.validate(scene, planned)
    one = fprm.validate(scene, planned, threads=1)
    assert one and one.certified_clearance == every_core.certified_clearance
    assert one.largest_step == every_core.largest_step
    with pytest.raises(ValueError, match="threads"):
        fprm.validate(scene, planned, threads=-1)


def test_a_path_survives_its_file(planned, tmp_path):
    file = str(tmp_path / "path.json")
    fprm.write_path(planned, file)
    read = fprm.read_path(file)
    assert len(read) == len(planned)
    np.testing.assert_array_equal(read.waypoints[-1].control_points,
                                  planned.waypoints[-1].control_points)
    assert read.stats["nodes"] == planned.stats["nodes"]


def test_a_broken_path_file_is_a_value_error_naming_it(tmp_path):
    file = tmp_path / "broken.json"
    file.write_text('{"format": "fprm-path", "version": 1}')
    with pytest.raises(ValueError, match="broken.json"):
        fprm.read_path(str(file))


@pytest.fixture(scope="module")
def turned():
    """The open scene with a goal turned 1.5 rad: planned in one basic step."""
    with open(OPEN_SCENE) as file:
        document = json.load(file)
    document["goal"]["translation"] = [0.1, 0.2, 0.05]
    document["goal"]["rotation"] = [0, 0, 1.5]
    return fprm.make_scene(document, OPEN_SCENE)


def test_plan_reports_progress(turned):
    seen = []
    assert fprm.plan(turned, seed=4, max_time=60, progress=seen.append)
    assert seen and seen[-1]["nodes"] > 0 and seen[-1]["equilibria"] > 0


def test_an_exception_in_the_progress_callback_stops_the_planner_and_is_raised(turned):
    class Stop(Exception):
        pass

    def stop(stats):
        raise Stop(stats["nodes"])

    with pytest.raises(Stop):
        fprm.plan(turned, seed=4, max_time=60, progress=stop)


def test_ctrl_c_stops_the_planner_with_keyboard_interrupt_and_keeps_the_roadmap(tmp_path):
    # The turned goal at a resolution of L/1000: some 9 s of planning (measured), so the
    # interrupt after 0.2 s always finds the planner running.
    with open(OPEN_SCENE) as file:
        document = json.load(file)
    document["goal"]["translation"] = [0.1, 0.2, 0.05]
    document["goal"]["rotation"] = [0, 0, 1.5]
    document["planner"]["resolution"] = 0.0005
    slow = fprm.make_scene(document, OPEN_SCENE)
    roadmap = tmp_path / "roadmap.json"
    timer = threading.Timer(0.2, _thread.interrupt_main)
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        fprm.plan(slow, seed=4, max_time=60, roadmap=str(roadmap))
    timer.join()
    assert roadmap.stat().st_size > 0


def test_plan_runs_beside_python_threads(scene):
    # The GIL is released while planning: a Python thread keeps running meanwhile.
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(1)
            stop.wait(0.001)

    thread = threading.Thread(target=tick)
    thread.start()
    path = fprm.plan(scene, seed=6, max_time=60, smooth=False)
    stop.set()
    thread.join()
    assert path and len(ticks) > 1


def test_plan_refuses_bad_budgets(scene):
    with pytest.raises(ValueError, match="max_time"):
        fprm.plan(scene, max_time=-1)
    with pytest.raises(ValueError, match="threads"):
        fprm.plan(scene, threads=5000)


def test_sweep_is_a_closed_mesh_around_the_path(scene, planned, tmp_path):
    # Grown by 2 cm: a coarser wrap, seconds instead of a minute (docs/sweep.md).
    swept = fprm.sweep(scene, planned, offset=0.02)
    assert swept.vertices.shape[1] == 3 and swept.faces.shape[1] == 3
    assert swept.margin >= swept.required_margin and swept.volume > 0
    # Every edge of a closed mesh has two faces.
    faces = swept.faces
    edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    assert (counts == 2).all()
    fprm.write_mesh(str(tmp_path / "swept.off"), swept.vertices, swept.faces)
    assert (tmp_path / "swept.off").stat().st_size > 0
    with pytest.raises(ValueError, match="offset"):
        fprm.sweep(scene, planned, offset=-1)


def test_render_is_an_rgb_array_with_the_plate_in_it(scene, planned, tmp_path):
    image = fprm.render(scene, planned, width=64, height=48, frames=1)
    assert image.shape == (48, 64, 3) and image.dtype == np.uint8
    assert len(np.unique(image.reshape(-1, 3), axis=0)) > 10
    fprm.write_png(str(tmp_path / "scene.png"), image)
    assert (tmp_path / "scene.png").read_bytes()[:4] == b"\x89PNG"
    with pytest.raises(ValueError, match="width"):
        fprm.render(scene, width=0)


def test_an_elastica_plate_is_planned_validated_and_written_with_its_midlines(tmp_path):
    with open(OPEN_SCENE) as file:
        document = json.load(file)
    document["plate"]["model"] = "elastica"
    scene = fprm.make_scene(document, OPEN_SCENE)
    path = fprm.plan(scene, seed=3, max_time=60)
    assert path.solved
    assert path.waypoints[0].control_points.shape == (129, 2)  # the midline's vertices
    assert not fprm.validate(scene, path).problems
    file = str(tmp_path / "elastica_path.json")
    fprm.write_path(path, file)
    with open(file) as written:
        waypoint = json.load(written)["waypoints"][1]
    assert len(waypoint["elastica"]["midline"]) == 129
    assert not fprm.validate(scene, fprm.read_path(file)).problems
