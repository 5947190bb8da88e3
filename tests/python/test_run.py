"""columba.run: a Result with numpy arrays and the CLI's record, the same bits as `columba run`
for the same seed, every form of solver, and each error path with the CLI's message."""

import _thread
import json
import math
import pathlib
import subprocess
import threading
import time

import numpy as np
import pytest

import columba


def sphere(dim=5):
    return columba.Problem("sphere", dim=dim)


def test_a_run_returns_the_best_point_its_trace_and_the_record():
    r = columba.run(sphere(), "pso", seed=1, budget_evals=2000)
    assert isinstance(r.x, np.ndarray) and r.x.shape == (5,)
    assert r.cost == r.record["best_cost"] == sphere().evaluate(r.x)
    assert r.evaluations == 2000 and r.stop_reason == "evaluations"
    assert r.trace.dtype.names == ("iteration", "evaluations", "best_cost", "population", "phase")
    assert r.trace["evaluations"][-1] == 2000
    assert np.all(np.diff(r.trace["best_cost"]) <= 0)
    assert r.stages[0]["solver"] == "pso" and r.report["cost"] == r.cost
    assert {"best_x", "seed", "budget", "options", "plugins", "commit", "trace"} <= r.record.keys()
    assert r.record["seed"] == 1 and r.record["problem"] == "sphere"


def test_the_same_seed_gives_the_same_bits_on_any_thread_count():
    a = columba.run(sphere(), "aoqpio", seed=7, budget_evals=3000)
    b = columba.run(sphere(), "aoqpio", seed=7, budget_evals=3000, threads=2)
    c = columba.run(sphere(), "aoqpio", seed=8, budget_evals=3000)
    assert a.x.tobytes() == b.x.tobytes() and a.cost == b.cost
    np.testing.assert_array_equal(a.trace["best_cost"], b.trace["best_cost"])
    assert a.x.tobytes() != c.x.tobytes()


def comparable(record):
    """A record without what differs between two runs of the same bits (times, the thread
    count), with +inf as JSON text has it (null)."""
    if isinstance(record, dict):
        return {k: comparable(v) for k, v in record.items()
                if k not in ("seconds", "threads", "cost_seconds")}
    if isinstance(record, list):
        return [comparable(v) for v in record]
    if isinstance(record, float) and math.isinf(record):
        return None
    return record


def test_uav_path_from_python_gives_the_clis_bits(cli, tmp_path):
    pipeline = "aoqpio[evaluations=6000] -> nlopt:LN_BOBYQA"
    out = tmp_path / "run.json"
    subprocess.run([cli, "run", "--problem", "uav_path", "--problem-opt", "map=map1",
                    "--solver", pipeline, "--seed", "5", "--budget-evals", "8000",
                    "--json", str(out)], check=True, capture_output=True)
    from_cli = json.loads(out.read_text())
    result = columba.run(columba.Problem("uav_path", map="map1"), pipeline, seed=5,
                         budget_evals=8000)
    assert [s["evaluations"] > 0 for s in from_cli["stages"]] == [True, True]
    assert result.x.tolist() == from_cli["best_x"]
    assert comparable(result.record) == comparable(from_cli)


def test_a_solver_is_a_name_a_pipeline_a_file_or_the_json_form(tmp_path):
    text = columba.run(sphere(), "pso -> nlopt:LN_BOBYQA", seed=2, budget_evals=900)
    stages = [{"solver": "pso"}, {"solver": "nlopt:LN_BOBYQA"}]
    (tmp_path / "p.json").write_text(json.dumps({"stages": stages}))
    for form in (tmp_path / "p.json", str(tmp_path / "p.json"), stages, {"stages": stages}):
        other = columba.run(sphere(), form, seed=2, budget_evals=900)
        assert other.x.tobytes() == text.x.tobytes()
    assert [s["solver"] for s in text.stages] == ["pso", "nlopt:LN_BOBYQA"]


def test_options_are_the_solvers_as_solver_opt_gives_them():
    r = columba.run(sphere(), "pso", seed=3, budget_evals=400, options={"population": 10})
    assert r.record["options"]["solver"][0]["population"] == 10
    r = columba.run(sphere(), "pso -> nlopt:LN_BOBYQA", seed=3, budget_evals=400,
                    options={"1.population": 10})
    assert r.stages[0]["options"]["population"] == 10
    with pytest.raises(columba.UsageError, match=r"several stages; name the stage"):
        columba.run(sphere(), "pso -> nlopt:LN_BOBYQA", seed=3, options={"population": 10})
    with pytest.raises(columba.UsageError, match=r"unknown option 'popsize'.*population"):
        columba.run(sphere(), "pso", seed=3, options={"popsize": 10})


def test_a_start_point_lets_a_local_solver_run_alone():
    with pytest.raises(columba.UsageError, match=r"start"):
        columba.run(sphere(), "nlopt:LN_BOBYQA", seed=1, budget_evals=100)
    r = columba.run(sphere(), "nlopt:LN_BOBYQA", seed=1, budget_evals=500,
                    start=np.full(5, 0.5))
    assert r.cost < 1e-6
    r = columba.run(sphere(), "pso", seed=1, budget_evals=100, start=np.zeros((2, 5)),
                    options={"population": 10})
    assert r.cost == 0.0
    with pytest.raises(columba.UsageError, match=r"start: expected 5 entries, got 3"):
        columba.run(sphere(), "pso", seed=1, start=[1.0, 2.0, 3.0])


@pytest.mark.parametrize("arguments, message", [
    ({"seed": -1}, r"seed: '-1' is not an integer in \[0, 18446744073709551615\]"),
    ({"seed": 1.5}, r"seed: '1.5' is not an integer"),
    ({"seed": 2**64}, r"is not an integer in"),
    ({"seed": 1, "budget_evals": 0}, r"budget_evals: must be an integer >= 1"),
    ({"seed": 1, "budget_seconds": -1.0}, r"budget_seconds: must be a finite number > 0"),
    ({"seed": 1, "budget_seconds": math.nan}, r"budget_seconds: must be a finite number > 0"),
    ({"seed": 1, "threads": 1000}, r"256"),
])
def test_bad_arguments_are_usage_errors_with_the_clis_messages(arguments, message):
    with pytest.raises(columba.UsageError, match=message):
        columba.run(sphere(), "pso", **arguments)


def test_unknown_solvers_and_files_are_usage_errors_naming_them(tmp_path):
    with pytest.raises(columba.UsageError, match=r"psoo.*aoqpio"):
        columba.run(sphere(), "psoo", seed=1)
    with pytest.raises(columba.UsageError, match=r"missing\.json"):
        columba.run(sphere(), str(tmp_path / "missing.json"), seed=1)
    (tmp_path / "bad.json").write_text('{"stages": [')
    with pytest.raises(columba.UsageError, match=r"bad\.json:1:"):
        columba.run(sphere(), tmp_path / "bad.json", seed=1)
    with pytest.raises(columba.UsageError, match=r"give a solver name"):
        columba.run(sphere(), 42, seed=1)


def test_ctrl_c_stops_a_plugin_problems_run_within_half_a_second():
    uav = columba.Problem("uav_path", map="map1")
    fired = []

    def interrupt():
        fired.append(time.monotonic())
        _thread.interrupt_main()

    timer = threading.Timer(0.3, interrupt)
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        columba.run(uav, "aoqpio", seed=1, budget_seconds=30, options={"Nc1": 100000,
                                                                       "Nc2": 200000})
    assert time.monotonic() - fired[0] < 0.5
    timer.join()
