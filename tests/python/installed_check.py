"""The installed module (cmake --install) imports from the prefix's site-packages and finds the
installed plugins, with no environment setting but PYTHONPATH. Run by ctest after the SDK's
install step (tests/sdk), with PREFIX set."""

import os
import pathlib

import columba


def test_the_installed_module_finds_the_installed_plugins():
    prefix = pathlib.Path(os.environ["PREFIX"]).resolve()
    assert pathlib.Path(columba.__file__).resolve().is_relative_to(prefix)
    files = {pathlib.Path(p["file"]).resolve() for p in columba.plugins()}
    assert files and all(f.is_relative_to(prefix) for f in files)
    r = columba.run(columba.Problem("sphere", dim=3), "pso", seed=1, budget_evals=200)
    assert r.evaluations == 200
