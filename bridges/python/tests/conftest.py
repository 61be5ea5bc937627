"""Shared fixtures: the repository's test scene, and one path planned on it for the module."""

import os

import pytest

import fprm

SOURCE = os.environ.get("FPRM_SOURCE_DIR",
                        os.path.join(os.path.dirname(__file__), "..", "..", ".."))
OPEN_SCENE = os.path.join(SOURCE, "tests", "data", "open_scene", "scene.json")
PLATE = os.path.join(SOURCE, "meshes", "plates", "spring_steel_belt.json")


@pytest.fixture(scope="session")
def scene():
    return fprm.read_scene(OPEN_SCENE)


@pytest.fixture(scope="session")
def planned(scene):
    return fprm.plan(scene, seed=3, max_time=60)
