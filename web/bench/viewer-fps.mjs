// Benchmark: the viewer's frame rate in headless Chromium (Debian's, software WebGL through
// SwiftShader, as on a machine without a GPU) while aerie streams a swarm of UAVs that move.
// A figure, not a test: it prints a table and fails only when it cannot measure.
//
//   node web/bench/viewer-fps.mjs [build/bin/aerie] [--sizes 67,500,2000] [--seconds 10]
import { rmSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { launchBrowser, startAerie } from "../test/harness.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const source = resolve(here, "..", "..");
const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : fallback;
};
const aerie = resolve(args.find((a) => !a.startsWith("--") && !/^[\d,]+$/.test(a)) ?? join(source, "build", "bin", "aerie"));
const sizes = option("--sizes", "2000").split(",").map(Number);
const seconds = Number(option("--seconds", "10"));
const query = option("--query", "");

const browser = await launchBrowser();
const context = browser.context;
const rows = [];
try {
  for (const size of sizes) {
    const run = startAerie(aerie, ["run", join(here, "swarm.epp"), "-D", `SWARM_SIZE=${size}`,
      "--duration", "0", "--realtime", "--quiet", "--view", "127.0.0.1:0"], source);
    const { url } = await run.ready;
    const child = run.child;
    try {
      const page = await context.newPage();
      await page.goto(url + query);
      await page.waitForFunction((n) => window.aerie?.drawn === n, size, { timeout: 60000, polling: 100 });
      await page.waitForTimeout(2000); // warm up
      const r = await page.evaluate(async (s) => {
        const a = window.aerie;
        const f0 = a.frames_received, t0 = a.time_s;
        let frames = 0;
        const start = performance.now();
        await new Promise((done) => {
          const tick = () => {
            frames++;
            if (performance.now() - start < s * 1000) requestAnimationFrame(tick);
            else done();
          };
          requestAnimationFrame(tick);
        });
        const wall = (performance.now() - start) / 1000;
        return { fps: frames / wall, messages: (a.frames_received - f0) / wall, sim: (a.time_s - t0) / wall, drawn: a.drawn,
          ...a.timing };
      }, seconds);
      rows.push({ size, ...r });
      await page.close();
    } finally {
      child.kill("SIGINT");
      await run.exited;
    }
  }
} finally {
  await context.close();
  rmSync(browser.profile, { recursive: true, force: true });
}
console.log(`viewer frame rate, headless Chromium (SwiftShader), 1280x800, ${seconds} s each`);
console.log("UAVs  drawn  render fps  frame messages/s  sim s per wall s  decode ms  update ms  render ms");
for (const r of rows) {
  console.log(`${String(r.size).padStart(4)}  ${String(r.drawn).padStart(5)}  ${r.fps.toFixed(1).padStart(10)}  ${r.messages.toFixed(1).padStart(16)}  ${r.sim.toFixed(2).padStart(16)}  ${r.decode_ms.toFixed(2).padStart(9)}  ${r.update_ms.toFixed(2).padStart(9)}  ${r.render_ms.toFixed(2).padStart(9)}`);
}
