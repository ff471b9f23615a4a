#include "tools/monitor/web_page.hpp"

namespace sgraphs::monitor {

const std::string& webPage() {
  static const std::string page = R"html(<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>sgraphs-monitor</title>
<style>
body { margin: 0; font: 12px sans-serif; background: #ffffff; color: #222; overflow: hidden; }
#map { position: absolute; left: 0; top: 0; width: 800px; height: 600px; background: #ffffff; }
#side { position: absolute; left: 815px; top: 4px; right: 4px; overflow: hidden; white-space: nowrap; }
table { border-collapse: collapse; }
td, th { padding: 2px 4px; border-bottom: 1px solid #ddd; text-align: right; }
td:first-child, th:first-child { text-align: left; }
.swatch { display: inline-block; width: 10px; height: 10px; margin-right: 4px; }
.dead { color: #999; }
h3 { margin: 10px 0 4px 0; font-size: 14px; }
</style></head>
<body>
<svg id="map" xmlns="http://www.w3.org/2000/svg" width="800" height="600" shape-rendering="crispEdges"></svg>
<div id="side">
<div id="title">sgraphs-monitor</div>
<h3>Agents</h3><table id="agents"></table>
<h3>Links from the reference</h3><div id="chains"></div>
<h3>Rejected samples</h3><div id="rejected"></div>
<div id="updated"></div>
</div>
<script>
"use strict";
const W = 800, H = 600, NS = "http://www.w3.org/2000/svg";
const query = new URLSearchParams(location.search);
const fixed = (query.get("bbox") || "").split(",").map(Number);
const hasFixed = fixed.length === 4 && fixed.every(Number.isFinite) && fixed[2] > fixed[0] && fixed[3] > fixed[1];

function roomCorners(r) {
  const c = Math.cos(r.yaw_rad), s = Math.sin(r.yaw_rad), hx = r.size_x_m / 2, hy = r.size_y_m / 2;
  return [[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]].map(([u, v]) =>
    [r.centre[0] + c * u - s * v, r.centre[1] + s * u + c * v]);
}

function windowOf(scene) {
  if (hasFixed) return fixed;
  const xs = [], ys = [];
  for (const r of scene.rooms) for (const [x, y] of roomCorners(r)) { xs.push(x); ys.push(y); }
  for (const w of scene.walls) { xs.push(w.a[0], w.b[0]); ys.push(w.a[1], w.b[1]); }
  for (const t of scene.trajectories) for (const p of t.points) { xs.push(p[0]); ys.push(p[1]); }
  if (xs.length === 0) return [-10, -10, 10, 10];
  return [Math.min(...xs) - 1, Math.min(...ys) - 1, Math.max(...xs) + 1, Math.max(...ys) + 1];
}

// A room's fill: its agent's colour halfway to white (opaque, so overlaps never blend), so that
// the walls on top, in the full colour, stay visible.
function tint(hex) {
  const half = i => Math.round((parseInt(hex.substr(i, 2), 16) + 255) / 2).toString(16).padStart(2, "0");
  return "#" + half(1) + half(3) + half(5);
}

function element(name, attributes) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, v);
  return e;
}

function drawScene(scene) {
  const [x0, y0, x1, y1] = windowOf(scene);
  const s = Math.min(W / (x1 - x0), H / (y1 - y0));
  const ox = (W - s * (x1 - x0)) / 2, oy = (H - s * (y1 - y0)) / 2;
  const px = x => ox + s * (x - x0), py = y => oy + s * (y1 - y);
  const svg = document.getElementById("map");
  while (svg.firstChild) svg.removeChild(svg.firstChild);
  const rooms = scene.rooms.slice().sort((a, b) => a.agent < b.agent ? -1 : a.agent > b.agent ? 1 : a.id - b.id);
  for (const r of rooms) {
    const points = roomCorners(r).map(([x, y]) => px(x).toFixed(2) + "," + py(y).toFixed(2)).join(" ");
    svg.appendChild(element("polygon", {points: points, fill: tint(r.colour), stroke: "none"}));
  }
  for (const w of scene.walls) {
    svg.appendChild(element("line", {x1: px(w.a[0]), y1: py(w.a[1]), x2: px(w.b[0]), y2: py(w.b[1]),
                                     stroke: w.colour, "stroke-width": 2}));
  }
  // Trajectories on top, in the full colour, as map.svg draws the robot's.
  for (const t of scene.trajectories) {
    const points = t.points.map(p => px(p[0]).toFixed(2) + "," + py(p[1]).toFixed(2)).join(" ");
    svg.appendChild(element("polyline", {points: points, fill: "none", stroke: t.colour, "stroke-width": 3,
                                         "stroke-linejoin": "round", "stroke-linecap": "round"}));
  }
  document.getElementById("title").textContent = "sgraphs-monitor: merged map in " + scene.frame +
    " (" + scene.rooms.length + " rooms, " + scene.walls.length + " walls, " + scene.trajectories.length +
    " trajectories)";
}

function cell(row, text, tag) {
  const c = document.createElement(tag || "td");
  c.textContent = text;
  row.appendChild(c);
  return c;
}

function drawFleet(fleet) {
  const table = document.getElementById("agents");
  table.textContent = "";
  const head = document.createElement("tr");
  for (const h of ["agent", "state", "age s", "keyframes", "rooms", "planes", "linked with", "bytes/s"]) cell(head, h, "th");
  table.appendChild(head);
  for (const a of fleet.agents) {
    const row = document.createElement("tr");
    if (!a.alive) row.className = "dead";
    const name = cell(row, "");
    const swatch = document.createElement("span");
    swatch.className = "swatch";
    swatch.style.background = a.colour;
    name.appendChild(swatch);
    name.appendChild(document.createTextNode(a.name + (a.name === fleet.reference ? " (ref)" : "")));
    cell(row, a.alive ? a.state : "gone");
    cell(row, a.age_s.toFixed(1));
    cell(row, a.keyframes);
    cell(row, a.rooms);
    cell(row, a.planes);
    cell(row, a.linked.join(", ") || "-");
    let bytes = 0;
    for (const t of Object.values(a.topics)) bytes += t.bytes_per_s;
    cell(row, bytes.toFixed(0));
    table.appendChild(row);
  }
  document.getElementById("chains").textContent = fleet.chains.length === 0 ? "none" :
    fleet.chains.map(c => c.from + " \u2192 " + c.to + (c.via.length ? " via " + c.via.join(", ") : " direct")).join("; ");
  const rejected = Object.entries(fleet.rejected);
  document.getElementById("rejected").textContent = rejected.length === 0 ? "none" :
    rejected.map(([k, v]) => k + " " + v).join(", ");
  document.getElementById("updated").textContent = "updated " + new Date().toLocaleTimeString();
}

async function update() {
  try {
    const [scene, fleet] = await Promise.all([fetch("/scene.json").then(r => r.json()),
                                              fetch("/fleet.json").then(r => r.json())]);
    drawScene(scene);
    drawFleet(fleet);
  } catch (e) {
    document.getElementById("updated").textContent = "monitor unreachable: " + e;
  }
}
update();
setInterval(update, 1000);
</script>
</body></html>
)html";
  return page;
}

}  // namespace sgraphs::monitor
