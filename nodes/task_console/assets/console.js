// The task console page: draw a task on the board, confirm, plan and perform it.
// Coordinates are the board's object frame in metres (x to the right, y up); the SVG flips y.
"use strict";

const SVG_NS = "http://www.w3.org/2000/svg";
const MARGIN = 0.08; // m of table shown around the board: clicks there are off the board
const $ = (id) => document.getElementById(id);

const page = {
  defaults: null,
  board: { shape: "rectangle" },
  shapes: [],
  pending: [], // points of the shape being drawn
  preview: { operations: [], issues: [] },
  state: null,
};

// ---------- small helpers ----------

function radio(name) {
  return document.querySelector(`input[name="${name}"]:checked`).value;
}

function svgElement(tag, attributes, parent) {
  const element = document.createElementNS(SVG_NS, tag);
  for (const [key, value] of Object.entries(attributes)) element.setAttribute(key, value);
  if (parent) parent.appendChild(element);
  return element;
}

async function api(method, path, body) {
  const options = { method, headers: {} };
  if (body !== undefined) {
    options.body = JSON.stringify(body);
    options.headers["Content-Type"] = "application/json";
  }
  let response;
  try {
    response = await fetch(path, options);
  } catch (e) {
    return { ok: false, body: { error: "the console does not answer: is task_console running?" } };
  }
  const text = await response.text();
  let parsed = {};
  try { parsed = text ? JSON.parse(text) : {}; } catch (e) { parsed = { error: text }; }
  return { ok: response.ok, status: response.status, body: parsed };
}

function setMessage(id, text, isError) {
  const element = $(id);
  element.textContent = text || "";
  element.classList.toggle("error", Boolean(isError));
}

const fmt = (v) => Number(v).toFixed(3);

// ---------- the board and the drawing ----------

function boardSketch() {
  const d = page.defaults.boards;
  const common = {
    thickness: Number($("thickness").value),
    mass: Number($("mass").value),
    friction: d.rectangle.friction,
  };
  if (page.board.shape === "round") {
    return { shape: "round", radius: Number($("radius").value), ...common };
  }
  return { shape: "rectangle", length: Number($("length").value), width: Number($("width").value), ...common };
}

function sketch() {
  return { board: boardSketch(), shapes: page.shapes, cut_spacing: page.defaults.cut_spacing };
}

function boardExtent(board) {
  if (board.shape === "round") return [board.radius, board.radius];
  return [board.length / 2, board.width / 2];
}

function drawBoardOutline(svg, board) {
  const [hx, hy] = boardExtent(board);
  const w = (isFinite(hx) && hx > 0 ? hx : 0.3) + MARGIN;
  const h = (isFinite(hy) && hy > 0 ? hy : 0.2) + MARGIN;
  svg.setAttribute("viewBox", `${-w} ${-h} ${2 * w} ${2 * h}`);
  svg.replaceChildren();
  svgElement("rect", { x: -w, y: -h, width: 2 * w, height: 2 * h, class: "table" }, svg);
  if (board.shape === "round") {
    svgElement("circle", { cx: 0, cy: 0, r: Math.max(hx, 0), class: "board" }, svg);
  } else {
    svgElement("rect", { x: -hx, y: -hy, width: 2 * Math.max(hx, 0), height: 2 * Math.max(hy, 0), class: "board" }, svg);
  }
  svgElement("line", { x1: -0.02, y1: 0, x2: 0.02, y2: 0, class: "axis" }, svg);
  svgElement("line", { x1: 0, y1: -0.02, x2: 0, y2: 0.02, class: "axis" }, svg);
}

function drawOperation(svg, op, cls, index) {
  const group = svgElement("g", { class: `operation ${cls}`, "data-index": index }, svg);
  const [x, y] = op.at;
  if (op.kind === "cutting") {
    const [dx, dy] = op.direction;
    const l = 0.012;
    svgElement("line", { x1: x - dx * l, y1: -(y - dy * l), x2: x + dx * l, y2: -(y + dy * l), class: `op cut ${cls}` }, group);
    svgElement("circle", { cx: x + dx * l, cy: -(y + dy * l), r: 0.003, class: `op tip ${cls}` }, group);
  } else {
    svgElement("circle", { cx: x, cy: -y, r: 0.006, class: `op push ${op.kind} ${cls}` }, group);
  }
  const title = svgElement("title", {}, group);
  title.textContent = `${index + 1}: ${op.name}`;
}

function shapeIssue(k) {
  return page.preview.issues.filter((i) => i.shape === k).map((i) => i.message).join("; ");
}

function drawShape(svg, shape, k) {
  const bad = shapeIssue(k) ? " bad" : "";
  const attrs = (extra) => ({ ...extra, class: `shape${bad}`, "data-shape": k });
  if (shape.kind === "point") {
    svgElement("circle", attrs({ cx: shape.at[0], cy: -shape.at[1], r: 0.01 }), svg);
  } else if (shape.kind === "line") {
    svgElement("line", attrs({ x1: shape.from[0], y1: -shape.from[1], x2: shape.to[0], y2: -shape.to[1] }), svg);
  } else if (shape.kind === "polyline") {
    const points = shape.points.map((p) => `${p[0]},${-p[1]}`).join(" ");
    svgElement(shape.closed ? "polygon" : "polyline", attrs({ points }), svg);
  } else if (shape.kind === "circle") {
    svgElement("circle", attrs({ cx: shape.centre[0], cy: -shape.centre[1], r: Math.max(shape.radius, 0) }), svg);
  }
  const label = labelPoint(shape);
  const text = svgElement("text", { x: label[0] + 0.008, y: -label[1] - 0.008, class: `label${bad}` }, svg);
  text.textContent = String(k + 1);
}

function labelPoint(shape) {
  if (shape.kind === "point") return shape.at;
  if (shape.kind === "line") return shape.from;
  if (shape.kind === "polyline") return shape.points[0];
  return [shape.centre[0] + shape.radius * 0.7, shape.centre[1] + shape.radius * 0.7];
}

function renderBoard() {
  const svg = $("board");
  drawBoardOutline(svg, boardSketch());
  page.shapes.forEach((shape, k) => drawShape(svg, shape, k));
  page.preview.operations.forEach((op, k) => drawOperation(svg, op, "planned", k));
  page.pending.forEach((p) => svgElement("circle", { cx: p[0], cy: -p[1], r: 0.005, class: "pending" }, svg));
  if (page.pending.length > 1) {
    const points = page.pending.map((p) => `${p[0]},${-p[1]}`).join(" ");
    svgElement("polyline", { points, class: "pending-line" }, svg);
  }
}

function boardPoint(event) {
  const svg = $("board");
  const point = svg.createSVGPoint();
  point.x = event.clientX;
  point.y = event.clientY;
  const local = point.matrixTransform(svg.getScreenCTM().inverse());
  return [Math.round(local.x * 1000) / 1000, Math.round(-local.y * 1000) / 1000];
}

function onBoardClick(event) {
  const p = boardPoint(event);
  const tool = radio("tool");
  if (tool !== "cutter") {
    addShape({ kind: "point", tool, at: p });
    return;
  }
  const mode = radio("mode");
  page.pending.push(p);
  if (mode === "line" && page.pending.length === 2) {
    addShape({ kind: "line", from: page.pending[0], to: page.pending[1] });
  } else if (mode === "circle" && page.pending.length === 2) {
    const [c, e] = page.pending;
    const radius = Math.round(Math.hypot(e[0] - c[0], e[1] - c[1]) * 1000) / 1000;
    addShape({ kind: "circle", centre: c, radius });
  } else {
    renderBoard();
    updateHint();
  }
}

function finishPolyline() {
  if (page.pending.length >= 2) {
    addShape({ kind: "polyline", points: page.pending.slice(), closed: false });
  }
}

function addShape(shape) {
  page.pending = [];
  page.shapes.push(shape);
  changed();
}

function changed() {
  renderShapes();
  updateHint();
  refreshPreview();
}

function updateHint() {
  const tool = radio("tool");
  const mode = radio("mode");
  $("cut-modes").hidden = tool !== "cutter";
  $("finish-polyline").hidden = !(tool === "cutter" && mode === "polyline");
  let hint;
  if (tool !== "cutter") hint = `Click where the ${tool === "drill" ? "hole" : tool === "punch" ? "puncture" : "peg"} goes.`;
  else if (mode === "line") hint = page.pending.length ? "Click the end of the cut." : "Click the start of the cut.";
  else if (mode === "circle") hint = page.pending.length ? "Click a point on the circle." : "Click the centre of the circle.";
  else hint = page.pending.length ? "Click the next corner; press finish polyline (or double-click) to end it." : "Click the first corner of the cut.";
  $("hint").textContent = hint;
}

// ---------- the list of shapes, editable ----------

function numberInput(value, onChange, title) {
  const input = document.createElement("input");
  input.type = "number";
  input.step = "0.005";
  input.value = value;
  input.title = title;
  input.addEventListener("change", () => onChange(Number(input.value)));
  return input;
}

function shapeEditors(shape) {
  const editors = [];
  const pair = (p, name) => {
    editors.push(numberInput(p[0], (v) => { p[0] = v; changed(); }, `${name} x, m`));
    editors.push(numberInput(p[1], (v) => { p[1] = v; changed(); }, `${name} y, m`));
  };
  if (shape.kind === "point") pair(shape.at, "position");
  if (shape.kind === "line") { pair(shape.from, "start"); pair(shape.to, "end"); }
  if (shape.kind === "circle") {
    pair(shape.centre, "centre");
    editors.push(numberInput(shape.radius, (v) => { shape.radius = v; changed(); }, "radius, m"));
  }
  if (shape.kind !== "point") {
    const count = numberInput(shape.count ?? "", (v) => {
      shape.count = Number.isFinite(v) && v > 0 ? Math.round(v) : undefined;
      changed();
    }, "cutting operations (empty: one every spacing)");
    count.step = "1";
    count.placeholder = "auto";
    count.className = "count";
    editors.push(count);
  }
  return editors;
}

function describe(shape) {
  if (shape.kind === "point") return { drill: "hole", punch: "puncture", peg: "peg" }[shape.tool];
  if (shape.kind === "line") return "straight cut";
  if (shape.kind === "polyline") return `cut along ${shape.points.length} corners`;
  return "circular cut";
}

function renderShapes() {
  const list = $("shapes");
  list.replaceChildren();
  page.shapes.forEach((shape, k) => {
    const item = document.createElement("li");
    item.dataset.shape = k;
    const name = document.createElement("span");
    name.className = "shape-name";
    name.textContent = describe(shape);
    item.appendChild(name);
    shapeEditors(shape).forEach((e) => item.appendChild(e));
    const remove = document.createElement("button");
    remove.type = "button";
    remove.textContent = "delete";
    remove.className = "delete";
    remove.addEventListener("click", () => { page.shapes.splice(k, 1); changed(); });
    item.appendChild(remove);
    const issue = document.createElement("span");
    issue.className = "issue";
    issue.textContent = shapeIssue(k);
    item.appendChild(issue);
    list.appendChild(item);
  });
  $("no-shapes").hidden = page.shapes.length > 0;
}

let previewSerial = 0;
async function refreshPreview() {
  const serial = ++previewSerial;
  const reply = await api("POST", "/api/preview", sketch());
  if (serial !== previewSerial) return;
  if (!reply.ok) {
    page.preview = { operations: [], issues: [{ shape: null, message: reply.body.error }] };
  } else {
    page.preview = reply.body;
  }
  const general = page.preview.issues.filter((i) => i.shape === null).map((i) => i.message);
  const boardIssue = general.filter((m) => m.startsWith("board"));
  $("board-issue").textContent = boardIssue.join("; ");
  $("sketch-issue").textContent = general.filter((m) => !m.startsWith("board") && page.shapes.length).join("; ");
  const n = page.preview.operations.length;
  $("summary").textContent = page.preview.issues.length ? "" : `${n} operations`;
  $("confirm").disabled = page.preview.issues.length > 0 || n === 0;
  renderShapes();
  renderBoard();
}

async function confirmTask() {
  $("confirm").disabled = true;
  setMessage("task-message", "publishing the task…");
  const reply = await api("POST", "/api/task", sketch());
  if (reply.ok) {
    setMessage("task-message", `task ${reply.body.task_id} accepted: ${reply.body.message}`);
  } else {
    if (reply.body.issues && reply.body.issues.length) page.preview.issues = reply.body.issues;
    setMessage("task-message", reply.body.error, true);
    renderShapes();
  }
  $("confirm").disabled = page.preview.issues.length > 0 || page.preview.operations.length === 0;
}

// ---------- planning ----------

async function plan() {
  const options = {
    planner: $("planner").value,
    contacts: $("contacts").value,
    environment: $("environment").value,
    samples: Number($("samples").value) || 0,
    seed: Number($("seed").value) || 0,
    motions: $("motions").checked,
    comfort: $("comfort").checked,
  };
  const reply = await api("POST", "/api/plan", options);
  setMessage("plan-message", reply.ok ? "planning…" : reply.body.error, !reply.ok);
}

function renderPlanning(state) {
  const p = state.planning;
  const accepted = state.task && state.task.status === "accepted";
  const busy = p.running || state.execution.running;
  $("plan-button").disabled = !accepted || busy || !state.services.planner;
  let note = "";
  if (!state.services.planner) note = "The planner (operation_graph_planner) is not running: planning is unavailable until it starts.";
  else if (!accepted) note = "Confirm a task to plan it.";
  else if ($("motions").checked && $("contacts").value === "grasps" && !state.services.regrasp_planner) note = "The regrasp planner is not running: motions between in-air grasps cannot be planned.";
  else if ($("comfort").checked && !state.services.comfort_optimiser) note = "The comfort optimiser is not running.";
  $("plan-note").textContent = note;
  $("plan-progress").firstElementChild.style.width = `${Math.round((p.running || state.plan ? p.fraction : 0) * 100)}%`;
  if (p.running) setMessage("plan-message", `planning: ${p.layer} ${p.message}`);
  else if (p.error) setMessage("plan-message", `no plan: ${p.error}`, true);
  else if (state.plan) setMessage("plan-message", p.message);
  renderPlan(state.plan);
}

let shownPlan = null;
function renderPlan(plan) {
  $("plan-result").hidden = !plan;
  if (!plan || plan === shownPlan) return;
  shownPlan = plan;
  $("plan-counts").textContent = `${plan.steps.length} configurations, ${plan.regrasp_count} regrasps, ` +
    `${plan.configuration_changes} configuration changes` + (plan.executable ? "" : " (no motions: cannot be performed)");
  $("plan-picture").innerHTML = plan.svg;
  const steps = $("plan-steps");
  steps.replaceChildren();
  plan.steps.forEach((s) => {
    const item = document.createElement("li");
    item.textContent = `${s.instruction} (operations ${s.operations.map((o) => o + 1).join(", ")})`;
    steps.appendChild(item);
  });
  const layers = $("plan-layers").tBodies[0];
  layers.replaceChildren();
  plan.layers.forEach(([name, time]) => {
    const row = layers.insertRow();
    row.insertCell().textContent = name;
    row.insertCell().textContent = time.toFixed(3);
  });
}

// ---------- performing ----------

async function execute() {
  const reply = await api("POST", "/api/execute", { speed_scale: Number($("speed").value) || 0 });
  setMessage("execute-message", reply.ok ? "starting…" : reply.body.error, !reply.ok);
}

async function operator(command) {
  const reply = await api("POST", "/api/operator", { command });
  if (!reply.ok) setMessage("execute-message", reply.body.error, true);
}

async function stopRobot() {
  const reply = await api("POST", "/api/stop");
  setMessage("execute-message", reply.ok ? "stop sent: the robot holds where it is" : reply.body.error, !reply.ok);
}

function renderPerform(state) {
  const e = state.execution;
  const plan = state.plan;
  const canStart = plan && plan.executable && !e.running && !state.planning.running && state.services.bridge;
  $("execute").disabled = !canStart;
  $("abort").disabled = !e.running;
  let note = "";
  if (!state.services.bridge) note = "The robot bridge (baxter_bridge) is not running: plans cannot be performed until it starts.";
  else if (state.robot.seen && state.robot.stopped) note = "The robot's e-stop is pressed.";
  else if (!plan) note = "Plan the task to perform it.";
  else if (!plan.executable) note = "This plan has no motions: plan it again with 'plan motions' ticked.";
  $("perform-note").textContent = note;
  $("execute-progress").firstElementChild.style.width = `${Math.round(e.progress * 100)}%`;
  const waiting = e.running && e.phase === "waiting_for_operator";
  $("regrasp").disabled = !waiting;
  $("regrasp").classList.toggle("ready", waiting);
  $("step").textContent = e.running || e.result ? `step ${Math.min(e.step + 1, e.total_steps)} of ${e.total_steps}` : "";
  if (e.running && $("execute-message").textContent === "starting…") setMessage("execute-message", "");
  $("prompt").textContent = e.running ? (waiting ? e.prompt : "the robot is moving: keep clear") : "";
  $("phase").textContent = e.running ? `phase: ${e.phase}` : "";
  if (e.result) setMessage("execute-message", e.failed ? `stopped: ${e.result}` : `done: ${e.result}`, e.failed);
  renderPerformBoard(state);
}

function renderPerformBoard(state) {
  const svg = $("perform-board");
  drawBoardOutline(svg, boardSketch());
  const task = state.task;
  if (!task) return;
  const e = state.execution;
  const now = new Set(e.running ? e.operations : []);
  const done = new Set();
  if (state.plan) {
    const current = e.result && !e.failed ? state.plan.steps.length : e.step;
    state.plan.steps.slice(0, Math.max(current, 0)).forEach((s) => s.operations.forEach((o) => done.add(o)));
  }
  task.operations.forEach((op, k) => {
    const cls = now.has(k) ? "now" : done.has(k) ? "done" : "later";
    drawOperation(svg, op, cls, k);
  });
}

// ---------- status and live state ----------

function renderServices(state) {
  for (const [name, up] of Object.entries(state.services)) {
    const pill = $(`svc-${name}`);
    if (!pill) continue;
    pill.classList.toggle("up", up);
    pill.classList.toggle("down", !up);
    pill.dataset.state = up ? "running" : "not running";
  }
  const robot = $("robot");
  const r = state.robot;
  robot.textContent = !r.seen ? "robot: no state" : r.stopped ? "robot: e-stop" : r.enabled ? "robot: enabled" : "robot: disabled";
  robot.classList.toggle("up", r.seen && r.enabled && !r.stopped);
  robot.classList.toggle("down", !r.seen || r.stopped);
}

function render(state) {
  page.state = state;
  renderServices(state);
  renderPlanning(state);
  renderPerform(state);
  document.body.dataset.revision = state.revision;
}

function connect() {
  const events = new EventSource("/api/events");
  events.addEventListener("state", (event) => {
    $("connection").textContent = "";
    render(JSON.parse(event.data));
  });
  events.onerror = () => {
    $("connection").textContent = "connection to the console lost: retrying…";
  };
}

// ---------- expert mode ----------

function renderModels(models) {
  const body = $("models").tBodies[0];
  body.replaceChildren();
  models.forEach((m) => {
    const row = body.insertRow();
    row.dataset.kind = m.kind;
    row.insertCell().textContent = m.kind;
    for (const key of ["fz", "fx", "fy", "tz", "n_primitives"]) {
      const input = document.createElement("input");
      input.type = "number";
      input.step = key === "n_primitives" ? "1" : "0.5";
      input.value = m[key];
      input.dataset.key = key;
      row.insertCell().appendChild(input);
    }
  });
}

async function saveModels() {
  const rows = Array.from($("models").tBodies[0].rows);
  const models = rows.map((row) => {
    const entry = { kind: row.dataset.kind };
    row.querySelectorAll("input").forEach((input) => { entry[input.dataset.key] = Number(input.value); });
    return entry;
  });
  const reply = await api("PUT", "/api/models", models);
  if (reply.ok) {
    renderModels(reply.body.models);
    setMessage("models-message", "saved: tasks confirmed from now on use these models");
  } else {
    setMessage("models-message", reply.body.error, true);
  }
}

// ---------- start ----------

function applyBoardDefaults() {
  const d = page.defaults.boards;
  $("length").value = d.rectangle.length;
  $("width").value = d.rectangle.width;
  $("radius").value = d.round.radius;
  $("thickness").value = d.rectangle.thickness;
  $("mass").value = d.rectangle.mass;
}

function wire() {
  $("board").addEventListener("click", onBoardClick);
  $("board").addEventListener("dblclick", finishPolyline);
  $("finish-polyline").addEventListener("click", finishPolyline);
  document.querySelectorAll('input[name="tool"], input[name="mode"]').forEach((r) =>
    r.addEventListener("change", () => { page.pending = []; updateHint(); renderBoard(); }));
  document.querySelectorAll('input[name="board"]').forEach((r) => r.addEventListener("change", () => {
    page.board.shape = radio("board");
    $("board-rectangle").hidden = page.board.shape !== "rectangle";
    $("board-round").hidden = page.board.shape !== "round";
    const d = page.defaults.boards[page.board.shape];
    $("mass").value = d.mass;
    changed();
  }));
  ["length", "width", "radius", "thickness", "mass"].forEach((id) => $(id).addEventListener("change", changed));
  $("clear").addEventListener("click", () => { page.shapes = []; page.pending = []; changed(); });
  $("confirm").addEventListener("click", confirmTask);
  $("plan-button").addEventListener("click", plan);
  ["motions", "comfort", "contacts"].forEach((id) => $(id).addEventListener("change", () => page.state && renderPlanning(page.state)));
  $("execute").addEventListener("click", execute);
  $("regrasp").addEventListener("click", () => operator("regrasp"));
  $("abort").addEventListener("click", () => operator("abort"));
  $("stop").addEventListener("click", stopRobot);
  $("expert").addEventListener("change", () => { $("expert-panel").hidden = !$("expert").checked; });
  $("save-models").addEventListener("click", saveModels);
}

async function start() {
  const reply = await api("GET", "/api/defaults");
  if (!reply.ok) {
    setMessage("task-message", reply.body.error, true);
    return;
  }
  page.defaults = reply.body;
  applyBoardDefaults();
  const environments = $("environment");
  page.defaults.environments.forEach((name) => {
    const option = document.createElement("option");
    option.value = name;
    option.textContent = name.replace(/_/g, " ");
    environments.appendChild(option);
  });
  if (page.defaults.environments.includes("flat_table")) environments.value = "flat_table";
  renderModels(page.defaults.models);
  wire();
  changed();
  connect();
}

start();
