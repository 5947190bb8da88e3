#!/usr/bin/python3
"""The fleet goals of docs/results/fleet.md, measured: runs campaigns/fleet-goals.json (the
recommended fleet pipeline on crossing fleets of 4 and 16 vehicles, W = 20) and, for every vehicle
of those fleets, the recommended uav_path pipeline (campaigns/pipelines/uav.json) on the uav_path
scenario of the same world with that vehicle's start, goal and W alone; then prints the goals
table from the two results files.

  lower bound  Σ_k min over runs of vehicle k's cost alone: no fleet can fly a vehicle cheaper
               than its best path without the others (up to the planner's own optimality gap)
  (a) feasible the share of the fleet runs that are feasible
  (b) cost     mean fleet cost / lower bound, at K = 4
  (c) time     mean fleet time / Σ_k mean time of vehicle k alone, at K = 4
  (d) growth   mean fleet time at K = 16 / at K = 4, for the same world and layout

Both campaigns run one run at a time on one thread (--jobs 1 --threads 1), so the times compare
like with like; they are wall-clock times of a shared machine, stated with its load.

  /usr/bin/python3 problems/uav_fleet/goals.py [--columba build/bin/columba]
      [--campaign campaigns/fleet-goals.json] [--out results/fleet-goals] [--table-only]

--table-only reads the results already in --out and runs nothing.
"""

import argparse
import json
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CAMPAIGN = os.path.join(ROOT, "campaigns/fleet-goals.json")
UAV_PIPELINE = os.path.join(ROOT, "campaigns/pipelines/uav.json")
# The keys of a fleet scenario that are a uav_path world's.
WORLD_KEYS = ("terrain", "threats", "weights", "bounds", "clearance", "penalty", "geo")


def load(path):
    with open(path) as f:
        return json.load(f)


def fleet_scenarios(campaign):
    """label -> (scenario file, scenario) of every problem of the goals campaign."""
    out = {}
    for p in campaign["problems"]:
        path = os.path.join(ROOT, p["options"]["scenario"])
        out[p["label"]] = (path, load(path))
    return out


def alone_scenario(path, fleet, vehicle):
    """The uav_path scenario of vehicle `vehicle` of the fleet scenario at `path`, alone."""
    s = {k: fleet[k] for k in WORLD_KEYS if k in fleet}
    terrain = s["terrain"]
    if "raster" in terrain:
        s["terrain"] = dict(terrain, raster=os.path.normpath(
            os.path.join(os.path.dirname(path), terrain["raster"])))
    s.update(name=f"{fleet['name']}-{vehicle['name']}", start=vehicle["start"],
             goal=vehicle["goal"], waypoints=vehicle["waypoints"])
    return s


def alone_campaign(campaign, scenarios, out):
    """Writes the per-vehicle uav_path scenarios and their campaign into `out`; returns its path."""
    folder = os.path.join(out, "alone-scenarios")
    os.makedirs(folder, exist_ok=True)
    problems = []
    for label, (path, fleet) in scenarios.items():
        for v in fleet["vehicles"]:
            name = f"{label}/{v['name']}"
            file = os.path.join(folder, f"{label}-{v['name']}.json")
            with open(file, "w") as f:
                json.dump(alone_scenario(path, fleet, v), f, indent=1)
            problems.append({"label": name, "problem": "uav_path", "options": {"scenario": file}})
    pipeline = load(UAV_PIPELINE)
    alone = {"name": "fleet-goals-alone",
             "description": "Every vehicle of campaigns/fleet-goals.json alone, planned by the "
                            "recommended uav_path pipeline (campaigns/pipelines/uav.json).",
             "runs": campaign["runs"], "seed": campaign["seed"], "problems": problems,
             "pipelines": [{"label": "uav.json", "stages": pipeline["stages"]}]}
    file = os.path.join(out, "alone-campaign.json")
    with open(file, "w") as f:
        json.dump(alone, f, indent=1)
    return file


def bench(columba, campaign_file, out):
    subprocess.run([columba, "bench", campaign_file, "--out", out, "--jobs", "1", "--threads", "1"],
                   check=True)


def records(folder):
    with open(os.path.join(folder, "results.jsonl")) as f:
        return [json.loads(line) for line in f if line.strip()]


def mean(values):
    return sum(values) / len(values)


def by_label(rows):
    out = {}
    for r in rows:
        out.setdefault(r["problem_label"], []).append(r)
    return out


def table(scenarios, fleet_rows, alone_rows):
    fleet = by_label(fleet_rows)
    alone = by_label(alone_rows)
    lines = ["| scenario | K | runs | feasible | fleet cost | lower bound | cost ratio (b) | "
             "fleet time (s) | K alone (s) | time ratio (c) | time / K=4 time (d) |",
             "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    times = {}
    for label, (_, s) in scenarios.items():
        runs = fleet.get(label, [])
        if not runs:
            continue
        k_count = len(s["vehicles"])
        each = [alone[f"{label}/{v['name']}"] for v in s["vehicles"]]
        bound = sum(min(r["best_cost"] for r in rs) for rs in each)
        alone_time = sum(mean([r["seconds"] for r in rs]) for rs in each)
        cost = mean([r["best_cost"] for r in runs])
        seconds = mean([r["seconds"] for r in runs])
        feasible = sum(1 for r in runs if r["report"]["feasible"])
        family = label.rsplit(str(k_count), 1)[0]
        times[(family, k_count)] = seconds
        growth = "-"
        if k_count != 4 and (family, 4) in times:
            growth = f"{seconds / times[(family, 4)]:.2f}"
        lines.append(f"| {label} | {k_count} | {len(runs)} | {feasible}/{len(runs)} | "
                     f"{cost:.4f} | {bound:.4f} | {cost / bound:.4f} | {seconds:.2f} | "
                     f"{alone_time:.2f} | {seconds / alone_time:.2f} | {growth} |")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--columba", default=os.path.join(ROOT, "build/bin/columba"))
    parser.add_argument("--campaign", default=CAMPAIGN)
    parser.add_argument("--out", default=os.path.join(ROOT, "results/fleet-goals"))
    parser.add_argument("--table-only", action="store_true")
    args = parser.parse_args()
    campaign = load(args.campaign)
    scenarios = fleet_scenarios(campaign)
    os.makedirs(args.out, exist_ok=True)
    alone_file = alone_campaign(campaign, scenarios, args.out)
    if not args.table_only:
        bench(args.columba, alone_file, os.path.join(args.out, "alone"))
        bench(args.columba, args.campaign, os.path.join(args.out, "fleet"))
    print(table(scenarios, records(os.path.join(args.out, "fleet")),
                records(os.path.join(args.out, "alone"))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
