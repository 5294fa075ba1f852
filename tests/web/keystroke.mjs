// A keystroke to a redrawn picture in `blk serve`, in Debian chromium with
// its default (CPU) rendering, for bench/serve.sh:
//   node tests/web/keystroke.mjs URL PREFIX DIGIT
// Nine one-digit edits of DIGIT after the last PREFIX in the served script
// (to DIGIT + 1, DIGIT + 2, DIGIT, … in turn: the last puts it back), each
// timed from the editor change until the page has put the new picture in
// and painted a frame. Prints one JSON line: median and largest whole
// time, blk's run, the page's part (request, JSON, SVG, drawing), each.
import { chromium } from "../../web/node_modules/playwright-core/index.mjs";

const [url, prefix, digit] = process.argv.slice(2);
const base = Number(digit);
const browser = await chromium.launch({
  executablePath: process.env.BLK_CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--headless=new"],
});
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  await page.goto(url);
  await page.waitForSelector("#picture svg", { timeout: 20000 });
  await page.waitForFunction(() => document.querySelector("#status").dataset.state === "ok");
  const times = [];
  for (let i = 0; i < 9; i++) {
    times.push(await page.evaluate(async ([k, prefix, base]) => {
      const v = window.blkPage.editor.view;
      const text = v.state.doc.toString();
      const at = text.lastIndexOf(prefix);
      if (at < 0) return [-1, 0];
      const from = at + prefix.length;
      const t0 = performance.now();
      v.dispatch({ changes: { from, to: from + 1, insert: String(base + ((k + 1) % 3)) } });
      while (window.blkPage.shownAt() < t0
             || document.querySelector("#status").dataset.state !== "ok") {
        await new Promise((r) => setTimeout(r, 1));
        if (performance.now() - t0 > 10000) return [-1, 0];
      }
      await new Promise((r) => requestAnimationFrame(() => r()));
      return [performance.now() - t0, window.blkPage.runMs()];
    }, [i, prefix, base]));
  }
  if (times.some((t) => t[0] < 0)) throw new Error(`no picture after an edit of ${prefix}${digit}`);
  const sorted = (xs) => xs.slice().sort((a, b) => a - b);
  const total = sorted(times.map((t) => t[0]));
  console.log(JSON.stringify({
    median: total[4], max: total[8],
    run: sorted(times.map((t) => t[1]))[4],
    page: sorted(times.map((t) => t[0] - t[1]))[4],
    each: times.map((t) => Math.round(t[0] * 10) / 10),
  }));
} finally {
  await browser.close();
}
