// Shared pieces of the page tests: the server (scripts/serve.py on a free port), the CLI (the
// reference every page figure is compared with), a browser on Debian's Chromium.

import { execFileSync, spawn } from 'node:child_process';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const OUT = path.join(ROOT, 'target', 'e2e');
export const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
/** The CLI's debug build (scripts/test-e2e.sh builds it): faster than `cargo run` per call. */
export const PADS = path.join(ROOT, 'target', 'debug', 'pads');

/** `pads ARGS` with `scenario` on standard input; its JSON output. */
export function cli(args, scenario) {
  const out = execFileSync(PADS, args, {
    cwd: ROOT,
    input: scenario === undefined ? '' : JSON.stringify(scenario),
    encoding: 'utf8',
    maxBuffer: 64 << 20,
  });
  return JSON.parse(out);
}

/** scripts/serve.py on a free port: `{proc, url}`. */
export function startServer() {
  return new Promise((resolve, reject) => {
    const p = spawn('python3', [path.join(ROOT, 'scripts', 'serve.py'), '--port', '0'], {
      stdio: ['ignore', 'ignore', 'pipe'],
    });
    let buf = '';
    const onData = (d) => {
      buf += d.toString();
      const m = buf.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) {
        p.stderr.off('data', onData);
        p.stderr.resume();
        resolve({ proc: p, url: `http://127.0.0.1:${m[1]}/` });
      }
    };
    p.stderr.on('data', onData);
    p.on('exit', (code) => reject(new Error(`serve.py exited (${code}): ${buf}`)));
  });
}

/** A headless Chromium (no sandbox: containers) and the console errors of its pages. */
export async function launch() {
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: ['--no-sandbox', '--disable-gpu'] });
  const consoleErrors = [];
  const watch = (page) => {
    page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
    page.on('pageerror', (e) => consoleErrors.push(String(e)));
    return page;
  };
  return { browser, consoleErrors, watch };
}

/** Opens the page (a real load even when only the fragment differs) and waits until every
 *  view of the current revision is drawn. */
export async function open(page, url) {
  await page.goto('about:blank');
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 90_000 });
  // Every section loaded (they load with their card otherwise: www/lazy.js).
  await page.evaluate(() => window.padsSections.loadAll());
  await drawn(page);
}

/** Waits until every view of the current revision is drawn. */
export function drawn(page) {
  return page.waitForFunction(() => window.padsState.renderedRevision >= window.padsState.revision, null, { timeout: 90_000 });
}

/** Polls `f(arg)` in `page` every 100 ms until it returns a truthy value; that value (an error
 *  naming `what` after `timeoutMs`). */
export async function pollUntil(page, f, arg, what, timeoutMs = 60_000) {
  const t0 = Date.now();
  for (;;) {
    const v = await page.evaluate(f, arg);
    if (v) return v;
    if (Date.now() - t0 > timeoutMs) throw new Error(`timed out waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 100));
  }
}
