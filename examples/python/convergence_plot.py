"""Convergence of PSO, PIO and AOQPIO on a Python problem, plotted with matplotlib into a PNG.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/convergence_plot.py convergence.png
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import columba  # noqa: E402


class Ackley:
    def __init__(self, dim):
        self.dim = dim

    def batch_fitness(self, dvs):
        x = dvs.reshape(-1, self.dim)
        return (-20 * np.exp(-0.2 * np.sqrt(np.mean(x * x, axis=1)))
                - np.exp(np.mean(np.cos(2 * np.pi * x), axis=1)) + 20 + np.e)

    def fitness(self, x):
        return self.batch_fitness(np.asarray(x))

    def get_bounds(self):
        return ([-32.768] * self.dim, [32.768] * self.dim)

    def get_name(self):
        return "Ackley"


def main(out="convergence.png", budget=30000):
    problem = columba.Problem(Ackley(20))
    figure, axes = plt.subplots(figsize=(6, 4))
    for solver in ("pso", "pio", "aoqpio"):
        trace = columba.run(problem, solver, seed=1, budget_evals=budget).trace
        axes.semilogy(trace["evaluations"], trace["best_cost"], label=solver)
    axes.set_xlabel("evaluations")
    axes.set_ylabel("best cost")
    axes.set_title("Ackley, D = 20, seed 1")
    axes.legend()
    figure.tight_layout()
    figure.savefig(out, dpi=100)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(*sys.argv[1:2])
