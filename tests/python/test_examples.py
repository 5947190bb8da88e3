"""examples/python/ runs as the README shows it (with smaller budgets, to stay quick)."""

import importlib.util

import pytest


def example(source_dir, name):
    path = source_dir / "examples" / "python" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(f"example_{name}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_pygmo_problem(source_dir, capsys):
    result = example(source_dir, "pygmo_problem").main(budget=6000, swarm=5000)
    assert result.stages[1]["evaluations"] > 0
    assert "AOQPIO + L-BFGS" in capsys.readouterr().out


def test_uav_path(source_dir):
    result = example(source_dir, "uav_path").main(budget=4000, swarm=3000)
    assert result.report["waypoints"] and result.stages[1]["evaluations"] > 0


def test_ask_tell(source_dir):
    result = example(source_dir, "ask_tell").main(budget=200)
    assert 0 < result.evaluations <= 200


def test_convergence_plot(source_dir, tmp_path):
    out = tmp_path / "convergence.png"
    example(source_dir, "convergence_plot").main(str(out), budget=3000)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
