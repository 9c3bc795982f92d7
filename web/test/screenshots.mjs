// Opens a report's index.html from disk in headless Chromium (Debian's /usr/bin/chromium, WebGL by
// SwiftShader) and screenshots the 3-D view: at the first snapshot, at the last (the slider moved
// by the keyboard, as a reader would), and at the last coloured by dissipation. Prints one JSON
// line: the files written, the frames drawn and any page errors. tests/cli/report_browser.sh
// checks the pictures.
import { chromium } from "playwright-core";
import path from "node:path";
import { pathToFileURL } from "node:url";

const [index, out] = process.argv.slice(2);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"],
});
const errors = [];
try {
  const page = await browser.newPage({ viewport: { width: 1200, height: 900 } });
  page.on("pageerror", (e) => errors.push(`pageerror: ${e.message}`));
  page.on("console", (m) => { if (m.type() === "error") errors.push(`console: ${m.text()}`); });
  await page.goto(pathToFileURL(path.resolve(index)).href);
  const view = page.locator("#collision-3d");
  await page.waitForSelector("#collision-3d[data-drawn-frame], #collision-3d[data-error]", { timeout: 30000 });
  const failure = await view.getAttribute("data-error");
  if (failure) throw new Error(`the view reports: ${failure}`);
  const canvas = view.locator("canvas");
  await canvas.scrollIntoViewIfNeeded();
  const shots = {};
  shots.first = path.join(out, "view_first.png");
  await canvas.screenshot({ path: shots.first });
  const slider = view.locator("input[type=range]");
  const last = await slider.getAttribute("max");
  await slider.focus();
  await page.keyboard.press("End");
  await page.waitForSelector(`#collision-3d[data-drawn-frame="${last}"]`, { timeout: 10000 });
  shots.last = path.join(out, "view_last.png");
  await canvas.screenshot({ path: shots.last });
  const colours = await view.locator("select option").evaluateAll((o) => o.map((x) => x.value));
  if (colours.includes("dissipation")) {
    await view.locator("select").selectOption("dissipation");
    await page.waitForSelector('#collision-3d[data-drawn-colour="dissipation"]', { timeout: 10000 });
    shots.dissipation = path.join(out, "view_dissipation.png");
    await canvas.screenshot({ path: shots.dissipation });
  }
  shots.page = path.join(out, "page_view.png");
  await view.screenshot({ path: shots.page });
  const label = await view.locator(".dv-time").textContent();
  const legend = await view.locator(".dv-legend").textContent();
  console.log(JSON.stringify({ shots, frames: Number(last) + 1, label, legend, colours, errors }));
} finally {
  await browser.close();
}
