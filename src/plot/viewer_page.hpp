// The viewer page's HTML, CSS and script (viewer.cpp fills in the title, and the data: the
// result as the library read it, written again by the library's writers).
// Kept apart from the C++ so that the page reads as one file; the colours repeat painter.cpp's
// palettes so that the page and the figures agree.
#pragma once

#include <string_view>

namespace sentinel::plot {

/// Placeholders that viewer_html replaces.
inline constexpr std::string_view kTitlePlaceholder = "@@SENTINEL_TITLE@@";
inline constexpr std::string_view kResultPlaceholder = "@@SENTINEL_RESULT_JSON@@";

inline constexpr std::string_view kViewerPage = R"HTML(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>@@SENTINEL_TITLE@@</title>
<script>
// Runs first, so that any later script error (a syntax error included) lands in #errors,
// where a test reading the page's DOM can see it.
(function () {
  'use strict';
  const pending = [];
  function record(message) {
    const box = document.getElementById('errors');
    if (!box) { pending.push(message); return; }
    box.hidden = false;
    box.textContent += message + '\n';
    box.setAttribute('data-error-count', String(Number(box.getAttribute('data-error-count')) + 1));
  }
  window.sentinelRecordError = record;
  window.addEventListener('error', function (e) {
    record('error: ' + e.message + ' (' + (e.filename || '?') + ':' + (e.lineno || '?') + ')');
  });
  window.addEventListener('unhandledrejection', function (e) {
    record('unhandled rejection: ' + (e.reason && e.reason.stack ? e.reason.stack : e.reason));
  });
  const consoleError = console.error;
  console.error = function () {
    record('console.error: ' + Array.prototype.join.call(arguments, ' '));
    return consoleError.apply(console, arguments);
  };
  document.addEventListener('DOMContentLoaded', function () { pending.splice(0).forEach(record); });
})();
</script>
<style>
  body { font: 14px/1.4 system-ui, sans-serif; margin: 16px; color: #1a1a1a; background: #fafafa; }
  h1 { font-size: 18px; margin: 0 0 4px; }
  #summary { color: #444; margin-bottom: 8px; }
  #layout { display: flex; flex-wrap: wrap; gap: 16px; align-items: flex-start; }
  canvas { background: #fff; border: 1px solid #ccc; display: block; }
  #side { min-width: 260px; max-width: 360px; }
  .controls { display: flex; flex-wrap: wrap; gap: 8px 12px; align-items: center; margin: 8px 0; }
  .controls input[type=range] { width: 320px; }
  button { min-width: 72px; }
  #legend { list-style: none; padding: 0; margin: 0; }
  #legend li { display: flex; align-items: center; gap: 6px; margin: 2px 0; }
  .swatch { display: inline-block; width: 22px; height: 4px; border-radius: 2px; }
  .dot { display: inline-block; width: 9px; height: 9px; border-radius: 50%; margin: 0 6px 0 6px; }
  .patch { display: inline-block; width: 22px; height: 12px; border: 1px solid #b8912b; }
  .mark { display: inline-block; width: 22px; text-align: center; font-weight: bold; }
  #events { font-variant-numeric: tabular-nums; }
  #errors { color: #b00020; white-space: pre-wrap; }
  #selftest { color: #555; }
  fieldset { border: 1px solid #ddd; }
  /* .controls' display: flex would otherwise show a hidden row (the tree's, for a run). */
  [hidden] { display: none !important; }
</style>
</head>
<body>
<h1>@@SENTINEL_TITLE@@</h1>
<div id="summary"></div>
<div id="layout">
  <div id="stage">
    <canvas id="map" aria-label="arena"></canvas>
    <div class="controls">
      <button id="play" type="button">Play</button>
      <label>time <input id="time" type="range" min="0" max="1000" step="1" value="0"></label>
      <span id="time-label"></span>
      <label>speed <select id="speed">
        <option value="0.25">0.25×</option><option value="0.5">0.5×</option>
        <option value="1" selected>1×</option><option value="2">2×</option>
        <option value="4">4×</option><option value="8">8×</option>
      </select></label>
    </div>
    <div class="controls" id="tree-controls" hidden>
      <button id="grow" type="button">Grow</button>
      <label>tree <input id="tree" type="range" min="1" max="1" step="1" value="1"></label>
      <span id="tree-label"></span>
      <label><input id="show-tree" type="checkbox" checked> show tree</label>
      <label title="edges as they are after rewiring, instead of as inserted"><input id="rewired" type="checkbox"> final edges</label>
    </div>
    <div class="controls" id="run-controls" hidden>
      <label id="planned-control" hidden title="the plan as its own model replays it"><input id="show-planned" type="checkbox" checked> planned paths</label>
      <label id="estimate-control" hidden title="where the Kalman filters put the robots"><input id="show-estimate" type="checkbox" checked> Kalman estimates</label>
    </div>
  </div>
  <div id="side">
    <ul id="legend"></ul>
    <h2 style="font-size:15px">Events</h2>
    <div id="events"></div>
  </div>
</div>
<pre id="errors" data-error-count="0" hidden></pre>
<pre id="selftest"></pre>
<script type="application/json" id="sentinel-result">@@SENTINEL_RESULT_JSON@@</script>
<script>
(function () {
  'use strict';
  const $ = (id) => document.getElementById(id);
  const result = JSON.parse($('sentinel-result').textContent);
  const scenario = result.scenario;
  const W = scenario.arena.width, H = scenario.arena.height;
  const safe = scenario.safe_house;
  const captureRadius = scenario.pursuer.capture_radius || 0;
  const times = result.trajectory.t;
  const last = times.length - 1;
  const players = [result.trajectory.pursuer].concat(result.trajectory.evaders);
  const tStart = times[0], tEnd = times[last];
  const captures = result.captures || [];
  const escapes = (result.escape_events || []).map((e) => e.evader);
  const waypoints = result.waypoints || [];
  // A vehicle (docs/model.md §7): its heading at each sample, drawn as an arrow; a point
  // pursuer has none and is drawn as a dot.
  const headings = Array.isArray(result.trajectory.heading) &&
    result.trajectory.heading.length === times.length ? result.trajectory.heading : null;
  const turnRadius = scenario.pursuer.turn_radius;
  // A closed-loop run: "trajectory" holds the true, flown positions; "planned" what the plan's
  // own model promised, and "series" what the Kalman filters made of the noisy motion capture.
  const planned = result.planned && result.planned.trajectory
    ? [result.planned.trajectory.pursuer].concat(result.planned.trajectory.evaders) : null;
  const series = result.series && Array.isArray(result.series.t) && result.series.t.length
    ? result.series : null;
  const estimates = series
    ? [series.pursuer.estimate].concat((series.evaders || []).map((e) => e.estimate)) : null;

  // The palettes of the figures (src/plot/painter.cpp).
  const PURSUER = '#1f5fbf';
  const EVADERS = ['#e08a0b', '#2a9d3f', '#7d4fb8', '#8c564b', '#8a8a1a', '#55708f', '#c06c84', '#1b7a7a'];
  const CAPTURE_SETS = ['#e41a1c', '#d01cb0', '#000000', '#ff8c00', '#228b22', '#4169e1', '#8b4513',
                        '#808080', '#6a3d9a', '#b8860b', '#ff69b4'];
  const NO_CAPTURE = '#00bcd4';
  const PURSUER_EDGE = '#0d2a5c';  // the vehicle's arrow: dark, to stand out on its own path
  const SAFE_FILL = '#f6e3a1', SAFE_EDGE = '#b8912b', ENTRY = '#b03060';
  const colourOf = (player) => player === 0 ? PURSUER : EVADERS[(player - 1) % EVADERS.length];
  // `hex` mixed with white (0: itself, 1: white), opaque: a faint line that hides what lies
  // under it, where transparency would let a dense tree show through.
  function tint(hex, white) {
    const channel = (i) => parseInt(hex.slice(1 + 2 * i, 3 + 2 * i), 16);
    const mix = (i) => Math.round(channel(i) + (255 - channel(i)) * white);
    return 'rgb(' + mix(0) + ',' + mix(1) + ',' + mix(2) + ')';
  }
  const nameOf = (player) => player === 0 ? 'P' : 'E' + (player - 1);
  const fixed = (x, digits) => Number(x).toFixed(digits);

  // The tree: the result's own, or the last snapshot's.
  let tree = result.tree || null;
  if (!tree && Array.isArray(result.snapshots) && result.snapshots.length)
    tree = result.snapshots[result.snapshots.length - 1].tree || null;
  if (tree && !(Array.isArray(tree.nodes) && tree.nodes.length)) tree = null;
  const nodes = [];
  const nodeById = new Map();
  const setColour = new Map([[0, NO_CAPTURE]]);
  let treeSize = 0;
  if (tree) {
    tree.nodes.forEach(function (n, i) {
      const captured = n.captured || [];
      const node = {
        id: n.id, x: n.position[0], y: n.position[1], parent: n.parent,
        firstParent: n.first_parent === undefined ? n.parent : n.first_parent,
        added: n.added === undefined ? i : n.added, kind: n.kind || '', heading: n.heading,
        mask: captured.reduce((m, e) => m + Math.pow(2, e), 0), captured: captured,
      };
      nodes.push(node);
      nodeById.set(node.id, node);
      treeSize = Math.max(treeSize, node.added + 1);
    });
    nodes.sort((a, b) => a.added - b.added);
    const masks = Array.from(new Set(nodes.map((n) => n.mask))).filter((m) => m !== 0).sort((a, b) => a - b);
    masks.forEach((m, rank) => setColour.set(m, CAPTURE_SETS[rank % CAPTURE_SETS.length]));
  }
  const bestNode = tree && tree.best !== undefined ? nodeById.get(tree.best) : undefined;

  // When each escaped evader stopped moving: its escape time.
  function timeStopped(path) {
    let lastMove = 0;
    for (let i = 1; i < path.length; ++i)
      if (path[i][0] !== path[i - 1][0] || path[i][1] !== path[i - 1][1]) lastMove = i;
    return times[lastMove];
  }
  const escapeTimes = new Map(escapes.map((e) => [e, timeStopped(players[e + 1])]));

  // ---- canvas geometry ----
  const canvas = $('map');
  const ctx = canvas.getContext('2d', { willReadFrequently: true });
  const cssWidth = Math.min(760, Math.max(360, window.innerWidth - 420));
  const margin = 30;
  const ppm = Math.min((cssWidth - 2 * margin) / W, (cssWidth - 2 * margin) / H);
  const cssHeight = Math.round(H * ppm + 2 * margin);
  const dpr = window.devicePixelRatio || 1;
  canvas.style.width = cssWidth + 'px';
  canvas.style.height = cssHeight + 'px';
  $('stage').style.width = (cssWidth + 2) + 'px';  // the controls wrap under the canvas
  canvas.width = Math.round(cssWidth * dpr);
  canvas.height = Math.round(cssHeight * dpr);
  const left = (cssWidth - W * ppm) / 2;
  const px = (x) => left + x * ppm;
  const py = (y) => margin + (H - y) * ppm;
  const background = document.createElement('canvas');
  background.width = canvas.width;
  background.height = canvas.height;

  // ---- state ----
  const state = {
    time: tStart, playing: false, growing: false, speed: 1,
    treeCount: treeSize, showTree: true, rewired: false, lastTick: 0, timer: 0, frame: 0,
    showPlanned: true, showEstimate: true,
  };

  // ---- drawing ----
  function line(c, points, colour, width, dash) {
    if (points.length < 2) return;
    c.beginPath();
    c.setLineDash(dash || []);
    c.strokeStyle = colour;
    c.lineWidth = width;
    c.moveTo(px(points[0][0]), py(points[0][1]));
    for (let i = 1; i < points.length; ++i) c.lineTo(px(points[i][0]), py(points[i][1]));
    c.stroke();
    c.setLineDash([]);
  }
  function circle(c, x, y, radius, fill, stroke, width) {
    c.beginPath();
    c.arc(px(x), py(y), radius, 0, 2 * Math.PI);
    if (fill) { c.fillStyle = fill; c.fill(); }
    if (stroke) { c.strokeStyle = stroke; c.lineWidth = width || 1; c.stroke(); }
  }
  function cross(c, x, y, arm, colour) {
    const cx = px(x), cy = py(y);
    c.lineCap = 'round';
    for (const [stroke, width] of [['#fff', 5], [colour, 2.4]]) {
      c.beginPath();
      c.strokeStyle = stroke;
      c.lineWidth = width;
      c.moveTo(cx - arm, cy - arm); c.lineTo(cx + arm, cy + arm);
      c.moveTo(cx - arm, cy + arm); c.lineTo(cx + arm, cy - arm);
      c.stroke();
    }
    c.lineCap = 'butt';
  }
  function label(c, text, x, y, colour, bold, align) {
    c.font = (bold ? 'bold ' : '') + '13px sans-serif';
    c.textAlign = align || 'left';
    c.lineWidth = 4;
    c.strokeStyle = 'rgba(255,255,255,0.85)';
    c.strokeText(text, x, y);
    c.fillStyle = colour;
    c.fillText(text, x, y);
  }
  function revealed(node) { return node.added < state.treeCount; }

  // Everything that does not move with time, redrawn only when the tree controls change.
  function drawBackground() {
    const c = background.getContext('2d');
    c.setTransform(dpr, 0, 0, dpr, 0, 0);
    c.fillStyle = '#fff';
    c.fillRect(0, 0, cssWidth, cssHeight);
    c.save();
    c.beginPath();
    c.rect(px(0), py(H), W * ppm, H * ppm);
    c.clip();
    c.beginPath();
    c.arc(px(safe.center[0]), py(safe.center[1]), safe.radius * ppm, 0, 2 * Math.PI);
    c.fillStyle = SAFE_FILL;
    c.fill();
    c.strokeStyle = SAFE_EDGE;
    c.lineWidth = 1.6;
    c.stroke();
    c.restore();
    c.strokeStyle = '#1a1a1a';
    c.lineWidth = 1.4;
    c.strokeRect(px(0), py(H), W * ppm, H * ppm);
    line(c, [[W / 2, H], [0, H], [0, 0], [W / 2, 0]], ENTRY, 3.2, [10, 6]);
    // The tree lowest and subdued: it is the background of the chase, which is drawn over it.
    if (tree && state.showTree) {
      c.lineWidth = 0.9;
      c.globalAlpha = 0.3;
      for (const node of nodes) {
        if (!revealed(node)) continue;
        const parent = nodeById.get(state.rewired ? node.parent : node.firstParent);
        if (!parent || !revealed(parent)) continue;
        line(c, [[parent.x, parent.y], [node.x, node.y]], setColour.get(node.mask), 0.9, [3, 2.2]);
      }
      c.globalAlpha = 0.45;
      for (const node of nodes) {
        if (!revealed(node)) continue;
        c.fillStyle = setColour.get(node.mask);
        if (node.kind === 'spawn') c.fillRect(px(node.x) - 3, py(node.y) - 3, 6, 6);
        else circle(c, node.x, node.y, 2.6, setColour.get(node.mask));
        // A vehicle's node is a pose: a short tick along its heading.
        if (node.heading !== undefined) {
          c.beginPath();
          c.strokeStyle = setColour.get(node.mask);
          c.lineWidth = 1.2;
          c.moveTo(px(node.x), py(node.y));
          c.lineTo(px(node.x) + 7 * Math.cos(node.heading), py(node.y) - 7 * Math.sin(node.heading));
          c.stroke();
        }
      }
      c.globalAlpha = 1;
      if (bestNode && revealed(bestNode)) circle(c, bestNode.x, bestNode.y, 7, null, '#000', 2);
    }
    // A run's plan beneath everything the robots did, thin and dashed (thesis Figs. 6.4/6.6:
    // the experiment thick, the simulation thin).
    if (planned && state.showPlanned) {
      c.globalAlpha = 0.7;
      for (let p = planned.length - 1; p >= 0; --p) line(c, planned[p], colourOf(p), 1.2, [5, 4]);
      c.globalAlpha = 1;
    }
    // The whole chase, faint but opaque over the tree, so that the course is visible before it
    // is replayed (at t = 0 the tree would otherwise hide it).
    for (let p = players.length - 1; p >= 0; --p) line(c, players[p], tint(colourOf(p), 0.35), 2.4);
    for (const w of waypoints) {
      c.beginPath();
      const x = px(w[0]), y = py(w[1]);
      c.moveTo(x, y - 4.5); c.lineTo(x + 4.5, y); c.lineTo(x, y + 4.5); c.lineTo(x - 4.5, y); c.closePath();
      c.fillStyle = '#fff'; c.fill();
      c.strokeStyle = PURSUER; c.lineWidth = 1.4; c.stroke();
    }
    for (let p = 0; p < players.length; ++p) {
      const start = players[p][0];
      circle(c, start[0], start[1], 6, '#fff', colourOf(p), 2);
    }
    // Scale bar: a round length near a quarter of the arena.
    let bar = 0.1;
    for (const candidate of [0.1, 0.2, 0.25, 0.5, 1, 2, 2.5, 5, 10, 20, 25, 50, 100, 200, 250, 500, 1000])
      if (candidate <= W / 4) bar = candidate;
    const y0 = py(0) + 16;
    c.strokeStyle = '#1a1a1a';
    c.lineWidth = 2;
    c.beginPath();
    c.moveTo(px(0), y0 - 5); c.lineTo(px(0), y0); c.lineTo(px(bar), y0); c.lineTo(px(bar), y0 - 5);
    c.stroke();
    c.font = '12px sans-serif';
    c.fillStyle = '#1a1a1a';
    c.textAlign = 'left';
    c.fillText(bar + ' m', px(bar) + 6, y0 + 4);
  }

  // The last sample of `at` (the trajectory's times unless given) not after t.
  function sampleIndex(t, at) {
    const ts = at || times, end = ts.length - 1;
    let lo = 0, hi = end;
    if (t >= ts[end]) return end;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (ts[mid] <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  function positionAt(path, i, t, at) {
    const ts = at || times, end = ts.length - 1;
    if (i >= end) return path[end];
    const t0 = ts[i], t1 = ts[i + 1];
    const f = t1 > t0 ? Math.min(1, Math.max(0, (t - t0) / (t1 - t0))) : 0;
    return [path[i][0] + f * (path[i + 1][0] - path[i][0]), path[i][1] + f * (path[i + 1][1] - path[i][1])];
  }
  // The vehicle's heading at t: between samples it turns the short way round.
  function headingAt(i, t) {
    if (i >= last) return headings[last];
    const t0 = times[i], t1 = times[i + 1];
    const f = t1 > t0 ? Math.min(1, Math.max(0, (t - t0) / (t1 - t0))) : 0;
    let turn = headings[i + 1] - headings[i];
    turn -= 2 * Math.PI * Math.round(turn / (2 * Math.PI));
    return headings[i] + f * turn;
  }
  // A dart at (x, y) pointing along `heading` (rad from +x; the canvas' y axis points down),
  // its tip `size` pixels ahead of the point.
  const ARROW = { tip: 12, back: 7, half: 6.5, notch: 3 };
  function arrow(c, x, y, heading, fill, stroke) {
    const cx = px(x), cy = py(y), ux = Math.cos(heading), uy = -Math.sin(heading);
    const at = (along, across) => [cx + along * ux - across * uy, cy + along * uy + across * ux];
    c.beginPath();
    for (const [a, b] of [[ARROW.tip, 0], [-ARROW.back, ARROW.half], [-ARROW.notch, 0], [-ARROW.back, -ARROW.half]]) {
      const [qx, qy] = at(a, b);
      if (a === ARROW.tip) c.moveTo(qx, qy); else c.lineTo(qx, qy);
    }
    c.closePath();
    c.fillStyle = fill; c.fill();
    c.strokeStyle = stroke; c.lineWidth = 1.5; c.stroke();
  }

  function draw() {
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(background, 0, 0);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const t = state.time;
    const i = sampleIndex(t);
    const now = players.map((path) => positionAt(path, i, t));
    for (let p = players.length - 1; p >= 0; --p) {
      const travelled = players[p].slice(0, i + 1);
      travelled.push(now[p]);
      line(ctx, travelled, colourOf(p), p === 0 ? 2.6 : 2.2);
    }
    if (captureRadius > 0)
      circle(ctx, now[0][0], now[0][1], captureRadius * ppm, 'rgba(31,95,191,0.08)', 'rgba(31,95,191,0.5)', 1);
    for (let p = players.length - 1; p >= 0; --p) {
      const out = p > 0 && (captures.some((c) => c.evader === p - 1 && c.time <= t) ||
                            (escapeTimes.has(p - 1) && escapeTimes.get(p - 1) <= t));
      if (p === 0 && headings) arrow(ctx, now[0][0], now[0][1], headingAt(i, t), PURSUER, PURSUER_EDGE);
      else circle(ctx, now[p][0], now[p][1], p === 0 ? 6.5 : 5.5, out ? '#fff' : colourOf(p), colourOf(p), 2);
      label(ctx, nameOf(p), px(now[p][0]) + 9, py(now[p][1]) - 8, colourOf(p), true);
    }
    // Each robot's Kalman estimate: a hollow ring wider than its dot, so that it shows even
    // when the filter is right on the true position, and its offset is the filter's error.
    if (estimates && state.showEstimate) {
      const j = sampleIndex(t, series.t);
      for (let p = estimates.length - 1; p >= 0; --p) {
        const at = positionAt(estimates[p], j, t, series.t);
        ctx.setLineDash([2, 2]);
        circle(ctx, at[0], at[1], 10, null, colourOf(p), 1.4);
        ctx.setLineDash([]);
      }
    }
    let closest = -1;
    captures.forEach((c, k) => { if (closest < 0 || c.distance < captures[closest].distance) closest = k; });
    captures.forEach(function (c, k) {
      if (c.time > t) return;
      cross(ctx, c.point[0], c.point[1], 7, '#000');
      const right = px(c.point[0]) + 70 < px(W);
      label(ctx, fixed(c.distance, 3) + ' m', px(c.point[0]) + (right ? 10 : -10), py(c.point[1]) - 10,
            '#1a1a1a', k === closest, right ? 'left' : 'right');
    });
    for (const [evader, when] of escapeTimes) {
      if (when > t) continue;
      const at = players[evader + 1][last];
      ctx.beginPath();
      const x = px(at[0]), y = py(at[1]);
      ctx.moveTo(x, y - 9); ctx.lineTo(x + 8, y + 5.5); ctx.lineTo(x - 8, y + 5.5); ctx.closePath();
      ctx.fillStyle = colourOf(evader + 1); ctx.fill();
      ctx.strokeStyle = '#000'; ctx.lineWidth = 1.3; ctx.stroke();
    }
    ctx.font = '13px sans-serif';
    ctx.fillStyle = '#1a1a1a';
    ctx.textAlign = 'right';
    ctx.fillText('t = ' + fixed(t, 2) + ' s', px(W), margin - 10);
    $('time-label').textContent = fixed(t, 2) + ' / ' + fixed(tEnd, 2) + ' s';
    if (tree) $('tree-label').textContent = 'N = ' + state.treeCount + ' of ' + treeSize + ' nodes';
  }

  // ---- controls ----
  const timeSlider = $('time'), treeSlider = $('tree'), playButton = $('play'), growButton = $('grow');
  function setTimeFromSlider() {
    state.time = tStart + (tEnd - tStart) * Number(timeSlider.value) / Number(timeSlider.max);
    draw();
  }
  function syncTimeSlider() {
    timeSlider.value = String(tEnd > tStart ? Math.round((state.time - tStart) / (tEnd - tStart) * Number(timeSlider.max)) : 0);
  }
  // Animation runs on requestAnimationFrame, with a timer as a fallback for pages that get no
  // frames (background tabs, headless runs with virtual time): whichever comes first ticks.
  function schedule() {
    if (state.frame || state.timer) return;
    const tick = function () {
      cancelAnimationFrame(state.frame);
      clearTimeout(state.timer);
      state.frame = 0;
      state.timer = 0;
      step();
    };
    state.frame = requestAnimationFrame(tick);
    state.timer = setTimeout(tick, 40);
  }
  function step() {
    const now = performance.now();
    const dt = Math.min(0.25, Math.max(0, (now - state.lastTick) / 1000));
    state.lastTick = now;
    if (state.playing) {
      state.time = Math.min(tEnd, state.time + dt * state.speed);
      syncTimeSlider();
      if (state.time >= tEnd) setPlaying(false);
    }
    if (state.growing) {
      // The whole tree grows in about five seconds at 1×.
      state.grown = (state.grown || 0) + dt * state.speed * Math.max(treeSize, 1) / 5;
      state.treeCount = Math.min(treeSize, 1 + Math.floor(state.grown));
      treeSlider.value = String(state.treeCount);
      drawBackground();
      if (state.treeCount >= treeSize) setGrowing(false);
    }
    draw();
    if (state.playing || state.growing) schedule();
  }
  function setPlaying(on) {
    state.playing = on;
    playButton.textContent = on ? 'Pause' : 'Play';
    if (on) {
      if (state.time >= tEnd) state.time = tStart;
      state.lastTick = performance.now();
      schedule();
    }
  }
  function setGrowing(on) {
    state.growing = on;
    growButton.textContent = on ? 'Stop' : 'Grow';
    if (on) {
      if (state.treeCount >= treeSize) { state.treeCount = 1; }
      state.grown = state.treeCount - 1;
      state.lastTick = performance.now();
      schedule();
    }
  }
  playButton.addEventListener('click', () => setPlaying(!state.playing));
  timeSlider.addEventListener('input', function () { setPlaying(false); setTimeFromSlider(); });
  $('speed').addEventListener('change', function () { state.speed = Number($('speed').value); });
  if (tree) {
    $('tree-controls').hidden = false;
    treeSlider.max = String(treeSize);
    treeSlider.value = String(treeSize);
    treeSlider.addEventListener('input', function () {
      setGrowing(false);
      state.treeCount = Number(treeSlider.value);
      drawBackground();
      draw();
    });
    growButton.addEventListener('click', () => setGrowing(!state.growing));
    $('show-tree').addEventListener('change', function () {
      state.showTree = $('show-tree').checked;
      drawBackground();
      draw();
    });
    $('rewired').addEventListener('change', function () {
      state.rewired = $('rewired').checked;
      drawBackground();
      draw();
    });
  }

  if (planned || estimates) {
    $('run-controls').hidden = false;
    $('planned-control').hidden = !planned;
    $('estimate-control').hidden = !estimates;
    $('show-planned').addEventListener('change', function () {
      state.showPlanned = $('show-planned').checked;
      drawBackground();
      draw();
    });
    $('show-estimate').addEventListener('change', function () {
      state.showEstimate = $('show-estimate').checked;
      draw();
    });
  }

  // ---- text around the canvas ----
  function valueText(value) {
    if (!value) return '';
    let text = value.escapes > 0 ? value.escapes + ' escape' + (value.escapes === 1 ? '' : 's') : 'no escape';
    if (value.distance !== null && value.distance !== undefined)
      text += ', closest capture ' + fixed(value.distance, 3) + ' m';
    return text;
  }
  // With a speed per evader, the smallest ratio (the fastest evader's), as the figures print it.
  const fastest = scenario.evaders.speeds ? Math.max(...scenario.evaders.speeds) : scenario.evaders.speed;
  const k = scenario.pursuer.speed / fastest;
  $('summary').textContent = (players.length - 1) + ' evader' + (players.length === 2 ? '' : 's') +
      ' · k = ' + Number(k.toPrecision(4)) + ' · r = ' + captureRadius + ' m · ' +
      (turnRadius !== undefined ? 'turn radius ρ = ' + turnRadius + ' m · ' : '') + valueText(result.value) +
      (result.stats && result.stats.nodes !== undefined ? ' · ' + result.stats.nodes + ' nodes' : '');
  const legend = $('legend');
  // kind: 'swatch' (a line), 'dashed' (a dashed line), 'dot', 'dots' (`colour` a list of
  // colours), 'patch' (an area) or a character to show in `colour`.
  function addLegend(colour, text, kind) {
    const item = document.createElement('li');
    const mark = document.createElement('span');
    if (kind === 'dots') {
      for (const each of colour) {
        const dot = document.createElement('span');
        dot.className = 'dot';
        dot.style.background = each;
        dot.style.margin = '0 1px';
        mark.appendChild(dot);
      }
    } else if (kind === 'dashed') {
      mark.className = 'swatch';
      mark.style.background = 'repeating-linear-gradient(90deg, ' + colour + ' 0 5px, transparent 5px 9px)';
    } else if (kind === undefined || kind === 'swatch' || kind === 'dot' || kind === 'patch') {
      mark.className = kind || 'swatch';
      mark.style.background = colour;
    } else {
      mark.className = 'mark';
      mark.style.color = colour;
      mark.textContent = kind;
    }
    item.appendChild(mark);
    item.appendChild(document.createTextNode(text));
    legend.appendChild(item);
  }
  for (let p = 0; p < players.length; ++p)
    addLegend(colourOf(p), (p === 0 ? 'pursuer ' : 'evader ') + nameOf(p) + (planned || estimates ? ' (flown)' : ''));
  if (headings) addLegend(PURSUER, 'pursuer\'s heading (a vehicle, turn radius ' + turnRadius + ' m)', '\u27A4');
  if (planned) addLegend('#555', 'planned (model), in each robot\'s colour', 'dashed');
  if (estimates) addLegend('#555', 'Kalman estimate (from motion capture)', '\u25CC');
  addLegend('#000', 'capture (distance to the safe house)', '\u2715');
  if (escapes.length) addLegend('#555', 'escape', '\u25B2');
  addLegend(SAFE_FILL, 'safe house', 'patch');
  addLegend(ENTRY, 'entry boundary (dashed)');
  // Two tree rows however many capture sets (2^n - 1 with n evaders), as in the figures: the
  // nodes before a capture, and the subtrees after one, a colour per capture set.
  if (tree) {
    if (nodes.some((n) => n.mask === 0)) addLegend(NO_CAPTURE, 'tree: none captured', 'dot');
    const sets = Array.from(setColour.keys()).filter((m) => m !== 0 && nodes.some((n) => n.mask === m));
    if (sets.length === 1) {
      const members = nodes.find((n) => n.mask === sets[0]).captured.slice().sort((a, b) => a - b);
      addLegend(setColour.get(sets[0]), 'tree: captured E' + members.join(', E'), 'dot');
    } else if (sets.length > 1) {
      addLegend(sets.slice(0, 4).map((m) => setColour.get(m)), 'tree: some captured (a colour per set)', 'dots');
    }
  }
  const events = captures.map((c) => ({ t: c.time, text: 'E' + c.evader + ' captured at ' + fixed(c.time, 3) +
      ' s, ' + fixed(c.distance, 3) + ' m from the safe house' }));
  for (const [evader, when] of escapeTimes) events.push({ t: when, text: 'E' + evader + ' escaped at ' + fixed(when, 3) + ' s' });
  events.sort((a, b) => a.t - b.t);
  $('events').textContent = events.length ? '' : 'none';
  for (const e of events) {
    const row = document.createElement('div');
    row.textContent = e.text;
    $('events').appendChild(row);
  }

  // "#t=2.5" opens the replay at that time (handy for sharing a moment of the chase).
  const startAt = /^#t=([0-9.eE+-]+)$/.exec(location.hash);
  if (startAt && isFinite(Number(startAt[1]))) {
    state.time = Math.min(tEnd, Math.max(tStart, Number(startAt[1])));
    syncTimeSlider();
  }
  drawBackground();
  draw();

  // ---- #selftest: drive the controls as a user would and check that the drawing follows ----
  function canvasHash() {
    const data = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
    let h = 0x811c9dc5;
    for (let i = 0; i < data.length; ++i) h = Math.imul(h ^ data[i], 0x01000193);
    return (h >>> 0).toString(16);
  }
  function slide(slider, value) {
    slider.value = String(value);
    slider.dispatchEvent(new Event('input', { bubbles: true }));
    slider.dispatchEvent(new Event('change', { bubbles: true }));
  }
  const wait = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
  async function selftest() {
    const notes = [];
    let ok = true;
    const expect = function (condition, what) { notes.push((condition ? 'ok ' : 'FAILED ') + what); ok = ok && condition; };
    const rowShown = (id) => getComputedStyle($(id)).display !== 'none';
    expect(rowShown('tree-controls') === Boolean(tree),
           'tree controls ' + (tree ? 'shown with a tree' : 'hidden without a tree'));
    expect(rowShown('run-controls') === Boolean(planned || estimates),
           'run controls ' + (planned || estimates ? 'shown for a run' : 'hidden'));
    if (tree && tEnd > tStart) {
      // At t = 0 the paths stand out over the full tree: along them the canvas is inkier (farther
      // from white) than at the tree's nodes (away from the start circles, drawn over both).
      slide(timeSlider, 0);
      const ink = function (x, y) {
        const d = ctx.getImageData(Math.round(px(x) * dpr), Math.round(py(y) * dpr), 1, 1).data;
        return 765 - d[0] - d[1] - d[2];
      };
      const mean = (values) => values.reduce((a, b) => a + b, 0) / Math.max(values.length, 1);
      const onPaths = [];
      players.forEach(function (path) {
        for (const [x, y] of path)
          if (Math.hypot(px(x) - px(path[0][0]), py(y) - py(path[0][1])) > 12) onPaths.push(ink(x, y));
      });
      const onNodes = nodes.map((n) => ink(n.x, n.y));
      expect(onPaths.length > 0 && mean(onPaths) > mean(onNodes),
             'at t = 0 the paths stand out over the tree (ink ' + Math.round(mean(onPaths)) +
             ' along them, ' + Math.round(mean(onNodes)) + ' at the nodes)');
    }
    const h0 = canvasHash();
    if (tEnd > tStart) {
      slide(timeSlider, 500);
      const h1 = canvasHash();
      expect(h1 !== h0, 'time slider to the middle redraws (' + h0 + ' -> ' + h1 + ')');
      expect(Math.abs(state.time - (tStart + tEnd) / 2) < 1e-9 * Math.max(1, tEnd), 'time follows the slider');
      slide(timeSlider, 1000);
      const h2 = canvasHash();
      expect(h2 !== h1, 'time slider to the end redraws (' + h1 + ' -> ' + h2 + ')');
      slide(timeSlider, 0);
      expect(canvasHash() === h0, 'time slider back to the start restores the first drawing');
      $('speed').value = '4';
      $('speed').dispatchEvent(new Event('change', { bubbles: true }));
      expect(state.speed === 4, 'speed selector sets 4x');
      playButton.click();
      await wait(400);
      expect(state.time > tStart, 'play advances time (t = ' + fixed(state.time, 3) + ' s)');
      if (state.playing) playButton.click();
      expect(!state.playing, 'pause stops');
      expect(canvasHash() !== h0, 'playing redraws');
      slide(timeSlider, 1000);
    } else {
      notes.push('time checks skipped: the game lasts no time');
    }
    if (planned) {
      const shown = canvasHash();
      $('show-planned').click();
      expect(canvasHash() !== shown, 'hiding the planned paths redraws');
      $('show-planned').click();
      expect(canvasHash() === shown, 'showing the planned paths again restores the drawing');
    }
    if (estimates && tEnd > tStart) {
      slide(timeSlider, 500);
      const shown = canvasHash();
      $('show-estimate').click();
      expect(canvasHash() !== shown, 'hiding the Kalman estimates redraws');
      $('show-estimate').click();
      expect(canvasHash() === shown, 'showing the Kalman estimates again restores the drawing');
      slide(timeSlider, 1000);
    }
    if (tree) {
      const full = canvasHash();
      slide(treeSlider, 1);
      const root = canvasHash();
      expect(treeSize === 1 || root !== full, 'tree slider to the root redraws (' + full + ' -> ' + root + ')');
      slide(treeSlider, Math.max(1, Math.ceil(treeSize / 2)));
      expect(state.treeCount === Math.max(1, Math.ceil(treeSize / 2)), 'tree count follows the slider');
      slide(treeSlider, treeSize);
      expect(canvasHash() === full, 'tree slider back to the full tree restores the drawing');
      $('show-tree').click();
      expect(canvasHash() !== full, 'hiding the tree redraws');
      $('show-tree').click();
      growButton.click();
      await wait(300);
      expect(state.treeCount < treeSize || !state.growing, 'grow restarts the tree from the root');
      if (state.growing) growButton.click();
      slide(treeSlider, treeSize);
    }
    if (headings && tEnd > tStart) {
      // The vehicle's arrow points along its recorded heading: 9 px ahead of the pursuer, on the
      // dart's axis, the canvas holds the arrow's saturated blue (not the faint path ahead, an
      // evader's colour or the page). Taken at samples where the heading is well away from the
      // x axis, so that a mirrored arrow would miss.
      const arrowBlue = (d) => d[0] + d[1] + d[2] < 400 && d[2] - d[0] > 80 && d[2] - d[1] > 50;
      const chosen = [];
      for (const fraction of [0.2, 0.4, 0.6, 0.8]) {
        let i = Math.round(fraction * last);
        while (i < last && Math.abs(Math.sin(headings[i])) < 0.5) ++i;
        if (i < last && !chosen.includes(i)) chosen.push(i);
      }
      let pointing = 0;
      for (const i of chosen) {
        slide(timeSlider, 0);
        state.time = times[i];
        draw();
        const [x, y] = players[0][i];
        const d = ctx.getImageData(Math.round((px(x) + 9 * Math.cos(headings[i])) * dpr),
                                   Math.round((py(y) - 9 * Math.sin(headings[i])) * dpr), 1, 1).data;
        if (arrowBlue(d)) ++pointing;
      }
      expect(chosen.length > 0 && pointing === chosen.length,
             'the pursuer\'s arrow points along its heading (' + pointing + ' of ' + chosen.length + ' samples)');
      slide(timeSlider, 1000);
    }
    const errors = Number($('errors').getAttribute('data-error-count'));
    expect(errors === 0, 'no script errors (' + errors + ')');
    const out = $('selftest');
    out.setAttribute('data-result', ok ? 'pass' : 'fail');
    out.textContent = 'SELFTEST' + ': ' + (ok ? 'pass' : 'fail') + '\n' + notes.join('\n');
  }
  if (location.hash === '#selftest') {
    selftest().catch(function (e) {
      window.sentinelRecordError('selftest: ' + (e && e.stack ? e.stack : e));
      $('selftest').textContent = 'SELFTEST' + ': fail (exception)';
    });
  }
})();
</script>
</body>
</html>
)HTML";

}  // namespace sentinel::plot
