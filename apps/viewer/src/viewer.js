// The page of `columba view`: reads the data the command inlined (the <script
// type="application/json" id="columba-data"> element), and shows per problem the 3-D scene (with
// a fleet's time slider), the convergence chart and the table. Every name from the data reaches
// the page as text (textContent), never as markup. The chart and the table are drawn after the
// scene's first frame, which is what the page is waited for.
//
// Testing hooks, on <body>: data-ready="true" once the scene's first frame is drawn, with
// data-paths, data-vehicles and data-threats the numbers of paths, vehicles and threats drawn,
// data-ready-ms the time from navigation and data-timing the times of the steps before it
// ("script" starts, "data" parsed, WebGL "context" made, "scene" built, first "frame" drawn);
// for a fleet data-time (s), data-markers (JSON: each vehicle's marker [x, y, z] at that time,
// as drawn) and data-min-separation (the least distance between two vehicles in the air then,
// or "null"); data-fps and data-frames after an automated orbit. The address's fragment sets the start state: #problem=N, #all-runs, #view=top|side,
// #time=SECONDS, #orbit=SECONDS.

import { PathScene } from "./scene.js";
import { ConvergenceChart } from "./chart.js";
import { SortableTable } from "./table.js";
import { Timeline } from "./timeline.js";
import { minimumSeparation } from "./fleet.js";
import { climbAt, formatNumber, terrainHeight, turnAt } from "./geometry.js";

// Milliseconds from navigation to each step before the first frame (the hook's data-timing).
const timing = { script: performance.now() };
const data = JSON.parse(document.getElementById("columba-data").textContent);
const options = new URLSearchParams(location.hash.slice(1));
const $ = (id) => document.getElementById(id);

const state = {
  problem: Math.min(Number(options.get("problem") || 0), data.problems.length - 1),
  hiddenPipelines: new Set(),
  hiddenVehicles: new Set(),
  allRuns: options.has("all-runs"),
  terrain: true,
  threats: true,
};

timing.data = performance.now();
const scene = new PathScene($("scene"));
timing.context = performance.now();
const chart = new ConvergenceChart($("chart"));
const table = new SortableTable($("table"));
const timeline = new Timeline({ panel: $("timeline"), slider: $("time"), play: $("play") }, showTime);
const colours = data.pipelines.map((p) => p.colour);
let panelsDrawn = false;  // the chart and the table, after the first frame

function currentProblem() {
  return data.problems[state.problem];
}

function legendEntry(text, colour, checked, onChange) {
  const item = document.createElement("li");
  const label = document.createElement("label");
  const box = document.createElement("input");
  box.type = "checkbox";
  box.checked = checked;
  box.addEventListener("change", () => onChange(box.checked));
  const swatch = document.createElement("span");
  swatch.className = "swatch";
  swatch.style.background = colour;
  label.append(box, swatch, document.createTextNode(text));
  item.appendChild(label);
  return item;
}

function buildLegend(problem) {
  const legend = $("legend");
  legend.replaceChildren();
  for (const best of problem.best) {
    const run = problem.runs[best.index];
    const pipeline = data.pipelines[run.pipeline];
    const text = `${pipeline.label} (run ${run.run}, J = ${formatNumber(run.cost, 6)})`;
    legend.appendChild(legendEntry(text, pipeline.colour, !state.hiddenPipelines.has(run.pipeline),
                                   (on) => togglePipeline(run.pipeline, on)));
  }
  problem.fleet?.vehicles.forEach((vehicle, k) => {
    const text = `${vehicle.name} (${formatNumber(vehicle.speed, 3)} km/s, lands at ` +
                 `${formatNumber(vehicle.arrival_time, 4)} s${vehicle.feasible === false ? ", infeasible" : ""})`;
    legend.appendChild(legendEntry(text, vehicle.colour, !state.hiddenVehicles.has(k), (on) => {
      if (on) state.hiddenVehicles.delete(k);
      else state.hiddenVehicles.add(k);
      refresh();
    }));
  });
  if (problem.world.terrain)
    legend.appendChild(legendEntry("terrain", "#9dbf6f", state.terrain, (on) => {
      state.terrain = on;
      refresh();
    }));
  if (problem.world.threats.length)
    legend.appendChild(legendEntry("threat (no-fly cylinder)", "rgba(192,0,0,0.4)", state.threats,
                                   (on) => { state.threats = on; refresh(); }));
}

function togglePipeline(pipeline, on) {
  if (on) state.hiddenPipelines.delete(pipeline);
  else state.hiddenPipelines.add(pipeline);
  refresh();
}

// Applies the state to the scene and the chart, and updates the hook.
function refresh() {
  const problem = currentProblem();
  scene.setVisibility(state);
  if (panelsDrawn) chart.show(problem.curves, colours, state.hiddenPipelines);
  document.body.dataset.paths = String(scene.visiblePathCount());
  document.body.dataset.vehicles = String(scene.visibleVehicleCount());
  document.body.dataset.threats = String(problem.world.threats.length);
}

function drawPanels() {
  const problem = currentProblem();
  table.show(problem.table.map((row) => ({ ...row, label: data.pipelines[row.pipeline].label,
                                            colour: data.pipelines[row.pipeline].colour })));
  chart.show(problem.curves, colours, state.hiddenPipelines);
}

// Moves the fleet to time t: the markers, the readout and the hook.
function showTime(t) {
  const fleet = currentProblem().fleet;
  if (!fleet) {
    for (const key of ["time", "markers", "minSeparation"]) delete document.body.dataset[key];
    return;
  }
  scene.setTime(t);
  const least = minimumSeparation(scene.flights, t);
  const required = fleet.separation === null ? "" : ` (to keep: ${formatNumber(fleet.separation, 4)} km)`;
  $("time-value").textContent = `t = ${formatNumber(t, 4)} s`;
  const separation = $("separation");
  separation.textContent = least === null
    ? "fewer than two vehicles in the air"
    : `least separation now ${formatNumber(least, 4)} km${required}`;
  separation.classList.toggle("violated", least !== null && fleet.separation !== null &&
                                          least < fleet.separation);
  document.body.dataset.time = String(t);
  document.body.dataset.markers = JSON.stringify(scene.markerPositions());
  document.body.dataset.minSeparation = String(least);
}

function showProblem(index) {
  state.problem = index;
  const problem = currentProblem();
  $("subtitle").textContent = [problem.label, problem.name, problem.description]
    .filter((s, k) => s && (k === 0 || s !== problem.label)).join(" — ");
  state.hiddenVehicles.clear();
  scene.show(problem, data.pipelines);
  buildLegend(problem);
  const end = Math.max(0, ...scene.flights.map((f) => (Number.isFinite(f.arrival) ? f.arrival : 0)));
  timeline.reset(problem.fleet ? end : 0, Number(options.get("time") || 0));
  if (problem.fleet) {
    const run = problem.runs[problem.fleet.run];
    $("fleet-run").textContent = `Fleet of ${data.pipelines[run.pipeline].label}, run ${run.run} ` +
                                 `(J = ${formatNumber(run.cost, 6)}):`;
  }
  if (panelsDrawn) drawPanels();
  refresh();
}

// The tooltip of a waypoint of a run's path ({run, best, index}) or of a vehicle's ({vehicle,
// flight, index}).
function tooltipText(problem, hit) {
  const { index } = hit;
  const path = hit.run ? hit.run.path : hit.vehicle.path;
  const v = path[index];
  const lines = [
    hit.run ? `${data.pipelines[hit.run.pipeline].label}, run ${hit.run.run}${hit.best ? " (best)" : ""}`
            : `${hit.vehicle.name}, at t = ${formatNumber(hit.flight.timeAt(index), 4)} s`,
    `vertex ${index} of ${path.length - 1}` +
      (index === 0 ? " (start)" : index === path.length - 1 ? " (goal)" : ""),
    `x ${formatNumber(v[0], 5)}, y ${formatNumber(v[1], 5)}, z ${formatNumber(v[2], 5)}`,
  ];
  if (problem.world.terrain)
    lines.push(`above terrain ${formatNumber(v[2] - terrainHeight(problem.world.terrain, v[0], v[1]), 4)}`);
  const turn = turnAt(path, index), climb = climbAt(path, index);
  if (turn !== null) lines.push(`turn ${formatNumber(turn, 3)}°`);
  if (climb !== null) lines.push(`climb ${formatNumber(climb, 3)}°`);
  return lines.join("\n");
}

function onPointerMove(event) {
  const tooltip = $("tooltip");
  const bounds = $("scene").getBoundingClientRect();
  const x = event.clientX - bounds.left, y = event.clientY - bounds.top;
  const hit = scene.pick(x, y);
  tooltip.hidden = !hit;
  if (!hit) return;
  tooltip.textContent = tooltipText(currentProblem(), hit);
  tooltip.style.left = `${x + 14}px`;
  tooltip.style.top = `${y + 14}px`;
}

function wireControls() {
  const select = $("problem");
  data.problems.forEach((problem, k) => select.add(new Option(problem.label, String(k))));
  select.value = String(state.problem);
  select.disabled = data.problems.length < 2;
  select.addEventListener("change", () => showProblem(Number(select.value)));
  $("view-top").addEventListener("click", () => scene.viewTop());
  $("view-side").addEventListener("click", () => scene.viewSide());
  $("view-3d").addEventListener("click", () => scene.viewThreeD());
  const slider = $("exaggeration");
  slider.addEventListener("input", () => {
    scene.setExaggeration(Number(slider.value));
    $("exaggeration-value").textContent = `${slider.value}×`;
  });
  const allRuns = $("all-runs");
  allRuns.checked = state.allRuns;
  allRuns.addEventListener("change", () => { state.allRuns = allRuns.checked; refresh(); });
  $("scene").addEventListener("pointermove", onPointerMove);
}

function start() {
  document.title = `${data.title} — Columba`;
  $("title").textContent = data.title;
  wireControls();
  showProblem(state.problem);
  if (options.get("view") === "top") scene.viewTop();
  if (options.get("view") === "side") scene.viewSide();
  timing.scene = performance.now();
  // Ready once the first frame with the scene has been drawn; then the chart and the table.
  scene.onceRendered(() => {
    timing.frame = performance.now();
    document.body.dataset.timing = Object.entries(timing).map(([k, ms]) => `${k} ${ms.toFixed(0)}`).join(", ");
    document.body.dataset.readyMs = timing.frame.toFixed(0);
    document.body.dataset.ready = "true";
    panelsDrawn = true;
    drawPanels();
    if (options.has("orbit"))
      scene.measureOrbit(Number(options.get("orbit")) || 3).then(({ frames, fps }) => {
        document.body.dataset.frames = String(frames);
        document.body.dataset.fps = fps.toFixed(1);
      });
  });
}

start();
