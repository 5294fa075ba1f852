// A keystroke to a redrawn picture in `blk serve`, in Debian chromium with
// its default (CPU) rendering, for bench/serve.sh:
//   node tests/web/keystroke.mjs URL PREFIX DIGIT
// Nine one-digit edits of DIGIT after the last PREFIX in the served script
// (`timeEdits` in browser.mjs). Prints one JSON line of the timings.
import { launch, timeEdits } from "./browser.mjs";

const [url, prefix, digit] = process.argv.slice(2);
const browser = await launch({ webgl: false });
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  await page.goto(url);
  // a 2D picture or the 3D view
  await page.waitForFunction(() => document.querySelector("#status").dataset.state === "ok",
    null, { timeout: 20000 });
  console.log(JSON.stringify(await timeEdits(page, prefix, Number(digit))));
} finally {
  await browser.close();
}
