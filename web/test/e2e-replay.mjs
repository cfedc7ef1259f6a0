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
  // A small page without antialiasing: software WebGL on a loaded machine must keep drawing
  // frames often enough to time the playback by them.
  browser = await launchBrowser({ width: 800, height: 500 });
  const page = browser.context.pages()[0] ?? (await browser.context.newPage());
  await page.goto(`${url}?aa=0&trail=0`);
  await page.waitForFunction(() => window.aerie?.mode === "replay" && window.aerie.drawn > 0, null, { timeout: 30000, polling: 100 });
  const hello = await page.evaluate(() => window.aerie.hello);
  await page.waitForFunction((n) => window.aerie.drawn === n, hello.players.length, { timeout: 30000, polling: 100 })
    .catch(async (e) => {
      console.log(await page.evaluate(() => JSON.stringify({ hello: window.aerie.hello, drawn: window.aerie.drawn, errors: window.aerie.errors, ids: window.aerie.ids() })));
      throw e;
    });
  check(true, `the replay draws all ${hello.players.length} players of the recording`);
  check(await page.isVisible("#playback"), "the playback controls are shown");

  // Simulated seconds per wall second at a speed, from 5 s into the recording.
  const rate = async (speed) => {
    await page.evaluate(() => window.aerie.send({ type: "pause" }));
    await page.evaluate(() => window.aerie.send({ type: "seek", time_s: 5 }));
    await page.waitForFunction(() => Math.abs(window.aerie.time_s - 5) < 0.05, null, { timeout: 30000, polling: 100 }).catch(async (e) => {
      console.log(await page.evaluate(() => JSON.stringify({ t: window.aerie.time_s, p: window.aerie.playback, errors: window.aerie.errors, closes: window.aerie.closes })));
      throw e;
    });
    await page.selectOption("#speed", String(speed));
    await page.waitForFunction((s) => window.aerie.playback?.speed === s, speed, { timeout: 30000, polling: 100 });
    await page.click("#play");
    await page.waitForFunction(() => window.aerie.playback?.playing === true, null, { timeout: 30000, polling: 100 });
    // Simulated time of the frames received in 6 s against the page's clock: the median of
    // the slopes between frames at least 1 s apart (Theil-Sen), so a page that stalls now
    // and then under load (software WebGL) does not skew it.
    const from = await page.evaluate(() => performance.now());
    await page.waitForTimeout(6000);
    const points = await page.evaluate((t) => window.aerie.history.filter(([w]) => w >= t), from);
    const slopes = [];
    for (let i = 0; i < points.length; i++) {
      for (let j = i + 1; j < points.length; j++) {
        if (points[j][0] - points[i][0] >= 1000) slopes.push((points[j][1] - points[i][1]) / ((points[j][0] - points[i][0]) / 1000));
      }
    }
    slopes.sort((a, b) => a - b);
    const [w0, s0] = points[0];
    const [w1, s1] = points[points.length - 1];
    console.log(`  ${speed}x: ${points.length} frames, t = ${s0.toFixed(2)} to ${s1.toFixed(2)} s in ${((w1 - w0) / 1000).toFixed(2)} s`);
    return slopes[Math.floor(slopes.length / 2)];
  };
  const r1 = await rate(1);
  const r4 = await rate(4);
  // Wide bounds: a function check (is 4x four times 1x, not 1x or 16x), not a timing goal,
  // and the page's clock is all there is to time it by on a loaded machine.
  check(Math.abs(r1 - 1) < 0.3, `1x plays ${r1.toFixed(2)} simulated s per s`);
  check(Math.abs(r4 / r1 - 4) < 0.9, `4x advances simulated time ${(r4 / r1).toFixed(2)} times as fast as 1x`);
  await page.screenshot({ path: join(artifacts, "replay.png") });

  // Pause holds the time; a step moves one recorded frame.
  await page.click("#play");
  await page.waitForFunction(() => window.aerie.playback?.playing === false, null, { timeout: 30000, polling: 100 });
  // The frame at the paused time reaches the page after the answer to the pause.
  await page.waitForFunction(() => Math.abs(window.aerie.time_s - window.aerie.playback.time_s) < 0.021, null, { timeout: 30000, polling: 100 });
  const held = await page.evaluate(() => window.aerie.time_s);
  await page.waitForTimeout(700);
  check(await page.evaluate((t) => window.aerie.time_s === t, held), `pause holds t = ${held} s`);
  await page.click("#step");
  await page.waitForFunction((t) => window.aerie.time_s > t, held, { timeout: 30000, polling: 100 });
  const stepped = await page.evaluate(() => window.aerie.time_s);
  const period = 1 / hello.frame_rate_hz; // the recorded rate (the run's, over --record-every)
  check(Math.abs(stepped - held - period) < 1e-6, `a step moves one recorded frame (${held} -> ${stepped} s, period ${period} s)`);
  await page.click("#step-back");
  await page.waitForFunction((t) => window.aerie.time_s < t, stepped, { timeout: 30000, polling: 100 });
  const back = await page.evaluate(() => window.aerie.time_s);
  check(Math.abs(back - held) < 1e-6, `a step back returns to ${held} s (${back} s)`);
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
