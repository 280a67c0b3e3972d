// The npm package as a user gets it: target/npm/pads-web-<version>.tgz (`make npm-package`)
// installed with `npm install ./pads-web-<version>.tgz --offline` into an empty temporary
// project, then
//  - a TypeScript consumer compiled with `tsc --strict` against the installed package's
//    declarations (the pinned typescript of tests/typecheck) and run in Node: `Pads.create()`
//    loads the wasm from the package's own file;
//  - a page importing the installed package through an import map (no bundler), served by
//    scripts/serve.py and loaded in Debian's Chromium (playwright-core).
// What is compared with what: the sighting count, largest gap and covariance σ both print, and
// the field of the invalid-input error, against the native `pads` CLI for the same scenarios.
// Tolerance: counts and the error field exactly; floats to 1e-12 relative plus 1e-11 absolute,
// the tolerance of the wasm vs native suite (crates/pads-web/tests/web.rs): the wasm build's
// libm differs from the native one in the last bit of some sin/cos/atan2 results, which moves
// the figures by a few ulps.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, execFileSync } from 'node:child_process';
import { mkdtempSync, mkdirSync, readFileSync, writeFileSync, rmSync, readdirSync, symlinkSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const PADS = process.env.PADS_BIN || path.join(ROOT, 'target', 'debug', 'pads');
const TSC = path.join(ROOT, 'tests', 'typecheck', 'node_modules', 'typescript', 'bin', 'tsc');

const SCENARIOS = [{}, { tracker: { gimbal_min_deg: -30, gimbal_max_deg: 30, mag_limit: 4 } }];
const BAD = { tracker: { gimbal_max_deg: 500 } };

/** The figures both consumers print for SCENARIOS and BAD (the same code in TS and the page). */
const CONSUMER = `
import { Pads, validate, type AvailabilityResult, type CovarianceResult } from 'pads-web';

export interface Figures {
  sightings: number;
  maxGapDeg: number;
  meanSigmaArcsec: number[];
}

export async function figures(scenarios: object[], bad: object): Promise<{ runs: Figures[]; errorField: string }> {
  const pads: Pads = await Pads.create();
  const runs = scenarios.map((s) => {
    const a: AvailabilityResult = pads.availability(s);
    const c: CovarianceResult = pads.covariance(s);
    return { sightings: a.sightings.length, maxGapDeg: a.gaps.max_deg, meanSigmaArcsec: Array.from(c.mean_sigma_arcsec) };
  });
  let errorField = '';
  try {
    pads.availability(bad);
  } catch (e) {
    errorField = (e as { field: string }).field;
  }
  if (validate(bad).valid) throw new Error('validate accepted a bad scenario');
  return { runs, errorField };
}
`;

const NODE_MAIN = `
declare const process: { argv: string[] };
import { figures } from './consumer.js';
const scenarios = JSON.parse(process.argv[2]);
const bad = JSON.parse(process.argv[3]);
console.log(JSON.stringify(await figures(scenarios, bad)));
`;

const PAGE = `<!doctype html>
<meta charset="utf-8">
<title>pads-web from the npm package</title>
<link rel="icon" href="data:,">
<script type="importmap">{ "imports": { "pads-web": "./node_modules/pads-web/index.js" } }</script>
<script type="module">
  import { figures } from './out/consumer.js';
  window.padsFigures = figures(${JSON.stringify(SCENARIOS)}, ${JSON.stringify(BAD)})
    .catch((e) => ({ failed: String(e && e.stack || e) }));
</script>
`;

let dir;
let server;
let browser;

/** Asserts `got` equals `want`: same structure, numbers to the tolerance in the header. */
function close(got, want, where = '') {
  if (typeof want === 'number' && typeof got === 'number') {
    const tol = 1e-12 * Math.max(Math.abs(got), Math.abs(want)) + 1e-11;
    assert.ok(Math.abs(got - want) <= tol, `${where}: ${got} vs ${want}`);
  } else if (want && typeof want === 'object') {
    assert.equal(typeof got, 'object', where);
    assert.deepEqual(Object.keys(got).sort(), Object.keys(want).sort(), where);
    for (const k of Object.keys(want)) close(got[k], want[k], `${where}.${k}`);
  } else {
    assert.equal(got, want, where);
  }
}

function cli(args, scenario) {
  return JSON.parse(execFileSync(PADS, args, { input: JSON.stringify(scenario), encoding: 'utf8', maxBuffer: 64 << 20 }));
}

function expected() {
  const runs = SCENARIOS.map((s) => {
    const a = cli(['availability'], s);
    const c = cli(['covariance'], s);
    return { sightings: a.sightings.length, maxGapDeg: a.gaps.max_deg, meanSigmaArcsec: c.mean_sigma_arcsec };
  });
  let errorField = '';
  try {
    execFileSync(PADS, ['availability'], { input: JSON.stringify(BAD), stdio: ['pipe', 'pipe', 'pipe'] });
  } catch (e) {
    errorField = JSON.parse(e.stderr.toString()).error.details[0].field;
  }
  return { runs, errorField };
}

before(() => {
  const tgz = readdirSync(path.join(ROOT, 'target', 'npm')).filter((f) => /^pads-web-.*\.tgz$/.test(f));
  assert.equal(tgz.length, 1, 'target/npm/ has one pads-web tarball (make npm-package)');
  dir = mkdtempSync(path.join(tmpdir(), 'pads-npm-'));
  writeFileSync(path.join(dir, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
  writeFileSync(path.join(dir, tgz[0]), readFileSync(path.join(ROOT, 'target', 'npm', tgz[0])));
  execFileSync('npm', ['install', `./${tgz[0]}`, '--offline', '--no-audit', '--no-fund', '--loglevel=error'], { cwd: dir });
  mkdirSync(path.join(dir, 'src'));
  writeFileSync(path.join(dir, 'src', 'consumer.ts'), CONSUMER);
  writeFileSync(path.join(dir, 'src', 'main.ts'), NODE_MAIN);
  writeFileSync(path.join(dir, 'tsconfig.json'), JSON.stringify({
    compilerOptions: {
      strict: true, target: 'es2022', module: 'nodenext', moduleResolution: 'nodenext',
      lib: ['es2022', 'esnext.disposable', 'dom'], outDir: 'out', rootDir: 'src', types: [], skipLibCheck: false,
    },
    include: ['src'],
  }));
  writeFileSync(path.join(dir, 'index.html'), PAGE);
  // scripts/serve.py serves a directory with the page's wasm in pkg/: here, the installed package.
  symlinkSync(path.join('node_modules', 'pads-web'), path.join(dir, 'pkg'));
});

after(async () => {
  if (browser) await browser.close();
  if (server) server.kill('SIGTERM');
  if (dir) rmSync(dir, { recursive: true, force: true });
});

test('the package installs offline and has its files', () => {
  const pkg = JSON.parse(readFileSync(path.join(dir, 'node_modules', 'pads-web', 'package.json'), 'utf8'));
  const cargo = readFileSync(path.join(ROOT, 'Cargo.toml'), 'utf8').match(/^version = "(.+)"$/m)[1];
  assert.equal(pkg.name, 'pads-web');
  assert.equal(pkg.version, cargo);
  assert.equal(pkg.type, 'module');
  assert.equal(pkg.types, './index.d.ts');
  for (const f of pkg.files) readFileSync(path.join(dir, 'node_modules', 'pads-web', f));
});

test('a TypeScript consumer compiles with tsc --strict and gives the CLI numbers in Node', () => {
  execFileSync(process.execPath, [TSC, '-p', 'tsconfig.json'], { cwd: dir, stdio: 'pipe' });
  const out = execFileSync(process.execPath, [path.join(dir, 'out', 'main.js'), JSON.stringify(SCENARIOS), JSON.stringify(BAD)], { cwd: dir, encoding: 'utf8' });
  const got = JSON.parse(out);
  close(got, expected());
  assert.equal(got.errorField, 'tracker.gimbal_max_deg');
});

test('tsc --strict rejects a wrong use of the declarations', () => {
  writeFileSync(path.join(dir, 'src', 'wrong.ts'), "import { Pads } from 'pads-web';\nconst p: Pads = await Pads.create();\nconst n: string = p.availability({}).sightings.length;\n");
  let failed = false;
  try {
    execFileSync(process.execPath, [TSC, '-p', 'tsconfig.json', '--noEmit'], { cwd: dir, stdio: 'pipe' });
  } catch (e) {
    failed = true;
    assert.match(e.stdout.toString(), /wrong\.ts.*TS2322/s);
  } finally {
    rmSync(path.join(dir, 'src', 'wrong.ts'));
  }
  assert.ok(failed, 'tsc accepted a number assigned to a string');
});

test('a page importing the installed package through an import map gives the same numbers', async () => {
  // out/consumer.js is the compiled consumer of the test above (tests run in order).
  server = spawn('python3', [path.join(ROOT, 'scripts', 'serve.py'), '--port', '0', '--dir', dir], { stdio: ['ignore', 'ignore', 'pipe'] });
  const url = await new Promise((resolve, reject) => {
    let buf = '';
    server.stderr.on('data', (d) => {
      buf += d.toString();
      const m = buf.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) resolve(`http://127.0.0.1:${m[1]}/`);
    });
    server.on('exit', (code) => reject(new Error(`serve.py exited ${code}: ${buf}`)));
  });
  browser = await chromium.launch({ executablePath: CHROMIUM, args: ['--no-sandbox'] });
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${url}index.html`);
  const got = await page.evaluate(() => window.padsFigures);
  assert.deepEqual(errors, []);
  assert.equal(got.failed, undefined, got.failed);
  close(got, expected());
});
