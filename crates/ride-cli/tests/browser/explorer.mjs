// The explorer page in headless Chromium (docs/explorer.md): load it, move a slider, check that
// the plotted FRF is `ride frf --format json` for the same --set to 1e-9, pin and overlay a
// variant, download the edited TOML and load it back, optimise two dampers and check the answer
// is `ride optimize`'s. Screenshots go to target/browser/.
//
//   RIDE=target/debug/ride node crates/ride-cli/tests/browser/explorer.mjs
//
// playwright-core from the npm registry (crates/ride-cli/tests/browser/package.json) drives
// Debian's chromium (CHROMIUM, default /usr/bin/chromium).
import { chromium } from "playwright-core";
import { spawn, execFileSync } from "node:child_process";
import { mkdirSync, readFileSync } from "node:fs";
import { createInterface } from "node:readline";

const ride = process.env.RIDE ?? "target/debug/ride";
const FV = "fixtures/vehicles/full-vehicle.toml";
mkdirSync("target/browser", { recursive: true });
const fail = (m) => { console.error("FAIL: " + m); process.exitCode = 1; };

const server = spawn(ride, ["serve", FV, "fixtures/vehicles/quarter-car-maxwell.toml",
  "--stevens", "fixtures/stevens/synthetic-params.csv", "--port", "0", "--workers", "2"]);
const line = await new Promise((ok) => createInterface({ input: server.stdout }).once("line", ok));
const url = line.match(/http:\/\/[0-9.:]+\//)[0];
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
try {
  const page = await browser.newPage({ acceptDownloads: true, viewport: { width: 1400, height: 1000 } });
  page.setDefaultTimeout(120_000);
  page.on("pageerror", (e) => fail("page error: " + e.message));
  await page.goto(url);
  await page.waitForFunction(() => window.explorer.frf !== null && window.explorer.refreshes >= 1);
  await page.screenshot({ path: "target/browser/loaded.png", fullPage: true });

  // a slider move: front.damping to 3000 N·s/m
  const before = await page.evaluate(() => window.explorer.refreshes);
  await page.locator('input[type=range][data-key="front.damping"]').fill("3000");
  await page.waitForFunction((n) => window.explorer.refreshes > n, before);
  const shown = await page.evaluate(() => ({ set: window.explorer.set, frf: window.explorer.frf, ms: window.explorer.drawnMs, status: document.getElementById("status").textContent }));
  if (shown.status) fail("status: " + shown.status);
  const cli = JSON.parse(execFileSync(ride, ["frf", FV, "--set", "front.damping=3000", "--input", "heave",
    "--spacing", "log", "--f-min", "0.5", "--f-max", "30", "--points", "300", "--channels", "seat_accel,body_accel",
    "--format", "json"]).toString());
  let worst = 0;
  for (const d of cli.dofs) {
    const p = shown.frf.dofs.find((x) => x.name === d.name);
    d.magnitude.forEach((m, i) => { worst = Math.max(worst, Math.abs(p.magnitude[i] / m - 1)); });
  }
  if (!(worst <= 1e-9)) fail(`plotted FRF differs from ride frf by ${worst}`);
  console.log(`slider move: set ${JSON.stringify(shown.set)}, FRF equal to ride frf within ${worst.toExponential(1)}, redrawn in ${shown.ms.toFixed(0)} ms`);

  // pin and overlay
  await page.click("#pin");
  const dashed = await page.locator('#frf-plot polyline[stroke-dasharray="5,3"]').count();
  if (dashed < 1) fail("no pinned overlay drawn");
  await page.locator('input[type=range][data-key="rear.damping"]').fill("3500");
  await page.waitForFunction((n) => window.explorer.refreshes > n, before + 1);
  await page.screenshot({ path: "target/browser/pinned.png", fullPage: true });
  console.log(`pinned: ${dashed} dashed overlay line(s)`);

  // download the edited TOML and load it back
  const [download] = await Promise.all([page.waitForEvent("download"), page.click("#download")]);
  const file = "target/browser/" + download.suggestedFilename();
  await download.saveAs(file);
  const text = readFileSync(file, "utf8");
  if (!/damping = 3000(\.0)?\s+# c, N·s\/m/.test(text)) fail("the downloaded TOML lost the value or its comment");
  if (!/damping = 3500/.test(text)) fail("the downloaded TOML lost rear.damping");
  const n = await page.evaluate(() => window.explorer.refreshes);
  await page.setInputFiles("#load", file);
  await page.waitForFunction((k) => window.explorer.refreshes > k && window.explorer.vehicle.name === "(pasted)", n);
  const reloaded = await page.locator('input[type=number][data-key="front.damping"]').inputValue();
  if (+reloaded !== 3000) fail(`reloaded front.damping is ${reloaded}`);
  await page.screenshot({ path: "target/browser/reloaded.png", fullPage: true });
  console.log(`downloaded ${file} (${text.length} bytes, comments kept) and loaded it back: front.damping = ${reloaded}`);

  // optimise the two dampers over their slider ranges: the answer is `ride optimize`'s, and the
  // optimum is set on the sliders and shown
  const m = await page.evaluate(() => window.explorer.refreshes);
  await page.click("#optimise");
  await page.waitForFunction((k) => window.explorer.optimum !== null && window.explorer.refreshes > k, m);
  const opt = await page.evaluate(() => ({ o: window.explorer.optimum, set: window.explorer.set, text: document.getElementById("optimum").textContent, status: document.getElementById("status").textContent }));
  if (opt.status) fail("status: " + opt.status);
  const req = opt.o.request;
  // the page sends typed free keys and constraints; the command line spells them as text
  const args = ["optimize", file, ...req.free.flatMap((f) => ["--free", `${f.key}=${f.lo}:${f.hi}`]), "--objective", req.objective,
    ...(req.constraints ?? []).flatMap((c) => ["--constraint", `${c.metric}<=${c.limit}`]), "--class", req.class, "--speed", String(req.speed), "--format", "json"];
  const want = JSON.parse(execFileSync(ride, args).toString());
  if (JSON.stringify(want) !== JSON.stringify(opt.o.result)) fail("the page's optimum is not ride optimize's");
  for (const [k, v] of Object.entries(want.values)) if (opt.set[k] !== v) fail(`slider ${k} shows ${opt.set[k]}, the optimum is ${v}`);
  if (!want.constraints.every((c) => c.satisfied)) fail("the optimum violates its constraint");
  await page.screenshot({ path: "target/browser/optimised.png", fullPage: true });
  console.log(`optimised ${req.free.map((f) => f.key).join(", ")}: ${opt.text}; equal to ride ${args.slice(0, -2).join(" ")}`);
} finally {
  await browser.close();
  server.kill();
}
