#!/usr/bin/python3
"""Writes the uav_path scenario suite: seeded scenarios of the kinds a planner meets beyond the
bundled maps. Each scenario is drawn from its own seed, so the suite regenerates bit for bit:

  scatter   3-12 threats strewn about the track
  wall      a wall of 3-5 threats across the track, 0.5-2.5 km between neighbouring edges,
            often wider than the workspace, so that the path must thread a gap
  walls     two such walls with their gaps apart, so that the path must weave
  weights   scatter or wall scenarios under lopsided weights (threat-, length- or altitude-heavy)
  ridge     a raster DEM (50 m cells) with a ridge higher than the workspace, crossed by one
            narrow pass
  maze      a raster DEM with two such ridges whose passes lie on opposite sides of the track
  ridge+    a ridge with two passes, one of them guarded by threats

Analytic scenarios have random headings, start-goal distances of 70-130 km and 16-36 waypoints;
raster ones 45-70 km (to keep the DEMs small). The scenario keys are those of
problems/uav_path/README.md; `best_known_cost` comes from the battery campaign
(campaigns/suite-battery.json) through best_known.py, and is kept when the suite is rewritten.

  /usr/bin/python3 problems/uav_path/suite/generate.py [--out DIR] [--check]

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

import numpy

SUITE = os.path.dirname(os.path.abspath(__file__))

# (file stem, kind, seed). Seeds are arbitrary but fixed: a scenario is its seed.
SCENARIOS = [(f"scatter-{i:02d}", "scatter", 100 + i) for i in range(1, 11)]
SCENARIOS += [(f"wall-{i:02d}", "wall", 200 + i) for i in range(1, 9)]
SCENARIOS += [(f"walls-{i:02d}", "walls", 300 + i) for i in range(1, 5)]
SCENARIOS += [(f"weights-{i:02d}", "weights", 400 + i) for i in range(1, 5)]
SCENARIOS += [("ridge-01", "ridge", 501), ("ridge-02", "ridge", 502),
              ("maze-01", "maze", 601), ("maze-02", "maze", 602),
              ("ridge-plus-01", "ridge+", 701), ("ridge-plus-02", "ridge+", 702)]


def r3(value):
    return round(value, 3)


class Track:
    """The start-goal line's frame: along-track u, cross-track v (as docs/spec.md section 2.2)."""

    def __init__(self, start, heading, distance):
        self.start = start
        self.e = (math.cos(heading), math.sin(heading))
        self.n = (-self.e[1], self.e[0])
        self.distance = distance

    def point(self, u, v):
        return (self.start[0] + u * self.e[0] + v * self.n[0],
                self.start[1] + u * self.e[1] + v * self.n[1])

    @property
    def goal(self):
        return self.point(self.distance, 0.0)


def analytic_height(terrain, x, y):
    r = math.hypot(x, y)
    s = (math.sin(x / 5 + 1) + math.sin(y / 5) + math.cos(terrain["alpha"] * r)
         + math.sin(terrain["beta"] * r))
    return terrain["amplitude"] * abs(s)


def draw_weights(rng, kind):
    if kind == "threat-heavy":
        length, threat = rng.uniform(0.05, 0.12), rng.uniform(0.55, 0.75)
    elif kind == "length-heavy":
        length, threat = rng.uniform(0.5, 0.7), rng.uniform(0.1, 0.25)
    elif kind == "altitude-heavy":
        length, threat = rng.uniform(0.03, 0.08), rng.uniform(0.05, 0.15)
    else:
        length, threat = rng.uniform(0.1, 0.3), rng.uniform(0.15, 0.4)
    length, threat = r3(length), r3(threat)
    return {"length": length, "threat": threat, "altitude": r3(1 - length - threat)}


def clear_of(threats, points, margin):
    return all(math.hypot(p[0] - t["x"], p[1] - t["y"]) >= t["radius"] + margin
               for t in threats for p in points)


def threat(rng, track, u, v, radius):
    x, y = track.point(u, v)
    return {"x": r3(x), "y": r3(y), "radius": r3(radius),
            "level": float(round(rng.uniform(20000, 100000), -2))}


def scatter(rng, track, count):
    threats = []
    while len(threats) < count:
        candidate = threat(rng, track, rng.uniform(0.15, 0.85) * track.distance,
                           max(-20.0, min(20.0, rng.gauss(0, 8))), rng.uniform(3, 10))
        if clear_of([candidate], [track.start, track.goal], 1.0):
            threats.append(candidate)
    return threats


def wall(rng, track, u, side):
    """3-5 threats in a line across the track at along-track u, gaps of 0.5-2.5 km between edges.
    side > 0 puts the wall's first gaps on the +v side of the track, side < 0 on the -v side."""
    count = rng.randint(3, 5)
    radii = [rng.uniform(3, 7) for _ in range(count)]
    gaps = [rng.uniform(0.5, 2.5) for _ in range(count - 1)]
    offsets = [0.0]
    for i in range(1, count):
        offsets.append(offsets[-1] + radii[i - 1] + gaps[i - 1] + radii[i])
    span = offsets[-1]
    # The track crosses the wall somewhere along it, off its middle by up to a third of its span.
    shift = -span / 2 + side * rng.uniform(0, span / 3)
    slant = rng.uniform(-0.15, 0.15)  # the wall is not quite square to the track
    return [threat(rng, track, u + slant * (o + shift), o + shift, r)
            for o, r in zip(offsets, radii)]


def endpoints_altitude(rng, height, point, clearance, z_max):
    return r3(min(height(*point) + clearance + rng.uniform(0.3, 1.5), z_max - 0.5))


def analytic_scenario(name, kind, seed):
    rng = random.Random(seed)
    terrain = {"alpha": r3(rng.uniform(0.1, 0.4)), "beta": r3(rng.uniform(0.1, 0.4)),
               "amplitude": r3(rng.uniform(1.0, 2.5))}
    track = Track((r3(rng.uniform(0, 40)), r3(rng.uniform(0, 40))), rng.uniform(0, 2 * math.pi),
                  rng.uniform(70, 130))
    z_max = r3(max(10.0, 4 * terrain["amplitude"] + rng.uniform(1, 4)))
    clearance = r3(rng.uniform(0.1, 0.3))
    style = kind
    weights_kind = "balanced"
    if kind == "weights":
        style = rng.choice(["scatter", "wall"])
        weights_kind = ["threat-heavy", "length-heavy", "altitude-heavy", "threat-heavy"][seed % 4]
    if style == "scatter":
        threats = scatter(rng, track, rng.randint(3, 12))
        what = f"{len(threats)} threats strewn about the track"
    elif style == "wall":
        threats = wall(rng, track, rng.uniform(0.3, 0.7) * track.distance, rng.choice([-1, 1]))
        threats += scatter(rng, track, rng.randint(0, 4))
        what = "a wall of threats across the track, and others strewn about"
    else:
        threats = wall(rng, track, rng.uniform(0.25, 0.4) * track.distance, 1)
        threats += wall(rng, track, rng.uniform(0.6, 0.75) * track.distance, -1)
        what = "two walls of threats with their gaps on opposite sides of the track"
    start, goal = track.start, track.goal
    threats = [t for t in threats if clear_of([t], [start, goal], 0.5)]
    height = lambda x, y: analytic_height(terrain, x, y)
    return {
        "name": name,
        "description": f"Generated (seed {seed}, {kind}): {what}; heading "
                       f"{math.degrees(math.atan2(track.e[1], track.e[0])) % 360:.0f} deg, "
                       f"{track.distance:.0f} km, {weights_kind} weights.",
        "start": [start[0], start[1], endpoints_altitude(rng, height, start, clearance, z_max)],
        "goal": [r3(goal[0]), r3(goal[1]), endpoints_altitude(rng, height, goal, clearance, z_max)],
        "terrain": terrain,
        "weights": draw_weights(rng, weights_kind),
        "waypoints": rng.randint(16, 36),
        "bounds": {"half_width": r3(rng.uniform(30, 45)), "z_min": 0, "z_max": z_max},
        "clearance": clearance,
        "threats": threats,
    }


CELL = 0.05  # km: 50 m cells


class Dem:
    """A synthetic elevation raster over the corridor's bounding box: rolling ground, ridges
    across the track (a Gaussian profile, higher than the workspace), each cut by passes."""

    def __init__(self, rng, track, half_width):
        corners = [track.point(u, v) for u in (-2, track.distance + 2)
                   for v in (-half_width - 2, half_width + 2)]
        self.x0 = math.floor(min(c[0] for c in corners))
        self.y0 = math.floor(min(c[1] for c in corners))
        self.cols = int(math.ceil((max(c[0] for c in corners) - self.x0) / CELL))
        self.rows = int(math.ceil((max(c[1] for c in corners) - self.y0) / CELL))
        xs = self.x0 + (numpy.arange(self.cols) + 0.5) * CELL
        ys = self.y0 + (self.rows - numpy.arange(self.rows) - 0.5) * CELL  # row 0 is north
        self.x, self.y = numpy.meshgrid(xs, ys)
        dx, dy = self.x - track.start[0], self.y - track.start[1]
        self.u = dx * track.e[0] + dy * track.e[1]
        self.v = dx * track.n[0] + dy * track.n[1]
        self.height = 0.15 + 0.0 * self.x  # km
        for _ in range(4):
            k = rng.uniform(0.05, 0.3)
            phase_x, phase_y = rng.uniform(0, 6.3), rng.uniform(0, 6.3)
            self.height += rng.uniform(0.02, 0.08) * (
                numpy.sin(k * self.x + phase_x) * numpy.cos(k * self.y + phase_y) + 1)

    def ridge(self, u, slant, crest, width, passes):
        """A ridge across the track at along-track u (tilted by `slant` km of u per km of v),
        `crest` km high, `width` km wide (Gaussian sigma), cut by passes [(v, half_width)]."""
        distance = self.u - (u + slant * self.v)
        profile = numpy.exp(-(distance / width) ** 2)
        notch = numpy.ones_like(self.v)
        for v, half in passes:
            notch *= 1 - numpy.exp(-((self.v - v) / half) ** 8)  # flat-floored: a real cut
        self.height = numpy.maximum(self.height, self.height + crest * profile * notch)

    def write(self, path):
        metres = numpy.round(self.height * 1000).astype(numpy.int16)
        with tempfile.TemporaryDirectory() as scratch:
            ascii_grid = os.path.join(scratch, "dem.asc")
            with open(ascii_grid, "w") as out:
                out.write(f"ncols {self.cols}\nnrows {self.rows}\nxllcorner {self.x0}\n"
                          f"yllcorner {self.y0}\ncellsize {CELL}\n")
                numpy.savetxt(out, metres, fmt="%d")
            subprocess.run(["gdal_translate", "-q", "-ot", "Int16", "-co", "COMPRESS=DEFLATE",
                            "-co", "PREDICTOR=2", "-co", "ZLEVEL=9", ascii_grid, path],
                           check=True)
        with open(path, "rb") as f:  # GDAL stamps nothing variable into the file; check anyway
            return f.read()

    def at(self, x, y):
        col = int((x - self.x0) / CELL)
        row = self.rows - 1 - int((y - self.y0) / CELL)
        return float(self.height[row, col])


def raster_scenario(name, kind, seed, out):
    rng = random.Random(seed)
    track = Track((r3(rng.uniform(5, 30)), r3(rng.uniform(5, 30))), rng.uniform(0, 2 * math.pi),
                  rng.uniform(45, 70))
    half_width = r3(rng.uniform(10, 15))
    z_max = 3.0
    dem = Dem(rng, track, half_width)
    crest = z_max + 1.0  # above the workspace: a ridge is crossed at a pass or not at all
    pass_width = lambda: rng.uniform(0.3, 1.0)  # half-widths: passes of 0.6-2 km
    threats = []
    if kind == "ridge":
        dem.ridge(rng.uniform(0.35, 0.65) * track.distance, rng.uniform(-0.3, 0.3), crest,
                  rng.uniform(1.0, 2.5), [(rng.uniform(-0.6, 0.6) * half_width, pass_width())])
        what = "a ridge higher than the workspace with one narrow pass"
    elif kind == "maze":
        side = rng.choice([-1, 1])
        for u, s in ((0.3, side), (0.7, -side)):
            dem.ridge(u * track.distance + rng.uniform(-3, 3), rng.uniform(-0.2, 0.2), crest,
                      rng.uniform(1.0, 2.0), [(s * rng.uniform(0.3, 0.7) * half_width,
                                               pass_width())])
        what = "two ridges whose passes lie on opposite sides of the track"
    else:
        u = rng.uniform(0.4, 0.6) * track.distance
        near, far = rng.uniform(-0.2, 0.2) * half_width, rng.choice([-1, 1]) * 0.6 * half_width
        dem.ridge(u, rng.uniform(-0.2, 0.2), crest, rng.uniform(1.0, 2.0),
                  [(near, pass_width()), (far, pass_width())])
        for k in range(rng.randint(2, 3)):
            threats.append(threat(rng, track, u + rng.uniform(-6, 6), near + rng.uniform(-5, 5),
                                  rng.uniform(1.5, 3)))
        what = "a ridge with two passes, the nearer one guarded by threats"
    dem_name = f"{name}.tif"
    dem.write(os.path.join(out, dem_name))
    start, goal = track.start, track.goal
    threats = [t for t in threats if clear_of([t], [start, goal], 0.5)]
    clearance = 0.05
    return {
        "name": name,
        "description": f"Generated (seed {seed}, {kind}): {what}; 50 m DEM, heading "
                       f"{math.degrees(math.atan2(track.e[1], track.e[0])) % 360:.0f} deg, "
                       f"{track.distance:.0f} km.",
        "start": [start[0], start[1], endpoints_altitude(rng, dem.at, start, clearance, z_max)],
        "goal": [r3(goal[0]), r3(goal[1]), endpoints_altitude(rng, dem.at, goal, clearance, z_max)],
        "terrain": {"raster": dem_name, "scale": 0.001},
        "weights": draw_weights(rng, "balanced"),
        "waypoints": rng.randint(16, 36),
        "bounds": {"half_width": half_width, "z_min": 0, "z_max": z_max},
        "clearance": clearance,
        "threats": threats,
    }


def write_suite(out, keep_best_from):
    os.makedirs(out, exist_ok=True)
    for name, kind, seed in SCENARIOS:
        if kind in ("ridge", "maze", "ridge+"):
            scenario = raster_scenario(name, kind, seed, out)
        else:
            scenario = analytic_scenario(name, kind, seed)
        known = os.path.join(keep_best_from, f"{name}.json")
        if os.path.exists(known):
            with open(known) as f:
                best = json.load(f).get("best_known_cost")
            if best is not None:
                scenario["best_known_cost"] = best
        with open(os.path.join(out, f"{name}.json"), "w") as f:
            json.dump(scenario, f, indent=2)
            f.write("\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=os.path.join(SUITE, "scenarios"))
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args()
    committed = os.path.join(SUITE, "scenarios")
    if not args.check:
        write_suite(args.out, committed)
        return 0
    with tempfile.TemporaryDirectory() as scratch:
        write_suite(scratch, committed)
        differ = [f for f in sorted(os.listdir(scratch))
                  if not os.path.exists(os.path.join(committed, f))
                  or open(os.path.join(scratch, f), "rb").read()
                  != open(os.path.join(committed, f), "rb").read()]
    for f in differ:
        print(f"generate.py: {f} differs from what the generator writes", file=sys.stderr)
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
