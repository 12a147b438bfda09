"""The mission timeline as one self-contained HTML page: scrub through the ticks and see the tree's
statuses, the blackboard entries that changed and the robot on the map.

    html = timeline_html(recorder.to_json(), grid=session.grid, map_doc=smap.to_json(), result=result)
    data = read_timeline_data(html)   # the embedded JSON back, for tests and scripts

Everything is inline (CSS, script, the occupancy grid as a base64 PNG, the data as JSON in a
``<script type="application/json">``): the page opens from disk with no network. The map is drawn
on a canvas: grid, rooms, furniture and objects as the map stood at the end of the mission, then,
at the selected tick, the path so far, the plan and goal being followed, the surfaces inspected
so far (numbered in order) and the robot with its heading.
"""

from __future__ import annotations

import base64
import html as html_escape
import json
import math
import re
from collections.abc import Mapping
from typing import Any

from executive.messages import OccupancyGrid

_DATA_ID = "timeline-data"
_ROBOT_RADIUS_M = 0.275


def _json_safe(value: Any) -> Any:
    """Floats that JSON cannot hold (nan, inf) become null; anything odd becomes its str."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if value is None or isinstance(value, (bool, int, str)):
        return value
    if isinstance(value, Mapping):
        return {str(k): _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    try:
        number = float(value)  # numpy scalars
    except (TypeError, ValueError):
        return str(value)
    return number if math.isfinite(number) else None


def _round(values: Any, digits: int = 3) -> list[float]:
    return [round(float(v), digits) for v in values]


def map_data(grid: OccupancyGrid | None, doc: Mapping[str, Any] | None) -> dict[str, Any]:
    """What the page's canvas draws: the grid as a PNG (one pixel a cell) and the map's items,
    without what the page does not show (semantic vectors, memory totals)."""
    from perception.map_drawing import inspection_markers

    doc = doc or {}
    out: dict[str, Any] = {"grid": None, "rooms": [], "furniture": [], "objects": [], "markers": {}}
    if grid is not None:
        from executive.map_output import grid_png

        rows, cols = grid.shape
        out["grid"] = {
            "png": base64.b64encode(grid_png(grid, scale=1)).decode("ascii"),
            "origin": _round(grid.origin_m[:2]),
            "resolution_m": float(grid.resolution_m),
            "rows": int(rows),
            "cols": int(cols),
        }
    for room in doc.get("rooms", []):
        out["rooms"].append({"id": room.get("id"), "label": room.get("label"),
                             "confidence": room.get("confidence"),
                             "polygon": [_round(p, 2) for p in room.get("polygon") or []],
                             "center": _round(room.get("mbr", {}).get("center", [0.0, 0.0]), 2)})
    for item in doc.get("furniture", []):
        out["furniture"].append({"id": item.get("id"), "label": item.get("label"), "room": item.get("room"),
                                 "pose": _round(item["pose"][:3]), "size": _round(item["size"][:2])})
    for obj in doc.get("objects", []):
        out["objects"].append({"id": obj.get("id"), "label": obj.get("label"), "on": obj.get("on"),
                               "position": _round(obj["position"][:2])})
    every_piece = [item["id"] for item in doc.get("furniture", [])]
    out["markers"] = {m.furniture_id: [round(m.x_m, 3), round(m.y_m, 3)]
                      for m in inspection_markers(doc, every_piece)}
    return out


def timeline_html(
    timeline: Mapping[str, Any],
    *,
    grid: OccupancyGrid | None = None,
    map_doc: Mapping[str, Any] | None = None,
    result: Mapping[str, Any] | None = None,
    title: str | None = None,
) -> str:
    """The page for ``timeline`` (``TimelineRecorder.to_json()``); see the module docstring."""
    data = {"timeline": timeline, "map": map_data(grid, map_doc), "result": result or {}}
    payload = json.dumps(_json_safe(data), separators=(",", ":"), ensure_ascii=False, allow_nan=False)
    # Inside <script> only "</script" or "<!--" could end the block early: escape every "<".
    payload = payload.replace("<", "\\u003c")
    heading = title or (f"errand: {result.get('command')}" if result and result.get("command") else "errand mission")
    return (_PAGE.replace("__TITLE__", html_escape.escape(heading))
            .replace("__DATA_ID__", _DATA_ID)
            .replace("__ROBOT_RADIUS__", repr(_ROBOT_RADIUS_M))
            .replace("__DATA__", payload))


def read_timeline_data(page: str) -> dict[str, Any]:
    """The JSON a page written by ``timeline_html`` embeds: {"timeline", "map", "result"}."""
    match = re.search(rf'<script type="application/json" id="{_DATA_ID}">(.*?)</script>', page, re.S)
    if match is None:
        raise ValueError("no embedded timeline data in this page")
    return json.loads(match.group(1))


_PAGE = r"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>__TITLE__</title>
<style>
  :root { --success: #9be59b; --failure: #f29b9b; --running: #9bc3f2; --invalid: #e6e6e6;
          --ink: #1d1d1f; --muted: #6b6b70; --line: #d8d8dc; --accent: #e4007c; }
  * { box-sizing: border-box; }
  body { margin: 0; font: 13px/1.4 system-ui, -apple-system, "Segoe UI", sans-serif; color: var(--ink);
         background: #f6f6f8; }
  header { padding: 10px 16px 6px; background: #fff; border-bottom: 1px solid var(--line); }
  h1 { font-size: 16px; margin: 0 0 4px; }
  h2 { font-size: 13px; margin: 0 0 6px; color: var(--muted); text-transform: uppercase; letter-spacing: .04em; }
  #summary { color: var(--muted); }
  #summary b { color: var(--ink); }
  .badge { display: inline-block; padding: 0 6px; border-radius: 4px; font-weight: 600; color: var(--ink); }
  #controls { position: sticky; top: 0; z-index: 2; display: flex; flex-wrap: wrap; gap: 6px; align-items: center;
              padding: 8px 16px; background: #fff; border-bottom: 1px solid var(--line); }
  #controls button { font: inherit; min-width: 32px; padding: 3px 8px; border: 1px solid var(--line);
                     border-radius: 5px; background: #fafafa; cursor: pointer; }
  #controls button:hover { background: #eee; }
  #scrub { flex: 1 1 320px; accent-color: var(--accent); }
  #clock { font-variant-numeric: tabular-nums; min-width: 210px; }
  #events { padding: 4px 16px; min-height: 24px; color: var(--muted); background: #fbfbfc;
            border-bottom: 1px solid var(--line); }
  main { display: grid; grid-template-columns: minmax(300px, 2fr) minmax(320px, 3fr); gap: 12px; padding: 12px 16px; }
  section { background: #fff; border: 1px solid var(--line); border-radius: 8px; padding: 10px; min-width: 0; }
  #tree { max-height: 70vh; overflow: auto; font-size: 12.5px; }
  .node { display: flex; gap: 6px; align-items: baseline; padding: 1px 4px; border-radius: 3px; margin: 1px 0;
          white-space: nowrap; border: 1px solid transparent; }
  .node .sym { color: var(--muted); width: 1.2em; text-align: center; flex: none; }
  .node .msg { color: var(--muted); overflow: hidden; text-overflow: ellipsis; }
  .node.changed { border-color: var(--ink); }
  .s-SUCCESS { background: var(--success); } .s-FAILURE { background: var(--failure); }
  .s-RUNNING { background: var(--running); } .s-INVALID { background: var(--invalid); }
  #map { width: 100%; display: block; border-radius: 4px; background: #fff; }
  #mapInfo { color: var(--muted); min-height: 1.4em; margin-top: 4px; }
  #bbPane { margin: 0 16px 16px; }
  #bbPane label { text-transform: none; letter-spacing: 0; color: var(--ink); font-weight: normal; margin-left: 12px; }
  table { border-collapse: collapse; width: 100%; table-layout: fixed; font-size: 12px; }
  th, td { text-align: left; vertical-align: top; padding: 3px 6px; border-bottom: 1px solid #eee; }
  th { color: var(--muted); font-weight: 600; }
  td { font-family: ui-monospace, "SFMono-Regular", Menlo, Consolas, monospace; word-break: break-all; }
  td.key { width: 22%; color: #2a4a8a; word-break: normal; }
  td.when { width: 9%; color: var(--muted); }
  tr.gone td { color: var(--muted); text-decoration: line-through; }
  tr.changed td { background: #fff6d5; }
  footer { padding: 0 16px 16px; color: var(--muted); }
  kbd { border: 1px solid var(--line); border-bottom-width: 2px; border-radius: 3px; padding: 0 4px; background: #fff; }
  @media (max-width: 900px) { main { grid-template-columns: 1fr; } }
</style>
</head>
<body>
<header><h1 id="title">__TITLE__</h1><div id="summary"></div></header>
<div id="controls">
  <button id="first" title="first tick (Home)">&#x23EE;</button>
  <button id="prevChange" title="previous status change ([)">&#x21E4;</button>
  <button id="prev" title="previous tick (&#x2190;)">&#x25C0;</button>
  <button id="play" title="play / pause (space)">&#x25B6;</button>
  <button id="next" title="next tick (&#x2192;)">&#x25B6;|</button>
  <button id="nextChange" title="next status change (])">&#x21E5;</button>
  <button id="last" title="last tick (End)">&#x23ED;</button>
  <input id="scrub" type="range" min="0" max="0" value="0" step="1" aria-label="tick">
  <span id="clock"></span>
  <label>speed <select id="speed">
    <option value="1">1&#xD7; sim</option><option value="2">2&#xD7;</option><option value="5" selected>5&#xD7;</option>
    <option value="10">10&#xD7;</option><option value="25">25&#xD7;</option><option value="100">100&#xD7;</option>
  </select></label>
</div>
<div id="events"></div>
<main>
  <section id="treePane"><h2>Tree at this tick</h2><div id="tree"></div></section>
  <section id="mapPane"><h2>Map</h2><canvas id="map"></canvas><div id="mapInfo"></div></section>
</main>
<section id="bbPane">
  <h2>Blackboard <span id="bbWhat"></span><label><input type="checkbox" id="fullState"> full state at this tick</label></h2>
  <table><thead id="bbHead"></thead><tbody id="bb"></tbody></table>
</section>
<footer>
  Keys: <kbd>&#x2190;</kbd>/<kbd>&#x2192;</kbd> a tick (with <kbd>Shift</kbd> ten), <kbd>PgUp</kbd>/<kbd>PgDn</kbd> a hundred,
  <kbd>Home</kbd>/<kbd>End</kbd>, <kbd>[</kbd>/<kbd>]</kbd> previous/next status change, <kbd>Space</kbd> play,
  <kbd>F</kbd> full blackboard. Colours: <span class="badge s-RUNNING">running</span> <span class="badge s-SUCCESS">success</span>
  <span class="badge s-FAILURE">failure</span> <span class="badge s-INVALID">not ticked</span>; a framed row changed at this tick.
  The map is the robot's map as it stood when the mission ended. <span id="overhead"></span>
</footer>
<script type="application/json" id="__DATA_ID__">__DATA__</script>
<script>
"use strict";
(function () {
  const D = JSON.parse(document.getElementById("__DATA_ID__").textContent);
  const TL = D.timeline, MAP = D.map, RES = D.result || {};
  const ROBOT_RADIUS = __ROBOT_RADIUS__;
  const rows = [TL.start].concat(TL.ticks);  // index 0: before the first tick
  const N = rows.length - 1;
  const period = TL.period_s || 0.1;
  const nodes = TL.nodes, M = nodes.length;
  const STATUS = ["INVALID", "RUNNING", "SUCCESS", "FAILURE"];
  const CODE = {INVALID: 0, RUNNING: 1, SUCCESS: 2, FAILURE: 3};
  const $ = (id) => document.getElementById(id);
  const el = (tag, cls, text) => { const e = document.createElement(tag); if (cls) e.className = cls;
                                   if (text !== undefined) e.textContent = text; return e; };

  // A change's tick -> the row index it belongs to (the last row at or before that tick).
  function indexOf(tick) {
    let lo = 0, hi = N;
    while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (rows[mid][0] <= tick) lo = mid; else hi = mid - 1; }
    return lo;
  }
  function bucket(list) {
    const out = Array.from({length: N + 1}, () => []);
    for (const c of list) out[indexOf(c[0])].push(c);
    return out;
  }
  // The last entry of a list of [index, value] pairs at or before i (or undefined).
  function lastAt(list, i) {
    let lo = 0, hi = list.length - 1, found;
    while (lo <= hi) { const mid = (lo + hi) >> 1; if (list[mid][0] <= i) { found = list[mid]; lo = mid + 1; } else hi = mid - 1; }
    return found;
  }

  const statusBy = bucket(TL.status_changes);
  const statusAt = new Uint8Array((N + 1) * M);
  const changeIdx = [];
  { const cur = new Uint8Array(M);
    for (let i = 0; i <= N; i++) {
      for (const [, node, s] of statusBy[i]) cur[node] = CODE[s] || 0;
      if (statusBy[i].length) changeIdx.push(i);
      statusAt.set(cur, i * M);
    } }
  const messages = Array.from({length: M}, () => []);
  for (const [t, node, text] of TL.message_changes) messages[node].push([indexOf(t), text]);
  const keysOrder = TL.keys;
  const bbByKey = keysOrder.map(() => []);
  const bbBy = Array.from({length: N + 1}, () => []);
  for (const [t, k, text] of TL.blackboard_changes) { const i = indexOf(t); bbByKey[k].push([i, text]); bbBy[i].push([k, text]); }
  const inspections = TL.inspections.map(([t, id]) => [indexOf(t), id]);
  const goals = TL.goals.map(([t, g]) => [indexOf(t), g]);
  const plans = TL.plans.map(([t, p]) => [indexOf(t), p]);

  // ---------------------------------------------------------------- header
  { const s = $("summary");
    const status = RES.status || "";
    const badge = el("span", "badge " + (status === "success" ? "s-SUCCESS" : status ? "s-FAILURE" : "s-INVALID"), status || "no result");
    s.appendChild(badge);
    const bits = [];
    if (RES.reason) bits.push(["reason", RES.reason]);
    if (RES.sim_time_s !== undefined) bits.push(["sim", RES.sim_time_s.toFixed(1) + " s"]);
    if (RES.wall_time_s !== undefined) bits.push(["wall", RES.wall_time_s.toFixed(2) + " s"]);
    bits.push(["ticks", String(N)]);
    if (RES.path_length_m !== undefined) bits.push(["driven", RES.path_length_m.toFixed(2) + " m"]);
    if (RES.visited && RES.visited.length) bits.push(["inspected", RES.visited.join(" \u2192 ")]);
    if (RES.found) bits.push(["found", RES.found.label + " (" + RES.found.object + ") on " + RES.found.support +
                                       " at " + Number(RES.found.sim_time_s).toFixed(1) + " s"]);
    for (const [k, v] of bits) { s.appendChild(document.createTextNode("  \u00B7  " + k + " ")); s.appendChild(el("b", "", v)); }
    if (TL.overhead_wall_s !== undefined && RES.wall_time_s)
      $("overhead").textContent = "Recording this timeline took " + (1000 * TL.overhead_wall_s).toFixed(0) +
        " ms of the mission's " + RES.wall_time_s.toFixed(2) + " s wall time.";
  }

  // ---------------------------------------------------------------- tree
  const SYMBOL = {sequence: "\u2192", selector: "?", parallel: "\u21C9", decorator: "\u25C7", leaf: "\u2022"};
  const nodeRows = nodes.map((n, i) => {
    const row = el("div", "node");
    row.style.paddingLeft = (4 + 16 * n.depth) + "px";
    row.appendChild(el("span", "sym", SYMBOL[n.kind] || "\u2022"));
    row.appendChild(el("span", "name", n.name));
    const msg = el("span", "msg", "");
    row.appendChild(msg);
    row.title = "node " + i + " (" + n.kind + ")";
    $("tree").appendChild(row);
    return {row, msg};
  });

  // ---------------------------------------------------------------- map
  const canvas = $("map"), ctx = canvas.getContext("2d");
  const staticLayer = document.createElement("canvas");
  const ROOM_COLOURS = ["#8dd3c7", "#ffffb3", "#bebada", "#fb8072", "#80b1d3", "#fdb462",
                        "#b3de69", "#fccde5", "#bc80bd", "#ccebc5", "#ffed6f", "#d9d9d9"];
  const G = MAP.grid;
  const bounds = (() => {
    if (G) return [G.origin[0], G.origin[1], G.origin[0] + G.cols * G.resolution_m, G.origin[1] + G.rows * G.resolution_m];
    const xs = [], ys = [];
    for (const r of rows) if (r[2] !== null) { xs.push(r[2]); ys.push(r[3]); }
    for (const f of MAP.furniture) { xs.push(f.pose[0]); ys.push(f.pose[1]); }
    if (!xs.length) return [0, 0, 1, 1];
    return [Math.min(...xs) - 1, Math.min(...ys) - 1, Math.max(...xs) + 1, Math.max(...ys) + 1];
  })();
  let scale = 1, dpr = 1;
  const PAD = 8;
  const px = (x) => PAD + (x - bounds[0]) * scale;
  const py = (y) => PAD + (bounds[3] - y) * scale;
  let gridImage = null;
  if (G) { gridImage = new Image(); gridImage.onload = () => { drawStatic(); render(); }; gridImage.src = "data:image/png;base64," + G.png; }

  function layout() {
    const width = Math.max(240, canvas.parentElement.clientWidth - 20);
    const spanX = bounds[2] - bounds[0], spanY = bounds[3] - bounds[1];
    scale = (width - 2 * PAD) / spanX;
    const height = Math.min(Math.round(spanY * scale + 2 * PAD), Math.round(window.innerHeight * 0.75));
    scale = Math.min(scale, (height - 2 * PAD) / spanY);
    dpr = window.devicePixelRatio || 1;
    for (const c of [canvas, staticLayer]) { c.width = Math.round(width * dpr); c.height = Math.round(height * dpr); }
    canvas.style.height = height + "px";
    drawStatic();
  }
  function drawStatic() {
    const g = staticLayer.getContext("2d");
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, staticLayer.width, staticLayer.height);
    if (gridImage && gridImage.complete && gridImage.naturalWidth) {
      g.imageSmoothingEnabled = false;
      g.drawImage(gridImage, px(bounds[0]), py(bounds[3]), (bounds[2] - bounds[0]) * scale, (bounds[3] - bounds[1]) * scale);
    }
    MAP.rooms.forEach((room, i) => {
      if (room.polygon.length < 3) return;
      g.beginPath();
      room.polygon.forEach(([x, y], j) => j ? g.lineTo(px(x), py(y)) : g.moveTo(px(x), py(y)));
      g.closePath();
      g.globalAlpha = 0.28; g.fillStyle = ROOM_COLOURS[i % ROOM_COLOURS.length]; g.fill();
      g.globalAlpha = 1;
    });
    for (const f of MAP.furniture) {
      g.save();
      g.translate(px(f.pose[0]), py(f.pose[1])); g.rotate(-f.pose[2]);
      g.fillStyle = "rgba(160,82,45,0.55)"; g.strokeStyle = "#5a2d0c"; g.lineWidth = 1;
      g.fillRect(-f.size[0] / 2 * scale, -f.size[1] / 2 * scale, f.size[0] * scale, f.size[1] * scale);
      g.strokeRect(-f.size[0] / 2 * scale, -f.size[1] / 2 * scale, f.size[0] * scale, f.size[1] * scale);
      g.restore();
    }
    g.fillStyle = "#1f4fd1";
    for (const o of MAP.objects) { g.beginPath(); g.arc(px(o.position[0]), py(o.position[1]), 2.5, 0, 2 * Math.PI); g.fill(); }
    g.font = "bold 11px system-ui, sans-serif"; g.textAlign = "center"; g.textBaseline = "middle";
    for (const room of MAP.rooms) {
      g.fillStyle = "rgba(30,30,30,0.75)";
      g.fillText(room.id + " " + room.label, px(room.center[0]), py(room.center[1]));
    }
  }
  function drawDynamic(i) {
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    ctx.drawImage(staticLayer, 0, 0);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const plan = lastAt(plans, i);
    if (plan && plan[1] && plan[1].length > 1) {
      ctx.beginPath(); ctx.setLineDash([5, 4]); ctx.strokeStyle = "#2b7bd6"; ctx.lineWidth = 1.5;
      plan[1].forEach(([x, y], j) => j ? ctx.lineTo(px(x), py(y)) : ctx.moveTo(px(x), py(y)));
      ctx.stroke(); ctx.setLineDash([]);
    }
    const goal = lastAt(goals, i);
    if (goal && goal[1] && goal[1][0] !== null) {
      const [gx, gy, gyaw] = goal[1];
      ctx.strokeStyle = "#2b7bd6"; ctx.lineWidth = 2;
      ctx.beginPath(); ctx.arc(px(gx), py(gy), 5, 0, 2 * Math.PI); ctx.stroke();
      ctx.beginPath(); ctx.moveTo(px(gx), py(gy)); ctx.lineTo(px(gx + 0.35 * Math.cos(gyaw)), py(gy + 0.35 * Math.sin(gyaw))); ctx.stroke();
    }
    ctx.beginPath(); ctx.strokeStyle = "#e4007c"; ctx.lineWidth = 2; ctx.globalAlpha = 0.85;
    let started = false;
    for (let j = 0; j <= i; j++) {
      const r = rows[j]; if (r[2] === null) continue;
      if (started) ctx.lineTo(px(r[2]), py(r[3])); else { ctx.moveTo(px(r[2]), py(r[3])); started = true; }
    }
    ctx.stroke(); ctx.globalAlpha = 1;
    const numbers = new Map();
    inspections.forEach(([at, id], n) => { if (at <= i) { if (!numbers.has(id)) numbers.set(id, []); numbers.get(id).push(n + 1); } });
    ctx.font = "bold 11px system-ui, sans-serif"; ctx.textAlign = "center"; ctx.textBaseline = "middle";
    for (const [id, list] of numbers) {
      const spot = MAP.markers[id]; if (!spot) continue;
      const text = list.join(","), w = Math.max(16, ctx.measureText(text).width + 8);
      ctx.fillStyle = "#e4007c"; ctx.strokeStyle = "#fff"; ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.ellipse(px(spot[0]), py(spot[1]), w / 2, 8, 0, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
      ctx.fillStyle = "#fff"; ctx.fillText(text, px(spot[0]), py(spot[1]) + 0.5);
    }
    const r = rows[i];
    if (r[2] !== null) {
      const x = px(r[2]), y = py(r[3]), radius = Math.max(4, ROBOT_RADIUS * scale), yaw = r[4] || 0;
      ctx.fillStyle = "rgba(255,255,255,0.85)"; ctx.strokeStyle = "#111"; ctx.lineWidth = 2;
      ctx.beginPath(); ctx.arc(x, y, radius, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
      ctx.beginPath(); ctx.moveTo(x, y); ctx.lineTo(x + radius * 1.4 * Math.cos(yaw), y - radius * 1.4 * Math.sin(yaw));
      ctx.strokeStyle = "#e4007c"; ctx.lineWidth = 3; ctx.stroke();
    }
  }
  function pointInPolygon(x, y, poly) {
    let inside = false;
    for (let a = 0, b = poly.length - 1; a < poly.length; b = a++) {
      const [xa, ya] = poly[a], [xb, yb] = poly[b];
      if ((ya > y) !== (yb > y) && x < (xb - xa) * (y - ya) / (yb - ya) + xa) inside = !inside;
    }
    return inside;
  }
  canvas.addEventListener("mousemove", (ev) => {
    const box = canvas.getBoundingClientRect();
    const x = bounds[0] + (ev.clientX - box.left - PAD) / scale, y = bounds[3] - (ev.clientY - box.top - PAD) / scale;
    let what = "";
    for (const f of MAP.furniture) {
      const c = Math.cos(-f.pose[2]), s = Math.sin(-f.pose[2]), dx = x - f.pose[0], dy = y - f.pose[1];
      if (Math.abs(c * dx - s * dy) <= f.size[0] / 2 && Math.abs(s * dx + c * dy) <= f.size[1] / 2) {
        what = f.id + ": " + f.label + (f.room ? " in " + f.room : ""); break;
      }
    }
    if (!what) for (const room of MAP.rooms) if (pointInPolygon(x, y, room.polygon)) { what = room.id + ": " + room.label; break; }
    $("mapInfo").textContent = "(" + x.toFixed(2) + ", " + y.toFixed(2) + ") m" + (what ? "  \u00B7  " + what : "");
  });
  canvas.addEventListener("mouseleave", () => { $("mapInfo").textContent = ""; });

  // ---------------------------------------------------------------- blackboard
  function bbRow(cells, cls) {
    const tr = el("tr", cls || "");
    for (const [text, c] of cells) tr.appendChild(el("td", c || "", text));
    return tr;
  }
  function renderBlackboard(i) {
    const body = $("bb"), head = $("bbHead"), full = $("fullState").checked;
    body.textContent = ""; head.textContent = "";
    const hr = el("tr");
    if (full) {
      for (const t of ["key", "value", "since tick"]) hr.appendChild(el("th", "", t));
      $("bbWhat").textContent = "(every entry at tick " + rows[i][0] + ")";
      keysOrder.forEach((key, k) => {
        const at = lastAt(bbByKey[k], i);
        if (at && at[1] !== null) body.appendChild(bbRow([[key, "key"], [at[1]], [String(rows[at[0]][0]), "when"]], at[0] === i ? "changed" : ""));
      });
    } else {
      for (const t of ["key", "new value", "before"]) hr.appendChild(el("th", "", t));
      $("bbWhat").textContent = "(entries changed at tick " + rows[i][0] + ")";
      for (const [k, text] of bbBy[i]) {
        const before = i > 0 ? lastAt(bbByKey[k], i - 1) : undefined;
        const old = before && before[1] !== null ? before[1] : "\u2014";
        body.appendChild(bbRow([[keysOrder[k], "key"], [text === null ? "(removed)" : text], [old]], text === null ? "gone" : ""));
      }
      if (!bbBy[i].length) body.appendChild(bbRow([["", "key"], ["no entry changed at this tick"], [""]]));
    }
    head.appendChild(hr);
  }

  // ---------------------------------------------------------------- rendering and controls
  let current = 0;
  function render() {
    const i = current;
    $("scrub").value = String(i);
    const r = rows[i];
    $("clock").textContent = "tick " + r[0] + " / " + rows[N][0] + "  \u00B7  sim " + Number(r[1]).toFixed(1) + " s";
    const changed = new Set(statusBy[i].map((c) => c[1]));
    for (let n = 0; n < M; n++) {
      const s = STATUS[statusAt[i * M + n]];
      const m = lastAt(messages[n], i);
      nodeRows[n].row.className = "node s-" + s + (changed.has(n) ? " changed" : "");
      nodeRows[n].msg.textContent = m && m[1] ? m[1] : "";
    }
    const ev = $("events");
    ev.textContent = "";
    if (statusBy[i].length) {
      ev.appendChild(document.createTextNode("status changes: "));
      statusBy[i].forEach(([, n, s], k) => {
        const before = i > 0 ? STATUS[statusAt[(i - 1) * M + n]] : "INVALID";
        ev.appendChild(el("span", "badge s-" + s, nodes[n].name + ": " + before + " \u2192 " + s));
        if (k < statusBy[i].length - 1) ev.appendChild(document.createTextNode(" "));
      });
    } else ev.textContent = "no status changed at this tick";
    renderBlackboard(i);
    drawDynamic(i);
  }
  function go(i) { current = Math.max(0, Math.min(N, i)); render(); }
  function jumpChange(direction) {
    if (direction > 0) { const j = changeIdx.find((c) => c > current); go(j === undefined ? N : j); }
    else { let j = 0; for (const c of changeIdx) if (c < current) j = c; go(j); }
  }
  let playing = false, lastTime = 0, carry = 0;
  function setPlaying(on) {
    playing = on && current < N;
    $("play").innerHTML = playing ? "&#x23F8;" : "&#x25B6;";
    if (playing) { lastTime = performance.now(); carry = 0; requestAnimationFrame(loop); }
  }
  function loop(now) {
    if (!playing) return;
    carry += (now - lastTime) / 1000 * Number($("speed").value) / period;
    lastTime = now;
    const steps = Math.floor(carry);
    if (steps > 0) { carry -= steps; go(current + steps); }
    if (current >= N) { setPlaying(false); return; }
    requestAnimationFrame(loop);
  }
  $("scrub").max = String(N);
  $("scrub").addEventListener("input", (e) => go(Number(e.target.value)));
  $("first").onclick = () => go(0);
  $("last").onclick = () => go(N);
  $("prev").onclick = () => go(current - 1);
  $("next").onclick = () => go(current + 1);
  $("prevChange").onclick = () => jumpChange(-1);
  $("nextChange").onclick = () => jumpChange(1);
  $("play").onclick = () => { if (!playing && current >= N) go(0); setPlaying(!playing); };
  $("fullState").onchange = () => render();
  document.addEventListener("keydown", (e) => {
    if (e.target instanceof HTMLSelectElement || e.altKey || e.ctrlKey || e.metaKey) return;
    const handled = {
      ArrowLeft: () => go(current - (e.shiftKey ? 10 : 1)), ArrowRight: () => go(current + (e.shiftKey ? 10 : 1)),
      PageUp: () => go(current - 100), PageDown: () => go(current + 100),
      Home: () => go(0), End: () => go(N), "[": () => jumpChange(-1), "]": () => jumpChange(1),
      " ": () => { if (!playing && current >= N) go(0); setPlaying(!playing); },
      f: () => { $("fullState").checked = !$("fullState").checked; render(); },
    }[e.key];
    if (handled) { e.preventDefault(); handled(); }
  });
  window.addEventListener("resize", () => { layout(); render(); });
  layout();
  go(0);
})();
</script>
</body>
</html>
"""
