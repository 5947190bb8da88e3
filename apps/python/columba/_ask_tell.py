"""Ask/tell: any solver or pipeline driven from outside, for objectives that cannot be called
from inside (a simulator, a lab).

    opt = columba.AskTell("aoqpio", [(-5, 5)] * 10, seed=1, budget_evals=3000)
    while not opt.done:
        X = opt.ask()                          # the solver's next batch, one point per row
        opt.tell(X, [simulate(x) for x in X])
    result = opt.result()
"""

from . import _columba
from ._bounds import Box, bounds_pair
from ._result import Result


class AskTell:
    """The solver runs as columba.run() would run it (same pipeline, seeds, evaluator, budget),
    each of its evaluations handed to the caller: ask() returns the points it waits for,
    tell() their values. On a problem that could be called directly, telling its values gives
    columba.run()'s result bit for bit.

    solver             a solver or pipeline, as columba.run() takes it (refiners that need a
                       gradient cannot run: ask/tell takes values only)
    bounds_or_problem  bounds (SciPy's (min, max) pairs, a scipy.optimize.Bounds, or pygmo's
                       (lower, upper)), or a problem (columba.Problem, a plugin's name, a
                       pygmo-style object) whose name, bounds and constraints the run takes; it is
                       never called
    seed, budget_evals, options   as for columba.run()
    nec, nic, c_tol, penalty      with bounds: the constraints the told values carry (pygmo's
                       equality and inequality counts and tolerance; the penalty as for a Python
                       problem)
    """

    def __init__(self, solver, bounds_or_problem, *, seed, budget_evals, options=None, nec=0,
                 nic=0, c_tol=None, penalty=1e6):
        problem = bounds_or_problem
        if not (isinstance(problem, (_columba.Problem, str)) or hasattr(problem, "get_bounds")):
            lower, upper = bounds_pair(bounds_or_problem)
            problem = _columba.Problem(Box(lower, upper, nec, nic), c_tol=c_tol, penalty=penalty)
        self._run = _columba._AskTell(solver, problem, seed, budget_evals, options)

    @property
    def done(self):
        """True once the run is over: call result()."""
        return self._run.done

    def ask(self):
        """The points the solver waits for, one per row (the same batch until it is told)."""
        return self._run.ask()

    def tell(self, X, f, constraints=None):
        """The values of the asked points X: f (one per point) and, for a constrained problem,
        constraints (one row per point, pygmo's order: equalities, then inequalities <= 0).
        Returns once the solver has asked again or finished."""
        self._run.tell(X, f, constraints)

    def result(self):
        """The run's Result, once done."""
        return Result(self._run.result())
