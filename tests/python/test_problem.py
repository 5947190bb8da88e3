"""columba.Problem for a plugin: dimension, bounds, evaluate, evaluate_batch, gradient, report,
and the errors of each, with the framework's messages."""

import numpy as np
import pytest

import columba


def test_a_plugin_problem_has_its_dimension_bounds_and_costs():
    sphere = columba.Problem("sphere", dim=4)
    assert sphere.name == "sphere" and sphere.dimension == 4
    lower, upper = sphere.bounds
    assert isinstance(lower, np.ndarray) and lower.shape == (4,)
    assert np.all(lower < upper)
    x = np.array([1.0, 2.0, 0.5, 0.0])
    assert sphere.evaluate(x) == 5.25
    assert sphere.evaluate([1, 2, 0.5, 0]) == 5.25
    rows = np.array([x, 2 * x, np.zeros(4)])
    np.testing.assert_array_equal(sphere.evaluate_batch(rows), [5.25, 21.0, 0.0])
    assert sphere.has_gradient
    np.testing.assert_array_equal(sphere.gradient(x), 2 * x)
    assert sphere.report(x)["cost"] == 5.25
    assert sphere.best_known_cost == 0.0
    assert "sphere" in repr(sphere)


def test_uav_path_reports_its_path():
    uav = columba.Problem("uav_path", map="map1")
    x = (uav.bounds[0] + uav.bounds[1]) / 2
    report = uav.report(x)
    assert {"path_length", "feasible", "waypoints"} <= report.keys()
    assert report["cost"] == uav.evaluate(x)


def test_an_unknown_option_is_a_usage_error_naming_the_key_and_the_choices():
    with pytest.raises(columba.UsageError, match=r"unknown option 'size'.*dim"):
        columba.Problem("sphere", size=3)
    with pytest.raises(columba.UsageError, match=r"dim.*\[1, 100000\]"):
        columba.Problem("sphere", dim=0)
    with pytest.raises(columba.UsageError, match=r"map.*map1"):
        columba.Problem("uav_path", map="map9")


def test_an_unknown_problem_lists_the_known_ones():
    with pytest.raises(columba.UsageError, match=r"sphere"):
        columba.Problem("spherical")


def test_points_of_the_wrong_size_or_shape_are_usage_errors():
    sphere = columba.Problem("sphere", dim=3)
    with pytest.raises(columba.UsageError, match=r"x: expected 3 entries, got 2"):
        sphere.evaluate([1.0, 2.0])
    with pytest.raises(columba.UsageError, match=r"X: expected a 2-D array .* N x 3.*\(2, 2\)"):
        sphere.evaluate_batch(np.zeros((2, 2)))
    with pytest.raises(columba.UsageError, match=r"1-D sequence of numbers"):
        sphere.evaluate("abc")


def test_a_gradient_where_none_is_offered_is_a_usage_error():
    spso = columba.Problem("spso_uav")
    assert not spso.has_gradient and spso.constraint_count > 0
    with pytest.raises(columba.UsageError, match=r"problem 'spso_uav' has no gradient"):
        spso.gradient(spso.bounds[0])
