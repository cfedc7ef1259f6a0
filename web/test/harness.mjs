// What the browser tests share: starting aerie and waiting for its viewer URL, launching
// Debian's chromium headless with a fresh profile (never a downloaded browser), and checks.
import { spawn } from "node:child_process";
import { mkdtempSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { chromium } from "playwright-core";

export class Checks {
  passes = 0;
  failures = 0;
  check(ok, what) {
    if (ok) this.passes++;
    else this.failures++;
    console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  }
  fail(what) {
    this.check(false, what);
  }
  // The closing line ctest matches, and the exit code.
  finish() {
    console.log(`${this.passes} passed, ${this.failures} failed`);
    process.exit(this.failures === 0 && this.passes > 0 ? 0 : 1);
  }
}

// Starts aerie and resolves with the viewer URL it prints and the number of players.
export function startAerie(aerie, args, cwd) {
  const child = spawn(aerie, args, { cwd, stdio: ["ignore", "pipe", "pipe"] });
  let out = "";
  let err = "";
  const ready = new Promise((resolveReady, reject) => {
    const timer = setTimeout(() => reject(new Error(`aerie printed no viewer URL in 60 s:\n${out}\n${err}`)), 60000);
    child.stdout.on("data", (d) => {
      out += d;
      const url = out.match(/^viewer: (http:\/\/\S+)$/m);
      const players = out.match(/: (\d+) players/);
      if (url) {
        clearTimeout(timer);
        resolveReady({ url: url[1], players: players ? Number(players[1]) : undefined });
      }
    });
    child.stderr.on("data", (d) => (err += d));
    child.on("exit", (code) => {
      clearTimeout(timer);
      reject(new Error(`aerie exited (${code}) before the viewer was up:\n${out}\n${err}`));
    });
  });
  const exited = new Promise((r) => child.on("exit", (code) => r({ code, out, err })));
  return { child, ready, exited, output: () => ({ out, err }) };
}

export async function launchBrowser(viewport = { width: 1280, height: 800 }) {
  const profile = mkdtempSync(join(tmpdir(), "aerie-chromium-"));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: "/usr/bin/chromium",
    headless: true,
    viewport,
    args: [
      "--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader",
      "--disable-background-networking", "--disable-component-update", "--disable-sync",
      "--no-first-run", "--disable-quic",
    ],
  });
  return { context, profile };
}

