"""columba.minimize: SciPy's conventions (bounds, constraints with SciPy's sign, args) and
OptimizeResult."""

import numpy as np
import pytest
import scipy.optimize

import columba


def rosen(x):
    return float(np.sum(100.0 * (x[1:] - x[:-1] ** 2) ** 2 + (1 - x[:-1]) ** 2))


def test_minimize_returns_scipys_optimize_result():
    res = columba.minimize(rosen, [(-2, 2)] * 3, "aoqpio[evaluations=5000] -> nlopt:LN_BOBYQA",
                           seed=1, budget_evals=8000)
    assert isinstance(res, scipy.optimize.OptimizeResult)
    assert res.success and res.status == 0 and res.message.startswith("stopped: ")
    assert res.fun == pytest.approx(0.0, abs=1e-6)
    np.testing.assert_allclose(res.x, np.ones(3), atol=1e-3)
    assert res.nfev == res.record["evaluations"] <= 8000 and res.nit > 0 and res.seed == 1
    assert res.record["solver"] == "aoqpio -> nlopt:LN_BOBYQA"


def test_the_same_seed_gives_the_same_answer_and_none_draws_one():
    a = columba.minimize(rosen, [(-2, 2)] * 2, seed=5, budget_evals=1000)
    b = columba.minimize(rosen, [(-2, 2)] * 2, seed=5, budget_evals=1000)
    assert a.x.tobytes() == b.x.tobytes()
    c = columba.minimize(rosen, scipy.optimize.Bounds([-2, -2], [2, 2]), budget_evals=500)
    assert isinstance(c.seed, int)


def test_inequalities_hold_where_fun_is_nonnegative_as_in_scipy():
    # min x0 + x1 subject to x0^2 + x1^2 <= 1 (SciPy: 1 - |x|^2 >= 0) and x0 = x1.
    constraints = [{"type": "ineq", "fun": lambda x: 1 - x @ x},
                   {"type": "eq", "fun": lambda x, k: x[0] - k * x[1], "args": (1.0,)}]
    res = columba.minimize(lambda x: x[0] + x[1], [(-2, 2)] * 2, "pso[evaluations=3000] -> nlopt:LN_COBYLA",
                           constraints=constraints, seed=3, budget_evals=6000, c_tol=1e-6)
    assert res.success
    np.testing.assert_allclose(res.x, [-np.sqrt(0.5)] * 2, atol=1e-4)
    assert res.fun == pytest.approx(-np.sqrt(2), abs=1e-4)


def test_args_reach_the_objective_and_bad_constraints_are_usage_errors():
    res = columba.minimize(lambda x, a: float((x[0] - a) ** 2), [(-5, 5)], args=(2.0,),
                           method="pso", seed=1, budget_evals=600)
    assert res.x[0] == pytest.approx(2.0, abs=1e-2)
    with pytest.raises(columba.UsageError, match=r"'type': 'eq' \| 'ineq'"):
        columba.minimize(rosen, [(-2, 2)] * 2, constraints=[{"type": "le", "fun": rosen}],
                         seed=1)
    with pytest.raises(ValueError, match=r"\(min, max\) pairs"):
        columba.minimize(rosen, [-2, 2], seed=1)
