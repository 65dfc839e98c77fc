// divesim serve: the page. Plain JavaScript; plots with uPlot (vendored, static/uPlot.LICENSE).
"use strict";
const S = { plots: {}, info: null, changes: {}, runJob: null, linJob: null, bandJob: null,
            seq: { run: 0, lin: 0, band: 0 },
            last: null, previous: null, lin: null, runs: 0, linTimer: null, runTimer: null };
window.divesim = S;  // read by the browser tests
const $ = (id) => document.getElementById(id);

async function api(path, body) {
  const opts = body === undefined ? {} :
    { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) };
  const r = await fetch(path, opts);
  return r.json();
}

function changeList() {
  return Object.entries(S.changes).map(([k, v]) => `${k}=${v}`);
}

function showError(text) {
  const e = $("error");
  if (text) { e.textContent = text; e.hidden = false; } else { e.textContent = ""; e.hidden = true; }
}

function setStatus(text, cls) { const s = $("status"); s.textContent = text; s.className = cls; }

// ------------------------------------------------------------------ jobs
async function request(kind, path, body, onDone, t0 = performance.now()) {
  // POST a job and follow it until it is no longer running (progress after 0.5 s); a
  // newer request of the same kind makes this one's answer stale: it is not shown
  const seq = ++S.seq[kind];
  let answer = await api(path, body);
  if (seq !== S.seq[kind]) return;
  S[kind + "Job"] = answer.job;
  while (answer.state === "running") {
    if (kind === "run" && performance.now() - t0 >= 500) {
      $("progress").hidden = false; $("cancel").hidden = false;
      $("progress").value = answer.progress || 0;
      setStatus(`running… ${Math.round(100 * (answer.progress || 0))} %`, "busy");
    }
    answer = await api(`/api/job?id=${answer.job}&wait=0.1`);
    if (seq !== S.seq[kind]) return;
  }
  if (kind === "run") { $("progress").hidden = true; $("cancel").hidden = true; }
  onDone(answer);
}

function run() {
  clearTimeout(S.runTimer);
  S.runTimer = setTimeout(runNow, 30);
}

async function runNow() {
  setStatus("running…", "busy");
  const changes = changeList();
  const t0 = performance.now();
  request("run", "/api/run", { changes }, (a) => {
    if (a.state === "done") {
      showError("");
      S.previous = S.last; S.last = a.result; S.runs += 1;
      drawPlots(); drawMetrics();
      if (S.changedAt !== undefined) S.latency = performance.now() - S.changedAt;
      S.lastRoundTrip = performance.now() - t0;
      setStatus(`ran (${S.runs})`, "idle");
      document.body.dataset.runs = String(S.runs);
      scheduleLinearize();
    } else if (a.state === "error") {
      showError(a.error); setStatus("failed", "failed");
      document.body.dataset.errors = String((+document.body.dataset.errors || 0) + 1);
    } else if (a.state === "cancelled") {
      setStatus("cancelled", "idle");
    }
  }, t0);
}

// ------------------------------------------------------------------ plots
function panelSignals(panel) {
  return panel.signals.map((s) => (typeof s === "string" ? { signal: s, label: s } :
    { signal: s.signal, label: s.label || s.signal }));
}

const COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf"];

function plotWidth(div) { return Math.max(300, div.clientWidth - 20); }

function plot(div, key, title, series, data, extra = {}) {
  // a uPlot chart in div (made again when its series change): drag to zoom, double-click
  // to reset, hover for values, click a legend entry to hide its signal
  const sig = JSON.stringify(series.map((s) => s.label)) + JSON.stringify(extra.scales || {});
  let u = S.plots[key];
  if (u && u._sig === sig) { u.setData(data, !u._zoomed); return u; }  // a zoom is kept
  if (u) u.destroy();
  div.innerHTML = "";
  const opts = { title, width: plotWidth(div), height: extra.height || 230,
                 scales: extra.scales || { x: { time: false } },
                 series: [{ label: extra.xlabel || "t (s)" }, ...series],
                 axes: extra.axes || [{ label: extra.xlabel || "t (s)" }, { label: extra.ylabel || "" }],
                 bands: extra.bands, cursor: { drag: { x: true, y: true }, sync: extra.sync },
                 legend: { live: true },
                 hooks: { setSelect: [(self) => { if (self.select.width > 0) self._zoomed = true; }] } };
  u = new uPlot(opts, data, div);
  u.over.addEventListener("dblclick", () => { u._zoomed = false; });
  u._sig = sig; u._meta = series.map((s) => s.meta);
  S.plots[key] = u;
  return u;
}

function drawPlots() {
  const box = $("plots");
  S.info.panels.forEach((panel, i) => {
    let div = $("plot" + i);
    if (!div) {
      div = document.createElement("div"); div.id = "plot" + i; div.className = "plot panel";
      box.appendChild(div);
    }
    const scale = panel.scale || 1;
    const sc = (ys) => ys.map((y) => (y === null ? null : scale * y));
    const series = [], data = [S.last.t];
    const sigs = panelSignals(panel);
    if (S.previous && S.previous.t.length === S.last.t.length) {
      for (const s of sigs) {
        series.push({ label: `${s.label} (previous)`, stroke: "#bbb", width: 1, meta: "previous" });
        data.push(sc(S.previous.signals[s.signal]));
      }
    }
    sigs.forEach((s, k) => {
      series.push({ label: s.label, stroke: COLOURS[k % COLOURS.length], width: 1.5, meta: s.signal });
      data.push(sc(S.last.signals[s.signal]));
    });
    for (const v of panel.limits || []) {
      series.push({ label: `limit ${v}`, stroke: "#c33", dash: [4, 4], width: 1, meta: "limit" });
      data.push(S.last.t.map(() => v));
    }
    plot(div, "p" + i, panel.title || "", series, data,
         { ylabel: panel.ylabel || "", scales: { x: { time: false }, y: { dir: panel.invert ? -1 : 1 } } });
  });
}

function fmt(v) { return v === null || v === undefined ? "—" : Number(v).toPrecision(6); }

function drawMetrics() {
  const tbl = $("metrics");
  tbl.innerHTML = "<tr><th>metric</th><th>value</th><th>previous</th><th>unit</th></tr>";
  for (const [k, v] of Object.entries(S.last.metrics)) {
    const tr = document.createElement("tr");
    const prev = S.previous ? S.previous.metrics[k] : undefined;
    tr.innerHTML = `<td>${k}</td><td class="v" data-metric="${k}" data-value="${v}">${fmt(v)}</td>` +
      `<td class="prev">${prev === undefined ? "" : fmt(prev)}</td><td>${S.last.units[k] || ""}</td>`;
    tbl.appendChild(tr);
  }
}

// ------------------------------------------------------------------ parameters
function paramRow(key, p, onChange) {
  const row = document.createElement("div"); row.className = "param"; row.dataset.key = key;
  const label = document.createElement("label"); label.textContent = p.name;
  label.title = (p.doc || "") + (p.unit ? ` [${p.unit}]` : "");
  row.appendChild(label);
  const current = S.changes[key];
  if (p.kind === "float" && p.value !== undefined) {
    const mid = document.createElement("div");
    const slider = document.createElement("input");
    slider.type = "range"; slider.className = "slider"; slider.dataset.key = key;
    const lo = document.createElement("input"), hi = document.createElement("input");
    lo.type = hi.type = "number"; lo.step = hi.step = "any";
    lo.value = p.lo; hi.value = p.hi; lo.title = "slider minimum"; hi.title = "slider maximum";
    const setRange = () => {
      slider.min = lo.value; slider.max = hi.value;
      slider.step = String((Number(hi.value) - Number(lo.value)) / 200 || "any");
    };
    setRange();
    slider.value = current !== undefined && isFinite(Number(current)) ? current : p.value;
    lo.onchange = hi.onchange = setRange;
    const field = document.createElement("input");
    field.type = "text"; field.className = "value"; field.dataset.key = key;
    field.value = current !== undefined ? current : String(p.value);
    slider.oninput = () => { field.value = slider.value; onChange(slider.value); };
    field.onchange = () => { if (isFinite(Number(field.value))) slider.value = field.value; onChange(field.value); };
    const range = document.createElement("div"); range.className = "range";
    range.append(lo, document.createTextNode("…"), hi);
    mid.append(slider, range); row.append(mid, field);
  } else {
    const field = document.createElement("input");
    field.type = "text"; field.className = "value"; field.dataset.key = key;
    field.value = current !== undefined ? current : p.text;
    field.onchange = () => onChange(field.value);
    row.append(field, document.createElement("span"));
    if (p.choices) field.title = "one of " + p.choices.join(", ");
  }
  if (current !== undefined) row.classList.add("changed");
  return row;
}

function change(key, value, row) {
  S.changedAt = performance.now();  // the change to plot latency (benchmarks/bench_serve.py)
  S.changes[key] = value;
  if (row) row.classList.add("changed");
  listChanges(); run();
}

function listChanges() {
  const ul = $("changes"); ul.innerHTML = "";
  const items = changeList();
  if (!items.length) ul.innerHTML = '<li class="hint">nothing yet</li>';
  for (const c of items) { const li = document.createElement("li"); li.textContent = c; ul.appendChild(li); }
}

function showBlock(name) {
  const b = S.info.blocks[name];
  const panel = $("block-panel");
  panel.innerHTML = `<h2>${name} <span class="hint">(${b.type})</span></h2>`;
  panel.dataset.block = name;
  document.querySelectorAll("#diagram .hit").forEach((r) =>
    r.classList.toggle("selected", r.dataset.block === name));
  if (!b.editable) { panel.insertAdjacentHTML("beforeend", `<p class="hint">${b.note}</p>`); }
  for (const p of b.params) {
    const key = `${name}.${p.name}`;
    const row = paramRow(key, p, (v) => change(key, v, row));
    if (!b.editable) row.querySelectorAll("input").forEach((i) => (i.disabled = true));
    panel.appendChild(row);
  }
  if (!b.params.length) panel.insertAdjacentHTML("beforeend", '<p class="hint">no parameters</p>');
}

function showNamed() {
  const box = $("named"); box.innerHTML = "";
  if (!S.info.parameters.length) return;
  $("named-panel").hidden = false;
  for (const p of S.info.parameters) {
    const key = `params.${p.name}`;
    const row = paramRow(key, p, (v) => change(key, v, row));
    box.appendChild(row);
  }
}

function drawDiagram() {
  const box = $("diagram");
  box.innerHTML = S.info.svg;
  const svg = box.querySelector("svg");
  const ns = "http://www.w3.org/2000/svg";
  for (const [name, [x, y, w, h]] of Object.entries(S.info.boxes)) {
    const r = document.createElementNS(ns, "rect");
    r.setAttribute("x", x); r.setAttribute("y", y); r.setAttribute("width", w);
    r.setAttribute("height", h); r.setAttribute("rx", 4);
    r.setAttribute("class", "hit"); r.dataset.block = name;
    const title = document.createElementNS(ns, "title"); title.textContent = name; r.appendChild(title);
    r.addEventListener("click", () => showBlock(S.info.blocks[name] ? name : expandName(name)));
    svg.appendChild(r);
  }
}

function expandName(box) {  // a collapsed subsystem: its first block
  return Object.keys(S.info.blocks).find((b) => b.startsWith(box + ".")) || box;
}

// ------------------------------------------------------------------ loop margins
function scheduleLinearize() {
  if (!S.info.points.length) return;
  clearTimeout(S.linTimer);
  S.linTimer = setTimeout(linearize, 50);
}

async function linearize() {
  $("margins").textContent = "linearising…";
  const opening = $("open").value, changes = changeList();
  request("lin", "/api/linearize", { changes, open: opening }, (a) => {
    const el = $("margins");
    if (a.state === "error") {
      el.textContent = a.error; el.dataset.error = a.error; el.dataset.open = opening;
      delete el.dataset.gm; delete el.dataset.pm; drawBode({}); return;
    }
    if (a.state !== "done") return;
    S.lin = a.result; delete el.dataset.error; el.dataset.changes = changes.join(" ");
    const m = a.result.margins;
    el.dataset.gm = m.gain_margin_db; el.dataset.pm = m.phase_margin_deg;
    el.dataset.open = opening;
    el.innerHTML = m.gain_margin_db === undefined ? "no margins at this point (see the output below)" :
      `gain margin <b>${m.gain_margin_db === null ? "inf" : fmt(m.gain_margin_db) + " dB"}</b>` +
      (m.phase_crossover ? ` at ${fmt(m.phase_crossover)} rad/s` : "") +
      `, phase margin <b>${m.phase_margin_deg === null ? "inf" : fmt(m.phase_margin_deg) + " deg"}</b>` +
      (m.gain_crossover ? ` at ${fmt(m.gain_crossover)} rad/s` : "");
    $("lin-text").textContent = a.result.text;
    drawBode(a.result);
  });
}

function drawBode(res) {
  const div = $("bode");
  if (!res.bode) { div.textContent = ""; for (const k of ["bm", "bp"]) { if (S.plots[k]) S.plots[k].destroy(); delete S.plots[k]; } return; }
  const b = res.bode, m = res.margins;
  let mag = $("bode-mag"), ph = $("bode-phase");
  if (!mag) {
    div.innerHTML = '<div id="bode-mag"></div><div id="bode-phase"></div>';
    mag = $("bode-mag"); ph = $("bode-phase");
  }
  const x = { scales: { x: { time: false, distr: 3 } }, xlabel: "ω (rad/s)", sync: { key: "bode" } };
  plot(mag, "bm", "|L| (dB)", [{ label: "|L| (dB)", stroke: COLOURS[0], width: 1.5, meta: "mag" },
                             { label: "0 dB", stroke: "#999", dash: [3, 3], width: 1, meta: "ref" }],
       [b.w, b.mag_db, b.w.map(() => 0)], { ...x, ylabel: "gain (dB)", height: 200 });
  plot(ph, "bp", "arg L (deg)", [{ label: "arg L (deg)", stroke: COLOURS[1], width: 1.5, meta: "phase" }],
       [b.w, b.phase_deg], { ...x, ylabel: "phase (deg)", height: 200 });
}

// ------------------------------------------------------------------ band
function fillBandControls() {
  const sel = $("band-target");
  for (const [name, b] of Object.entries(S.info.blocks)) {
    if (!b.editable) continue;
    for (const p of b.params) if (p.kind === "float" && p.value) sel.add(new Option(`${name}.${p.name}`));
  }
  for (const p of S.info.parameters) if (p.kind === "float" && p.value) sel.add(new Option(`params.${p.name}`));
  const ps = $("band-panel-select");
  S.info.panels.forEach((p, i) => ps.add(new Option(p.title || `panel ${i + 1}`, String(i))));
}

async function runBand() {
  $("band-note").textContent = "running the variants…";
  const body = { changes: changeList(), target: $("band-target").value,
                 spread: Number($("band-spread").value) / 100, samples: Math.round(Number($("band-samples").value)) };
  request("band", "/api/band", body, (a) => {
    if (a.state === "error") { $("band-note").textContent = a.error; return; }
    if (a.state !== "done") return;
    S.band = a.result; drawBand();
  });
}

function drawBand() {
  const r = S.band, panel = S.info.panels[Number($("band-panel-select").value)];
  const scale = panel.scale || 1;
  const sc = (ys) => ys.map((y) => (y === null ? null : scale * y));
  const series = [], data = [r.t], bands = [];
  panelSignals(panel).forEach((s, k) => {
    const b = r.bands[s.signal]; if (!b) return;
    const c = COLOURS[k % COLOURS.length];
    series.push({ label: `${s.label} (max)`, stroke: c, width: 0.5, meta: "max" }); data.push(sc(b.max));
    series.push({ label: `${s.label} (min)`, stroke: c, width: 0.5, meta: "min" }); data.push(sc(b.min));
    series.push({ label: `${s.label} (mean)`, stroke: c, width: 1.5, meta: "mean" }); data.push(sc(b.mean));
    bands.push({ series: [series.length - 2, series.length - 1], fill: c + "33" });
  });
  plot($("band"), "band", panel.title || "", series, data,
       { ylabel: panel.ylabel || "", bands, scales: { x: { time: false }, y: { dir: panel.invert ? -1 : 1 } } });
  $("band-note").textContent = `${r.samples} variants, ${r.target} ~ normal(${fmt(r.value)}, ${fmt(r.sd)})` +
    (r.diverged ? `; ${r.diverged} diverged (left out)` : "") + `. The same plan: ${r.command}`;
}

// ------------------------------------------------------------------ save
async function save() {
  const a = await api("/api/save", { changes: changeList() });
  if (a.error) { showError(a.error); return; }
  showError("");
  $("saved").hidden = false; $("saved-path").textContent = a.path;
  $("saved-command").textContent = a.command; $("saved-yaml").textContent = a.yaml;
}

// ------------------------------------------------------------------ start
async function start() {
  S.info = await api("/api/info");
  document.title = `divesim serve: ${S.info.name}`;
  $("title").textContent = `${S.info.name}`;
  $("backend").textContent = `backend ${S.info.backend}`;
  drawDiagram(); showNamed(); fillBandControls();
  if (S.info.points.length) {
    $("loop-panel").hidden = false;
    for (const p of S.info.points) $("open").add(new Option(p));
    $("open").onchange = linearize;
  }
  $("cancel").onclick = () => { if (S.runJob) api("/api/cancel", { job: S.runJob }); };
  $("save").onclick = save;
  $("reset").onclick = () => { S.changes = {}; listChanges(); const b = $("block-panel").dataset.block;
                               if (b) showBlock(b); showNamed(); run(); };
  $("band-run").onclick = runBand;
  $("band-panel-select").onchange = () => { if (S.band) drawBand(); };
  window.addEventListener("resize", () => {
    for (const u of Object.values(S.plots)) u.setSize({ width: plotWidth(u.root.parentNode), height: u.height });
  });
  const first = Object.keys(S.info.blocks).find((b) => S.info.blocks[b].params.length);
  if (first) showBlock(first);
  runNow();
}
start();
