#!/usr/bin/python3
"""Sets each suite scenario's best_known_cost from campaign results: the lowest cost of a
feasible run of that scenario (a results.jsonl line whose problem_label is the scenario's name),
rounded down to 8 decimals, and only where it lowers the scenario's current value; with
--replace, whatever the current value (after a change of the model, under which the old best may
no longer be feasible: every scenario the results hold is set from them alone).

  /usr/bin/python3 problems/uav_path/suite/best_known.py [--replace] results/suite-battery/results.jsonl [...]
"""

import json
import math
import os
import sys

SCENARIOS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenarios")


def lowest_feasible(paths):
    best = {}
    for path in paths:
        with open(path) as f:
            for number, line in enumerate(f, 1):
                try:
                    record = json.loads(line)
                except json.JSONDecodeError as e:
                    sys.exit(f"best_known.py: {path}:{number}: not JSON ({e})")
                if not record.get("report", {}).get("feasible"):
                    continue
                name, cost = record["problem_label"], record["best_cost"]
                if math.isfinite(cost) and cost < best.get(name, math.inf):
                    best[name] = cost
    return best


def main():
    args = sys.argv[1:]
    replace = "--replace" in args
    paths = [a for a in args if a != "--replace"]
    if not paths:
        sys.exit(__doc__)
    for name, cost in sorted(lowest_feasible(paths).items()):
        path = os.path.join(SCENARIOS, f"{name}.json")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            scenario = json.load(f)
        value = math.floor(cost * 1e8) / 1e8
        if replace or value < scenario.get("best_known_cost", math.inf):
            scenario["best_known_cost"] = value
            with open(path, "w") as f:
                json.dump(scenario, f, indent=2)
                f.write("\n")
            print(f"{name}: best known cost {value}")


if __name__ == "__main__":
    main()
