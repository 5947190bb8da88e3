// The campaign's table for one problem, a row per pipeline (the statistics `columba table`
// computes), sorted by the column whose header was clicked last; a second click reverses it.

import { formatNumber } from "./geometry.js";

const COLUMNS = [
  { key: "label", title: "pipeline", text: (v) => v },
  { key: "runs", title: "runs", text: (v) => String(v) },
  { key: "best", title: "best", text: (v) => formatNumber(v, 6) },
  { key: "median", title: "median", text: (v) => formatNumber(v, 6) },
  { key: "mean", title: "mean", text: (v) => formatNumber(v, 6) },
  { key: "ratio", title: "J / J_best", text: (v) => formatNumber(v, 4) },
  { key: "feasible", title: "feasible", text: (v) => (v === null ? "–" : `${Math.round(100 * v)} %`) },
  { key: "seconds", title: "time (s)", text: (v) => formatNumber(v, 3) },
];

// Missing values (null) sort last whichever the direction.
function compare(a, b, key, direction) {
  if (a[key] === b[key]) return 0;
  if (a[key] === null) return 1;
  if (b[key] === null) return -1;
  return (a[key] < b[key] ? -1 : 1) * direction;
}

export class SortableTable {
  constructor(table) {
    this.table = table;
    this.sortKey = "mean";
    this.direction = 1;
    this.rows = [];
  }

  // rows: [{label, colour, runs, best, median, mean, ratio, feasible, seconds}]
  show(rows) {
    this.rows = rows;
    this.draw();
  }

  sortBy(key) {
    this.direction = key === this.sortKey ? -this.direction : 1;
    this.sortKey = key;
    this.draw();
  }

  draw() {
    this.table.replaceChildren();
    const head = this.table.createTHead().insertRow();
    for (const column of COLUMNS) {
      const cell = document.createElement("th");
      const arrow = column.key === this.sortKey ? (this.direction > 0 ? " ▲" : " ▼") : "";
      cell.textContent = column.title + arrow;
      cell.addEventListener("click", () => this.sortBy(column.key));
      head.appendChild(cell);
    }
    const body = this.table.createTBody();
    const sorted = [...this.rows].sort((a, b) => compare(a, b, this.sortKey, this.direction));
    for (const row of sorted) {
      const tr = body.insertRow();
      for (const column of COLUMNS) {
        const cell = tr.insertCell();
        cell.textContent = column.text(row[column.key]);
        if (column.key === "label") cell.style.borderLeft = `6px solid ${row.colour}`;
      }
    }
  }
}
