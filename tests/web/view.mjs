// The page of `blk view` in a real browser, run by tests/serve.rs:
//   node tests/web/view.mjs URL2D URL3D ARTEFACTS
// URL2D serves a 2D mesh file, URL3D a hex mesh file. Prints one JSON line
// of what it saw; exits 1 on the first failed check.
import { launch } from "./browser.mjs";

const [url2, url3, artefacts] = process.argv.slice(2);
const seen = {};
const fail = (what) => { console.error("FAIL: " + what); console.log(JSON.stringify(seen)); process.exit(1); };
const browser = await launch({ webgl: true });
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(url2);
  await page.waitForSelector("#picture svg", { timeout: 20000 });
  await page.waitForFunction(() => document.querySelector("#status").dataset.state === "ok");
  seen.flat = {
    nodes: Number(await page.$eval("#stats", (e) => e.dataset.nodes)),
    cells: Number(await page.$eval("#stats", (e) => e.dataset.cells)),
    editor_hidden: await page.$eval("#editor", (e) => getComputedStyle(e).display === "none"),
    title: await page.title(),
    shown: await page.$eval("#shown", (e) => e.textContent),
    status: await page.$eval("#status", (e) => e.textContent),
    vertices: await page.$$eval("#vertices circle, #vertices rect, #vertices polygon", (m) => m.length),
    picture_width: await page.$eval("#picture svg", (s) => s.getBoundingClientRect().width),
  };
  const count = await page.evaluate(() => window.blkPage.elements() ? window.blkPage.elements().quality.length / 3 : 0);
  if (!count) fail("no elements for hovering");
  const [hx, hy] = await page.evaluate((i) => window.blkPage.elementCentre(i), Math.floor(count / 2));
  await page.mouse.move(hx, hy);
  await page.waitForFunction(() => document.querySelector("#hover").textContent.length > 0, null, { timeout: 5000 });
  seen.flat.hover = await page.$eval("#hover", (e) => e.textContent);
  await page.click("#by-quality");
  seen.flat.coloured = await page.$$eval("#quality-fill path", (p) => p.reduce((n, e) => n + Number(e.dataset.elements), 0));
  await page.screenshot({ path: `${artefacts}/view-2d.png` });

  await page.goto(url3);
  await page.waitForFunction(() => !document.querySelector("#view3d").hidden, null, { timeout: 20000 });
  await page.waitForSelector("#canvas3d canvas", { timeout: 20000 });
  await page.waitForTimeout(300);
  seen.solid = {
    nodes: Number(await page.$eval("#stats", (e) => e.dataset.nodes)),
    patches: await page.$$eval("#legend3d .patch", (p) => p.map((e) => e.dataset.patch)),
    // pixels that are not the background: the mesh is drawn
    drawn: await page.evaluate(() => {
      const c = document.querySelector("#canvas3d canvas");
      const copy = document.createElement("canvas");
      copy.width = c.width; copy.height = c.height;
      const g = copy.getContext("2d");
      g.drawImage(c, 0, 0);
      const d = g.getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200) n++;
      return n;
    }),
  };
  await page.screenshot({ path: `${artefacts}/view-3d.png` });
  seen.errors = errors;
  if (errors.length) fail("page errors: " + errors.join("; "));
} finally {
  await browser.close();
}
console.log(JSON.stringify(seen));
