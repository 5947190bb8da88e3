// A fleet's vehicles in time (docs/spec.md §5.2): every vehicle leaves its start at t = 0 and
// flies its path at its constant speed v along the 3-D arc length, so at time t it is at arc
// length σ = v·t; it lands at its goal at T = S / v (S the path's length) and stays there.
// Zero-length segments are passed in no time.

export class Flight {
  // path: [[x, y, z], ...] start to goal; speed: km/s.
  constructor(path, speed) {
    this.path = path;
    this.speed = speed;
    this.arc = [0];  // the arc length at each vertex
    for (let e = 0; e + 1 < path.length; e++)
      this.arc.push(this.arc[e] + Math.hypot(path[e + 1][0] - path[e][0],
                                             path[e + 1][1] - path[e][1],
                                             path[e + 1][2] - path[e][2]));
    this.length = this.arc[this.arc.length - 1];
    this.arrival = speed > 0 ? this.length / speed : Infinity;
  }

  // Whether the vehicle is still flying at time t (it lands at T).
  inAir(t) {
    return t <= this.arrival;
  }

  // The position at time t as [x, y, z]: at the start before t = 0, at the goal after T.
  positionAt(t) {
    const sigma = Math.min(Math.max(this.speed * t, 0), this.length);
    let e = 0;
    while (e + 2 < this.arc.length && this.arc[e + 1] <= sigma) e++;
    const a = this.path[e], b = this.path[e + 1] || a;
    const l = this.arc[e + 1] - this.arc[e];
    const lambda = l > 0 ? Math.min(1, (sigma - this.arc[e]) / l) : 1;
    return [0, 1, 2].map((i) => a[i] + lambda * (b[i] - a[i]));
  }

  // The time at which the vehicle passes vertex k.
  timeAt(k) {
    return this.speed > 0 ? this.arc[k] / this.speed : 0;
  }
}

// The least 3-D distance at time t between two vehicles both still in the air (the pairs the
// separation rows of §5.3 constrain); null when fewer than two are flying.
export function minimumSeparation(flights, t) {
  let least = null;
  const positions = flights.map((f) => f.positionAt(t));
  for (let i = 0; i < flights.length; i++) {
    if (!flights[i].inAir(t)) continue;
    for (let j = i + 1; j < flights.length; j++) {
      if (!flights[j].inAir(t)) continue;
      const p = positions[i], q = positions[j];
      const d = Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
      if (least === null || d < least) least = d;
    }
  }
  return least;
}
