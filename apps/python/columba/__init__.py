"""Columba from Python: the framework's plugins, problems, runs, ask/tell and campaigns.

    import columba
    columba.plugins()                                # every solver and problem plugin
    result = columba.run(columba.Problem("uav_path", map="map1"),
                         "aoqpio -> nlopt:LN_BOBYQA", seed=1, budget_evals=30000)
    result.cost, result.x, result.record             # record: what `columba run --json` writes

A problem written in Python follows pygmo's user-defined-problem protocol (fitness, get_bounds,
optionally get_nec, get_nic, gradient, batch_fitness, get_name, get_extra_info) and runs under
every solver and pipeline. See docs/python.md for the whole reference.
"""

from ._columba import Problem, RunError, UsageError, __version__, describe, plugins
from ._columba import _run
from ._ask_tell import AskTell
from ._campaign import bench, table
from ._minimize import minimize
from ._result import Result

__all__ = [
    "AskTell",
    "Problem",
    "Result",
    "RunError",
    "UsageError",
    "bench",
    "describe",
    "minimize",
    "plugins",
    "run",
    "table",
]


def run(problem, solver, *, seed, budget_evals=None, budget_seconds=None, threads=1,
        options=None, start=None):
    """Runs a solver or a pipeline on a problem once, as `columba run` does; returns a Result.

    problem         a columba.Problem, a problem plugin's name, or a pygmo-style object
    solver          a solver's name ("aoqpio"), a pipeline ("aoqpio -> nlopt:LN_BOBYQA", stages
                    with budgets in brackets as on the command line), a pipeline file (.json, str
                    or pathlib.Path), or the pipeline's JSON form as lists and dicts
    seed            the run's seed, an integer in [0, 2**64 - 1]: the same seed gives the same
                    bits as `columba run --seed`
    budget_evals    stop after this many evaluations (the pipeline's total)
    budget_seconds  stop after this much wall time (shared out between the stages)
    threads         evaluation threads (0: every core); the results do not depend on it
    options         solver options, as --solver-opt gives them: {"Nc1": 100}, or
                    {"1.Nc1": 100, "nlopt:LN_BOBYQA.xtol_rel": 1e-8} in a longer pipeline
    start           a point (1-D) or points (2-D rows) the first stage starts from

    Raises UsageError (a ValueError) for what the CLI calls a usage error, RunError (a
    RuntimeError) for a failure during the run, and an exception raised by a Python problem's
    code (KeyboardInterrupt on Ctrl-C included) unchanged.
    """
    return Result(_run(problem, solver, seed, budget_evals, budget_seconds, threads, options,
                       start))
