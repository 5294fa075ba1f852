// The page of `blk serve` in a real browser (Debian chromium through
// playwright-core), run by tests/serve.rs:
//   node tests/web/page.mjs URL FILE ARTEFACTS
// FILE is the script the server serves (its folder is a scratch copy).
// Prints one JSON line of what it saw; exits 1 on the first failed check.
import fs from "node:fs";
import { launch, timeEdits } from "./browser.mjs";

const [url, file, artefacts, solidScript] = process.argv.slice(2);
const seen = {};
const fail = (what) => { console.error("FAIL: " + what); console.log(JSON.stringify(seen)); process.exit(1); };
const browser = await launch({ webgl: true });
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(url);
  // the first picture: the script as it is on disk
  await page.waitForSelector("#picture svg", { timeout: 20000 });
  await page.waitForFunction(() => document.querySelector("#status").dataset.state === "ok");
  seen.first = {
    nodes: Number(await page.$eval("#stats", (e) => e.dataset.nodes)),
    cells: Number(await page.$eval("#stats", (e) => e.dataset.cells)),
    svg: (await page.$eval("#picture", (e) => e.innerHTML)).length,
    highlighted: await page.$$eval(".cm-content span", (s) => s.length),
  };
  await page.screenshot({ path: `${artefacts}/first.png` });

  // an edit in the page: the divisions double, the picture is redrawn
  const before = await page.$eval("#picture", (e) => e.innerHTML);
  await page.click(".cm-content");
  await page.keyboard.press("Control+End");
  await page.keyboard.type("\nblock Extra = quad((0, -2), (1, -2), (1, -1), (0, -1)) divisions [3, 3, 3, 3]\nwrite Extra \"extra.svg\"\n");
  await page.waitForFunction((b) => document.querySelector("#picture").innerHTML !== b
      && document.querySelector("#status").dataset.state === "ok", before, { timeout: 20000 });
  seen.edited = {
    nodes: Number(await page.$eval("#stats", (e) => e.dataset.nodes)),
    shown: await page.$eval("#shown", (e) => e.textContent),
  };
  await page.screenshot({ path: `${artefacts}/edited.png` });

  // a keystroke to a redrawn picture: the small block Extra (9 elements);
  // bench/serve.sh times the whole channel with tests/web/keystroke.mjs
  // (this browser draws through SwiftShader for the WebGL view, which
  // makes rastering a picture of thousands of elements ~5× slower)
  seen.redraw_ms = await timeEdits(page, "quad((0, -", 2);

  // an error: a squiggle at the span, the message on hover, the last
  // good picture kept and marked stale
  await page.keyboard.type("prnt Extra\n");
  // every key runs the script: wait for the run of the whole line
  await page.waitForFunction(() => {
    const s = document.querySelector(".cm-lintRange-error");
    return s && s.textContent === "prnt" && document.querySelector("#status").dataset.state === "error";
  }, null, { timeout: 20000 });
  seen.error = {
    stale: await page.$eval("#picture", (e) => e.classList.contains("stale")),
    squiggle: await page.$eval(".cm-lintRange-error", (e) => e.textContent),
    status: await page.$eval("#status", (e) => e.textContent),
  };
  await page.hover(".cm-lintRange-error");
  await page.waitForSelector(".cm-tooltip-lint", { timeout: 10000 });
  seen.error.tooltip = await page.$eval(".cm-tooltip-lint", (e) => e.textContent);
  await page.screenshot({ path: `${artefacts}/error.png` });

  // another editor saves the file: the page takes the new text and redraws
  // (once the page's own edits are gone: unsaved edits win over the disk)
  await page.evaluate(() => window.blkPage.editor.setText(window.blkPage.diskText()));
  const disk = fs.readFileSync(file, "utf8").replace("param n = 16", "param n = 8");
  fs.writeFileSync(file, disk);
  await page.waitForFunction(() => document.querySelector(".cm-content").textContent.includes("param n = 8"), null, { timeout: 20000 });
  await page.waitForFunction((n) => Number(document.querySelector("#stats").dataset.nodes) !== n
      && document.querySelector("#status").dataset.state === "ok", seen.first.nodes, { timeout: 20000 });
  seen.saved = { nodes: Number(await page.$eval("#stats", (e) => e.dataset.nodes)) };

  // labels switch off; zooming keeps them readable (same size on screen)
  const size0 = await page.$eval("#divisions text", (t) => t.getBoundingClientRect().height);
  await page.mouse.move(1000, 400);
  for (let i = 0; i < 5; i++) await page.mouse.wheel(0, -200);
  await page.waitForTimeout(200);
  const size1 = await page.$eval("#divisions text", (t) => t.getBoundingClientRect().height);
  seen.zoom = { before: size0, after: size1 };
  await page.click("[data-layer=divisions]");
  seen.labels_hidden = await page.$eval("#divisions", (g) => getComputedStyle(g).display === "none");
  await page.screenshot({ path: `${artefacts}/zoomed.png` });
  // an element's quality on hover, and the colouring by quality
  await page.click("[data-layer=vertices]");
  await page.dblclick("#picture");
  const count = await page.evaluate(() => window.blkPage.elements() ? window.blkPage.elements().quality.length / 3 : 0);
  if (!count) fail("no elements for hovering");
  const [hx, hy] = await page.evaluate((i) => window.blkPage.elementCentre(i), Math.floor(count / 2));
  await page.mouse.move(hx, hy);
  await page.waitForFunction(() => document.querySelector("#hover").textContent.length > 0, null, { timeout: 5000 });
  seen.hover = await page.$eval("#hover", (e) => e.textContent);
  await page.click("#by-quality");
  seen.coloured = await page.$$eval("#quality-fill path", (p) => p.reduce((n, e) => n + Number(e.dataset.elements), 0));
  seen.elements = count;
  await page.screenshot({ path: `${artefacts}/quality.png` });

  // a variant table: sorted by a column, a row drawn, its line inserted
  await page.evaluate((t) => {
    const v = window.blkPage.editor.view;
    v.dispatch({ changes: { from: 0, to: v.state.doc.length, insert: t } });
  }, "block B = quad((0, 0), (3, 0), (3, 2), (0, 2)) divisions [12, 6, 7, 11]\nvariants B with pair()\n");
  await page.waitForSelector("#variants tr.row", { timeout: 20000 });
  seen.variants = {
    head: await page.$eval("#variant-head", (e) => e.textContent),
    rows: await page.$$eval("#variants tr.row", (r) => r.length),
  };
  await page.click("#variants th[data-key=elements]");
  seen.variants.sorted = await page.$$eval("#variants tr.row", (rows) =>
    rows.map((r) => Number(r.children[r.children.length - 2].textContent)));
  const index = await page.$$eval("#variants tr.row", (rows) => {
    const r = rows.find((r) => Array.from(r.children).slice(1, 7).map((c) => c.textContent).join(",") === "4,3,1,4,3,3");
    return r ? r.dataset.index : null;
  });
  if (!index) fail("no row n = [4, 3, 1, 4, 3, 3]");
  await page.click(`#variants tr.row[data-index="${index}"]`);
  await page.waitForFunction(() => !document.querySelector("#variant-pick").hidden
      && Number(document.querySelector("#stats").dataset.nodes) > 0, null, { timeout: 20000 });
  seen.variants.picked = {
    line: await page.$eval("#variant-line", (e) => e.textContent),
    nodes: Number(await page.$eval("#stats", (e) => e.dataset.nodes)),
    cells: Number(await page.$eval("#stats", (e) => e.dataset.cells)),
  };
  await page.screenshot({ path: `${artefacts}/variant.png` });
  await page.click("#variant-insert");
  await page.waitForFunction(() => document.querySelector(".cm-content").textContent.includes("refine B with pair(n = [4, 3, 1, 4, 3, 3]"), null, { timeout: 10000 });
  await page.waitForFunction(() => document.querySelector("#status").dataset.state === "ok", null, { timeout: 20000 });
  seen.variants.inserted = await page.$eval("#status", (e) => e.dataset.state);

  // a 3D mesh: the WebGL view of its boundary, coloured by patch; it turns
  // with the mouse and the clipping plane cuts it
  await page.evaluate((t) => {
    const v = window.blkPage.editor.view;
    v.dispatch({ changes: { from: 0, to: v.state.doc.length, insert: t } });
  }, fs.readFileSync(solidScript, "utf8"));
  await page.waitForFunction(() => !document.querySelector("#view3d").hidden
      && document.querySelector("#status").dataset.state === "ok", null, { timeout: 30000 });
  await page.waitForTimeout(300);
  const pixels = () => page.$eval("#canvas3d canvas", (c) => c.toDataURL());
  const blank = (url) => url.length;
  const shot0 = await pixels();
  seen.solid = {
    nodes: Number(await page.$eval("#stats", (e) => e.dataset.nodes)),
    cells: Number(await page.$eval("#stats", (e) => e.dataset.cells)),
    patches: await page.$$eval("#legend3d .patch", (p) => p.map((x) => x.dataset.patch)),
    png: blank(shot0),
  };
  await page.screenshot({ path: `${artefacts}/solid.png` });
  const box = await page.$eval("#canvas3d canvas", (c) => { const r = c.getBoundingClientRect(); return [r.x + r.width / 2, r.y + r.height / 2]; });
  await page.mouse.move(box[0], box[1]);
  await page.mouse.down();
  await page.mouse.move(box[0] + 120, box[1] + 40, { steps: 8 });
  await page.mouse.up();
  await page.waitForTimeout(200);
  const shot1 = await pixels();
  seen.solid.turned = shot1 !== shot0;
  await page.click("#clip");
  await page.waitForTimeout(200);
  seen.solid.clipped = (await pixels()) !== shot1;
  await page.screenshot({ path: `${artefacts}/solid-clipped.png` });
  seen.page_errors = errors;
} finally {
  await browser.close();
}
console.log(JSON.stringify(seen));

