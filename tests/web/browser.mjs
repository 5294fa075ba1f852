// What the browser scripts share: Debian chromium through playwright-core,
// and the timing of one-digit edits in the page of `blk serve`.
import { chromium } from "../../web/node_modules/playwright-core/index.mjs";

/// Headless chromium; `webgl`: through SwiftShader (WebGL without a GPU,
/// but every picture rastered in software GL: slower for large SVGs).
export function launch({ webgl }) {
  const args = ["--no-sandbox", "--headless=new"];
  if (webgl) args.push("--use-angle=swiftshader", "--enable-unsafe-swiftshader");
  return chromium.launch({ executablePath: process.env.BLK_CHROMIUM || "/usr/bin/chromium", args });
}

/// Nine one-digit edits of the digit `base` after the last `prefix` in the
/// page's script (to base + 1, base + 2, base, … in turn: the last puts it
/// back), each timed from the editor change until the page has put the new
/// picture in and painted a frame: the median and largest whole time,
/// blk's run, the page's part (request, JSON, SVG, drawing), and each.
export async function timeEdits(page, prefix, base) {
  const times = [];
  for (let i = 0; i < 9; i++) {
    times.push(await page.evaluate(async ([k, prefix, base]) => {
      const v = window.blkPage.editor.view;
      const at = v.state.doc.toString().lastIndexOf(prefix);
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
      // the 3D view: until its frame is rastered (reading a pixel waits
      // for the GL commands; a frame in software GL is not done at once)
      const view3d = document.querySelector("#view3d");
      const canvas = view3d && !view3d.hidden && view3d.querySelector("canvas");
      if (canvas) {
        const gl = canvas.getContext("webgl2");
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      }
      return [performance.now() - t0, window.blkPage.runMs()];
    }, [i, prefix, base]));
  }
  if (times.some((t) => t[0] < 0)) throw new Error(`no picture after an edit of ${prefix}${base}`);
  const sorted = (xs) => xs.slice().sort((a, b) => a - b);
  const total = sorted(times.map((t) => t[0]));
  return {
    median: total[4], max: total[8],
    run: sorted(times.map((t) => t[1]))[4],
    page: sorted(times.map((t) => t[0] - t[1]))[4],
    each: times.map((t) => Math.round(t[0] * 10) / 10),
  };
}
