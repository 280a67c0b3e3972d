// @ts-check
// Interactive charts: a readout beside every chart (hover, touch, or focus and the arrow keys),
// zoom and pan of the time axes (wheel, drag, pinch; +/− keys; a reset button), and the sky's
// switch between the orbit frame and the celestial RA/Dec map.
//
// The readout is the engine's own `pick` of the chart drawn (Pads.pickChart): the engine
// worker keeps what it drew (`drawView`), so a pick is one small call there, latest wins (a
// lane per chart). Charts drawn in their own worker (sweep, comparison, Monte-Carlo) pick and
// redraw in that worker (`ChartView.source`). Zoomed views are redrawn in the worker with the
// view's x range (`Pads.chart(name, doc, {x_min, x_max, …})`); the layout sent back with each
// drawing maps pixels to data for the zoom. The box's `data-x-range` is the x range drawn.

import { charts } from './charts.js';
import { engine, isOvertaken } from './engine.js';
import { fmt } from './tables.js';

/** @typedef {import('./charts.js').ChartView} ChartView */
/** @typedef {import('./pkg/pads_web.js').ChartLayout} ChartLayout */
/** @typedef {import('./pkg/pads_web.js').PanelLayout} PanelLayout */

/** Charts whose x axis zooms (Pads.chart accepts an x range for them). */
const ZOOMABLE = new Set(['attitude', 'gaps', 'sweep', 'heads', 'two-axis']);
/** Page chart box → engine chart name. */
const ENGINE_CHARTS = /** @type {Record<string, string>} */ ({
  sky: 'sky', gaps: 'gaps', attitude: 'attitude', gyro: 'gyro', heads: 'heads', 'two-axis': 'two-axis',
});
const SOURCE_CHARTS = ['sweep', 'compare', 'montecarlo', 'simulation'];
const WHEEL_FACTOR = 1.25;

/** @param {number} v @param {number} d */
const n = (v, d) => fmt(v, d);
/** @param {number[] | null | undefined} a @param {number} d @param {string} unit */
const axes = (a, d, unit) => (a ? `roll ${n(a[0], d)}${unit}, pitch ${n(a[1], d)}${unit}, yaw ${n(a[2], d)}${unit}` : '—');

/** A star readout in words. @param {any} s */
function starText(s) {
  const head = `${s.name} (${s.catalog_id}), mag ${n(s.mag, 2)}, RA ${n(s.ra_deg, 2)}°, Dec ${n(s.dec_deg, 2)}°`;
  if (!s.sightings.length) return `${head}; not sighted`;
  const seen = s.sightings.map((/** @type {any} */ x) => `t = ${n(x.t_s, 0)} s (orbit angle ${n(x.orbit_angle_deg, 1)}°), gimbal ${n(x.gimbal_relative_deg, 2)}°`);
  return `${head}; sighted at ${seen.join('; ')}`;
}

/**
 * The readout of chart `name` in words.
 * @param {string} name @param {any} r @returns {string}
 */
export function describe(name, r) {
  if (!r) return 'outside the plots';
  switch (name) {
    case 'attitude': {
      const u = r.nearest_update ? `; nearest update #${r.nearest_update.index + 1} at ${n(r.nearest_update.t_h, 3)} h` : '';
      const e = r.simulated && r.simulated.error_arcsec ? `; simulated error ${axes(r.simulated.error_arcsec, 2, '″')}` : '';
      if (r.panel === 'bias') return `t = ${n(r.t_h, 3)} h: bias σ ${axes(r.bias_sigma_deg_per_h, 5, ' °/h')}${e}${u}`;
      return `t = ${n(r.t_h, 3)} h: σ ${axes(r.sigma_arcsec, 2, '″')} (RSS ${n(r.rss_arcsec, 2)}″)${e}${u}`;
    }
    case 'simulation':
      return r.category === 'nees'
        ? `mean NEES / dof ${n(r.value, 3)} (95 % interval ${n(r.bounds_95[0], 3)}–${n(r.bounds_95[1], 3)})`
        : `${r.category}: RMS error ${n(r.error_rms_arcsec, 3)}″, covariance σ ${n(r.covariance_sigma_arcsec, 3)}″, ratio ${n(r.value, 3)} (95 % interval ${n(r.bounds_95[0], 3)}–${n(r.bounds_95[1], 3)})`;
    case 'sky':
      return r.star ? starText(r.star) : `orbit frame longitude ${n(r.orbit_lon_deg, 1)}°, latitude ${n(r.orbit_lat_deg, 1)}°`;
    case 'celestial':
      return r.star ? starText(r.star) : `RA ${n(r.ra_deg, 1)}°, Dec ${n(r.dec_deg, 1)}°`;
    case 'gaps':
      if (r.panel === 'histogram') {
        return r.bin ? `gaps of ${n(r.bin.lower_deg, 1)}–${n(r.bin.upper_deg, 1)}°: ${r.bin.count}` : `gap ${n(r.gap_deg, 1)}°: no bin`;
      }
      if (!r.nearest) return `orbit angle ${n(r.orbit_angle_deg, 1)}°, gimbal ${n(r.gimbal_relative_deg, 1)}°`;
      return `${r.nearest.name} (HIP ${r.nearest.id}), mag ${n(r.nearest.mag, 2)}: sighted at t = ${n(r.nearest.sighting.t_s, 0)} s `
        + `(orbit angle ${n(r.nearest.sighting.orbit_angle_deg, 2)}°), gimbal ${n(r.nearest.sighting.gimbal_relative_deg, 2)}°, `
        + `gap after ${n(r.nearest.sighting.gap_after_deg, 2)}°`;
    case 'gyro': {
      const sym = r.panel === 'allan' ? 'τ' : 't';
      const unit = r.panel === 'allan' ? ' °/h' : '″';
      const vals = r.curves.map((/** @type {any} */ c) => `${c.label} ${c.value == null ? '—' : c.value.toPrecision(3)}${unit}`);
      return `${sym} = ${r.x_s.toPrecision(3)} s: ${r.panel === 'allan' ? 'Allan deviation' : 'σ_θ'} ${vals.join(', ')}`;
    }
    case 'sweep':
      return `day ${r.day.day}: ${r.day.count} sightings per orbit, largest gap ${n(r.day.max_gap_deg, 2)}°`;
    case 'compare':
      return `${r.label}${r.axis ? ` ${r.axis}` : ''}: mean σ ${axes(r.kind.mean_sigma_arcsec, 2, '″')}; budget ${axes(r.kind.budget_total_arcsec, 2, '″')}`;
    case 'montecarlo': {
      const u = r.update;
      return `update #${r.index + 1} at ${n(r.t_h, 3)} h: sample RMS ${axes(u.sample_post_rms_arcsec, 2, '″')} vs σ ${axes(u.covariance_post_sigma_arcsec, 2, '″')}; NEES ${n(u.nees_post, 2)}`;
    }
    case 'heads': {
      const at = `orbit angle ${n(r.orbit_angle_deg, 1)}° (t = ${n(r.t_s, 0)} s)`;
      const stars = `stars in field ${r.stars_in_field.map((/** @type {number} */ s, /** @type {number} */ i) => `head ${i + 1}: ${s}`).join(', ')}`;
      if (r.head == null) return `${at}: ${stars}`;
      const o = r.outage
        ? `outage (${r.outage.cause.replace(/_/g, ' ')}) ${n(r.outage.start_deg, 1)}–${n(r.outage.end_deg, 1)}°, ${n(r.outage.duration_s, 0)} s`
        : 'attitude available';
      return `head ${r.head + 1} at ${at}: ${o}; ${stars}`;
    }
    case 'two-axis': {
      const u = r.update;
      if (!u) return `orbit angle ${n(r.orbit_angle_deg, 1)}°: no update`;
      return `update at t = ${n(u.t_s, 0)} s (orbit angle ${n(u.orbit_angle_deg, 1)}°): ${u.star} (HIP ${u.id}), mag ${n(u.mag, 2)}, `
        + `outer ${n(u.outer_deg, 2)}°, inner ${n(u.inner_deg, 2)}°, of ${u.candidates} candidates`;
    }
    default:
      return JSON.stringify(r);
  }
}

/** The panel of a layout under chart pixel (x, y). @param {ChartLayout} l @param {number} x @param {number} y */
const panelAt = (l, x, y) => l.panels.find((p) => x >= p.plot_px.left && x <= p.plot_px.left + p.plot_px.width
  && y >= p.plot_px.top && y <= p.plot_px.top + p.plot_px.height);
/** Data x of pixel px on a (linear) axis. @param {PanelLayout} p @param {number} px */
const dataX = (p, px) => p.x.lo + ((px - p.x.px_at_lo) / (p.x.px_at_hi - p.x.px_at_lo)) * (p.x.hi - p.x.lo);

class Interactive {
  /** @param {ChartView} view @param {string} chartName */
  constructor(view, chartName) {
    this.view = view;
    this.name = chartName;
    /** the x range shown, or null (the whole range) @type {[number, number] | null} */
    this.xRange = null;
    /** the whole x range (from a drawing without a range) @type {[number, number] | null} */
    this.full = null;
    /** @type {ChartLayout | null} */
    this.layout = null;
    /** @type {unknown} */
    this.doc = null;
    /** the readout point, chart px @type {{x: number, y: number} | null} */
    this.point = null;
    this.seq = 0;
    this.zoomSeq = 0;
    /** active pointers (pinch) @type {Map<number, {x: number, y: number}>} */
    this.pointers = new Map();
    /** @type {{x: number, range: [number, number]} | null} */
    this.drag = null;
    const box = view.box;
    box.tabIndex = 0;
    box.classList.add('interactive');
    this.marker = document.createElement('span');
    this.marker.className = 'chart-marker';
    this.marker.hidden = true;
    this.readout = document.createElement('p');
    this.readout.className = 'chart-readout';
    this.readout.dataset.testid = 'chart-readout';
    this.readout.dataset.chart = view.name;
    this.readout.setAttribute('aria-live', 'polite');
    this.readout.textContent = 'Hover or touch the chart (or focus it and use the arrow keys) to read its values.';
    box.after(this.readout);
    if (ZOOMABLE.has(chartName)) {
      const bar = document.createElement('div');
      bar.className = 'row buttons zoom-bar';
      const reset = document.createElement('button');
      reset.type = 'button';
      reset.textContent = 'Reset zoom';
      reset.dataset.testid = 'zoom-reset';
      reset.dataset.chart = view.name;
      reset.disabled = true;
      reset.addEventListener('click', () => this.setRange(null));
      const hint = document.createElement('span');
      hint.className = 'hint';
      hint.textContent = 'wheel, drag or pinch to zoom and pan the time axis; + / − keys';
      bar.append(reset, hint);
      this.readout.after(bar);
      this.resetButton = reset;
      box.style.touchAction = 'pan-y';
    }
    if (SOURCE_CHARTS.includes(view.name)) {
      view.onSource = (s) => this.drawn(s.layout, s.doc);
    } else {
      view.interactive = {
        chartName: () => this.name,
        spec: () => this.spec(),
        drawn: (layout, doc) => this.drawn(layout, doc),
      };
    }
    this.wire();
  }

  /** The view sent with a drawing: the layers a feature adds (the attitude chart's simulated
   *  error, simulation.js) and the x range, if zoomed. */
  spec() {
    const extra = this.view.viewExtra ? this.view.viewExtra() : {};
    return this.xRange ? { ...extra, x_min: this.xRange[0], x_max: this.xRange[1] } : extra;
  }

  /** A drawing arrived. @param {ChartLayout} layout @param {unknown} doc */
  drawn(layout, doc) {
    this.layout = layout;
    this.doc = doc;
    const p = layout.panels[0];
    if (p && ZOOMABLE.has(this.name)) {
      if (!this.xRange) this.full = [p.x.lo, p.x.hi];
      this.view.box.dataset.xRange = `${p.x.lo},${p.x.hi}`;
    }
    if (this.resetButton) this.resetButton.disabled = !this.xRange;
    if (this.point) this.pick(this.point.x, this.point.y);
  }

  /** The element showing the chart (canvas or image). */
  surface() {
    const v = this.view;
    return /** @type {HTMLElement | null} */ (v.showing === 'image' ? v.box.querySelector('img') : v.canvas);
  }

  /** Chart pixel of a client position, or null. @param {number} cx @param {number} cy */
  toChart(cx, cy) {
    const el = this.surface();
    if (!el || !this.layout) return null;
    const r = el.getBoundingClientRect();
    if (r.width <= 0 || r.height <= 0) return null;
    return { x: ((cx - r.left) / r.width) * this.layout.width_px, y: ((cy - r.top) / r.height) * this.layout.height_px };
  }

  /** Reads the chart at chart pixel (x, y) (latest wins). @param {number} x @param {number} y */
  async pick(x, y) {
    if (!this.layout) return;
    this.point = { x, y };
    this.placeMarker();
    const seq = ++this.seq;
    const lane = { lane: `pick-${this.view.name}`, seq };
    const src = this.view.source;
    try {
      const r = src
        ? await src.runner.call('pickChart', [src.chart, src.doc, { ...src.spec, ...this.spec(), width: this.layout.width_px, height: this.layout.height_px }, x, y], lane)
        : await engine.call('pickView', [this.view.name, x, y], lane);
      if (seq !== this.seq) return;
      this.readout.textContent = describe(this.name, r);
      this.readout.dataset.readout = JSON.stringify(r);
      this.readout.dataset.x = String(x);
      this.readout.dataset.y = String(y);
    } catch (e) {
      if (!isOvertaken(e)) this.readout.textContent = String(/** @type {any} */ (e).message || e);
    }
  }

  placeMarker() {
    const el = this.surface();
    if (!el || !this.layout || !this.point) {
      this.marker.hidden = true;
      return;
    }
    if (!this.marker.isConnected) this.view.box.appendChild(this.marker);
    const sx = el.clientWidth / this.layout.width_px;
    const sy = el.clientHeight / this.layout.height_px;
    this.marker.style.left = `${el.offsetLeft + this.point.x * sx}px`;
    this.marker.style.top = `${el.offsetTop + this.point.y * sy}px`;
    this.marker.hidden = false;
  }

  /** Shows `range` (null: all), redrawn in the worker. @param {[number, number] | null} range */
  setRange(range) {
    if (range && this.full) {
      const span = Math.min(range[1] - range[0], this.full[1] - this.full[0]);
      let lo = Math.max(this.full[0], range[0]);
      if (lo + span > this.full[1]) lo = this.full[1] - span;
      range = [lo, lo + span];
      const eps = 1e-9 * (this.full[1] - this.full[0]);
      if (range[0] <= this.full[0] + eps && range[1] >= this.full[1] - eps) range = null;
      else if (range[1] - range[0] < 1e-4 * (this.full[1] - this.full[0])) return;
    }
    this.xRange = range;
    this.redraw();
  }

  /** Redraws at the current range (coalesced to one per frame). */
  redraw() {
    if (this.frame) return;
    this.frame = requestAnimationFrame(async () => {
      this.frame = 0;
      const seq = ++this.zoomSeq;
      const src = this.view.source;
      try {
        if (src) {
          const layout = this.view.layout();
          const d = await src.runner.call('chart', [src.chart, src.doc, { ...src.spec, ...this.spec(), width: layout.width, height: layout.height }]);
          if (seq !== this.zoomSeq) return;
          await this.view.drawSvg(d.svg, layout);
          this.drawn(d.layout, src.doc);
        } else if (this.doc !== null) {
          await this.view.draw('', [this.doc], { lane: `zoom-${this.view.name}`, seq });
        }
      } catch (e) {
        if (!isOvertaken(e)) this.view.showError(e);
      }
    });
  }

  /** Zooms by `factor` about chart pixel x. @param {number} factor @param {number} px @param {number} py */
  zoomAt(factor, px, py) {
    if (!ZOOMABLE.has(this.name) || !this.layout) return;
    const p = panelAt(this.layout, px, py) || this.layout.panels[0];
    const x = dataX(p, Math.min(Math.max(px, p.plot_px.left), p.plot_px.left + p.plot_px.width));
    this.setRange([x - (x - p.x.lo) * factor, x + (p.x.hi - x) * factor]);
  }

  wire() {
    const box = this.view.box;
    box.addEventListener('pointermove', (ev) => {
      const c = this.toChart(ev.clientX, ev.clientY);
      if (!c) return;
      if (this.pointers.has(ev.pointerId)) this.pointers.set(ev.pointerId, { x: ev.clientX, y: ev.clientY });
      if (this.pointers.size === 2 && this.pinch) {
        const [a, b] = [...this.pointers.values()];
        const d = Math.hypot(a.x - b.x, a.y - b.y);
        if (d > 0 && this.pinch.d > 0) {
          const mid = this.toChart((a.x + b.x) / 2, (a.y + b.y) / 2);
          if (mid) this.zoomAt(this.pinch.d / d, mid.x, mid.y);
          this.pinch.d = d;
        }
        return;
      }
      if (this.drag && this.layout && ZOOMABLE.has(this.name)) {
        const p = this.layout.panels[0];
        const dx = ((c.x - this.drag.x) / (p.x.px_at_hi - p.x.px_at_lo)) * (this.drag.range[1] - this.drag.range[0]);
        if (Math.abs(c.x - this.drag.x) > 2) {
          this.setRange([this.drag.range[0] - dx, this.drag.range[1] - dx]);
          return;
        }
      }
      this.pick(c.x, c.y);
    });
    box.addEventListener('pointerdown', (ev) => {
      const c = this.toChart(ev.clientX, ev.clientY);
      if (!c || !this.layout) return;
      this.pointers.set(ev.pointerId, { x: ev.clientX, y: ev.clientY });
      if (this.pointers.size === 2) {
        const [a, b] = [...this.pointers.values()];
        this.pinch = { d: Math.hypot(a.x - b.x, a.y - b.y) };
        this.drag = null;
        return;
      }
      const p = this.layout.panels[0];
      if (ev.pointerType === 'mouse' && p && ZOOMABLE.has(this.name)) this.drag = { x: c.x, range: [p.x.lo, p.x.hi] };
      this.pick(c.x, c.y);
    });
    const up = (/** @type {PointerEvent} */ ev) => {
      this.pointers.delete(ev.pointerId);
      if (this.pointers.size < 2) this.pinch = null;
      this.drag = null;
    };
    box.addEventListener('pointerup', up);
    box.addEventListener('pointercancel', up);
    box.addEventListener('pointerleave', up);
    box.addEventListener('wheel', (ev) => {
      if (!ZOOMABLE.has(this.name)) return;
      const c = this.toChart(ev.clientX, ev.clientY);
      if (!c || !this.layout || !panelAt(this.layout, c.x, c.y)) return;
      ev.preventDefault();
      this.zoomAt(ev.deltaY > 0 ? WHEEL_FACTOR : 1 / WHEEL_FACTOR, c.x, c.y);
    }, { passive: false });
    box.addEventListener('keydown', (ev) => {
      if (!this.layout) return;
      const p0 = this.layout.panels[0];
      if (!p0) return;
      const pt = this.point || { x: p0.plot_px.left + p0.plot_px.width / 2, y: p0.plot_px.top + p0.plot_px.height / 2 };
      const p = panelAt(this.layout, pt.x, pt.y) || p0;
      const step = (ev.shiftKey ? 10 : 1) * Math.max(1, p.plot_px.width / 100);
      const vstep = (ev.shiftKey ? 10 : 1) * Math.max(1, p.plot_px.height / 50);
      const clampX = (/** @type {number} */ x) => Math.min(p.plot_px.left + p.plot_px.width, Math.max(p.plot_px.left, x));
      const bounds = this.layout.panels;
      const top = Math.min(...bounds.map((b) => b.plot_px.top));
      const bottom = Math.max(...bounds.map((b) => b.plot_px.top + b.plot_px.height));
      const clampY = (/** @type {number} */ y) => Math.min(bottom, Math.max(top, y));
      const moves = /** @type {Record<string, () => void>} */ ({
        ArrowLeft: () => this.pick(clampX(pt.x - step), pt.y),
        ArrowRight: () => this.pick(clampX(pt.x + step), pt.y),
        ArrowUp: () => this.pick(pt.x, clampY(pt.y - vstep)),
        ArrowDown: () => this.pick(pt.x, clampY(pt.y + vstep)),
        '+': () => this.zoomAt(1 / WHEEL_FACTOR, pt.x, pt.y),
        '=': () => this.zoomAt(1 / WHEEL_FACTOR, pt.x, pt.y),
        '-': () => this.zoomAt(WHEEL_FACTOR, pt.x, pt.y),
        0: () => this.setRange(null),
      });
      const f = moves[ev.key];
      if (!f) return;
      ev.preventDefault();
      f();
    });
    box.addEventListener('focus', () => {
      if (!this.point && this.layout) {
        const p = this.layout.panels[0];
        if (p) this.pick(p.plot_px.left + p.plot_px.width / 2, p.plot_px.top + p.plot_px.height / 2);
      }
    });
  }
}

/** The interactive state of each chart box, by name (for the tests and the console). */
export const interactives = /** @type {Map<string, Interactive>} */ (new Map());

/** Makes every scenario chart interactive (call after the charts are created), and wires the
 *  sky's frame switch. */
export function initInteractive() {
  for (const [box, name] of [...Object.entries(ENGINE_CHARTS), ...SOURCE_CHARTS.map((s) => [s, s])]) {
    const view = charts.get(box);
    if (view && !interactives.has(box)) interactives.set(box, new Interactive(view, name));
  }
  const frame = /** @type {HTMLSelectElement | null} */ (document.getElementById('sky-frame'));
  const sky = interactives.get('sky');
  if (frame && sky) {
    frame.addEventListener('change', () => {
      sky.name = frame.value === 'celestial' ? 'celestial' : 'sky';
      sky.view.box.setAttribute('aria-label', sky.name === 'celestial' ? 'Sky map in right ascension and declination' : 'Sky map in the orbit frame');
      sky.view.box.dataset.frame = sky.name;
      sky.readout.textContent = 'Hover or touch the map to read a star.';
      sky.redraw();
    });
  }
  window.padsInteractive = interactives;
}
