"""columba.minimize: SciPy's conventions (scipy.optimize.minimize and OptimizeResult) over
columba.run()."""

import os

import numpy as np

from . import _columba
from ._bounds import bounds_pair
from ._result import Result

try:
    from scipy.optimize import OptimizeResult
except ImportError:  # SciPy is optional: an object with the same attributes
    class OptimizeResult(dict):
        """scipy.optimize.OptimizeResult's stand-in: a dict whose keys are attributes."""

        def __getattr__(self, name):
            try:
                return self[name]
            except KeyError as missing:
                raise AttributeError(name) from missing

        __setattr__ = dict.__setitem__


def _constraint_list(constraints):
    if isinstance(constraints, dict):
        return [constraints]
    listed = list(constraints)
    for c in listed:
        if not isinstance(c, dict) or c.get("type") not in ("eq", "ineq") or "fun" not in c:
            raise _columba.UsageError(
                "constraints: each must be a dict {'type': 'eq' | 'ineq', 'fun': f, 'args': ()} "
                f"(SciPy's form; an 'ineq' fun(x) >= 0 holds), got {c!r}")
    return listed


class _ScipyProblem:
    """fun, bounds and SciPy's constraints as a pygmo-style problem: fitness is
    [f, h..., -g...] for SciPy's equalities h(x) = 0 and inequalities g(x) >= 0."""

    def __init__(self, fun, args, lower, upper, constraints):
        self._fun, self._args, self._bounds = fun, tuple(args), (lower, upper)
        self._eq = [c for c in constraints if c["type"] == "eq"]
        self._ineq = [c for c in constraints if c["type"] == "ineq"]
        # How many values each constraint returns, from one call at the centre of the box.
        centre = (lower + upper) / 2
        self._nec = sum(np.size(self._call(c, centre)) for c in self._eq)
        self._nic = sum(np.size(self._call(c, centre)) for c in self._ineq)

    @staticmethod
    def _call(constraint, x):
        return np.atleast_1d(np.asarray(constraint["fun"](x, *constraint.get("args", ())),
                                        dtype=float))

    def fitness(self, x):
        f = float(self._fun(x, *self._args))
        if not self._eq and not self._ineq:
            return [f]
        parts = [[f]] + [self._call(c, x) for c in self._eq] + [-self._call(c, x)
                                                                 for c in self._ineq]
        return np.concatenate(parts)

    def get_bounds(self):
        return self._bounds

    def get_nec(self):
        return self._nec

    def get_nic(self):
        return self._nic

    def get_name(self):
        return getattr(self._fun, "__name__", "fun")


_SUCCESS = {"finished", "converged", "evaluations", "iterations", "seconds", "target"}


def minimize(fun, bounds, method="aoqpio", *, constraints=(), options=None, seed=None,
             budget_evals=None, args=(), c_tol=0.0):
    """Minimises fun(x, *args) over bounds with a Columba solver or pipeline, in SciPy's terms.

    fun           the objective, f(x) -> float (x a 1-D numpy array)
    bounds        SciPy's sequence of (min, max) pairs, or a scipy.optimize.Bounds (finite)
    method        any solver or pipeline columba.run() takes ("aoqpio", "pso -> nlopt:LN_BOBYQA")
    constraints   SciPy's dicts {"type": "ineq" | "eq", "fun": g, "args": ()}: an inequality
                  holds where g(x) >= 0 (SciPy's sign), an equality where |h(x)| <= c_tol; each
                  fun is called once at the centre of the box to learn how many values it gives
    options       the solver's options ({"Nc1": 100}; "1.KEY" in a pipeline)
    seed          the run's seed; None draws one from the system (it is in res.seed)
    budget_evals  the evaluation budget (None: the solver's own schedule)
    c_tol         pygmo's constraint tolerance (0: an equality must hold exactly, which a swarm
                  never meets; give 1e-6 or so with equality constraints)

    Returns a scipy.optimize.OptimizeResult (a stand-in with the same attributes without SciPy):
    x, fun, nfev, nit, success, status (0 success, 1 stopped by a failure, 2 infeasible),
    message, and Columba's seed and record.
    """
    lower, upper = bounds_pair(bounds)
    problem = _columba.Problem(
        _ScipyProblem(fun, args, lower, upper, _constraint_list(constraints)), c_tol=c_tol)
    if seed is None:
        seed = int.from_bytes(os.urandom(8), "little")
    result = Result(_columba._run(problem, method, seed, budget_evals, None, 1, options, None))
    feasible = result.report.get("feasible", True)
    status = 0 if feasible and result.stop_reason in _SUCCESS else (2 if not feasible else 1)
    message = f"stopped: {result.stop_reason}" + ("" if feasible else " (infeasible)")
    return OptimizeResult(x=result.x, fun=float(result.report["fitness"][0]),
                          nfev=result.evaluations, nit=result.iterations, success=status == 0,
                          status=status, message=message, seed=seed, record=result.record)
