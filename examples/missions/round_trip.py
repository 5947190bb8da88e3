# Round trip of every format: for a run record and its exported missions (columba export RUN --out DIR
# --format all), evaluate --mission on each file and compare its vertices with the run's.
# Usage: python3 round_trip.py COLUMBA SCENARIO RUN.json DIR
import json, subprocess, sys, math
B, scen, run, outdir = sys.argv[1:5]
rep = json.load(open(run))["report"]
def verts(r): return [r["start"]] + r["waypoints"] + [r["goal"]]
ref = verts(rep)
for ext in ["plan", "waypoints", "kml", "geojson", "gpx"]:
    out = subprocess.run([B, "evaluate", "--problem", "uav_path", "--problem-opt", "scenario=" + scen,
                          "--mission", f"{outdir}/mission.{ext}"], capture_output=True, text=True, check=True).stdout
    r = json.loads(out)
    v = verts(r)
    dh = max(math.hypot(a[0]-b[0], a[1]-b[1]) for a, b in zip(v, ref)) * 1e6
    dz = max(abs(a[2]-b[2]) for a, b in zip(v, ref)) * 1e6
    print(f"{ext:10s} cost {r['cost']:.10g} (run {rep['cost']:.10g})  max horizontal {dh:.3g} mm  max vertical {dz:.3g} mm")
