"use strict";
// The danli episode viewer: reads the trace data embedded in the page and draws one step at a time.
const D = JSON.parse(document.getElementById("trace-data").textContent);
const $ = (id) => document.getElementById(id);
const images = {};
let current = 0;

for (const [id, uri] of Object.entries(D.images)) {
  const img = new Image();
  img.onload = () => { if (Object.values(images).every((i) => i.complete)) show(current); };
  img.src = uri;
  images[id] = img;
}

function el(tag, attrs, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attrs || {})) {
    if (key === "class") node.className = value; else if (key === "title") node.title = value; else node.setAttribute(key, value);
  }
  for (const child of children) node.append(child instanceof Node ? child : document.createTextNode(String(child)));
  return node;
}

function fill(node, children) { node.replaceChildren(...children); }

function table(id) { return D.tables[id].map((row) => D.rows[row]); }

function colour(cls) { return D.palette[cls] || "#999999"; }

function extent() {
  if (D.extent) return D.extent;
  const xs = [], zs = [];
  for (const s of D.steps) { xs.push(s.pose.x); zs.push(s.pose.z); }
  for (const row of table(D.steps[D.steps.length - 1].believed)) if (row.position) { xs.push(row.position[0]); zs.push(row.position[1]); }
  return [Math.min(...xs) - 1, Math.min(...zs) - 1, Math.max(...xs) + 1, Math.max(...zs) + 1];
}

function showHeader() {
  $("title").textContent = `${D.episode} · ${D.task} · ${D.settings}`;
  const result = $("result");
  if (D.goal) {
    result.textContent = `${D.goal.success ? "succeeded" : "failed"}: ${D.goal.satisfied}/${D.goal.total} goal conditions`;
    result.className = D.goal.success ? "success" : "failure";
  }
  const slider = $("slider");
  slider.max = String(D.steps.length - 1);
  fill($("dialog"), D.dialog.length ? D.dialog.map(([who, text]) => el("li", {}, el("b", {}, `${who}: `), text))
    : [el("li", { class: "empty" }, "no dialog")]);
  const goal = $("goal");
  if (!D.goal) { fill(goal, [el("span", { class: "empty" }, "not scored")]); return; }
  const unmet = D.goal.unmet.map((u) => el("li", { class: "unmet" }, u));
  fill(goal, [el("div", {}, `${D.goal.satisfied} of ${D.goal.total} met${D.goal.success ? ": the task succeeded" : ""}`),
    unmet.length ? el("ul", {}, ...unmet) : el("div", { class: "empty" }, "no unmet condition listed")]);
}

function show(index) {
  current = Math.max(0, Math.min(D.steps.length - 1, index));
  $("slider").value = String(current);
  const step = D.steps[current];
  $("step-label").textContent = `step ${current} of ${D.steps.length - 1} (${step.index} action${step.index === 1 ? "" : "s"})`;
  showNow(step);
  showFrames(step);
  showMap(step);
  showTable(step);
  showSubgoals(step);
  showPlan(step);
  showRecoveries(step);
  fill($("notes"), step.notes.length ? step.notes.map((n) => el("li", {}, n)) : [el("li", { class: "empty" }, "none at this step")]);
}

function showNow(step) {
  const a = step.action;
  const action = a ? el("span", { class: a.success ? "" : "failed" },
    `${a.name}${a.target ? " " + a.target : ""}${a.success ? "" : " FAILED: " + (a.reason || "")}`) : el("span", {}, "start of the episode");
  const planStep = step.plan_step !== null ? step.plan[step.plan_step] : null;
  fill($("now"), [el("b", {}, "action "), action, " · ", el("b", {}, "subgoal "), step.subgoal || "none",
    " · ", el("b", {}, "plan step "), planStep || "none", step.holding ? ` · holding ${step.holding}` : ""]);
}

function drawImage(canvas, id) {
  const g = canvas.getContext("2d");
  g.imageSmoothingEnabled = false;
  g.fillStyle = "#464646";
  g.fillRect(0, 0, canvas.width, canvas.height);
  const img = id ? images[id] : null;
  if (img && img.complete) g.drawImage(img, 0, 0, canvas.width, canvas.height);
  return g;
}

function showFrames(step) {
  drawImage($("frame"), step.frame);
  const depth = $("depth");
  if (step.depth) depth.src = D.images[step.depth]; else depth.removeAttribute("src");
  const a = step.action, before = D.steps[current - 1];
  const canvas = $("clicked");
  if (a && a.point && before) {
    const g = drawImage(canvas, before.frame);
    const x = a.point[1] * canvas.width, y = a.point[0] * canvas.height;
    for (const [style, width] of [["#000000", 5], ["#ffe600", 2]]) {
      g.strokeStyle = style; g.lineWidth = width;
      g.beginPath(); g.arc(x, y, 9, 0, 2 * Math.PI); g.moveTo(x - 14, y); g.lineTo(x + 14, y); g.moveTo(x, y - 14); g.lineTo(x, y + 14); g.stroke();
    }
    $("click-caption").textContent = `${a.name} clicked at (y ${a.point[0].toFixed(2)}, x ${a.point[1].toFixed(2)}) on the view it was chosen on`;
    canvas.style.display = "";
  } else {
    canvas.style.display = "none";
    $("click-caption").textContent = "no point clicked at this step";
  }
}

function showMap(step) {
  const canvas = $("map"), g = canvas.getContext("2d");
  const [x0, z0, x1, z1] = extent();
  const scale = Math.min(canvas.width / (x1 - x0), canvas.height / (z1 - z0));
  const px = (x) => (x - x0) * scale, pz = (z) => (z - z0) * scale;
  g.imageSmoothingEnabled = false;
  g.fillStyle = "#464646";
  g.fillRect(0, 0, canvas.width, canvas.height);
  if ($("show-layers").checked) {
    for (const layer of step.layers) {
      const img = images[layer.image];
      if (img && img.complete) g.drawImage(img, px(layer.origin[0]), pz(layer.origin[1]), img.width * layer.cell * scale, img.height * layer.cell * scale);
    }
  }
  const ids = $("show-ids").checked;
  const truth = table(step.truth);
  const real = Object.fromEntries(truth.map((t) => [t.id, t]));
  const believed = table(step.believed).filter((b) => b.position && !b.held);
  believed.sort((a, b) => area(b) - area(a));
  g.font = "10px sans-serif";
  for (const b of believed) {
    const [w, h] = box(b);
    g.globalAlpha = b.excluded ? 0.3 : 0.8;
    g.fillStyle = colour(b.class_name);
    g.fillRect(px(b.position[0]) - w / 2, pz(b.position[1]) - h / 2, w, h);
    g.globalAlpha = 1;
    g.strokeStyle = "#222"; g.lineWidth = 1;
    g.strokeRect(px(b.position[0]) - w / 2, pz(b.position[1]) - h / 2, w, h);
  }
  if ($("show-truth").checked) {
    g.setLineDash([4, 3]);
    for (const t of truth.filter((t) => t.position)) {
      const [w, h] = box(t);
      g.strokeStyle = "#ffffff";
      g.strokeRect(px(t.position[0]) - w / 2, pz(t.position[1]) - h / 2, w, h);
      if (ids && !believed.some((b) => b.id === t.id)) { g.fillStyle = "#ddd"; g.fillText(t.id, px(t.position[0]) + 2, pz(t.position[1]) + 10); }
    }
    g.setLineDash([]);
    for (const b of believed) {
      const t = real[b.id];
      const wrong = !t || !t.position || Math.hypot(t.position[0] - b.position[0], t.position[1] - b.position[1]) > 0.25;
      if (!wrong) continue;
      g.strokeStyle = "#ff2d2d"; g.lineWidth = 2;
      const [w, h] = box(b);
      g.strokeRect(px(b.position[0]) - w / 2 - 2, pz(b.position[1]) - h / 2 - 2, w + 4, h + 4);
      if (t && t.position) { g.beginPath(); g.moveTo(px(b.position[0]), pz(b.position[1])); g.lineTo(px(t.position[0]), pz(t.position[1])); g.stroke(); }
    }
  }
  if (ids) {
    g.fillStyle = "#000";
    for (const b of believed) g.fillText(b.id, px(b.position[0]) + 2, pz(b.position[1]) - 2);
  }
  g.strokeStyle = "#2874e6"; g.lineWidth = 2;
  g.beginPath();
  D.steps.slice(0, current + 1).forEach((s, n) => (n ? g.lineTo(px(s.pose.x), pz(s.pose.z)) : g.moveTo(px(s.pose.x), pz(s.pose.z))));
  g.stroke();
  const ax = px(step.pose.x), az = pz(step.pose.z);
  if (step.nav_point) {
    const tx = px(step.nav_point[0]), tz = pz(step.nav_point[1]);
    g.strokeStyle = "#ff9f1c"; g.lineWidth = 3;
    g.beginPath(); g.arc(tx, tz, 9, 0, 2 * Math.PI); g.stroke();
    g.setLineDash([5, 4]); g.beginPath(); g.moveTo(ax, az); g.lineTo(tx, tz); g.stroke(); g.setLineDash([]);
  }
  const angle = step.pose.heading * Math.PI / 180, dx = Math.sin(angle), dz = Math.cos(angle);
  g.fillStyle = "#dc1e1e";
  g.beginPath();
  g.moveTo(ax + dx * 13, az + dz * 13);
  g.lineTo(ax - dx * 6 + dz * 7, az - dz * 6 - dx * 7);
  g.lineTo(ax - dx * 6 - dz * 7, az - dz * 6 + dx * 7);
  g.closePath(); g.fill();
  $("map-legend").textContent = "north (z = 0) at the top · red arrow: the agent and its heading · blue: its path so far · orange: where it is going"
    + " · filled boxes: instances it believes in" + ($("show-truth").checked ? " · dashed: true instances; red: believed where they are not" : "")
    + (step.layers.length ? ` · map layers: ${step.layers.map((l) => l.name).join(", ")}` : "");

  function area(i) { return i.size ? i.size[0] * i.size[1] : 0; }
  function box(i) { return i.size ? [Math.max(i.size[0] * scale, 4), Math.max(i.size[1] * scale, 4)] : [5, 5]; }
}

function showTable(step) {
  const changed = Object.fromEntries(step.changes.map((c) => [c.id, c]));
  const needle = $("filter").value.trim().toLowerCase();
  const rows = table(step.believed).filter((b) => !needle || b.id.toLowerCase().includes(needle) || b.class_name.toLowerCase().includes(needle));
  fill($("instances").tBodies[0], rows.map((b) => {
    const change = changed[b.id];
    const classes = [change ? change.kind : "", b.excluded ? "excluded" : ""].join(" ").trim();
    const states = b.states.map((s) => el("span", { class: `state ${s.value}${s.certain ? " certain" : ""}`, title: s.certain ? "set by the agent's own action" : "perceived" },
      `${s.name}=${s.value}${s.confidence !== null ? ` (${s.confidence.toFixed(2)})` : ""}`));
    return el("tr", { class: classes, title: change ? change.detail : "" },
      el("td", {}, el("span", { class: "swatch", style: `background:${colour(b.class_name)}` }), b.id + (b.held ? " (held)" : "")),
      el("td", {}, b.class_name), el("td", {}, ...states), el("td", {}, b.parents.join(", ")), el("td", {}, String(b.first_seen)));
  }));
  $("table-count").textContent = `(${table(step.believed).length} believed, ${table(step.truth).length} true)`;
  fill($("changes"), step.changes.length ? step.changes.map((c) => el("li", {}, el("b", {}, `${c.id} ${c.kind}`), `: ${c.detail}`))
    : [el("li", { class: "empty" }, "nothing changed")]);
}

function showSubgoals(step) {
  const begun = step.subgoals.map((s) => el("li", {}, el("span", { class: `status ${s.status}` }, s.status), s.nested ? `(to clear) ${s.subgoal}` : s.subgoal,
    s.reason ? el("div", { class: "empty" }, s.reason) : ""));
  const started = new Set(step.subgoals.map((s) => s.subgoal));
  const final = D.steps[D.steps.length - 1].subgoals.filter((s) => !s.nested && !started.has(s.subgoal));
  const pending = final.map((s) => el("li", {}, el("span", { class: "status pending" }, "pending"), s.subgoal));
  fill($("subgoals"), begun.length + pending.length ? [...begun, ...pending] : [el("li", { class: "empty" }, "no subgoal yet")]);
}

function showPlan(step) {
  fill($("plan"), step.plan.length ? step.plan.map((p, n) => {
    const state = step.plan_step === null ? "" : n < step.plan_step ? "done" : n === step.plan_step ? "current" : "";
    return el("li", { class: state }, p);
  }) : [el("li", { class: "empty" }, "no plan")]);
}

function recovery(r) {
  const path = r.path.map(([q, a]) => `${q} ${a ? "yes" : "no"}`).join(" → ");
  return el("div", { class: "recovery" },
    el("div", {}, el("b", {}, r.error), ` on ${r.action || "planning"}${r.target ? " " + r.target : ""}: ${r.detail}`),
    el("div", { class: "path" }, path || "(no question asked)"),
    el("div", {}, "→ ", el("span", { class: "strategy" }, r.strategy), `: ${r.reason}`));
}

function showRecoveries(step) {
  fill($("recoveries"), step.recoveries.length ? step.recoveries.map(recovery) : [el("div", { class: "empty" }, "none at this step")]);
  const earlier = [];
  D.steps.slice(0, current).forEach((s, n) => s.recoveries.forEach((r) => {
    const item = el("li", {}, `step ${n}: ${r.error} → ${r.strategy}`);
    item.addEventListener("click", () => show(n));
    earlier.push(item);
  }));
  fill($("history"), earlier.length ? earlier : [el("li", { class: "empty" }, "none")]);
}

$("slider").addEventListener("input", (e) => show(Number(e.target.value)));
$("prev").addEventListener("click", () => show(current - 1));
$("next").addEventListener("click", () => show(current + 1));
for (const id of ["show-layers", "show-truth", "show-ids"]) $(id).addEventListener("change", () => show(current));
$("filter").addEventListener("input", () => show(current));
document.addEventListener("keydown", (e) => {
  if (e.target === $("slider") || e.target === $("filter")) return;
  const moves = { ArrowLeft: -1, ArrowRight: 1, PageUp: -10, PageDown: 10 };
  if (e.key in moves) show(current + moves[e.key]);
  else if (e.key === "Home") show(0);
  else if (e.key === "End") show(D.steps.length - 1);
  else return;
  e.preventDefault();
});
showHeader();
show(0);
