"""Plates, equilibria and meshes through the bindings, the cases of the solve and mesh tests."""

import math

import numpy as np
import pytest

import fprm
from conftest import PLATE


def test_read_plate_gives_its_values_and_a_chosen_control_point_count():
    plate = fprm.read_plate(PLATE)
    assert plate.length == 0.5 and plate.width == 0.06 and plate.thickness == 0.0005
    assert plate.material.name == "spring_steel"
    assert not plate.control_points_given and plate.control_points >= 5


def test_solve_returns_numpy_control_points_whose_ends_are_the_grasp():
    plate = fprm.read_plate(PLATE)
    solution = fprm.solve(plate, (0.45, 0.0, 0.0))
    points = solution.control_points
    assert isinstance(points, np.ndarray) and points.shape == (plate.control_points, 2)
    np.testing.assert_allclose(points[0], [0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(points[-1], [0.45, 0.0], atol=1e-12)
    assert solution.converged and solution.stable and solution.admissible
    # Buckled by end-shortening: the midline leaves the x1 axis, all its energy is bending.
    curve = solution.curve(51)
    assert curve.shape == (51, 3) and np.abs(curve[:, 2]).max() > 0.05
    assert solution.energy > 0 and solution.bending_energy > solution.stretching_energy
    assert solution.max_curvature < solution.curvature_limit


def test_a_grasp_beyond_the_plates_length_is_not_admissible_and_says_why():
    solution = fprm.solve(fprm.read_plate(PLATE), (0.7, 0.0, 0.0))
    assert not solution.admissible and solution.reason


def test_make_plate_checks_like_a_file():
    plate = fprm.make_plate({"length": 0.6, "width": 0.08, "thickness": 3e-4,
                             "material": "aluminum"})
    assert math.isclose(plate.curvature_limit, 2 * plate.material.yield_strain / 3e-4)
    with pytest.raises(ValueError, match="thickness"):
        fprm.make_plate({"length": 0.6, "width": 0.08, "thickness": -1, "material": "aluminum"})


def test_solve_refuses_an_elastica_plate_rather_than_solving_it_as_bezier():
    plate = fprm.make_plate({"length": 0.5, "width": 0.06, "thickness": 5e-4,
                             "material": "spring_steel", "model": "elastica"})
    assert plate.to_dict()["model"] == "elastica"
    with pytest.raises(ValueError, match="model"):
        fprm.solve(plate, (0.45, 0.0, 0.0))
    with pytest.raises(ValueError, match="rod"):
        fprm.make_plate({"length": 0.5, "width": 0.06, "thickness": 5e-4,
                         "material": "spring_steel", "model": "rod"})


@pytest.mark.parametrize("grasp, word", [((math.nan, 0, 0), "grasp"), ((1e9, 0, 0), "grasp"),
                                         ((1, 2), "three")])
def test_bad_grasps_are_value_errors_naming_the_grasp(grasp, word):
    with pytest.raises(ValueError, match=word):
        fprm.solve(fprm.read_plate(PLATE), grasp)


def test_a_missing_file_is_a_value_error_naming_it():
    with pytest.raises(ValueError, match="no_such_plate.json"):
        fprm.read_plate("no_such_plate.json")


def test_plate_mesh_is_vertices_and_faces_at_the_pose():
    plate = fprm.read_plate(PLATE)
    points = fprm.solve(plate, (0.5, 0.0, 0.0)).control_points
    vertices, faces = fprm.plate_mesh(plate, points, translation=(1.0, 0.0, 0.0))
    assert vertices.shape[1] == 3 and faces.shape[1] == 3 and faces.max() < len(vertices)
    assert vertices[:, 0].min() == pytest.approx(1.0) and vertices[:, 0].max() == pytest.approx(1.5)
    solid_vertices, _ = fprm.plate_mesh(plate, points, solid=True)
    assert np.ptp(solid_vertices[:, 2]) == pytest.approx(plate.thickness)
