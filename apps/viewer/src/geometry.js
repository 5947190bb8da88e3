// The numbers a tooltip shows and the terrain's colours, computed from the page's data the way the
// figures of `columba plot` compute them (apps/columba/plot/world.cpp, plot/paths.cpp).

// The cell of a sorted axis that holds `value` and the fraction across it, clamped to the grid.
function locate(axis, value) {
  if (axis.length === 1) return [0, 0];
  let i = 0;
  while (i + 2 < axis.length && axis[i + 1] <= value) i++;
  const t = (value - axis[i]) / (axis[i + 1] - axis[i]);
  return [i, Math.min(1, Math.max(0, t))];
}

// The terrain height at (x, y): bilinear between grid points, held at the edge outside the grid.
export function terrainHeight(grid, x, y) {
  const [i, tx] = locate(grid.x, x);
  const [j, ty] = locate(grid.y, y);
  const i1 = Math.min(i + 1, grid.x.length - 1);
  const j1 = Math.min(j + 1, grid.y.length - 1);
  const low = grid.z[j][i] * (1 - tx) + grid.z[j][i1] * tx;
  const high = grid.z[j1][i] * (1 - tx) + grid.z[j1][i1] * tx;
  return low * (1 - ty) + high * ty;
}

const DEGREES = 180 / Math.PI;

// The turn at vertex k: the angle between the horizontal directions of the segments before and
// after it (the problem's max_turn_deg is the largest of these); null at the ends.
export function turnAt(path, k) {
  if (k === 0 || k === path.length - 1) return null;
  const ax = path[k][0] - path[k - 1][0], ay = path[k][1] - path[k - 1][1];
  const bx = path[k + 1][0] - path[k][0], by = path[k + 1][1] - path[k][1];
  if ((ax === 0 && ay === 0) || (bx === 0 && by === 0)) return null;
  return Math.atan2(Math.abs(ax * by - ay * bx), ax * bx + ay * by) * DEGREES;
}

// The climb angle of the segment that arrives at vertex k (negative when it descends); null at
// the start.
export function climbAt(path, k) {
  if (k === 0) return null;
  const dx = path[k][0] - path[k - 1][0], dy = path[k][1] - path[k - 1][1];
  return Math.atan2(path[k][2] - path[k - 1][2], Math.hypot(dx, dy)) * DEGREES;
}

// The terrain palette of the static figures: dark green valleys, light green, sand, brown peaks.
const PALETTE = [
  [0, [0x31, 0x69, 0x4b]],
  [0.35, [0x9d, 0xbf, 0x6f]],
  [0.65, [0xe3, 0xd2, 0x9b]],
  [1, [0x9c, 0x76, 0x50]],
];

// The palette's colour at t in [0, 1], as three numbers in [0, 1].
export function terrainColour(t) {
  const s = Math.min(1, Math.max(0, t));
  let k = 1;
  while (k < PALETTE.length - 1 && PALETTE[k][0] < s) k++;
  const [t0, c0] = PALETTE[k - 1];
  const [t1, c1] = PALETTE[k];
  const f = (s - t0) / (t1 - t0);
  return c0.map((c, i) => (c + f * (c1[i] - c)) / 255);
}

// A number for people: a few significant digits, no exponent for ordinary sizes.
export function formatNumber(value, digits = 4) {
  if (value === null || value === undefined) return "–";
  if (!Number.isFinite(value)) return String(value);
  const magnitude = Math.abs(value);
  if (magnitude !== 0 && (magnitude >= 1e6 || magnitude < 1e-3)) return value.toExponential(digits - 1);
  return Number(value.toPrecision(digits)).toString();
}
