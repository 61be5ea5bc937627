"""python3 -m fprm: the version, and where the package was imported from."""

import os

import fprm

print(f"fprm {fprm.__version__} ({os.path.dirname(fprm.__file__)})")
