#!/usr/bin/python3
"""The fleet goals of docs/results/fleet.md, measured. For every problem of
campaigns/fleet-goals.json (crossing fleets of 4 and 16 vehicles, W = 20), one scenario after the
other: each vehicle alone, planned by the recommended uav_path pipeline
(campaigns/pipelines/uav.json) on the uav_path scenario of the same world with that vehicle's
start, goal and W; then the fleet, planned by the campaign's pipeline (the recommended
campaigns/pipelines/fleet.json). Every run is `columba run --threads 1 --json`, one at a time,
timed by its own record (wall clock) and by the CPU time of its process, so that a loaded machine
inflates the two sides of a ratio alike; the goals table is printed in Markdown.

  lower bound  Σ_k vehicle k's cost alone: no fleet flies a vehicle cheaper than its best path
               without the others (up to the planner's own optimality gap)
  (a) feasible the fleet's report says feasible (terrain, threats, separation, arrival)
  (b) cost     fleet cost / lower bound
  (c) time     fleet time / Σ_k time of vehicle k alone
  (d) growth   fleet time at K = 16 / at K = 4, for the same world and layout

  /usr/bin/python3 problems/uav_fleet/goals.py [--columba build/bin/columba]
      [--campaign campaigns/fleet-goals.json] [--out results/fleet-goals] [--table-only]

The records go to --out (alone/*.json, fleet/*.json); --table-only prints the table from them.
"""

import argparse
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CAMPAIGN = os.path.join(ROOT, "campaigns/fleet-goals.json")
UAV_PIPELINE = os.path.join(ROOT, "campaigns/pipelines/uav.json")
# The keys of a fleet scenario that are a uav_path world's.
WORLD_KEYS = ("terrain", "threats", "weights", "bounds", "clearance", "penalty", "geo")


def load(path):
    with open(path) as f:
        return json.load(f)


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


def run(columba, arguments, record):
    """One `columba run` writing `record`; returns its CPU seconds (user + system)."""
    started = os.times()
    subprocess.run([columba, "run", "--threads", "1", "--json", record] + arguments, check=True,
                   stdout=subprocess.DEVNULL)
    ended = os.times()
    return (ended.children_user - started.children_user
            + ended.children_system - started.children_system)


def measure(columba, campaign, out):
    os.makedirs(out, exist_ok=True)
    pipeline = os.path.join(out, "fleet-pipeline.json")
    with open(pipeline, "w") as f:
        json.dump({"stages": campaign["pipelines"][0]["stages"]}, f)
    for folder in ("alone", "fleet"):
        os.makedirs(os.path.join(out, folder), exist_ok=True)
    for p in campaign["problems"]:
        path = os.path.join(ROOT, p["options"]["scenario"])
        fleet = load(path)
        for v in fleet["vehicles"]:
            stem = os.path.join(out, "alone", f"{p['label']}-{v['name']}")
            with open(stem + ".scenario.json", "w") as f:
                json.dump(alone_scenario(path, fleet, v), f, indent=1)
            cpu = run(columba, ["--problem", "uav_path", "--problem-opt",
                                f"scenario={stem}.scenario.json", "--pipeline", UAV_PIPELINE,
                                "--seed", str(campaign["seed"])], stem + ".json")
            with open(stem + ".cpu", "w") as f:
                f.write(f"{cpu}\n")
        stem = os.path.join(out, "fleet", p["label"])
        cpu = run(columba, ["--problem", "uav_fleet", "--problem-opt", f"scenario={path}",
                            "--pipeline", pipeline, "--seed", str(campaign["seed"])],
                  stem + ".json")
        with open(stem + ".cpu", "w") as f:
            f.write(f"{cpu}\n")
        print(f"{time.strftime('%H:%M:%S')} {p['label']} done", file=sys.stderr)


def result(stem):
    r = load(stem + ".json")
    with open(stem + ".cpu") as f:
        return r, float(f.read())


def table(campaign, out):
    lines = ["| scenario | K | feasible (a) | fleet cost | lower bound | cost ratio (b) | "
             "fleet time (s) | K alone (s) | time ratio (c) | CPU ratio (c) | "
             "time / K=4 (d) | CPU / K=4 (d) |",
             "| --- | ---: | :---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    at_four = {}
    for p in campaign["problems"]:
        label = p["label"]
        fleet = load(os.path.join(ROOT, p["options"]["scenario"]))
        k_count = len(fleet["vehicles"])
        r, cpu = result(os.path.join(out, "fleet", label))
        alone = [result(os.path.join(out, "alone", f"{label}-{v['name']}"))
                 for v in fleet["vehicles"]]
        bound = sum(a["best_cost"] for a, _ in alone)
        alone_seconds = sum(a["seconds"] for a, _ in alone)
        alone_cpu = sum(c for _, c in alone)
        family = label[: -len(str(k_count))]
        if k_count == 4:
            at_four[family] = (r["seconds"], cpu)
        growth = ("-", "-")
        if k_count != 4 and family in at_four:
            growth = (f"{r['seconds'] / at_four[family][0]:.2f}",
                      f"{cpu / at_four[family][1]:.2f}")
        lines.append(
            f"| {label} | {k_count} | {'yes' if r['report']['feasible'] else 'no'} | "
            f"{r['best_cost']:.4f} | {bound:.4f} | {r['best_cost'] / bound:.4f} | "
            f"{r['seconds']:.2f} | {alone_seconds:.2f} | {r['seconds'] / alone_seconds:.2f} | "
            f"{cpu / alone_cpu:.2f} | {growth[0]} | {growth[1]} |")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--columba", default=os.path.join(ROOT, "build/bin/columba"))
    parser.add_argument("--campaign", default=CAMPAIGN)
    parser.add_argument("--out", default=os.path.join(ROOT, "results/fleet-goals"))
    parser.add_argument("--table-only", action="store_true")
    args = parser.parse_args()
    campaign = load(args.campaign)
    if not args.table_only:
        measure(args.columba, campaign, args.out)
    print(table(campaign, args.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
