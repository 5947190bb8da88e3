"""columba.AskTell: any solver driven from outside gives columba.run()'s bits on a problem that
could be called directly; constraints told beside the values; and each misuse a usage error."""

import numpy as np
import pytest

import columba
from pygmo_tutorials import my_constrained_udp, sphere_function


def drive(opt, values):
    asks = 0
    while not opt.done:
        X = opt.ask()
        assert X.ndim == 2
        opt.tell(X, *values(X))
        asks += 1
    return opt.result(), asks


@pytest.mark.parametrize("solver", ["aoqpio", "pso -> nlopt:LN_BOBYQA"])
def test_ask_tell_on_a_plugin_problem_gives_the_bits_of_run(solver):
    sphere = columba.Problem("sphere", dim=4)
    direct = columba.run(sphere, solver, seed=4, budget_evals=1500)
    opt = columba.AskTell(solver, sphere, seed=4, budget_evals=1500)
    told, asks = drive(opt, lambda X: (sphere.evaluate_batch(X),))
    assert told.x.tobytes() == direct.x.tobytes() and told.cost == direct.cost
    assert told.evaluations == direct.evaluations == 1500
    np.testing.assert_array_equal(told.trace["best_cost"], direct.trace["best_cost"])
    assert told.report == {"cost": told.cost, "fitness": [told.cost]}  # the values told
    assert asks >= 10


def test_ask_tell_with_bounds_gives_the_bits_of_run_on_the_python_problem():
    udp = sphere_function(3)
    direct = columba.run(udp, "aoqpio", seed=2, budget_evals=2000)
    opt = columba.AskTell("aoqpio", [(-1, 1)] * 3, seed=2, budget_evals=2000)
    told, _ = drive(opt, lambda X: ([udp.fitness(x)[0] for x in X],))
    assert told.x.tobytes() == direct.x.tobytes() and told.cost == direct.cost
    assert told.record["problem"] == "ask_tell"
    assert told.report == {"cost": told.cost, "fitness": [told.cost]}


def test_constraints_are_told_beside_the_values():
    udp = my_constrained_udp()
    direct = columba.run(columba.Problem(udp, c_tol=1e-3), "aoqpio", seed=6, budget_evals=3000)
    opt = columba.AskTell("aoqpio", udp.get_bounds(), seed=6, budget_evals=3000, nec=4, nic=2,
                          c_tol=1e-3)

    def values(X):
        fitness = np.array([udp.fitness(x) for x in X])
        return fitness[:, 0], fitness[:, 1:]

    told, _ = drive(opt, values)
    assert told.x.tobytes() == direct.x.tobytes() and told.cost == direct.cost
    assert told.report["feasible"] == direct.report["feasible"]


def test_misuse_is_a_usage_error_saying_what_to_do():
    opt = columba.AskTell("pso", [(-1, 1)] * 2, seed=1, budget_evals=40,
                          options={"population": 20})
    X = opt.ask()
    assert X.shape == (20, 2)
    np.testing.assert_array_equal(opt.ask(), X)  # the same batch until told
    with pytest.raises(columba.UsageError, match=r"not the batch ask\(\) returned \(20 points\)"):
        opt.tell(X[::-1], np.zeros(20))
    with pytest.raises(columba.UsageError, match=r"f \(one value per point\): expected 20"):
        opt.tell(X, np.zeros(3))
    with pytest.raises(columba.UsageError, match=r"has no constraints; give f alone"):
        opt.tell(X, np.zeros(20), np.zeros((20, 1)))
    with pytest.raises(columba.UsageError, match=r"the run is not over"):
        opt.result()
    opt.tell(X, np.sum(X**2, axis=1))
    opt.tell(opt.ask(), np.zeros(20))
    assert opt.done
    with pytest.raises(columba.UsageError, match=r"the run is over \(done is True\)"):
        opt.ask()
    assert opt.result().evaluations == 40


def test_a_bad_value_or_solver_fails_where_it_is_given():
    opt = columba.AskTell("pso", [(-1, 1)] * 2, seed=1, budget_evals=100)
    X = opt.ask()
    with pytest.raises(columba.RunError, match=r"returned NaN"):
        opt.tell(X, np.full(len(X), np.nan))
    with pytest.raises(columba.UsageError, match=r"unknown"):
        columba.AskTell("psoo", [(-1, 1)] * 2, seed=1, budget_evals=100)
    with pytest.raises(columba.UsageError, match=r"requires a start|start"):
        columba.AskTell("nlopt:LN_BOBYQA", [(-1, 1)] * 2, seed=1, budget_evals=100)


def test_an_abandoned_run_ends_quietly():
    opt = columba.AskTell("aoqpio", [(-1, 1)] * 5, seed=1, budget_evals=10**6)
    opt.tell(opt.ask(), np.zeros(len(opt.ask())))
    del opt  # the solver's thread is stopped and joined
