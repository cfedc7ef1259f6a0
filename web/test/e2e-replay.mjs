// End-to-end test of a recording in the viewer: record a short run of thesis demo 2, replay it
// with `aerie replay FILE --view`, and check in Debian's chromium that the playback controls
// work: 4x advances simulated time four times as fast as 1x, pause holds it, a step moves one
// recorded frame. Screenshots go to build/test-artifacts/viewer/.
//
//   node web/test/e2e-replay.mjs build/bin/aerie
import { spawnSync } from "node:child_process";
import { mkdirSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { Checks, launchBrowser, startAerie } from "./harness.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const source = resolve(here, "..", "..");
const aerie = resolve(process.argv[2] ?? join(source, "build", "bin", "aerie"));
const artifacts = join(source, "build", "test-artifacts", "viewer");
mkdirSync(artifacts, { recursive: true });
const work = mkdtempSync(join(tmpdir(), "aerie-e2e-replay-"));
const checks = new Checks();
const check = (ok, what) => checks.check(ok, what);

const mcap = join(work, "run.mcap");
const recorded = spawnSync(aerie, ["run", "scenarios/thesis/demo2.epp", "-D", "SWARM_SIZE=8", "--fast",
  "--duration", "60", "--record", mcap, "--quiet"], { cwd: source, encoding: "utf8" });
check(recorded.status === 0, `recorded 60 s of demo 2 with 8 swarming UAVs (exit ${recorded.status}) ${recorded.stderr}`);

const replay = startAerie(aerie, ["replay", mcap, "--view", "127.0.0.1:0"], source);
let browser;
try {
  const { url } = await replay.ready;
  browser = await launchBrowser();
  const page = browser.context.pages()[0] ?? (await browser.context.newPage());
  await page.goto(url);
  await page.waitForFunction(() => window.aerie?.mode === "replay" && window.aerie.drawn > 0, null, { timeout: 30000 });
  const hello = await page.evaluate(() => window.aerie.hello);
  await page.waitForFunction((n) => window.aerie.drawn === n, hello.players.length, { timeout: 10000 });
  check(true, `the replay draws all ${hello.players.length} players of the recording`);
  check(await page.isVisible("#playback"), "the playback controls are shown");

  // Simulated seconds per wall second at a speed, from 5 s into the recording.
  const rate = async (speed) => {
    await page.evaluate(() => window.aerie.send({ type: "pause" }));
    await page.evaluate(() => window.aerie.send({ type: "seek", time_s: 5 }));
    await page.waitForFunction(() => Math.abs(window.aerie.time_s - 5) < 0.05, null, { timeout: 5000 });
    await page.selectOption("#speed", String(speed));
    await page.waitForFunction((s) => window.aerie.playback?.speed === s, speed, { timeout: 5000 });
    await page.click("#play");
    await page.waitForFunction(() => window.aerie.playback?.playing === true, null, { timeout: 5000 });
    const a = await page.evaluate(() => ({ sim: window.aerie.time_s, wall: performance.now() }));
    await page.waitForTimeout(2500);
    const b = await page.evaluate(() => ({ sim: window.aerie.time_s, wall: performance.now() }));
    return (b.sim - a.sim) / ((b.wall - a.wall) / 1000);
  };
  const r1 = await rate(1);
  const r4 = await rate(4);
  check(Math.abs(r1 - 1) < 0.25, `1x plays ${r1.toFixed(2)} simulated s per s`);
  check(Math.abs(r4 / r1 - 4) < 0.6, `4x advances simulated time ${(r4 / r1).toFixed(2)} times as fast as 1x`);
  await page.screenshot({ path: join(artifacts, "replay.png") });

  // Pause holds the time; a step moves one recorded frame.
  await page.click("#play");
  await page.waitForFunction(() => window.aerie.playback?.playing === false, null, { timeout: 5000 });
  const held = await page.evaluate(() => window.aerie.time_s);
  await page.waitForTimeout(700);
  check(await page.evaluate((t) => window.aerie.time_s === t, held), `pause holds t = ${held} s`);
  await page.click("#step");
  await page.waitForFunction((t) => window.aerie.time_s > t, held, { timeout: 5000 });
  const stepped = await page.evaluate(() => window.aerie.time_s);
  // One recorded frame: the frame period times the recording's stride (--record-every).
  check(stepped - held > 0 && stepped - held <= 1.0, `a step moves one recorded frame (${held} -> ${stepped} s)`);
} catch (e) {
  checks.fail(e.stack ?? String(e));
  const { out, err } = replay.output();
  console.log(`aerie stdout:\n${out}\naerie stderr:\n${err}`);
} finally {
  if (browser) {
    await browser.context.close();
    rmSync(browser.profile, { recursive: true, force: true });
  }
  if (replay.child.exitCode === null) replay.child.kill("SIGINT");
  await replay.exited;
  rmSync(work, { recursive: true, force: true });
}
checks.finish();
