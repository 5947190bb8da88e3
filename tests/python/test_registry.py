"""columba.plugins(), columba.describe() and the exception types: the registry as `columba
plugins` shows it, found with no environment setting."""

import os
import subprocess
import sys

import pytest

import columba


def test_import_finds_the_plugins_built_beside_the_module_with_no_setting():
    env = {k: v for k, v in os.environ.items() if k != "COLUMBA_PLUGIN_PATH"}
    out = subprocess.run(
        [sys.executable, "-c", "import columba; print(len(columba.plugins()))"],
        env=env, check=True, capture_output=True, text=True).stdout
    assert int(out) > 10


def test_plugins_lists_solvers_then_problems_with_their_description():
    listed = columba.plugins()
    names = {p["name"]: p for p in listed}
    assert {"pso", "aoqpio", "sphere", "uav_path"} <= names.keys()
    assert names["aoqpio"]["kind"] == "solver" and names["sphere"]["kind"] == "problem"
    assert set(names["pso"]) == {"name", "kind", "version", "summary", "file"}
    kinds = [p["kind"] for p in listed]
    assert kinds == sorted(kinds, key=lambda k: k != "solver")


def test_describe_gives_each_option_with_type_default_range_and_doc():
    sphere = columba.describe("sphere")
    assert sphere["kind"] == "problem"
    (dim,) = sphere["options"]
    assert dim == {"name": "dim", "type": "integer", "default": 30, "range": "[1, 100000]",
                   "choices": None, "doc": "number of decision variables D"}
    handling = {o["name"]: o for o in columba.describe("aoqpio")["options"]}["constraint_handling"]
    assert handling["type"] == "choice"
    assert handling["choices"] == ["penalty", "feasibility", "epsilon"]


def test_an_unknown_name_is_a_usage_error_listing_the_known_ones():
    with pytest.raises(columba.UsageError, match=r"unknown plugin 'nope'; available: .*aoqpio"):
        columba.describe("nope")


def test_usage_and_run_errors_are_value_and_runtime_errors():
    assert issubclass(columba.UsageError, ValueError)
    assert issubclass(columba.RunError, RuntimeError)
    assert not issubclass(columba.UsageError, RuntimeError)
