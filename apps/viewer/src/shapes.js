// The scene's solids as triangles with their light baked into the vertex colours, so that the
// whole scene draws with one unlit three.js material (MeshBasicMaterial, vertex colours): one
// shader program to compile before the first frame, which under software GL (SwiftShader) costs
// a few hundred milliseconds per program. The light is what a Lambert material under an ambient
// and a directional light gives, and it does not depend on the camera, so baking it is exact.
//
// Coordinates are display coordinates: the problem's x and y, and z times the vertical
// exaggeration (the shapes are rebuilt when it changes, so tubes stay round and normals true).

import * as THREE from "three";

const AMBIENT = 1.4, SUN = 2.2;  // light intensities, as three.js lights
const TO_SUN = new THREE.Vector3(-1, -2, 3).normalize();
// Faces around a path's tube: a path is a few pixels wide, and software GL pays per triangle.
const SIDES = 4;

// The unit ball as an octahedron (6 directions, 8 faces) and as one whose faces are each cut
// into four (18 directions, 32 faces); both sides are drawn, so the faces' winding does not
// matter.
const OCTAHEDRON = {
  directions: [[1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]],
  faces: [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4], [0, 1, 5], [1, 2, 5], [2, 3, 5], [3, 0, 5]],
};
const ROUND_BALL = (() => {
  const directions = [], faces = [], known = new Map();
  const at = (d) => {
    const n = d.map((c) => c / Math.hypot(...d));
    const id = n.map((c) => c.toFixed(5)).join();
    if (!known.has(id)) { known.set(id, directions.length); directions.push(n); }
    return known.get(id);
  };
  const sum = (a, b) => a.map((c, i) => c + b[i]);
  const around = [[1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]];
  for (let k = 0; k < 4; k++)
    for (const pole of [[0, 0, 1], [0, 0, -1]]) {
      const a = around[k], b = around[(k + 1) % 4];
      const ab = sum(a, b), bp = sum(b, pole), pa = sum(pole, a);
      for (const face of [[a, ab, pa], [ab, b, bp], [pa, bp, pole], [ab, bp, pa]])
        faces.push(face.map(at));
    }
  return { directions, faces };
})();

// A colour (CSS string or number) in linear RGB, as three.js keeps vertex colours.
export function linearColour(colour) {
  return new THREE.Color(colour);
}

export class ShapeBuilder {
  constructor() {
    this.positions = [];
    this.colours = [];
    this.index = [];
  }

  get vertexCount() {
    return this.positions.length / 3;
  }

  // Appends a vertex at p ([x, y, z]) lit as a surface of normal n (unit, [x, y, z]).
  vertex(p, n, colour) {
    const light = (AMBIENT + SUN * Math.max(0, n[0] * TO_SUN.x + n[1] * TO_SUN.y + n[2] * TO_SUN.z)) /
                  Math.PI;
    this.positions.push(p[0], p[1], p[2]);
    this.colours.push(colour.r * light, colour.g * light, colour.b * light);
    return this.vertexCount - 1;
  }

  triangle(a, b, c) {
    this.index.push(a, b, c);
  }

  quad(a, b, c, d) {
    this.index.push(a, b, c, a, c, d);
  }

  // The terrain grid as a surface, z scaled by `factor`, coloured per vertex by colourAt(height).
  terrain(grid, factor, colourAt) {
    const nx = grid.x.length, ny = grid.y.length, first = this.vertexCount;
    const { x, y, z } = grid;
    for (let j = 0; j < ny; j++) {
      const j0 = Math.max(0, j - 1), j1 = Math.min(ny - 1, j + 1);
      for (let i = 0; i < nx; i++) {
        // The normal from central differences (one-sided at the edges).
        const i0 = Math.max(0, i - 1), i1 = Math.min(nx - 1, i + 1);
        const dzdx = (factor * (z[j][i1] - z[j][i0])) / ((x[i1] - x[i0]) || 1);
        const dzdy = (factor * (z[j1][i] - z[j0][i])) / ((y[j1] - y[j0]) || 1);
        const length = Math.hypot(dzdx, dzdy, 1);
        this.vertex([x[i], y[j], factor * z[j][i]], [-dzdx / length, -dzdy / length, 1 / length],
                    colourAt(z[j][i]));
      }
    }
    for (let j = 0; j + 1 < ny; j++)
      for (let i = 0; i + 1 < nx; i++) {
        const a = first + j * nx + i;
        this.quad(a, a + 1, a + 1 + nx, a + nx);
      }
  }

  // A vertical cylinder's side of radius r around (x, y) from z0 to z1.
  cylinder(x, y, r, z0, z1, colour, sides = 48) {
    const first = this.vertexCount;
    for (let k = 0; k <= sides; k++) {
      const a = (2 * Math.PI * k) / sides, c = Math.cos(a), s = Math.sin(a);
      this.vertex([x + r * c, y + r * s, z0], [c, s, 0], colour);
      this.vertex([x + r * c, y + r * s, z1], [c, s, 0], colour);
    }
    for (let k = 0; k < sides; k++) {
      const a = first + 2 * k;
      this.quad(a, a + 2, a + 3, a + 1);
    }
  }

  // A straight tube of radius r from a to b (display coordinates), `sides` faces around;
  // nothing when they coincide.
  tube(a, b, r, colour, sides = SIDES) {
    const axis = new THREE.Vector3(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    if (axis.lengthSq() === 0) return;
    axis.normalize();
    const helper = Math.abs(axis.z) < 0.9 ? new THREE.Vector3(0, 0, 1) : new THREE.Vector3(1, 0, 0);
    const u = new THREE.Vector3().crossVectors(axis, helper).normalize();
    const v = new THREE.Vector3().crossVectors(axis, u);
    const first = this.vertexCount;
    for (let k = 0; k < sides; k++) {
      const angle = (2 * Math.PI * k) / sides, c = Math.cos(angle), s = Math.sin(angle);
      const n = [c * u.x + s * v.x, c * u.y + s * v.y, c * u.z + s * v.z];
      this.vertex([a[0] + r * n[0], a[1] + r * n[1], a[2] + r * n[2]], n, colour);
      this.vertex([b[0] + r * n[0], b[1] + r * n[1], b[2] + r * n[2]], n, colour);
    }
    for (let k = 0; k < sides; k++) {
      const p = first + 2 * k, q = first + 2 * ((k + 1) % sides);
      this.quad(p, q, q + 1, p + 1);
    }
  }

  // A polyline as tubes, with an octahedron of radius `ball` at every vertex (which marks the
  // waypoints and closes the joints); points in display coordinates.
  polyline(points, r, ball, colour) {
    for (let k = 0; k + 1 < points.length; k++) this.tube(points[k], points[k + 1], r, colour);
    for (const p of points) this.ball(p, ball, colour, OCTAHEDRON);
  }

  // A horizontal ring of tube radius r around (x, y) at height z (a thin tube of three faces).
  ring(x, y, radius, z, r, colour, steps = 40) {
    let previous = [x + radius, y, z];
    for (let k = 1; k <= steps; k++) {
      const a = (2 * Math.PI * k) / steps;
      const next = [x + radius * Math.cos(a), y + radius * Math.sin(a), z];
      this.tube(previous, next, r, colour, 3);
      previous = next;
    }
  }

  // A ball of radius r at p, of the given unit ball's faces.
  ball(p, r, colour, unit = ROUND_BALL) {
    const first = this.vertexCount;
    for (const n of unit.directions)
      this.vertex([p[0] + r * n[0], p[1] + r * n[1], p[2] + r * n[2]], n, colour);
    for (const [a, b, c] of unit.faces) this.triangle(first + a, first + b, first + c);
  }

  // A cube of half-size h at p, its faces lit as a box's.
  box(p, h, colour) {
    for (let axis = 0; axis < 3; axis++)
      for (const sign of [-1, 1]) {
        const n = [0, 0, 0];
        n[axis] = sign;
        const u = [0, 0, 0], v = [0, 0, 0];
        u[(axis + 1) % 3] = 1;
        v[(axis + 2) % 3] = sign;
        const corner = (su, sv) => p.map((c, i) => c + h * (n[i] + su * u[i] + sv * v[i]));
        const first = this.vertexCount;
        for (const [su, sv] of [[-1, -1], [1, -1], [1, 1], [-1, 1]])
          this.vertex(corner(su, sv), n, colour);
        this.quad(first, first + 1, first + 2, first + 3);
      }
  }

  // The triangles as one geometry (null when there are none).
  geometry() {
    if (!this.index.length) return null;
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute("position", new THREE.Float32BufferAttribute(this.positions, 3));
    geometry.setAttribute("color", new THREE.Float32BufferAttribute(this.colours, 3));
    geometry.setIndex(this.index);
    return geometry;
  }
}
