"""The result of a run: what `columba run` prints, with numpy arrays."""

import math

import numpy as np

_TRACE_DTYPE = np.dtype([("iteration", np.int64), ("evaluations", np.int64),
                         ("best_cost", np.float64), ("population", np.int64),
                         ("phase", "U16")])


def _number(value):
    """A record's number, where JSON's null stands for +inf (no finite cost)."""
    return math.inf if value is None else value


def trace_array(rows):
    """A record's trace as a structured numpy array with the fields of _TRACE_DTYPE."""
    return np.array([(r["iteration"], r["evaluations"], _number(r["best_cost"]),
                      r.get("population", 0), r.get("phase", "")) for r in rows],
                    dtype=_TRACE_DTYPE)


class Result:
    """One run.

    x            the best point (numpy array)
    cost         its cost
    evaluations  evaluations spent, over every stage
    iterations   iterations, over every stage
    seconds      wall time
    stop_reason  why the run stopped ("finished", "evaluations", "seconds", "converged", ...)
    trace        the convergence trace: a structured numpy array with the fields iteration,
                 evaluations, best_cost, population and phase, one row per iteration
    stages       one dict per pipeline stage (solver, cost_in, cost_out, evaluations, seconds,
                 stop_reason, ...)
    report       the problem's report of the best point (a dict)
    record       the whole record, the same dict as `columba run --json` writes
    """

    __slots__ = ("x", "cost", "evaluations", "iterations", "seconds", "stop_reason", "trace",
                 "stages", "report", "record")

    def __init__(self, record):
        self.record = record
        self.x = np.array(record["best_x"], dtype=float)
        self.cost = _number(record["best_cost"])
        self.evaluations = record["evaluations"]
        self.iterations = record["iterations"]
        self.seconds = record["seconds"]
        self.stop_reason = record["stop_reason"]
        self.trace = trace_array(record["trace"])
        self.stages = record["stages"]
        self.report = record["report"]

    def __repr__(self):
        return (f"columba.Result(problem={self.record['problem']!r}, "
                f"solver={self.record['solver']!r}, cost={self.cost!r}, "
                f"evaluations={self.evaluations}, stop_reason={self.stop_reason!r})")
