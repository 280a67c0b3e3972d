// A/B benchmark of two builds of the page (BENCHMARKS.md "Web tool"): alternating, a fresh
// browser per load, 1440×900: the first full render (navigation → every view drawn, the page's
// window.padsLoad) and ten edits of the magnitude limit (3.5 ↔ 3.6) per load — the main
// thread blocked by the input event, the charts in the viewport shown, the whole page shown.
// "before" is the page whose engine ran on the main thread (charts as images: shown when
// decoded and painted); "after" the worker page (window.padsState.breakdown). Not a test.
//
//   python3 scripts/serve.py --port 8732 --dir OLD/www & python3 scripts/serve.py --port 8731 &
//   N=4 node tests/e2e/ab-page.mjs http://127.0.0.1:8732/ http://127.0.0.1:8731/
// AB_WORKERS=1 measures both pages as worker pages (two builds of today's page).
import { chromium } from 'playwright-core';
const [before, after] = process.argv.slice(2);
if (!before || !after) throw new Error('usage: node ab-page.mjs URL_BEFORE URL_AFTER');
const SITES = { before, after };
const N = Number(process.env.N || 4);
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const res = { before: { load: [], charts: [], whole: [], blocked: [] }, after: { load: [], charts: [], whole: [], blocked: [] } };
for (let k = 0; k < N; k++) {
  for (const which of ['before', 'after']) {
    const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', args: ['--no-sandbox', '--disable-gpu'] });
    const page = await browser.newPage({ viewport: { width: 1440, height: 900 } });
    await page.goto(SITES[which]);
    await page.waitForSelector('body[data-ready="true"]', { timeout: 60000 });
    res[which].load.push(await page.evaluate(() => window.padsLoad.navigationToFirstChartMs)); console.log(which, JSON.stringify(await page.evaluate(() => window.padsLoad)));
    await page.waitForTimeout(500);
    const mode = which === 'before' && !process.env.AB_WORKERS ? 'before' : 'after';
    const r = await page.evaluate(async (which) => {
      const el = document.getElementById('mag-limit');
      const frame = () => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
      const out = [];
      for (let i = 0; i < 10; i++) {
        el.value = i % 2 ? '3.5' : '3.6';
        const t0 = performance.now();
        el.dispatchEvent(new Event('input', { bubbles: true }));
        const blocked = performance.now() - t0;
        if (which === 'before') {
          // The charts are images of their SVG: shown when decoded and painted.
          const imgs = [...document.querySelectorAll('.chart img')];
          const inView = imgs.filter((im) => im.getBoundingClientRect().top < innerHeight);
          await Promise.all(inView.map((im) => im.decode().catch(() => {})));
          await frame();
          const charts = performance.now() - t0;
          await Promise.all(imgs.map((im) => im.decode().catch(() => {})));
          await frame();
          out.push({ blocked, charts, whole: performance.now() - t0 });
        } else {
          const rev = window.padsState.revision;
          while (window.padsState.renderedRevision < rev) await new Promise((r) => setTimeout(r, 0));
          await frame();
          const b = window.padsState.breakdown;
          out.push({ blocked, charts: b.viewportChartsMs, whole: performance.now() - t0 });
        }
        await new Promise((r) => setTimeout(r, 50));
      }
      return out;
    }, mode);
    res[which].charts.push(...r.map((x) => x.charts));
    res[which].whole.push(...r.map((x) => x.whole));
    res[which].blocked.push(...r.map((x) => x.blocked));
    await browser.close();
  }
}
for (const w of ['before', 'after']) {
  const x = res[w];
  console.log(w, JSON.stringify({ firstRenderMs: median(x.load), firstRenderRange: [Math.min(...x.load), Math.max(...x.load)].map(Math.round),
    chartsInViewMs: median(x.charts), wholePageMs: median(x.whole), mainThreadBlockedMs: median(x.blocked), blockedMaxMs: Math.max(...x.blocked) }));
}
