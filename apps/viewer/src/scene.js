// The 3-D scene of one problem: the terrain surface, the threat cylinders, start and goal, and
// the paths, under orbit / pan / zoom controls. Coordinates are the problem's own (km, z up); the
// vertical exaggeration scales the whole world along z, so the paths stay on their terrain.

import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { Line2 } from "three/examples/jsm/lines/Line2.js";
import { LineGeometry } from "three/examples/jsm/lines/LineGeometry.js";
import { LineMaterial } from "three/examples/jsm/lines/LineMaterial.js";
import { terrainColour } from "./geometry.js";

const THREAT_COLOUR = 0xc00000;
const PICK_RADIUS_PX = 9;

// The box the scene covers: the terrain grid, the threats and every path.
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
  for (const run of problem.runs) for (const v of run.path) cover(v[0], v[1], v[2]);
  if (!Number.isFinite(box.x0)) Object.assign(box, { x0: -1, x1: 1, y0: -1, y1: 1, z1: 1 });
  box.size = Math.max(box.x1 - box.x0, box.y1 - box.y0, 1e-9);
  return box;
}

function terrainMesh(grid) {
  const nx = grid.x.length, ny = grid.y.length;
  let low = Infinity, high = -Infinity;
  for (const row of grid.z) for (const h of row) { low = Math.min(low, h); high = Math.max(high, h); }
  const positions = new Float32Array(nx * ny * 3);
  const colours = new Float32Array(nx * ny * 3);
  const colour = new THREE.Color();
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const k = j * nx + i, h = grid.z[j][i];
      positions.set([grid.x[i], grid.y[j], h], 3 * k);
      const [r, g, b] = terrainColour(high > low ? (h - low) / (high - low) : 0.5);
      colour.setRGB(r, g, b, THREE.SRGBColorSpace);
      colours.set([colour.r, colour.g, colour.b], 3 * k);
    }
  }
  const index = [];
  for (let j = 0; j + 1 < ny; j++) {
    for (let i = 0; i + 1 < nx; i++) {
      const a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      index.push(a, b, d, a, d, c);
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute("position", new THREE.BufferAttribute(positions, 3));
  geometry.setAttribute("color", new THREE.BufferAttribute(colours, 3));
  geometry.setIndex(index);
  geometry.computeVertexNormals();
  const material = new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide });
  return new THREE.Mesh(geometry, material);
}

// A translucent no-fly cylinder from the ground to `top`, with rings at both ends.
function threatCylinder(threat, top) {
  const group = new THREE.Group();
  const geometry = new THREE.CylinderGeometry(threat.radius, threat.radius, top, 48, 1, false);
  geometry.rotateX(Math.PI / 2);
  geometry.translate(threat.x, threat.y, top / 2);
  const material = new THREE.MeshLambertMaterial({
    color: THREAT_COLOUR, transparent: true, opacity: 0.28, depthWrite: false,
    side: THREE.DoubleSide,
  });
  group.add(new THREE.Mesh(geometry, material));
  const ring = [];
  for (let k = 0; k < 48; k++) {
    const a = (2 * Math.PI * k) / 48;
    ring.push(new THREE.Vector3(threat.x + threat.radius * Math.cos(a),
                                threat.y + threat.radius * Math.sin(a), 0));
  }
  for (const z of [0, top]) {
    const points = ring.map((p) => new THREE.Vector3(p.x, p.y, z));
    const line = new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints(points),
                                    new THREE.LineBasicMaterial({ color: THREAT_COLOUR }));
    group.add(line);
  }
  return group;
}

function pointCloud(vertices, colour, size) {
  const geometry = new THREE.BufferGeometry().setFromPoints(
    vertices.map((v) => new THREE.Vector3(v[0], v[1], v[2])));
  const material = new THREE.PointsMaterial({ color: colour, size, sizeAttenuation: false });
  return new THREE.Points(geometry, material);
}

export class PathScene {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setClearColor(0xf4f6f8);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.add(new THREE.AmbientLight(0xffffff, 1.4));
    const sun = new THREE.DirectionalLight(0xffffff, 2.2);
    sun.position.set(-1, -2, 3);
    this.scene.add(sun);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener("change", () => this.requestRender());
    this.world = new THREE.Group();
    this.scene.add(this.world);
    this.layers = { terrain: null, threats: null, ends: null };
    this.paths = [];  // {pipeline, kind: "best" | "run", object, points, info}
    this.pending = false;
    this.lineMaterials = [];
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  // Replaces the content by the problem's: its world and the best path of each pipeline (every
  // run's path is made when first asked for: a campaign has hundreds).
  show(problem, pipelines) {
    this.world.clear();
    this.paths = [];
    this.lineMaterials = [];
    this.problem = problem;
    this.pipelines = pipelines;
    this.runPathsMade = false;
    this.extent = extentOf(problem);
    const { world } = problem;
    this.layers.terrain = world.terrain ? terrainMesh(world.terrain) : null;
    const top = 1.15 * Math.max(this.extent.z1, 1e-9);
    this.layers.threats = new THREE.Group();
    for (const threat of world.threats) this.layers.threats.add(threatCylinder(threat, top));
    const ends = [world.start, world.goal].filter(Boolean);
    this.layers.ends = ends.length ? pointCloud(ends, 0x000000, 12) : null;
    for (const layer of Object.values(this.layers)) if (layer) this.world.add(layer);
    for (const best of problem.best) this.addBestPath(problem.runs[best.index], pipelines);
    this.threatCount = world.threats.length;
    this.viewThreeD();
  }

  addBestPath(run, pipelines) {
    if (run.path.length < 2) return;
    const colour = pipelines[run.pipeline].colour;
    const geometry = new LineGeometry();
    geometry.setPositions(run.path.flat());
    const material = new LineMaterial({ color: colour, linewidth: 3, worldUnits: false });
    material.resolution.set(this.width, this.height);
    this.lineMaterials.push(material);
    const line = new Line2(geometry, material);
    line.computeLineDistances();
    const group = new THREE.Group();
    group.add(line, pointCloud(run.path, colour, 6));
    this.world.add(group);
    this.paths.push({ pipeline: run.pipeline, kind: "best", object: group, run });
  }

  addRunPath(run, pipelines) {
    if (run.path.length < 2) return;
    const colour = pipelines[run.pipeline].colour;
    const points = run.path.map((v) => new THREE.Vector3(v[0], v[1], v[2]));
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points),
                                new THREE.LineBasicMaterial({ color: colour, transparent: true,
                                                              opacity: 0.45 }));
    this.world.add(line);
    this.paths.push({ pipeline: run.pipeline, kind: "run", object: line, run });
  }

  // Which paths show: those of the pipelines not hidden, every run's only with allRuns.
  setVisibility({ hiddenPipelines, allRuns, terrain, threats }) {
    if (allRuns && !this.runPathsMade) {
      for (const run of this.problem.runs) this.addRunPath(run, this.pipelines);
      this.runPathsMade = true;
    }
    for (const p of this.paths)
      p.object.visible = !hiddenPipelines.has(p.pipeline) && (p.kind === "best" || allRuns);
    if (this.layers.terrain) this.layers.terrain.visible = terrain;
    if (this.layers.threats) this.layers.threats.visible = threats;
    this.requestRender();
  }

  visiblePathCount() {
    return this.paths.filter((p) => p.object.visible).length;
  }

  setExaggeration(factor) {
    this.world.scale.z = factor;
    this.requestRender();
  }

  // The camera placements: an oblique 3-D view, straight down, and from the south.
  place(offset, lookAtHeight) {
    const e = this.extent, f = this.world.scale.z;
    const target = new THREE.Vector3((e.x0 + e.x1) / 2, (e.y0 + e.y1) / 2, lookAtHeight * f);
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
    for (const m of this.lineMaterials) m.resolution.set(this.width, this.height);
    this.requestRender();
  }

  requestRender() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => { this.pending = false; this.render(); });
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }

  // The waypoint of a visible path nearest to the canvas point (x, y) in pixels, within a few
  // pixels: {run, index, best}; null when none is that close.
  pick(x, y) {
    this.world.updateMatrixWorld();
    const p = new THREE.Vector3();
    let nearest = null, distance = PICK_RADIUS_PX;
    for (const path of this.paths) {
      if (!path.object.visible) continue;
      path.run.path.forEach((v, index) => {
        p.set(v[0], v[1], v[2]).applyMatrix4(this.world.matrixWorld).project(this.camera);
        if (p.z > 1) return;  // behind the camera
        const d = Math.hypot((p.x + 1) / 2 * this.width - x, (1 - p.y) / 2 * this.height - y);
        if (d < distance) { distance = d; nearest = { run: path.run, index, best: path.kind === "best" }; }
      });
    }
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
