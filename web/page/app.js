// The page of `blk serve`: the script on the left (BlkEditor, CodeMirror),
// the mesh on the right, redrawn after every edit (debounced) and on every
// save of the file by another editor (server-sent events). A broken edit
// keeps the last good picture, marked stale.
"use strict";
const names = JSON.parse(document.getElementById("names").textContent);
const picture = document.getElementById("picture");
const status = document.getElementById("status");
let diskText = null;     // the file's text as last read or saved
let zoom = null;         // the viewBox the user chose, kept across redraws
let natural = null;      // the picture's own viewBox
let pending = null, running = false, again = false;

const editor = BlkEditor.create(document.getElementById("editor"), "", {
  keywords: names.keywords,
  builtins: names.builtins,
  onChange: () => schedule(),
  onSave: save,
});

/// An edit runs at once when no run is going on; edits made during a run
/// are taken together by the next one (so typing never queues runs).
function schedule() {
  clearTimeout(pending);
  pending = setTimeout(evaluate, 0);
}

async function evaluate() {
  if (running) { again = true; return; }
  running = true;
  status.dataset.state = "running";
  status.textContent = "running…";
  try {
    show(await result(await fetch("/eval", {
      method: "POST", body: editor.text(), headers: { Accept: RESULT_FRAME },
    })));
  } catch (e) {
    status.dataset.state = "error";
    status.textContent = "the server does not answer";
  }
  running = false;
  if (again) { again = false; evaluate(); }
}

let lastMs = 0, shownAt = 0;
function show(result, keepTable) {
  lastMs = result.ms;
  try { showResult(result, keepTable); } finally { shownAt = performance.now(); }
}

function showResult(result, keepTable) {
  editor.setDiagnostics(result.diagnostics);
  if (!keepTable && result.ok) showVariants(result.variants || []);
  const errors = result.diagnostics.filter((d) => d.severity === "error").length;
  status.dataset.state = result.ok ? "ok" : "error";
  status.textContent = result.ok
    ? `${names.view ? "read" : "ok"} in ${result.ms} ms`
    : `${errors} error${errors === 1 ? "" : "s"}`;
  document.getElementById("output").textContent = (result.printed || "") + (result.rendered || "");
  const view3d = document.getElementById("view3d");
  if (!result.ok) {
    picture.classList.add("stale");
    view3d.classList.add("stale");
    return;
  }
  picture.classList.remove("stale");
  view3d.classList.remove("stale");
  const stats = document.getElementById("stats");
  stats.dataset.nodes = result.nodes;
  stats.dataset.cells = result.cells;
  stats.textContent = result.cells ? `${result.nodes} nodes, ${result.cells} ${result.cell_kind}` : "";
  document.getElementById("shown").textContent = result.shown;
  view3d.hidden = !result.solid;
  picture.hidden = !!result.solid;
  if (result.solid) {
    const legend = viewer().show(decodeSolid(result.solid));
    document.getElementById("legend3d").innerHTML = legend.map((p) =>
      `<span class="patch" data-patch="${p.name}"><i style="background:${p.colour}"></i>${p.name} (${p.kind}, ${p.faces})</span>`).join("");
    return;
  }
  if (result.svg) {
    picture.innerHTML = result.svg;
    const svg = picture.querySelector("svg");
    svg.removeAttribute("width");
    svg.removeAttribute("height");
    const vb = svg.getAttribute("viewBox").split(" ").map(Number);
    const same = natural && natural.every((x, i) => Math.abs(x - vb[i]) < 1e-9);
    natural = vb;
    if (!same) zoom = null;
    apply();
    setElements(result.elements);
    hoverAfterFrame();
  } else {
    picture.innerHTML = "";
    setElements(null);
  }
}

/// A result from its answer: JSON, or the binary frame (the JSON's length
/// as u32, the JSON, zeros to a multiple of 4, then the 3D boundary's
/// arrays, which the JSON names by offset: viewed in place, not decoded).
const RESULT_FRAME = "application/x-blk-result";
async function result(r) {
  if (!(r.headers.get("Content-Type") || "").startsWith(RESULT_FRAME)) return r.json();
  const buf = await r.arrayBuffer();
  const n = new DataView(buf).getUint32(0, true);
  const out = JSON.parse(new TextDecoder().decode(new Uint8Array(buf, 4, n)));
  if (out.solid) out.solid.arrays = { buf, base: 4 + n + ((4 - (n % 4)) % 4) };
  return out;
}

/// A 3D boundary's typed arrays (f32 points, u16 or u32 quads): views of
/// the binary frame, or decoded from base64 (a server-sent event's result).
function decodeSolid(solid) {
  const Index = solid.index === "u32" ? Uint32Array : Uint16Array;
  const array = (a, Type) => {
    if (typeof a !== "string") {
      const { buf, base } = solid.arrays;
      return new Type(buf, base + a.at, a.bytes / Type.BYTES_PER_ELEMENT);
    }
    const s = atob(a), out = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
    return new Type(out.buffer);
  };
  return {
    ...solid,
    positions: array(solid.positions, Float32Array),
    patches: solid.patches.map((p) => ({ ...p, quads: array(p.quads, Index) })),
  };
}

/// The view box (pan and zoom) and label sizes that stay readable.
function apply() {
  const svg = picture.querySelector("svg");
  if (!svg || !natural) return;
  const vb = zoom || natural;
  svg.setAttribute("viewBox", vb.join(" "));
  const k = vb[2] / natural[2];          // < 1 when zoomed in
  // labels and vertex markers keep their size on screen at any zoom: one
  // variable on the picture that app.css's rules scale them by (a style
  // on each of hundreds of labels made every redraw restyle them all)
  svg.style.setProperty("--k", String(k));
  svg.classList.toggle("zoomed", Math.abs(k - 1) > 1e-9);
  // the legend belongs to the whole picture: shown when it is whole
  const legend = svg.querySelector("#legend");
  if (legend) legend.style.visibility = k < 0.98 ? "hidden" : "";
}

picture.addEventListener("wheel", (e) => {
  const svg = picture.querySelector("svg");
  if (!svg || !natural) return;
  e.preventDefault();
  const vb = (zoom || natural).slice();
  const r = svg.getBoundingClientRect();
  const s = Math.min(r.width / vb[2], r.height / vb[3]);
  const cx = vb[0] + (e.clientX - r.left - (r.width - vb[2] * s) / 2) / s;
  const cy = vb[1] + (e.clientY - r.top - (r.height - vb[3] * s) / 2) / s;
  const f = e.deltaY > 0 ? 1.2 : 1 / 1.2;
  zoom = [cx - (cx - vb[0]) * f, cy - (cy - vb[1]) * f, vb[2] * f, vb[3] * f];
  apply();
}, { passive: false });

let drag = null;
picture.addEventListener("mousedown", (e) => { drag = { x: e.clientX, y: e.clientY, vb: (zoom || natural || []).slice() }; });
window.addEventListener("mouseup", () => { drag = null; });
window.addEventListener("mousemove", (e) => {
  const svg = picture.querySelector("svg");
  if (!drag || !svg || !natural) return;
  const r = svg.getBoundingClientRect();
  const s = Math.min(r.width / drag.vb[2], r.height / drag.vb[3]);
  zoom = [drag.vb[0] - (e.clientX - drag.x) / s, drag.vb[1] - (e.clientY - drag.y) / s, drag.vb[2], drag.vb[3]];
  apply();
});
picture.addEventListener("dblclick", () => { zoom = null; apply(); });
document.getElementById("fit").addEventListener("click", () => { zoom = null; apply(); });

for (const box of document.querySelectorAll("[data-layer]")) {
  box.addEventListener("change", () => {
    picture.classList.toggle("hide-" + box.dataset.layer, !box.checked);
  });
}

async function save(text) {
  const r = await fetch("/save", { method: "POST", body: text });
  if (r.ok) { diskText = text; status.textContent = "saved"; }
}

async function start() {
  if (names.view) {
    // `blk view`: a mesh file, no script; redrawn when the file changes
    document.body.classList.add("view");
    evaluate();
    const events = new EventSource("/events");
    events.onmessage = (m) => {
      const ev = JSON.parse(m.data);
      if (ev.kind === "file") show(ev.result);
    };
    return;
  }
  const r = await fetch("/source");
  const src = await r.json();
  diskText = src.text;
  editor.setText(src.text);
  evaluate();
  const events = new EventSource("/events");
  events.onmessage = (m) => {
    const ev = JSON.parse(m.data);
    if (ev.kind !== "file") return;
    // the editor's own unsaved edits win over the disk
    if (editor.text() === diskText || editor.text() === ev.text) {
      diskText = ev.text;
      editor.setText(ev.text);
      show(ev.result);
    } else {
      diskText = ev.text;
      status.textContent = "the file changed on disk (your edits are kept)";
    }
  };
}
// ---- element quality: hover names the element, colour by scaled Jacobian
// The elements come beside the SVG as data (corners in the picture's
// pixels, quality, sub-block): hidden polygons for them cost the browser
// half of every redraw.
let elements = null;
const byQuality = document.getElementById("by-quality");
function setElements(e) {
  elements = e || null;
  if (elements) {
    // buckets over the picture, to find the element under the cursor
    const c = elements.corners, n = c.length / 8;
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (let i = 0; i < c.length; i += 2) {
      x0 = Math.min(x0, c[i]); x1 = Math.max(x1, c[i]);
      y0 = Math.min(y0, c[i + 1]); y1 = Math.max(y1, c[i + 1]);
    }
    const k = Math.max(1, Math.ceil(Math.sqrt(n / 4)));
    const w = (x1 - x0) / k || 1, h = (y1 - y0) / k || 1;
    const buckets = Array.from({ length: k * k }, () => []);
    const at = (v, lo, size) => Math.min(k - 1, Math.max(0, Math.floor((v - lo) / size)));
    for (let e = 0; e < n; e++) {
      let a = Infinity, b = Infinity, p = -Infinity, q = -Infinity;
      for (let j = 0; j < 4; j++) {
        const x = c[8 * e + 2 * j], y = c[8 * e + 2 * j + 1];
        a = Math.min(a, x); p = Math.max(p, x); b = Math.min(b, y); q = Math.max(q, y);
      }
      for (let i = at(a, x0, w); i <= at(p, x0, w); i++)
        for (let j = at(b, y0, h); j <= at(q, y0, h); j++) buckets[j * k + i].push(e);
    }
    elements.grid = { x0, y0, w, h, k, buckets, at };
  }
  colourCells();
}
/// The element whose quad holds (x, y) (picture pixels), or -1.
function elementAt(x, y) {
  if (!elements) return -1;
  const g = elements.grid, c = elements.corners;
  for (const e of g.buckets[g.at(y, g.y0, g.h) * g.k + g.at(x, g.x0, g.w)]) {
    let inside = false;
    for (let j = 0, i = 3; j < 4; i = j++) {
      const xi = c[8 * e + 2 * i], yi = c[8 * e + 2 * i + 1];
      const xj = c[8 * e + 2 * j], yj = c[8 * e + 2 * j + 1];
      if ((yi > y) !== (yj > y) && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
    }
    if (inside) return e;
  }
  return -1;
}
/// Colour by quality: one path per colour step under the mesh lines (a
/// handful of elements instead of one per element).
function colourCells() {
  const svg = picture.querySelector("svg");
  if (!svg) return;
  const old = svg.querySelector("#quality-fill");
  if (old) old.remove();
  if (!byQuality.checked || !elements) return;
  const steps = 20, d = Array(steps + 1).fill(""), count = Array(steps + 1).fill(0);
  const c = elements.corners, n = c.length / 8;
  for (let e = 0; e < n; e++) {
    const q = Math.max(0, Math.min(1, elements.quality[3 * e]));
    const s = Math.round(q * steps);
    d[s] += `M${c[8 * e]} ${c[8 * e + 1]}L${c[8 * e + 2]} ${c[8 * e + 3]}L${c[8 * e + 4]} ${c[8 * e + 5]}L${c[8 * e + 6]} ${c[8 * e + 7]}Z`;
    count[s]++;
  }
  const ns = "http://www.w3.org/2000/svg";
  const group = document.createElementNS(ns, "g");
  group.id = "quality-fill";
  group.setAttribute("fill-opacity", "0.55");
  d.forEach((path, s) => {
    if (!path) return;
    // red (0) → yellow (0.5) → green (1)
    const q = s / steps;
    const r = q < 0.5 ? 220 : Math.round(220 * (1 - q) * 2);
    const g = q < 0.5 ? Math.round(200 * q * 2) : 200;
    const p = document.createElementNS(ns, "path");
    p.setAttribute("d", path);
    p.setAttribute("fill", `rgb(${r},${g},60)`);
    p.dataset.elements = count[s];
    group.appendChild(p);
  });
  svg.insertBefore(group, svg.querySelector("#mesh") || null);
}
byQuality.addEventListener("change", colourCells);
// The cursor over the picture, and what is under it. The browser sends a
// mouse move after a layout even when the mouse stays put: those are
// skipped (each asked for the picture's layout at once and rewrote the
// line), and a redraw brings the line up to date once its frame is out.
let cursor = null;
picture.addEventListener("mousemove", (e) => {
  if (cursor && cursor.x === e.clientX && cursor.y === e.clientY) return;
  cursor = { x: e.clientX, y: e.clientY };
  hover();
});
picture.addEventListener("mouseleave", () => { cursor = null; hover(); });
function hover() {
  const svg = picture.querySelector("svg");
  let text = "";
  if (svg && elements && cursor) {
    const pt = new DOMPoint(cursor.x, cursor.y).matrixTransform(svg.getScreenCTM().inverse());
    const i = elementAt(pt.x, pt.y);
    if (i >= 0) {
      const [sj, lo, hi] = elements.quality.slice(3 * i, 3 * i + 3);
      text = `element ${i} of sub-block ${elements.sub_blocks[elements.sub_block[i]]}: `
        + `angles ${lo.toFixed(1)}°..${hi.toFixed(1)}°, scaled Jacobian ${sj.toFixed(3)}`;
    }
  }
  const line = document.getElementById("hover");
  if (line.textContent !== text) line.textContent = text;
}
function hoverAfterFrame() {
  if (cursor) requestAnimationFrame(() => setTimeout(hover, 0));
}

// ---- the 3D view (three.js), made when a 3D mesh is first shown
let view3 = null;
function viewer() {
  if (!view3) {
    view3 = BlkViewer.create(document.getElementById("canvas3d"));
    const clip = document.getElementById("clip"), at = document.getElementById("clip-at");
    const update = () => view3.setClip(clip.checked, Number(at.value));
    clip.addEventListener("change", update);
    at.addEventListener("input", update);
    document.getElementById("fit3d").addEventListener("click", () => view3.fit());
  }
  return view3;
}

// ---- variant tables: a row redraws the block with that internal vector
let family = null, sortKey = "index", sortDir = "asc", chosen = null;

function showVariants(families) {
  const box = document.getElementById("variants");
  family = families.length ? families[families.length - 1] : null;
  box.hidden = !family;
  document.getElementById("variant-pick").hidden = true;
  chosen = null;
  if (!family) return;
  const f = family;
  document.getElementById("variant-head").textContent =
    `variants of ${f.block} with ${f.template} (${f.orientation}), N = [${f.external.join(", ")}]: ` +
    `${f.count} variant${f.count === 1 ? "" : "s"}` +
    (f.rows.length < f.count ? ` (the best ${f.rows.length} shown)` : "") + " — click a row to draw it";
  drawTable();
}

function drawTable() {
  const f = family;
  const cols = [["index", "#"], ...f.params.map((p, i) => ["n" + i, p]),
    ["block_angle", "block angle"], ["min_angle", "min element angle"],
    ["max_angle", "max element angle"], ["elements", "elements"], ["size", "size"]];
  const val = (r, k) => (k.startsWith("n") && k !== "n" && !isNaN(k.slice(1))) ? r.n[Number(k.slice(1))] : r[k];
  const rows = f.rows.slice().sort((a, b) => {
    const x = val(a, sortKey), y = val(b, sortKey);
    const d = (x === null) - (y === null) || (x < y ? -1 : x > y ? 1 : 0);
    return (sortDir === "asc" ? d : -d) || a.index - b.index;
  });
  const fmt = (x, k) => x === null || x === undefined ? "–"
    : (typeof x === "number" && !Number.isInteger(x)) ? x.toFixed(k === "size" ? 3 : 2) : String(x);
  const head = cols.map(([k, t]) => `<th data-key="${k}"${k === sortKey ? ` data-sort="${sortDir}"` : ""}>${t}</th>`).join("");
  const body = rows.map((r) => `<tr class="row${r.index === f.best ? " best" : ""}${chosen === r.index ? " chosen" : ""}" data-index="${r.index}">` +
    cols.map(([k]) => `<td>${fmt(val(r, k), k)}</td>`).join("") + "</tr>").join("");
  const table = document.getElementById("variant-table");
  table.innerHTML = `<table><thead><tr>${head}</tr></thead><tbody>${body}</tbody></table>`;
  table.querySelectorAll("th").forEach((th) => th.addEventListener("click", () => {
    const k = th.dataset.key;
    sortDir = k === sortKey && sortDir === "asc" ? "desc" : "asc";
    sortKey = k;
    drawTable();
  }));
  table.querySelectorAll("tr.row").forEach((tr) => tr.addEventListener("click", () => pick(Number(tr.dataset.index))));
}

/// The block refined with one row's vector, drawn without changing the
/// script; the line that does it is offered to insert.
async function pick(index) {
  const f = family;
  const row = f.rows.find((r) => r.index === index);
  if (!row) return;
  chosen = index;
  const line = `refine ${f.block} with ${f.template}(n = [${row.n.join(", ")}], ${f.orientation})`;
  document.getElementById("variant-line").textContent = line;
  document.getElementById("variant-pick").hidden = false;
  drawTable();
  const text = editor.text() + `\n${line}\nwrite ${f.block} "variant.svg"\n`;
  const r = await fetch("/eval", { method: "POST", body: text });
  const result = await r.json();
  result.diagnostics = result.diagnostics.filter((d) => d.to <= editor.text().length);
  show(result, true);
}

document.getElementById("variant-insert").addEventListener("click", () => {
  const line = document.getElementById("variant-line").textContent;
  const text = editor.text();
  editor.view.dispatch({ changes: { from: text.length, insert: (text.endsWith("\n") ? "" : "\n") + line + "\n" } });
});

// for the browser tests (tests/web/page.mjs)
window.blkPage = {
  editor, diskText: () => diskText, runMs: () => lastMs, shownAt: () => shownAt,
  elements: () => elements,
  /// the centre of element i on screen (for tests that hover it)
  elementCentre: (i) => {
    const svg = picture.querySelector("svg"), c = elements.corners, m = svg.getScreenCTM();
    let x = 0, y = 0;
    for (let j = 0; j < 4; j++) { x += c[8 * i + 2 * j] / 4; y += c[8 * i + 2 * j + 1] / 4; }
    const p = new DOMPoint(x, y).matrixTransform(m);
    return [p.x, p.y];
  },
};
start();
