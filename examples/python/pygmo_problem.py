"""A problem written in pygmo's protocol, solved by AOQPIO and by a pipeline that polishes the
swarm's best point with a gradient-based refiner.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/pygmo_problem.py
"""

import numpy as np

import columba


class Rastrigin:
    """pygmo's user-defined-problem protocol: fitness and get_bounds, the rest optional."""

    def __init__(self, dim):
        self.dim = dim

    def fitness(self, x):
        return [10 * self.dim + float(np.sum(x * x - 10 * np.cos(2 * np.pi * x)))]

    def gradient(self, x):
        return 2 * x + 20 * np.pi * np.sin(2 * np.pi * x)

    def batch_fitness(self, dvs):  # every point of a swarm in one numpy call
        x = dvs.reshape(-1, self.dim)
        return 10 * self.dim + np.sum(x * x - 10 * np.cos(2 * np.pi * x), axis=1)

    def get_bounds(self):
        return ([-5.12] * self.dim, [5.12] * self.dim)

    def get_name(self):
        return "Rastrigin"


def main(budget=30000, swarm=25000):
    problem = columba.Problem(Rastrigin(10))
    alone = columba.run(problem, "aoqpio", seed=1, budget_evals=budget)
    print(f"AOQPIO:          cost {alone.cost:.6g} after {alone.evaluations} evaluations")
    hybrid = columba.run(problem, f"aoqpio[evaluations={swarm}] -> nlopt:LD_LBFGS", seed=1,
                         budget_evals=budget)
    for stage in hybrid.stages:
        start = "cold start" if stage["cost_in"] is None else f"{stage['cost_in']:.6g}"
        print(f"  {stage['solver']:<16} {start} -> {stage['cost_out']:.6g}")
    print(f"AOQPIO + L-BFGS: cost {hybrid.cost:.6g} at x = {np.round(hybrid.x, 6)}")
    return hybrid


if __name__ == "__main__":
    main()
