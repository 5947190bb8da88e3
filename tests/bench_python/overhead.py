"""The Python module's cost per evaluation outside the user's function (a benchmark, not a
test): sphere-30 written in Python, AOQPIO at the paper's settings (N = 150, Nc1 = 150,
Nc2 = 200), with batch_fitness (numpy) and with a scalar fitness alone, and SciPy's
differential_evolution on the same function for the same number of evaluations.

    PYTHONPATH=build/python /usr/bin/python3 tests/bench_python/overhead.py [--repeats 5]

The time inside the user's function is read with perf_counter at its entry and exit, so the
clock reads themselves count as outside (the figures err against Columba). Each figure is the
median over the repeats. Prints a Markdown table (docs/performance.md, "Python").
"""

import argparse
import statistics
import time

import numpy as np
import scipy.optimize

import columba

DIM = 30


class Timed:
    """The time spent inside the wrapped functions."""

    def __init__(self):
        self.inside = 0.0


class ScalarSphere:
    def __init__(self, timer):
        self.timer = timer

    def fitness(self, x):
        start = time.perf_counter()
        value = float(np.dot(x, x))
        self.timer.inside += time.perf_counter() - start
        return [value]

    def get_bounds(self):
        return ([-100.0] * DIM, [100.0] * DIM)


class BatchSphere(ScalarSphere):
    def batch_fitness(self, dvs):
        start = time.perf_counter()
        x = dvs.reshape(-1, DIM)
        values = np.einsum("ij,ij->i", x, x)
        self.timer.inside += time.perf_counter() - start
        return values


def columba_outside(problem_class):
    timer = Timed()
    start = time.perf_counter()
    result = columba.run(problem_class(timer), "aoqpio", seed=1)
    total = time.perf_counter() - start
    return (total - timer.inside) / result.evaluations, result.evaluations, total


def scipy_outside(evaluations, updating):
    timer = Timed()
    sphere = ScalarSphere(timer)
    popsize = 5  # 5 x 30 = 150 points per generation, AOQPIO's N
    generations = evaluations // (popsize * DIM) - 1
    start = time.perf_counter()
    result = scipy.optimize.differential_evolution(
        lambda x: sphere.fitness(x)[0], [(-100.0, 100.0)] * DIM, popsize=popsize,
        maxiter=generations, tol=0, polish=False, seed=1, init="random", updating=updating)
    total = time.perf_counter() - start
    return (total - timer.inside) / result.nfev, result.nfev, total


def loop_outside(evaluations):
    """The reference: a plain Python loop calling the same fitness on random points."""
    timer = Timed()
    sphere = ScalarSphere(timer)
    points = np.random.default_rng(1).uniform(-100, 100, (evaluations, DIM))
    start = time.perf_counter()
    for x in points:
        sphere.fitness(x)
    total = time.perf_counter() - start
    return (total - timer.inside) / evaluations, evaluations, total


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    repeats = parser.parse_args().repeats
    figures = {}
    for name, measure in (("batch", lambda: columba_outside(BatchSphere)),
                          ("scalar", lambda: columba_outside(ScalarSphere))):
        runs = [measure() for _ in range(repeats)]
        figures[name] = (statistics.median(r[0] for r in runs), runs[0][1],
                         statistics.median(r[2] for r in runs))
    evaluations = figures["scalar"][1]
    for name, measure in (("scipy", lambda: scipy_outside(evaluations, "immediate")),
                          ("scipy_deferred", lambda: scipy_outside(evaluations, "deferred")),
                          ("loop", lambda: loop_outside(evaluations))):
        runs = [measure() for _ in range(repeats)]
        figures[name] = (statistics.median(r[0] for r in runs), runs[0][1],
                         statistics.median(r[2] for r in runs))
    rows = [("AOQPIO, batch_fitness (numpy)", "batch", "<= 1 us"),
            ("AOQPIO, scalar fitness", "scalar", "<= 3 us"),
            ("SciPy differential_evolution, scalar (updating='immediate', its default)",
             "scipy", ""),
            ("SciPy differential_evolution, scalar (updating='deferred')", "scipy_deferred", ""),
            ("reference: a Python loop calling the same fitness", "loop", "")]
    print("| sphere-30 in Python | evaluations | run (s) | outside the function per "
          "evaluation | goal |")
    print("|---|---|---|---|---|")
    for label, key, goal in rows:
        outside, evaluations, total = figures[key]
        print(f"| {label} | {evaluations} | {total:.3f} | {outside * 1e6:.2f} us | {goal} |")
    for key in ("scipy", "scipy_deferred"):
        ratio = figures["scalar"][0] / figures[key][0]
        print(f"\nColumba's scalar overhead / SciPy's ({key}): {ratio:.3f} (goal <= 0.5)")


if __name__ == "__main__":
    main()
