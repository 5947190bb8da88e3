#!/usr/bin/python3
"""Writes the crossing fleet scenarios (campaigns/scenarios/fleet-*.json): K vehicles whose straight
lines cross, over two worlds, from a fixed seed per scenario, so that they regenerate bit for bit.

  worlds    map     the bundled maps' world (map1's terrain and threats, problems/uav_path/maps),
                    separation 1 km; the middle threat sits where the lines cross
            dem     the raster DEM of problems/uav_path/suite/scenarios/ridge-plus-01.tif (reused,
                    not copied), on the rolling ground south-west of its ridge, separation 0.5 km
  layouts   circle  vehicle k starts on a circle at angle θ0 + π·k/K and flies to the opposite
                    point, so every two straight lines cross at the centre; simultaneous arrival
                    (tolerance 30 s): with equal lengths they would meet there at the same time
            groups  two groups of K/2 in parallel lanes, one flying east and one north, so that
                    every line of one group crosses every line of the other; free arrival
  K         2, 4, 8, 16, every vehicle with W = 20 waypoints

The seed jitters θ0, each radius (or lane) and the endpoints' height above the ground. Endpoints
lie at ground + clearance + 0.3-0.8 km (the DEM's heights read with gdallocationinfo).

  /usr/bin/python3 campaigns/scenarios/fleet_generate.py [--out DIR] [--check]

--check regenerates into a scratch folder and fails when a committed file differs.
"""

import argparse
import json
import math
import os
import random
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
DEM_SCENARIO = os.path.join(ROOT, "problems/uav_path/suite/scenarios/ridge-plus-01.json")
WAYPOINTS = 20
SIZES = (2, 4, 8, 16)
# (world, layout) -> seed base; scenario K draws from seed base + K.
SEEDS = {("map", "circle"): 1100, ("map", "groups"): 1200, ("dem", "circle"): 1300,
         ("dem", "groups"): 1400}


def r3(value):
    return round(value, 3)


def map_world():
    with open(os.path.join(ROOT, "problems/uav_path/maps/map1.json")) as f:
        m = json.load(f)
    world = {k: m[k] for k in ("terrain", "threats", "weights", "bounds", "clearance", "penalty")}
    terrain = m["terrain"]

    def height(x, y):
        r = math.hypot(x, y)
        s = (math.sin(x / 5 + 1) + math.sin(y / 5) + math.cos(terrain["alpha"] * r)
             + math.sin(terrain["beta"] * r))
        return terrain["amplitude"] * abs(s)

    return {"world": world, "height": height, "centre": (54.0, 62.5), "radius": 42.0,
            "separation": 1.0, "what": "the bundled maps' world (map1's terrain and threats)"}


def dem_world():
    with open(DEM_SCENARIO) as f:
        s = json.load(f)
    dem = os.path.join(os.path.dirname(DEM_SCENARIO), s["terrain"]["raster"])
    terrain = dict(s["terrain"], raster=os.path.relpath(dem, HERE))
    world = {"terrain": terrain, "threats": s["threats"], "weights": s["weights"],
             "bounds": dict(s["bounds"], half_width=6.0), "clearance": s["clearance"],
             "penalty": 10000.0}

    def height(x, y):
        out = subprocess.run(["gdallocationinfo", "-valonly", "-geoloc", dem, str(x), str(y)],
                             check=True, capture_output=True, text=True).stdout
        return float(out) * s["terrain"]["scale"]

    return {"world": world, "height": height, "centre": (30.0, 23.0), "radius": 11.0,
            "separation": 0.5,
            "what": "the raster DEM of the suite's ridge-plus-01 (rolling ground south-west of "
                    "its ridge, with its threats)"}


def endpoint(rng, world, x, y):
    for t in world["world"]["threats"]:
        if math.hypot(x - t["x"], y - t["y"]) < t["radius"] + 1:
            sys.exit(f"fleet_generate.py: ({x:.3f}, {y:.3f}) lies within 1 km of a threat")
    z = world["height"](x, y) + world["world"]["clearance"] + rng.uniform(0.3, 0.8)
    return [r3(x), r3(y), r3(z)]


def circle(rng, world, k_count):
    cx, cy = world["centre"]
    theta0 = rng.uniform(0, math.pi)
    vehicles = []
    for k in range(k_count):
        theta = theta0 + math.pi * k / k_count
        radius = world["radius"] * rng.uniform(0.97, 1.0)
        c, s = math.cos(theta), math.sin(theta)
        vehicles.append({"start": endpoint(rng, world, cx + radius * c, cy + radius * s),
                         "goal": endpoint(rng, world, cx - radius * c, cy - radius * s)})
    return vehicles, {"mode": "simultaneous", "tolerance": 30}


def groups(rng, world, k_count):
    cx, cy = world["centre"]
    half = world["radius"]
    lanes = k_count // 2
    spacing = 1.2 * half / lanes
    vehicles = []
    for group in range(2):
        for lane in range(lanes):
            offset = (lane - (lanes - 1) / 2) * spacing + rng.uniform(-0.1, 0.1) * spacing
            if group == 0:  # eastbound
                a, b = (cx - half, cy + offset), (cx + half, cy + offset)
            else:  # northbound
                a, b = (cx + offset, cy - half), (cx + offset, cy + half)
            vehicles.append({"start": endpoint(rng, world, *a), "goal": endpoint(rng, world, *b)})
    return vehicles, {"mode": "free"}


def scenario(world_name, layout, k_count):
    world = map_world() if world_name == "map" else dem_world()
    rng = random.Random(SEEDS[(world_name, layout)] + k_count)
    vehicles, arrival = (circle if layout == "circle" else groups)(rng, world, k_count)
    for k, v in enumerate(vehicles):
        v["name"] = f"v{k:02d}"
        v["waypoints"] = WAYPOINTS
    how = ("on a circle, each flying to the opposite point, arriving together"
           if layout == "circle" else
           "in two groups crossing at right angles (eastbound, northbound), arriving freely")
    name = f"fleet-{world_name}-{layout}{k_count}"
    out = {"name": name,
           "description": f"Generated (fleet_generate.py, seed "
                          f"{SEEDS[(world_name, layout)] + k_count}): {k_count} vehicles {how}, "
                          f"over {world['what']}.",
           **world["world"],
           "speed": {"min": 0.03, "max": 0.08},
           "separation": world["separation"],
           "arrival": arrival,
           "vehicles": [{"name": v["name"], "start": v["start"], "goal": v["goal"],
                         "waypoints": v["waypoints"]} for v in vehicles]}
    return name, out


def formatted(s):
    """One key per line and one vehicle per line: short files with readable diffs."""
    lines = [f"  {json.dumps(k)}: {json.dumps(v)}" for k, v in s.items() if k != "vehicles"]
    vehicles = ",\n".join(f"    {json.dumps(v)}" for v in s["vehicles"])
    lines.append(f'  "vehicles": [\n{vehicles}\n  ]')
    return "{\n" + ",\n".join(lines) + "\n}\n"


def write_all(out_dir):
    for world_name in ("map", "dem"):
        for layout in ("circle", "groups"):
            for k_count in SIZES:
                name, s = scenario(world_name, layout, k_count)
                with open(os.path.join(out_dir, name + ".json"), "w") as f:
                    f.write(formatted(s))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", default=HERE)
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args()
    if not args.check:
        write_all(args.out)
        return 0
    with tempfile.TemporaryDirectory() as scratch:
        write_all(scratch)
        stale = [n for n in sorted(os.listdir(scratch))
                 if open(os.path.join(scratch, n)).read()
                 != open(os.path.join(HERE, n)).read()]
    for n in stale:
        print(f"stale: campaigns/scenarios/{n}", file=sys.stderr)
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
