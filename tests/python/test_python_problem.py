"""Problems written in Python, in pygmo's protocol: pygmo's own tutorial classes run unchanged
under swarms and pipelines; constraints, gradients and batches; the GIL with two threads;
exceptions and Ctrl-C reaching the caller unchanged; and a usage error for each malformed class."""

import _thread
import threading
import time
import traceback

import numpy as np
import pytest

import columba
from pygmo_tutorials import (my_constrained_udp, sphere_function, sphere_function_batch,
                             sphere_function_with_gradient)


def test_pygmos_sphere_tutorial_runs_unchanged_under_aoqpio_and_a_pipeline():
    problem = columba.Problem(sphere_function(3))
    assert problem.name == "Sphere Function"
    assert problem.extra_info == "\tDimensions: 3" and problem.dimension == 3
    assert problem.evaluate([0.5, 0.5, 0.0]) == 0.5
    swarm = columba.run(problem, "aoqpio", seed=1, budget_evals=5000)
    assert swarm.cost < 1e-3 and swarm.record["problem"] == "Sphere Function"
    assert swarm.record["plugins"] == [{"name": "aoqpio", "kind": "solver", "version": "1.0.0",
                                        "file": "columba_pio.so"}]
    assert swarm.report["fitness"] == [swarm.cost]
    hybrid = columba.run(sphere_function_with_gradient(3), "aoqpio[evaluations=2000] -> nlopt:LD_LBFGS", seed=1,
                         budget_evals=3000)
    assert hybrid.cost < 1e-12 and hybrid.stages[1]["evaluations"] > 0


def test_pygmos_constrained_tutorial_reaches_a_feasible_point():
    problem = columba.Problem(my_constrained_udp(), c_tol=1e-6)
    assert problem.constraint_count == 6 and problem.has_gradient
    r = columba.run(problem, "aoqpio[evaluations=10000] -> nlopt:LD_SLSQP", seed=3,
                    budget_evals=20000)
    assert r.cost == pytest.approx(1.13807, abs=1e-4)
    assert r.report["feasible"]
    fitness = my_constrained_udp().fitness(r.x)
    assert all(abs(c) <= 1e-6 for c in fitness[1:5]) and all(c <= 1e-6 for c in fitness[5:])
    assert r.report["fitness"] == fitness
    assert r.cost == fitness[0]  # feasible: no penalty


def test_constraints_cost_the_l1_penalty_beyond_c_tol():
    class Disc:
        def fitness(self, x):
            return [x[0], x[1] - 0.5, x[0] ** 2 + x[1] ** 2 - 1]  # x1 = 0.5, |x| <= 1

        def get_bounds(self):
            return ([-2, -2], [2, 2])

        def get_nec(self):
            return 1

        def get_nic(self):
            return 1

    problem = columba.Problem(Disc(), c_tol=[0.1, 0.0], penalty=100.0)
    assert problem.evaluate([0.0, 0.55]) == 0.0  # |h| = 0.05 <= 0.1, g < 0: feasible
    assert problem.evaluate([2.0, 1.0]) == pytest.approx(2.0 + 100 * (0.4 + 4.0))
    assert problem.report([2.0, 1.0])["feasible"] is False
    r = columba.run(problem, "pso", seed=2, budget_evals=4000)
    assert r.report["feasible"] and r.cost == pytest.approx(-np.sqrt(1 - 0.4**2), abs=0.05)


def test_a_batch_is_one_batch_fitness_call_with_the_bits_of_single_calls():
    calls = {"batch": 0, "single": 0}

    class Counted(sphere_function_batch):
        def fitness(self, x):
            calls["single"] += 1
            return super().fitness(x)

        def batch_fitness(self, dvs):
            calls["batch"] += 1
            return super().batch_fitness(dvs)

    batched = columba.run(Counted(4), "pso", seed=5, budget_evals=400,
                          options={"population": 20})
    assert calls == {"batch": 20, "single": 1}  # the single call: the record's report
    single = columba.run(sphere_function(4), "pso", seed=5, budget_evals=400,
                         options={"population": 20})
    assert batched.x.tobytes() == single.x.tobytes()
    rows = np.array([[0.1, 0.2, 0.3, 0.4], [1, 0, 0, 0]])
    np.testing.assert_allclose(columba.Problem(Counted(4)).evaluate_batch(rows), [0.3, 1.0])


def test_two_threads_give_the_bits_of_one():
    class Busy(sphere_function):
        def fitness(self, x):
            return [float(np.sum(np.cos(3 * x) + x * x))]

    one = columba.run(Busy(6), "aoqpio", seed=9, budget_evals=3000, threads=1)
    two = columba.run(Busy(6), "aoqpio", seed=9, budget_evals=3000, threads=2)
    assert one.x.tobytes() == two.x.tobytes() and one.cost == two.cost
    np.testing.assert_array_equal(one.trace["best_cost"], two.trace["best_cost"])


class Failing(Exception):
    pass


@pytest.mark.parametrize("threads", [1, 2])
def test_an_exception_in_fitness_reaches_the_caller_unchanged(threads):
    class Fragile(sphere_function):
        calls = 0

        def fitness(self, x):
            Fragile.calls += 1
            if Fragile.calls == 150:
                raise Failing("point 150 is bad")
            return [sum(x * x)]

    problem = columba.Problem(Fragile(3))
    with pytest.raises(Failing, match=r"^point 150 is bad$") as raised:
        columba.run(problem, "pso", seed=1, budget_evals=2000, threads=threads)
    frames = traceback.extract_tb(raised.value.__traceback__)
    assert frames[-1].name == "fitness" and "raise Failing" in frames[-1].line
    assert Fragile.calls < 200  # the run stopped there
    Fragile.calls = 1000  # the same problem runs again
    assert columba.run(problem, "pso", seed=1, budget_evals=100).evaluations == 100


def test_ctrl_c_stops_a_python_problems_run_within_half_a_second():
    class Slow(sphere_function):
        def fitness(self, x):
            time.sleep(0.0005)
            return [sum(x * x)]

    fired = []

    def interrupt():
        fired.append(time.monotonic())
        _thread.interrupt_main()

    timer = threading.Timer(0.3, interrupt)
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        columba.run(Slow(3), "pso", seed=1, budget_evals=10**7, threads=2)
    assert time.monotonic() - fired[0] < 0.5
    timer.join()


def test_a_sparse_gradient_is_placed_by_gradient_sparsity():
    class Sparse(sphere_function):
        def gradient(self, x):
            return [2 * x[0], 2 * x[2]]

        def gradient_sparsity(self):
            return [(0, 0), (0, 2)]

    np.testing.assert_array_equal(columba.Problem(Sparse(3)).gradient([1.0, 2.0, 3.0]),
                                  [2.0, 0.0, 6.0])


class NoFitness:
    def get_bounds(self):
        return ([0], [1])


class TwoObjectives(sphere_function):
    def get_nobj(self):
        return 2


class Integers(sphere_function):
    def get_nix(self):
        return 1


class Mismatched(sphere_function):
    def get_bounds(self):
        return ([0, 0], [1])


class Unbounded(sphere_function):
    def get_bounds(self):
        return ([0, -np.inf], [1, 1])


@pytest.mark.parametrize("udp, message", [
    (NoFitness(), r"a NoFitness is not a pygmo-style problem: it has no fitness\(\)"),
    (TwoObjectives(2), r"get_nobj\(\) is 2; Columba minimises a single objective"),
    (Integers(2), r"get_nix\(\) is 1"),
    (Mismatched(2), r"2 lower and 1 upper bounds"),
    (Unbounded(2), r"entry 1 is \[-inf, 1.000000\]; Columba needs finite bounds"),
    (42, r"a int is not a pygmo-style problem"),
])
def test_a_malformed_class_is_a_usage_error_saying_what_is_wrong(udp, message):
    with pytest.raises(columba.UsageError, match=message):
        columba.Problem(udp)


def test_unknown_keywords_and_bad_tolerances_are_usage_errors():
    with pytest.raises(columba.UsageError, match=r"unknown option 'ctol'; .* c_tol, penalty"):
        columba.Problem(sphere_function(2), ctol=1)
    with pytest.raises(columba.UsageError, match=r"c_tol must be finite and >= 0"):
        columba.Problem(my_constrained_udp(), c_tol=-1)
    with pytest.raises(columba.UsageError, match=r"c_tol \(one per constraint\): expected 6"):
        columba.Problem(my_constrained_udp(), c_tol=[0.1, 0.2])


def test_a_bad_fitness_value_stops_the_run_with_a_run_error():
    class Short(sphere_function):
        def fitness(self, x):
            return [1.0, 2.0]

    class NotANumber(sphere_function):
        def fitness(self, x):
            return [float("nan")]

    with pytest.raises(columba.RunError, match=r"fitness\(\).*expected 1 entries, got 2"):
        columba.run(Short(2), "pso", seed=1, budget_evals=100)
    with pytest.raises(columba.RunError, match=r"'Sphere Function' returned NaN at x ="):
        columba.run(NotANumber(2), "pso", seed=1, budget_evals=100)


def test_has_methods_returning_false_withdraw_a_capability_as_in_pygmo():
    class Withdrawn(sphere_function_batch):
        def gradient(self, x):
            return 2 * x

        def has_gradient(self):
            return False

        def batch_fitness(self, dvs):
            raise AssertionError("batch_fitness withdrawn, never called")

        def has_batch_fitness(self):
            return False

    problem = columba.Problem(Withdrawn(2))
    assert not problem.has_gradient
    assert columba.run(problem, "pso", seed=1, budget_evals=300).evaluations == 300


def test_a_time_budget_stops_a_python_problems_run():
    class Slow(sphere_function_batch):
        def batch_fitness(self, dvs):
            time.sleep(0.01)
            return super().batch_fitness(dvs)

    start = time.monotonic()
    r = columba.run(Slow(3), "pso", seed=1, budget_seconds=0.3, options={"population": 10})
    assert r.stop_reason == "seconds" and time.monotonic() - start < 1.0


def test_a_direct_call_raises_the_functions_exception_and_the_next_call_works():
    class Once(sphere_function):
        raised = False

        def fitness(self, x):
            if not Once.raised:
                Once.raised = True
                raise Failing("first call")
            return [sum(x * x)]

    problem = columba.Problem(Once(2))
    with pytest.raises(Failing, match="first call"):
        problem.evaluate([1.0, 1.0])
    assert problem.evaluate([1.0, 1.0]) == 2.0
