// @ts-check
// Chart views: the boxes `#chart-<name>` of the page. Each holds a <canvas> handed over to the
// engine worker (`transferControlToOffscreen`), which draws the chart's SVG straight into it —
// the main thread neither parses nor decodes a chart. The SVG stays the chart's exported form
// (`await chart.svg()`, the SVG/PNG buttons). Sizes are derived from the box's width within
// the engine's bounds, so that every chart draws at every width (a phone too).

import { engine, errorText } from './engine.js';
import { downloadChart } from './charts-io.js';

/** The engine's bounds on a chart's size (pads-charts WIDTH_RULE, HEIGHT_RULE), px. Sizes are
 *  clamped into them, so that a narrower bound set there still works here. */
export const CHART_BOUNDS = { width: [200, 4000], height: [150, 4000] };
/** Charts are laid out at least this wide and scaled down to a narrower box (a phone): the
 *  charts' captions, legends and tick labels are laid out for desktop widths and collide
 *  below about this width (text then shows at 70–90 % of its size). */
const MIN_LAYOUT_WIDTH_PX = 400;
/** On a box narrower than this (a phone held upright) charts are drawn taller. */
const NARROW_PX = 560;
const NARROW_ASPECT_FACTOR = 1.3;

/** @typedef {{width: number, height: number, cssWidth: number, dpr: number}} Layout */

/** @param {number} v @param {number[]} range */
const clamp = (v, [lo, hi]) => Math.min(hi, Math.max(lo, v));

/**
 * The chart size for a box `cssWidth` CSS px wide: the layout width (10-px steps, within the
 * bounds), the height from the aspect ratio (taller on a narrow box), within the bounds.
 * @param {number} cssWidth @param {number} aspect @returns {Layout}
 */
export function chartLayout(cssWidth, aspect) {
  const css = cssWidth > 0 ? cssWidth : 800;
  const width = clamp(Math.max(MIN_LAYOUT_WIDTH_PX, Math.round(css / 10) * 10), CHART_BOUNDS.width);
  const a = css < NARROW_PX ? aspect * NARROW_ASPECT_FACTOR : aspect;
  const height = clamp(Math.round(width * a), CHART_BOUNDS.height);
  return { width, height, cssWidth: Math.min(css, width * 4), dpr: Math.min(3, window.devicePixelRatio || 1) };
}

/** Every chart view by name (for the downloads, the tests and the console). */
export const charts = /** @type {Map<string, ChartView>} */ (new Map());

/** Called (debounced) when a chart box changes its layout width. */
let onResize = () => {};
/** @param {() => void} f */
export function whenChartsResize(f) {
  onResize = f;
}
let resizeTimer = 0;
const resizes = new ResizeObserver((entries) => {
  let changed = false;
  for (const e of entries) {
    const view = [...charts.values()].find((c) => c.box === e.target);
    if (!view) continue;
    const w = e.contentRect.width;
    if (view.width && chartLayout(w, view.aspect).width !== chartLayout(view.width, view.aspect).width) changed = true;
    view.width = w;
  }
  if (changed) {
    clearTimeout(resizeTimer);
    resizeTimer = window.setTimeout(() => onResize(), 150);
  }
});

/** More view fields of a chart, by chart name (guide.js: `b2_case` on the attitude chart).
 * @type {Map<string, () => Record<string, unknown>>} */
export const viewExtras = new Map();

export class ChartView {
  /** @param {string} name the box is `#chart-<name>` @param {number} aspect height / width */
  constructor(name, aspect) {
    this.name = name;
    this.aspect = aspect;
    this.box = /** @type {HTMLElement} */ (document.getElementById(`chart-${name}`));
    /** @type {HTMLCanvasElement | null} */
    this.canvas = null;
    /** what is shown: 'canvas', 'image' (fallback), 'note' or '' */
    this.showing = '';
    /** the layout of the chart on screen */
    this.drawn = /** @type {Layout | null} */ (null);
    /** the box's width, CSS px, as last observed (no forced layout to read it) */
    this.width = 0;
    /** set by interactive.js: readout, zoom and the chart's name and view
     * @type {{chartName: () => string, spec: () => Record<string, unknown>, drawn: (layout: any, doc: unknown) => void} | null} */
    this.interactive = null;
    /** @type {{runner: import('./engine.js').WorkerRunner, chart: string, doc: unknown, spec: Record<string, unknown>, layout: any} | null} */
    this.source = null;
    /** called when a source is set (interactive.js) @type {(s: any) => void} */
    this.onSource = () => {};
    /** extra fields of the chart's view (simulation.js) @type {(() => Record<string, unknown>) | null} */
    this.viewExtra = null;
    charts.set(name, this);
    resizes.observe(this.box);
  }

  /** The layout for the box's width. */
  layout() {
    return chartLayout(this.width || this.box.clientWidth, this.aspect);
  }

  /** The canvas, created and handed to the engine worker on first use. */
  ensureCanvas() {
    if (this.canvas) return this.canvas;
    const c = document.createElement('canvas');
    c.setAttribute('role', 'img');
    c.setAttribute('aria-label', this.box.getAttribute('aria-label') || this.name);
    c.dataset.testid = 'chart-canvas';
    this.box.textContent = '';
    this.box.appendChild(c);
    const off = c.transferControlToOffscreen();
    engine.call('attachCanvas', [this.name, off], { transfer: [off] });
    this.canvas = c;
    return c;
  }

  /**
   * Draws the engine chart `method(...args, width, height)`; resolves with the worker's reply
   * (times), rejects with the engine's error (the box then shows it as a note).
   * @param {string} method @param {unknown[]} args @param {{lane?: string, seq?: number}} [opts]
   * @param {Layout} [layout]
   */
  async draw(method, args, opts = {}, layout = this.layout()) {
    this.ensureCanvas();
    // An interactive chart (interactive.js) is drawn by name in its view (zoom), and keeps its layout.
    const iv = this.interactive;
    // An overlay chart's pinned designs (args[1], pins.js) travel in the view.
    const pins = Array.isArray(args[1]) && args[1].length ? { pins: args[1] } : {};
    // Layers of other modules in the view (guide.js: the printed App. B.2 σ).
    Object.assign(pins, viewExtras.get(this.name)?.() || {});
    const reply = iv
      ? await engine.post('drawView', [this.name, iv.chartName(), args[0], { ...iv.spec(), ...pins }, layout], opts)
      : await engine.post('drawChart', [this.name, method, args, layout], opts);
    this.shown(reply.ok, layout);
    if (iv) iv.drawn(reply.ok.chartLayout, args[0]);
    return reply;
  }

  /** Draws an SVG made by another worker. @param {string} svg @param {Layout} [layout] */
  async drawSvg(svg, layout = this.layout()) {
    this.ensureCanvas();
    const reply = await engine.post('drawSvg', [this.name, svg, layout], {});
    this.shown(reply.ok, layout);
    return reply;
  }

  /** A chart drawn from another worker's engine (sweep, comparison, Monte-Carlo): where its
   * picks and zoomed redraws go (interactive.js).
   * @param {{runner: import('./engine.js').WorkerRunner, chart: string, doc: unknown, spec: Record<string, unknown>, layout: any}} source */
  setSource(source) {
    this.source = source;
    this.onSource(source);
  }

  /** @param {{svg?: string, width?: number, height?: number}} r @param {Layout} layout */
  shown(r, layout) {
    const c = /** @type {HTMLCanvasElement} */ (this.canvas);
    this.drawn = layout;
    if (r.svg) {
      this.showImage(r.svg);
      return;
    }
    c.style.aspectRatio = `${r.width} / ${r.height}`;
    this.show('canvas');
  }

  /** @param {'canvas' | 'image' | 'note'} what */
  show(what) {
    if (this.showing === what) return;
    this.showing = what;
    // Its export buttons work when a chart is shown.
    for (const b of downloadButtons(this.name)) b.disabled = what === 'note';
    for (const el of /** @type {HTMLElement[]} */ ([...this.box.children])) {
      el.hidden = !(what === 'canvas' ? el === this.canvas : el.dataset.kind === what);
    }
  }

  /** The SVG as an image (the slow path, for SVG the canvas painter does not know). @param {string} svg */
  showImage(svg) {
    let img = /** @type {HTMLImageElement | null} */ (this.box.querySelector('img'));
    if (!img) {
      img = document.createElement('img');
      img.dataset.kind = 'image';
      img.alt = this.box.getAttribute('aria-label') || this.name;
      this.box.appendChild(img);
    }
    if (img.src) URL.revokeObjectURL(img.src);
    img.src = URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' }));
    this.show('image');
  }

  /** A note (as text) in place of the chart. @param {string} text */
  showNote(text) {
    let p = /** @type {HTMLElement | null} */ (this.box.querySelector('[data-kind="note"]'));
    if (!p) {
      p = document.createElement('p');
      p.className = 'note';
      p.dataset.kind = 'note';
      p.dataset.testid = 'chart-error';
      this.box.appendChild(p);
    }
    p.textContent = text;
    this.drawn = null;
    this.show('note');
    engine.call('clearChart', [this.name]).catch(() => {});
  }

  /** @param {unknown} e */
  showError(e) {
    this.showNote(errorText(e));
  }

  /** The SVG on screen, or null. @returns {Promise<string | null>} */
  svg() {
    return this.showing === 'note' || !this.showing ? Promise.resolve(null) : engine.call('chartSvg', [this.name]);
  }
}

/** Wires every `[data-download]` (`[data-enc-download]`) button: SVG or PNG (`data-format`)
 *  of the chart it names. */
export function wireChartDownloads() {
  const buttons = document.querySelectorAll('[data-download], [data-enc-download]');
  for (const b of /** @type {HTMLButtonElement[]} */ ([...buttons])) {
    const name = b.dataset.download || b.dataset.encDownload || '';
    const box = document.getElementById(`chart-${name}`);
    const what = box?.getAttribute('aria-label') || box?.closest('section')?.querySelector('h2')?.textContent || name;
    b.setAttribute('aria-label', `Download the chart “${what}” as ${(b.dataset.format || 'svg').toUpperCase()}`);
    // Disabled until the chart is drawn (ChartView.show).
    b.disabled = charts.get(name)?.showing !== 'canvas' && charts.get(name)?.showing !== 'image';
    b.addEventListener('click', async () => {
      const c = charts.get(b.dataset.download || b.dataset.encDownload || '');
      if (!c) return;
      const svg = await c.svg();
      if (svg) downloadChart(svg, c.name, b.dataset.format || 'svg');
    });
  }
}

/** The export buttons of the chart `name`. @param {string} name @returns {HTMLButtonElement[]} */
function downloadButtons(name) {
  return /** @type {HTMLButtonElement[]} */ ([...document.querySelectorAll(`[data-download="${name}"], [data-enc-download="${name}"]`)]);
}

/**
 * Names a section's table downloads for assistive technology ("Download the Compare trackers
 * table as CSV") and enables them when their result exists.
 * @param {string[]} ids the buttons' ids @param {boolean} ready whether the result exists
 */
export function tableDownloads(ids, ready) {
  for (const id of ids) {
    const b = /** @type {HTMLButtonElement | null} */ (document.getElementById(id));
    if (!b) continue;
    if (!b.hasAttribute('aria-label')) {
      // The visible text ("CSV", "Δ JSON") is part of the name (WCAG 2.5.3).
      const h = b.closest('section')?.querySelector('h2')?.textContent || id;
      b.setAttribute('aria-label', `Download the ${h} table as ${b.textContent?.trim() || (/json$/i.test(id) ? 'JSON' : 'CSV')}`);
    }
    b.disabled = !ready;
  }
}

window.padsCharts = {
  /** @param {string} name */
  svg: (name) => charts.get(name)?.svg() ?? Promise.resolve(null),
  charts,
};
