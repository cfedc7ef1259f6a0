// End-to-end test of the viewer in a real browser (Debian's chromium, driven by playwright-core):
// a real `aerie run --view` of thesis demo 2, the page counts the UAVs it draws, a click on
// one selects and follows it, and the panel's altitude and speed are checked against the
// simulation's own state (its --trajectories CSV, every frame). Screenshots are kept in
// build/test-artifacts/viewer/.
//
//   node web/test/e2e.mjs build/bin/aerie [--readme-shot]
//
// --readme-shot also copies the demo 2 screenshot to docs/img/viewer-demo2.png (README).
import { copyFileSync, mkdirSync, mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { Checks, launchBrowser, startAerie } from "./harness.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const source = resolve(here, "..", "..");
const aerie = resolve(process.argv[2] ?? join(source, "build", "bin", "aerie"));
const readmeShot = process.argv.includes("--readme-shot");
const artifacts = join(source, "build", "test-artifacts", "viewer");
mkdirSync(artifacts, { recursive: true });
const work = mkdtempSync(join(tmpdir(), "aerie-e2e-"));

const checks = new Checks();
const check = (ok, what) => checks.check(ok, what);

// The row of the trajectory CSV (columns found by their header names) at `time` for `id`.
function trajectoryRow(csvPath, time, id) {
  const [header, ...lines] = readFileSync(csvPath, "utf8").split("\n");
  const col = Object.fromEntries(header.split(",").map((name, i) => [name, i]));
  const want = time.toFixed(3);
  for (const line of lines) {
    const f = line.split(",");
    if (f[col.time_s] === want && Number(f[col.id]) === id) return { alt: Number(f[col.alt_m]), tas: Number(f[col.tas_mps]) };
  }
  return undefined;
}

const firstNumber = (text) => Number(/-?\d+(\.\d+)?/.exec(text)?.[0]);

const csv = join(work, "trajectories.csv");
const run = startAerie(aerie, [
  "run", "scenarios/thesis/demo2.epp", "--realtime", "--duration", "0",
  "--trajectories", csv, "--trajectory-rate", "50", "--view", "127.0.0.1:0",
], source);
let browser;
try {
  const { url, players } = await run.ready;
  console.log(`aerie serves ${url} (${players} players)`);
  browser = await launchBrowser();
  const page = browser.context.pages()[0] ?? (await browser.context.newPage());
  const consoleErrors = [];
  page.on("console", (m) => m.type() === "error" && consoleErrors.push(m.text()));
  page.on("pageerror", (e) => consoleErrors.push(String(e)));
  await page.goto(url);

  const expected = players; // demo 2: 64 swarming UAVs and the three navigators, all UAVs
  await page.waitForFunction((n) => window.aerie?.drawn === n, expected, { timeout: 30000, polling: 100 });
  const drawn = await page.evaluate(() => window.aerie.drawn);
  check(drawn === expected, `the page draws ${expected} UAVs (drew ${drawn})`);
  const hello = await page.evaluate(() => window.aerie.hello);
  check(hello?.players?.length === expected && hello.mode === "live", "hello lists every player, live mode");
  const n1 = hello?.players?.find((p) => p.id === 1);
  const n2 = hello?.players?.find((p) => p.id === 2);
  check(n1?.route?.length > 1 && n1.role === "navigator", `N1 is a navigator and comes with its route (${n1?.route?.length} waypoints)`);
  await page.screenshot({ path: join(artifacts, "overview.png") });

  // Click N2 (id 2) where the page says it is drawn: it is selected and followed.
  const id = 2;
  const at = await page.evaluate((i) => window.aerie.screenOf(i), id);
  check(at !== undefined, "N2 is on screen");
  await page.mouse.click(at.x, at.y);
  await page.waitForFunction((i) => window.aerie.selected === i, id, { timeout: 5000, polling: 100 });
  check(true, "a click on N2 selects it");
  await page.waitForTimeout(1500);
  const follow = await page.evaluate((i) => {
    const s = window.aerie.state(i);
    const t = window.aerie.cameraTarget();
    return Math.hypot(t[0] - s.e, t[1] + s.d, t[2] + s.n);
  }, id);
  check(follow < 60, `the camera follows N2 (target ${follow.toFixed(1)} m from it)`);

  // The panel against the simulation's own state at the same simulated time.
  const shown = await page.evaluate(() => ({
    time: window.aerie.time_s,
    alt: document.getElementById("sel-alt").textContent,
    speed: document.getElementById("sel-speed").textContent,
    name: document.getElementById("sel-name").textContent,
    mode: document.getElementById("sel-mode").textContent,
  }));
  check(shown.name.startsWith(`${n2.callsign} (id 2`), `the panel names N2 (${shown.name})`);
  check(shown.mode.startsWith("route"), `N2 flies its route (mode ${shown.mode})`);
  await page.screenshot({ path: join(artifacts, "follow-n2.png") });

  // Range tool: shift-click N1 too.
  const at1 = await page.evaluate(() => window.aerie.screenOf(1));
  if (at1) {
    await page.keyboard.down("Shift");
    await page.mouse.click(at1.x, at1.y);
    await page.keyboard.up("Shift");
    await page.waitForTimeout(300);
    const range = await page.evaluate(() => {
      const a = window.aerie.state(2), b = window.aerie.state(1);
      return {
        text: document.getElementById("range-slant").textContent,
        slant: Math.hypot(a.n - b.n, a.e - b.e, a.d - b.d),
      };
    });
    check(Math.abs(firstNumber(range.text) - range.slant) < 1, `range N2 -> N1 slant ${range.text} (state ${range.slant.toFixed(0)} m)`);
    await page.screenshot({ path: join(artifacts, "range.png") });
  } else {
    check(false, "N1 is on screen for the range tool");
  }

  // A swarming UAV's Reynolds vectors and dynamic waypoint (the agent decides every 5 s),
  // for the README's picture.
  await page.click("#deselect");
  await page.click("#home");
  await page.waitForFunction(() => window.aerie.ids().some((i) => i >= 100 && window.aerie.state(i).detail.result), null, { timeout: 15000, polling: 100 });
  await page.waitForTimeout(300);
  // A swarming UAV in the open part of the picture (not under the panel), away from the others.
  const { swarmId, sat } = await page.evaluate(() => {
    const ids = window.aerie.ids();
    const at = ids.map((i) => [i, window.aerie.screenOf(i)]).filter(([, p]) => p && p.x > 40 && p.x < 940 && p.y > 60 && p.y < 700);
    let best;
    for (const [i, p] of at) {
      if (i < 100 || !window.aerie.state(i).detail.result) continue;
      const gap = Math.min(...at.filter(([j]) => j !== i).map(([, q]) => Math.hypot(q.x - p.x, q.y - p.y)));
      if (!best || gap > best.gap) best = { swarmId: i, sat: p, gap };
    }
    return best ?? {};
  });
  check(sat !== undefined, `a swarming UAV (id ${swarmId}) is on screen`);
  if (sat) await page.mouse.click(sat.x, sat.y);
  await page.waitForFunction((i) => window.aerie.selected === i, swarmId, { timeout: 5000, polling: 100 });
  await page.waitForTimeout(1500);
  const vectors = await page.evaluate(() => window.aerie.vectorsDrawn());
  check(["separation", "alignment", "cohesion", "result", "waypoint"].every((v) => vectors.includes(v)) ||
        ["alignment", "cohesion", "result", "waypoint"].every((v) => vectors.includes(v)),
        `the Reynolds vectors and the dynamic waypoint of UAV ${swarmId} are drawn (${vectors.join(", ")})`);
  const swarmMode = await page.evaluate(() => document.getElementById("sel-mode").textContent);
  check(swarmMode.startsWith("waypoint"), `UAV ${swarmId} chases its dynamic waypoint (mode ${swarmMode})`);
  await page.evaluate(() => window.aerie.orbit(3.5, 0.7, 5000));
  await page.waitForTimeout(800);
  await page.screenshot({ path: join(artifacts, "demo2.png") });
  if (readmeShot) {
    mkdirSync(join(source, "docs", "img"), { recursive: true });
    copyFileSync(join(artifacts, "demo2.png"), join(source, "docs", "img", "viewer-demo2.png"));
    console.log("wrote docs/img/viewer-demo2.png");
  }
  check(consoleErrors.length === 0, `no errors in the page (${consoleErrors.join("; ")})`);
  const errors = await page.evaluate(() => window.aerie.errors);
  check(errors.length === 0, `no decode errors (${errors.join("; ")})`);

  // Let the writer catch up, then end the run as a user would (Ctrl-C) and compare.
  run.child.kill("SIGINT");
  const { code } = await run.exited;
  check(code === 0, `aerie ends cleanly on Ctrl-C (exit code ${code})`);
  const row = trajectoryRow(csv, shown.time, id);
  check(row !== undefined, `the trajectory has N2 at t = ${shown.time?.toFixed(3)} s`);
  if (row) {
    const alt = firstNumber(shown.alt);
    const speed = firstNumber(shown.speed);
    check(Math.abs(alt - row.alt) <= 0.051, `panel altitude ${alt} m = simulation ${row.alt} m`);
    check(Math.abs(speed - row.tas) <= 0.051, `panel speed ${speed} m/s = simulation ${row.tas} m/s`);
  }
} catch (e) {
  checks.fail(e.stack ?? String(e));
  const { out, err } = run.output();
  console.log(`aerie stdout:\n${out}\naerie stderr:\n${err}`);
} finally {
  if (browser) {
    await browser.context.close();
    rmSync(browser.profile, { recursive: true, force: true });
  }
  if (run.child.exitCode === null) run.child.kill("SIGKILL");
  rmSync(work, { recursive: true, force: true });
}
checks.finish();
