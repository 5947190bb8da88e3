"""Ask/tell around an objective the solver cannot call itself: here a "simulator" run as a
separate program, one batch of points at a time.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/ask_tell.py
"""

import json
import subprocess
import sys

import numpy as np

import columba

# The external program: reads points (JSON rows) on stdin, writes one value per point.
SIMULATOR = """
import json, sys
points = json.load(sys.stdin)
print(json.dumps([sum((xi - 0.3) ** 2 for xi in x) + 0.1 * x[0] * x[1] for x in points]))
"""


def simulate(points):
    out = subprocess.run([sys.executable, "-c", SIMULATOR], input=json.dumps(points.tolist()),
                         capture_output=True, text=True, check=True).stdout
    return np.array(json.loads(out))


def main(budget=2000):
    opt = columba.AskTell(f"pso[evaluations={budget * 3 // 4}] -> nlopt:LN_BOBYQA",
                          [(-1.0, 1.0)] * 4, seed=3, budget_evals=budget,
                          options={"1.population": 40})
    batches = 0
    while not opt.done:
        points = opt.ask()  # one row per point the solver waits for
        opt.tell(points, simulate(points))
        batches += 1
    result = opt.result()
    print(f"{batches} batches, {result.evaluations} evaluations: cost {result.cost:.8g} at "
          f"x = {np.round(result.x, 5)}")
    return result


if __name__ == "__main__":
    main()
