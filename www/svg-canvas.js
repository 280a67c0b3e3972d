// @ts-check
// Draws the SVG that pads-charts writes (plotters' SVG backend: one element per line — rect,
// line, polyline, polygon, circle, text — integer coordinates, flat, no groups or styles) onto
// a canvas 2D context. The engine worker uses it to paint charts straight into the page's
// canvases (OffscreenCanvas), so that the main thread never parses or decodes a chart. The SVG
// text stays the chart's exported form; this is only its on-screen rendering.
//
// Anything outside that subset throws `UnsupportedSvg` (the caller then shows the SVG as an
// image instead), so a new kind of element in pads-charts degrades to the slower path, never
// to a wrong picture.

export class UnsupportedSvg extends Error {}

const ATTR = /([\w:-]+)="([^"]*)"/g;
const ENTITIES = /** @type {Record<string, string>} */ ({ '&lt;': '<', '&gt;': '>', '&amp;': '&', '&quot;': '"', '&apos;': "'" });

/** @param {string} s */
const unescape = (s) => (s.includes('&') ? s.replace(/&(lt|gt|amp|quot|apos);/g, (m) => ENTITIES[m]) : s);

/** @param {string} line @returns {Record<string, string>} */
function attrs(line) {
  /** @type {Record<string, string>} */
  const a = {};
  ATTR.lastIndex = 0;
  for (let m = ATTR.exec(line); m; m = ATTR.exec(line)) a[m[1]] = m[2];
  return a;
}

/** @param {string} text @returns {number[]} */
function points(text) {
  const out = [];
  for (const p of text.trim().split(/\s+/)) {
    if (!p) continue;
    const i = p.indexOf(',');
    out.push(Number(p.slice(0, i)), Number(p.slice(i + 1)));
  }
  return out;
}

/** The pixel size the SVG declares. @param {string} svg @returns {{width: number, height: number}} */
export function svgSize(svg) {
  const w = svg.match(/width="(\d+)"/);
  const h = svg.match(/height="(\d+)"/);
  if (!w || !h) throw new UnsupportedSvg('no width/height');
  return { width: Number(w[1]), height: Number(h[1]) };
}

/**
 * The canvas state set only when it changes (parsing a colour or a font costs more than
 * drawing a small circle).
 * @param {OffscreenCanvasRenderingContext2D | CanvasRenderingContext2D} ctx
 */
function styler(ctx) {
  /** @type {Record<string, string | number>} */
  const now = {};
  /** @param {'fillStyle' | 'strokeStyle' | 'font' | 'textAlign' | 'globalAlpha' | 'lineWidth'} k @param {string | number} v */
  return (k, v) => {
    if (now[k] !== v) {
      now[k] = v;
      /** @type {any} */ (ctx)[k] = v;
    }
  };
}

/**
 * Paints `svg` on `ctx`, scaled by `scale` (canvas pixels per SVG pixel). Runs of opaque
 * elements of one style (the sky's star field, grid lines) are filled or stroked as one path:
 * for opaque paint that is the same picture as element by element.
 * @param {OffscreenCanvasRenderingContext2D | CanvasRenderingContext2D} ctx
 * @param {string} svg
 * @param {number} scale
 */
export function drawSvg(ctx, svg, scale) {
  const lines = svg.split('\n');
  if (!lines[0].startsWith('<svg')) throw new UnsupportedSvg('not an SVG');
  const set = styler(ctx);
  ctx.save();
  ctx.setTransform(scale, 0, 0, scale, 0, 0);
  ctx.lineCap = 'butt';
  ctx.lineJoin = 'miter';
  ctx.textBaseline = 'alphabetic';
  // The open batch: a path of opaque shapes of one style, painted when the style changes.
  let batch = '';
  const flush = () => {
    if (!batch) return;
    if (batch[0] === 'f') ctx.fill();
    else ctx.stroke();
    batch = '';
  };
  /** @param {string} key 'f…' fill or 's…' stroke, with the style */
  const begin = (key) => {
    if (batch === key) return;
    flush();
    batch = key;
    ctx.beginPath();
  };
  for (let i = 1; i < lines.length; i++) {
    const line = lines[i];
    if (line === '' || line === '</svg>') continue;
    const tag = line.slice(1, line.indexOf(' '));
    const a = attrs(line);
    const alpha = a.opacity === undefined ? 1 : Number(a.opacity);
    const opaque = alpha === 1;
    const width = Number(a['stroke-width'] ?? 1);
    if (!opaque) flush();
    set('globalAlpha', alpha);
    switch (tag) {
      case 'rect': {
        flush();
        const [x, y, w, h] = [Number(a.x), Number(a.y), Number(a.width), Number(a.height)];
        if (a.fill && a.fill !== 'none') {
          set('fillStyle', a.fill);
          ctx.fillRect(x, y, w, h);
        }
        if (a.stroke && a.stroke !== 'none') {
          set('strokeStyle', a.stroke);
          set('lineWidth', width);
          ctx.strokeRect(x, y, w, h);
        }
        break;
      }
      case 'line':
        if (opaque) begin(`s${a.stroke}${width}`);
        else ctx.beginPath();
        set('strokeStyle', a.stroke);
        set('lineWidth', width);
        ctx.moveTo(Number(a.x1), Number(a.y1));
        ctx.lineTo(Number(a.x2), Number(a.y2));
        if (!opaque) ctx.stroke();
        break;
      case 'polyline':
      case 'polygon': {
        flush();
        const p = points(a.points ?? '');
        if (p.length < 4) break;
        ctx.beginPath();
        ctx.moveTo(p[0], p[1]);
        for (let k = 2; k < p.length; k += 2) ctx.lineTo(p[k], p[k + 1]);
        if (tag === 'polygon') {
          ctx.closePath();
          set('fillStyle', a.fill);
          ctx.fill();
        } else {
          set('strokeStyle', a.stroke);
          set('lineWidth', width);
          ctx.stroke();
        }
        break;
      }
      case 'circle': {
        const [cx, cy, r] = [Number(a.cx), Number(a.cy), Number(a.r)];
        const fill = a.fill && a.fill !== 'none';
        const stroke = a.stroke && a.stroke !== 'none';
        if (opaque && fill !== stroke) {
          begin(fill ? `f${a.fill}` : `s${a.stroke}${width}`);
          if (fill) set('fillStyle', a.fill);
          else {
            set('strokeStyle', a.stroke);
            set('lineWidth', width);
          }
          ctx.moveTo(cx + r, cy);
          ctx.arc(cx, cy, r, 0, 2 * Math.PI);
          break;
        }
        flush();
        ctx.beginPath();
        ctx.arc(cx, cy, r, 0, 2 * Math.PI);
        if (fill) {
          set('fillStyle', a.fill);
          ctx.fill();
        }
        if (stroke) {
          set('strokeStyle', a.stroke);
          set('lineWidth', width);
          ctx.stroke();
        }
        break;
      }
      case 'text': {
        flush();
        // The text is the next line, then the closing tag (SVG drops the surrounding newlines).
        const text = unescape((lines[i + 1] ?? '').trim());
        if (lines[i + 2] !== '</text>') throw new UnsupportedSvg('multi-line text');
        i += 2;
        const size = Number(a['font-size']);
        const x = Number(a.x);
        const y = Number(a.y);
        set('font', `${a['font-style'] === 'italic' ? 'italic ' : ''}${a['font-weight'] === 'bold' ? 'bold ' : ''}${size}px ${a['font-family'] || 'sans-serif'}`);
        set('fillStyle', a.fill);
        set('textAlign', a['text-anchor'] === 'middle' ? 'center' : a['text-anchor'] === 'end' ? 'right' : 'left');
        // plotters' dy: 0.76em (top), 0.5ex (centre), -0.5ex (bottom); 1 ex ≈ 0.5 em.
        const dy = a.dy === '0.76em' ? 0.76 * size : a.dy === '0.5ex' ? 0.25 * size : a.dy === '-0.5ex' ? -0.25 * size : 0;
        const rot = a.transform && a.transform.match(/^rotate\(([-\d.]+), ?([-\d.]+), ?([-\d.]+)\)$/);
        if (a.transform && !rot) throw new UnsupportedSvg(`transform ${a.transform}`);
        if (rot) {
          ctx.save();
          ctx.translate(x, y);
          ctx.rotate((Number(rot[1]) * Math.PI) / 180);
          ctx.fillText(text, 0, dy);
          ctx.restore();
        } else {
          ctx.fillText(text, x, y + dy);
        }
        break;
      }
      default:
        throw new UnsupportedSvg(`element <${tag}>`);
    }
  }
  flush();
  ctx.restore();
}
