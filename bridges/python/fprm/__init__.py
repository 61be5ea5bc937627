"""fprm: quasi-static path planning for elastic plates held by two opposite edges.

The C++ library's facade as Python functions (docs/python.md): read_plate, make_plate, solve,
read_scene, make_scene, check, plan, read_path, write_path, validate, sweep, render, ... Bad input
raises ValueError with fprm's one-line message; design studies over many scenes and seeds are in
fprm.study.
"""

from fprm._fprm import *  # noqa: F401,F403 (the bindings are the package's API)
from fprm._fprm import __version__  # noqa: F401
