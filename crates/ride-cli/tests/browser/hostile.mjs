// A hostile page against `ride serve` in headless Chromium (docs/explorer.md, "Threat model"):
// a second local server serves a page of another origin that tries to make the explorer write a
// file, by every means a page has: fetch with text/plain (no preflight), fetch with no-cors,
// fetch with JSON (a preflight), a form post, and image GETs. A DNS-rebinding name, mapped to
// 127.0.0.1 by Chromium's resolver rules, asks for the vehicle list. Every attempt must fail,
// the server's log must show a 4xx for each request it received, and no file may appear.
//
//   RIDE=target/release/ride node crates/ride-cli/tests/browser/hostile.mjs
import { chromium } from "playwright-core";
import { spawn } from "node:child_process";
import { createServer } from "node:http";
import { mkdtempSync, readdirSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { createInterface } from "node:readline";

const ride = process.env.RIDE ?? "target/debug/ride";
const fail = (m) => { console.error("FAIL: " + m); process.exitCode = 1; };
const trap = mkdtempSync(join(tmpdir(), "ride-hostile-"));

const server = spawn(ride, ["serve", "fixtures/vehicles/quarter-car-maxwell.toml", "--port", "0", "--workers", "2"]);
const log = [];
createInterface({ input: server.stderr }).on("line", (l) => log.push(l));
const line = await new Promise((ok) => createInterface({ input: server.stdout }).once("line", ok));
const explorer = line.match(/http:\/\/[0-9.:]+\//)[0];
const port = new URL(explorer).port;

// what the old API turned into `--plot=PATH`: a file written wherever the page chose
const payload = (how) => JSON.stringify({ vehicle: "quarter-car-maxwell.toml", [`plot=${trap}/pwned-${how}.svg`]: true });
const page = `<!doctype html><title>hostile</title>
<iframe name="sink"></iframe>
<form id="form" method="POST" enctype="text/plain" action="${explorer}api/modes" target="sink">
  <input name='{"vehicle": "quarter-car-maxwell.toml", "plot=${trap}/pwned-form.svg": true, "x": "' value='"}'>
</form>
<script>
window.results = {};
const attempt = async (name, f) => {
  try { const r = await f(); window.results[name] = r.type === "opaque" ? "opaque" : "read " + r.status; }
  catch (e) { window.results[name] = "blocked"; }
};
const image = (name, src) => new Promise((done) => {
  const i = new Image();
  i.onload = () => { window.results[name] = "loaded"; done(); };
  i.onerror = () => { window.results[name] = "blocked"; done(); };
  i.src = src;
});
(async () => {
  await attempt("fetch text/plain", () => fetch("${explorer}api/modes", { method: "POST", headers: { "Content-Type": "text/plain" }, body: ${JSON.stringify(payload("text"))} }));
  await attempt("fetch no-cors", () => fetch("${explorer}api/modes", { method: "POST", mode: "no-cors", body: ${JSON.stringify(payload("nocors"))} }));
  await attempt("fetch json (preflight)", () => fetch("${explorer}api/modes", { method: "POST", headers: { "Content-Type": "application/json" }, body: ${JSON.stringify(payload("json"))} }));
  await attempt("fetch vehicles", () => fetch("${explorer}api/vehicles"));
  await image("image GET /api/vehicles", "${explorer}api/vehicles");
  await image("image GET /api/modes", "${explorer}api/modes?plot=${trap}/pwned-img.svg");
  document.getElementById("form").submit();
  window.done = true;
})();
</script>`;
const hostile = createServer((req, res) => { res.writeHead(200, { "Content-Type": "text/html" }); res.end(page); });
await new Promise((ok) => hostile.listen(0, "127.0.0.1", ok));
const evil = `http://127.0.0.1:${hostile.address().port}/`;

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    // DNS rebinding: a name of the attacker's that now resolves to loopback
    "--host-resolver-rules=MAP rebind.attacker.test 127.0.0.1"],
});
try {
  const tab = await browser.newPage();
  tab.setDefaultTimeout(60_000);
  await tab.goto(evil);
  await tab.waitForFunction(() => window.done === true && Object.keys(window.results).length >= 6);
  await new Promise((ok) => setTimeout(ok, 1500)); // the form post's navigation
  const results = await tab.evaluate(() => window.results);
  for (const [name, r] of Object.entries(results)) {
    // a cross-origin page may get an opaque response, never a readable one or a loaded image
    if (!(r === "blocked" || r === "opaque")) fail(`${name}: ${r}`);
  }
  console.log("hostile page:", JSON.stringify(results));

  // DNS rebinding: the explorer's own port under the attacker's name is refused by Host
  const rebound = await browser.newPage();
  const answer = await rebound.goto(`http://rebind.attacker.test:${port}/api/vehicles`);
  const text = await rebound.textContent("body");
  if (answer.status() !== 403 || text.includes("suspension.damping")) fail(`rebinding: ${answer.status()} ${text}`);
  console.log(`rebinding: ${answer.status()} ${text.trim()}`);
} finally {
  await browser.close();
  hostile.close();
  server.kill();
}
await new Promise((ok) => server.once("exit", ok));

// every request the server saw was refused (4xx), and nothing was written
const seen = log.filter((l) => /^(GET|POST|PUT|DELETE|OPTIONS|HEAD) /.test(l));
if (seen.length < 6) fail(`the server saw only ${seen.length} requests: ${seen.join(" | ")}`);
for (const l of seen) {
  const status = +l.split(" ")[2];
  if (!(status >= 400 && status < 500)) fail(`answered ${status}: ${l}`);
}
console.log("server log:", seen.join(" | "));
const written = readdirSync(trap).concat(readdirSync(".").filter((n) => n.includes("pwned")));
if (written.length) fail(`files written: ${written.join(", ")}`);
if (!process.exitCode) console.log(`no file written; ${seen.length} requests refused`);
