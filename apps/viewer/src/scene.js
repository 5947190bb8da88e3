// The 3-D scene of one problem: the terrain surface, the threat cylinders, start and goal, the
// paths and a fleet's vehicles with a marker each at the current time, under orbit / pan / zoom
// controls. Coordinates are the problem's own (km, z up); the vertical exaggeration multiplies
// every z, and the shapes are rebuilt for it (shapes.js).
//
// Every solid is drawn with one unlit material over baked light (two instances of one shader
// program: the opaque solids and the translucent threats), so the first frame compiles one
// program; every run's thin path, made on request, adds a second.

import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { ShapeBuilder, linearColour } from "./shapes.js";
import { terrainColour } from "./geometry.js";
import { Flight } from "./fleet.js";

const THREAT_COLOUR = "#c00000";
const PICK_RADIUS_PX = 9;
// Sizes as shares of the scene's extent (radii, and the ends' half-side); in the 3-D view of a
// 960 × 640 window a share of 0.001 is about 0.4 px: paths about 3 px wide.
const SIZE = { tube: 0.0038, waypoint: 0.0065, ring: 0.0015, end: 0.012, marker: 0.02 };

// The box the scene covers: the terrain grid, the threats, every path and every vehicle's.
function extentOf(problem) {
  const box = { x0: Infinity, x1: -Infinity, y0: Infinity, y1: -Infinity, z0: 0, z1: 0 };
  const cover = (x, y, z, r = 0) => {
    box.x0 = Math.min(box.x0, x - r); box.x1 = Math.max(box.x1, x + r);
    box.y0 = Math.min(box.y0, y - r); box.y1 = Math.max(box.y1, y + r);
    box.z1 = Math.max(box.z1, z);
  };
  const world = problem.world;
  if (world.terrain) {
    const { x, y, z } = world.terrain;
    cover(x[0], y[0], 0);
    cover(x[x.length - 1], y[y.length - 1], 0);
    for (const row of z) for (const h of row) box.z1 = Math.max(box.z1, h);
  }
  for (const t of world.threats) cover(t.x, t.y, 0, t.radius);
  const paths = problem.runs.map((run) => run.path)
    .concat(problem.fleet ? problem.fleet.vehicles.map((v) => v.path) : []);
  for (const path of paths) for (const v of path) cover(v[0], v[1], v[2]);
  if (!Number.isFinite(box.x0)) Object.assign(box, { x0: -1, x1: 1, y0: -1, y1: 1, z1: 1 });
  box.size = Math.max(box.x1 - box.x0, box.y1 - box.y0, 1e-9);
  return box;
}

export class PathScene {
  constructor(container) {
    this.container = container;
    // The canvas at its final size before the context is made: resizing a multisampled drawing
    // buffer afterwards costs as much again under software GL.
    const canvas = document.createElement("canvas"), ratio = window.devicePixelRatio || 1;
    canvas.width = Math.floor(Math.max(1, container.clientWidth) * ratio);
    canvas.height = Math.floor(Math.max(1, container.clientHeight) * ratio);
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(ratio);
    this.renderer.setClearColor(0xf4f6f8);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener("change", () => this.requestRender());
    this.world = new THREE.Group();
    this.scene.add(this.world);
    // Transparent both, so that they share a program (three.js compiles an opaque material's
    // separately); the solids, written to the depth buffer, are drawn before the veils, in one
    // pass and without blending, as an opaque material is (three.js draws a transparent
    // double-sided one twice, back faces first).
    this.solid = new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.DoubleSide,
                                               transparent: true, blending: THREE.NoBlending,
                                               forceSinglePass: true });
    // One pass for the veils too: their layers, of one colour and opacity, blend alike in any
    // order.
    this.veil = new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.DoubleSide,
                                              transparent: true, opacity: 0.28, depthWrite: false,
                                              forceSinglePass: true });
    this.runLine = new THREE.LineBasicMaterial({ vertexColors: true, transparent: true,
                                                 opacity: 0.45 });
    // Compiles the solids' program now, on the GPU's thread, while the page builds the scene.
    const warm = new THREE.Scene().add(new THREE.Mesh(new THREE.BufferGeometry(), this.solid));
    this.renderer.compileAsync(warm, this.camera);
    this.factor = 1;
    this.time = 0;
    this.visibility = { hiddenPipelines: new Set(), hiddenVehicles: new Set(), allRuns: false,
                        terrain: true, threats: true };
    this.pending = false;
    this.afterRender = [];
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  // Replaces the content by the problem's: its world, the best path of each pipeline and a
  // fleet's vehicles (every run's path is made when first asked for: a campaign has hundreds).
  show(problem, pipelines) {
    this.problem = problem;
    this.pipelines = pipelines;
    this.extent = extentOf(problem);
    this.flights = problem.fleet
      ? problem.fleet.vehicles.map((v) => new Flight(v.path, v.speed)) : [];
    this.build();
    this.viewThreeD();
  }

  display(v) {
    return [v[0], v[1], v[2] * this.factor];
  }

  // The objects of the current problem at the current exaggeration.
  build() {
    this.world.traverse((object) => object.geometry && object.geometry.dispose());
    this.world.clear();
    this.paths = [];     // {pipeline, kind: "best" | "run", object, run}
    this.vehicles = [];  // {index, object, marker, flight, vehicle}
    const size = this.extent.size, world = this.problem.world;
    this.layers = { terrain: null, threats: new THREE.Group() };
    if (world.terrain) this.layers.terrain = this.add(this.terrain(world.terrain));
    this.world.add(this.layers.threats);
    const veils = new ShapeBuilder(), rings = new ShapeBuilder();
    const red = linearColour(THREAT_COLOUR), top = 1.15 * Math.max(this.extent.z1, 1e-9) * this.factor;
    for (const t of world.threats) {
      veils.cylinder(t.x, t.y, t.radius, 0, top, red, 40);
      for (const z of [0, top]) rings.ring(t.x, t.y, t.radius, z, SIZE.ring * size, red);
    }
    this.add(veils, this.veil, this.layers.threats).renderOrder = 1;
    this.add(rings, this.solid, this.layers.threats);
    const ends = new ShapeBuilder(), black = linearColour("#000000");
    for (const end of [world.start, world.goal].filter(Boolean))
      ends.box(this.display(end), SIZE.end * size, black);
    this.add(ends);
    for (const best of this.problem.best) this.addBestPath(this.problem.runs[best.index]);
    if (this.runPathsMade) this.addRunPaths();
    this.problem.fleet?.vehicles.forEach((vehicle, index) => this.addVehicle(vehicle, index));
    this.apply();
    this.setTime(this.time);
  }

  terrain(grid) {
    let low = Infinity, high = -Infinity;
    for (const row of grid.z) for (const h of row) { low = Math.min(low, h); high = Math.max(high, h); }
    const colour = new THREE.Color();
    const shapes = new ShapeBuilder();
    shapes.terrain(grid, this.factor, (h) => {
      const [r, g, b] = terrainColour(high > low ? (h - low) / (high - low) : 0.5);
      return colour.setRGB(r, g, b, THREE.SRGBColorSpace).clone();
    });
    return shapes;
  }

  // A mesh of the shapes in `material` (the solid one by default) under `parent`; null when
  // there are no shapes.
  add(shapes, material = this.solid, parent = this.world) {
    const geometry = shapes.geometry();
    const mesh = geometry ? new THREE.Mesh(geometry, material) : new THREE.Group();
    parent.add(mesh);
    return mesh;
  }

  polyline(path, colour) {
    const shapes = new ShapeBuilder(), size = this.extent.size;
    shapes.polyline(path.map((v) => this.display(v)), SIZE.tube * size, SIZE.waypoint * size,
                    linearColour(colour));
    return shapes;
  }

  addBestPath(run) {
    if (run.path.length < 2) return;
    const object = this.add(this.polyline(run.path, this.pipelines[run.pipeline].colour));
    this.paths.push({ pipeline: run.pipeline, kind: "best", object, run });
  }

  // Every run's path, thin and translucent: one line object per pipeline.
  addRunPaths() {
    const byPipeline = new Map();
    for (const run of this.problem.runs) {
      if (run.path.length < 2) continue;
      if (!byPipeline.has(run.pipeline)) byPipeline.set(run.pipeline, []);
      byPipeline.get(run.pipeline).push(run);
    }
    for (const [pipeline, runs] of byPipeline) {
      const positions = [], colours = [];
      const colour = linearColour(this.pipelines[pipeline].colour);
      for (const run of runs)
        for (let k = 0; k + 1 < run.path.length; k++) {
          positions.push(...this.display(run.path[k]), ...this.display(run.path[k + 1]));
          colours.push(colour.r, colour.g, colour.b, colour.r, colour.g, colour.b);
        }
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute("position", new THREE.Float32BufferAttribute(positions, 3));
      geometry.setAttribute("color", new THREE.Float32BufferAttribute(colours, 3));
      const object = new THREE.LineSegments(geometry, this.runLine);
      this.world.add(object);
      for (const run of runs) this.paths.push({ pipeline, kind: "run", object, run });
    }
    this.runPathsMade = true;
  }

  // A vehicle's path in its colour and its marker, a larger and darker ball that setTime moves.
  addVehicle(vehicle, index) {
    const object = new THREE.Group();
    this.world.add(object);
    if (vehicle.path.length >= 2) this.add(this.polyline(vehicle.path, vehicle.colour), this.solid, object);
    const ball = new ShapeBuilder();
    ball.ball([0, 0, 0], SIZE.marker * this.extent.size, linearColour(vehicle.colour).multiplyScalar(0.35));
    const marker = this.add(ball, this.solid, object);
    this.vehicles.push({ index, object, marker, flight: this.flights[index], vehicle });
  }

  // Which objects show: the paths of the pipelines and the vehicles not hidden, every run's
  // path only with allRuns, the terrain and the threats as asked.
  setVisibility(visibility) {
    Object.assign(this.visibility, visibility);
    if (this.visibility.allRuns && !this.runPathsMade) this.addRunPaths();
    this.apply();
  }

  apply() {
    const { hiddenPipelines, hiddenVehicles, allRuns, terrain, threats } = this.visibility;
    for (const p of this.paths)
      p.object.visible = !hiddenPipelines.has(p.pipeline) && (p.kind === "best" || allRuns);
    for (const v of this.vehicles) v.object.visible = !hiddenVehicles.has(v.index);
    if (this.layers.terrain) this.layers.terrain.visible = terrain;
    this.layers.threats.visible = threats;
    this.requestRender();
  }

  visiblePathCount() {
    return this.paths.filter((p) => p.object.visible).length;
  }

  visibleVehicleCount() {
    return this.vehicles.filter((v) => v.object.visible).length;
  }

  // Moves every vehicle's marker to where it is at time t (s).
  setTime(t) {
    this.time = t;
    for (const v of this.vehicles) v.marker.position.fromArray(this.display(v.flight.positionAt(t)));
    this.requestRender();
  }

  // The markers' positions as drawn, in the problem's coordinates (z without the exaggeration).
  markerPositions() {
    return this.vehicles.map(({ marker: { position: p } }) => [p.x, p.y, p.z / this.factor]);
  }

  setExaggeration(factor) {
    this.factor = factor;
    this.build();
  }

  // The camera placements: an oblique 3-D view, straight down, and from the south.
  place(offset, lookAtHeight) {
    const e = this.extent;
    const target = new THREE.Vector3((e.x0 + e.x1) / 2, (e.y0 + e.y1) / 2, lookAtHeight * this.factor);
    this.camera.near = e.size / 1000;
    this.camera.far = e.size * 20;
    this.camera.updateProjectionMatrix();
    this.camera.position.copy(target).addScaledVector(offset, e.size);
    this.controls.target.copy(target);
    this.controls.update();
    this.requestRender();
  }

  viewThreeD() { this.place(new THREE.Vector3(-0.42, -0.95, 0.72), this.extent.z1 / 3); }
  // A hair off the vertical: OrbitControls cannot orbit from exactly above.
  viewTop() { this.place(new THREE.Vector3(0, -1e-4, 1.3), 0); }
  viewSide() { this.place(new THREE.Vector3(0, -1.9, 0), this.extent.z1 / 2); }

  resize() {
    this.width = Math.max(1, this.container.clientWidth);
    this.height = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(this.width, this.height, false);
    this.camera.aspect = this.width / this.height;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  requestRender() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => { this.pending = false; this.render(); });
  }

  // Calls `callback` once, right after the next frame is drawn.
  onceRendered(callback) {
    this.afterRender.push(callback);
    this.requestRender();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
    const callbacks = this.afterRender;
    this.afterRender = [];
    for (const callback of callbacks) callback();
  }

  // The waypoint of a visible path or vehicle nearest to the canvas point (x, y) in pixels,
  // within a few pixels: {run, index, best} or {vehicle, flight, index}; null when none is that
  // close.
  pick(x, y) {
    const p = new THREE.Vector3();
    let nearest = null, distance = PICK_RADIUS_PX;
    const consider = (path, hit) => path.forEach((v, index) => {
      p.fromArray(this.display(v)).project(this.camera);
      if (p.z > 1) return;  // behind the camera
      const d = Math.hypot((p.x + 1) / 2 * this.width - x, (1 - p.y) / 2 * this.height - y);
      if (d < distance) { distance = d; nearest = { ...hit, index }; }
    });
    for (const path of this.paths)
      if (path.object.visible) consider(path.run.path, { run: path.run, best: path.kind === "best" });
    for (const v of this.vehicles)
      if (v.object.visible) consider(v.vehicle.path, { vehicle: v.vehicle, flight: v.flight });
    return nearest;
  }

  // Turns the camera around the target for `seconds` of wall time, rendering every animation
  // frame, and resolves with the frames drawn per second (the page's frame-rate hook).
  measureOrbit(seconds) {
    return new Promise((resolve) => {
      const start = performance.now();
      let frames = 0;
      this.controls.autoRotate = true;
      this.controls.autoRotateSpeed = 30;
      const frame = () => {
        this.controls.update(1 / 60);
        this.render();
        frames++;
        const elapsed = (performance.now() - start) / 1000;
        if (elapsed < seconds) requestAnimationFrame(frame);
        else { this.controls.autoRotate = false; resolve({ frames, fps: frames / elapsed }); }
      };
      requestAnimationFrame(frame);
    });
  }
}
