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
 * Paints `svg` on `ctx`, scaled by `scale` (canvas pixels per SVG pixel).
 * @param {OffscreenCanvasRenderingContext2D | CanvasRenderingContext2D} ctx
 * @param {string} svg
 * @param {number} scale
 */
export function drawSvg(ctx, svg, scale) {
  const lines = svg.split('\n');
  if (!lines[0].startsWith('<svg')) throw new UnsupportedSvg('not an SVG');
  ctx.save();
  ctx.setTransform(scale, 0, 0, scale, 0, 0);
  ctx.lineCap = 'butt';
  ctx.lineJoin = 'miter';
  for (let i = 1; i < lines.length; i++) {
    const line = lines[i];
    if (line === '' || line === '</svg>') continue;
    const tag = line.slice(1, line.indexOf(' '));
    const a = attrs(line);
    ctx.globalAlpha = a.opacity === undefined ? 1 : Number(a.opacity);
    switch (tag) {
      case 'rect': {
        const [x, y, w, h] = [Number(a.x), Number(a.y), Number(a.width), Number(a.height)];
        if (a.fill && a.fill !== 'none') {
          ctx.fillStyle = a.fill;
          ctx.fillRect(x, y, w, h);
        }
        if (a.stroke && a.stroke !== 'none') {
          ctx.strokeStyle = a.stroke;
          ctx.lineWidth = Number(a['stroke-width'] ?? 1);
          ctx.strokeRect(x, y, w, h);
        }
        break;
      }
      case 'line':
        ctx.strokeStyle = a.stroke;
        ctx.lineWidth = Number(a['stroke-width'] ?? 1);
        ctx.beginPath();
        ctx.moveTo(Number(a.x1), Number(a.y1));
        ctx.lineTo(Number(a.x2), Number(a.y2));
        ctx.stroke();
        break;
      case 'polyline':
      case 'polygon': {
        const p = points(a.points ?? '');
        if (p.length < 4) break;
        ctx.beginPath();
        ctx.moveTo(p[0], p[1]);
        for (let k = 2; k < p.length; k += 2) ctx.lineTo(p[k], p[k + 1]);
        if (tag === 'polygon') {
          ctx.closePath();
          ctx.fillStyle = a.fill;
          ctx.fill();
        } else {
          ctx.strokeStyle = a.stroke;
          ctx.lineWidth = Number(a['stroke-width'] ?? 1);
          ctx.stroke();
        }
        break;
      }
      case 'circle':
        ctx.beginPath();
        ctx.arc(Number(a.cx), Number(a.cy), Number(a.r), 0, 2 * Math.PI);
        if (a.fill && a.fill !== 'none') {
          ctx.fillStyle = a.fill;
          ctx.fill();
        }
        if (a.stroke && a.stroke !== 'none') {
          ctx.strokeStyle = a.stroke;
          ctx.lineWidth = Number(a['stroke-width'] ?? 1);
          ctx.stroke();
        }
        break;
      case 'text': {
        // The text is the next line, then the closing tag (SVG drops the surrounding newlines).
        const text = unescape((lines[i + 1] ?? '').trim());
        if (lines[i + 2] !== '</text>') throw new UnsupportedSvg('multi-line text');
        i += 2;
        const size = Number(a['font-size']);
        const x = Number(a.x);
        const y = Number(a.y);
        ctx.font = `${a['font-style'] === 'italic' ? 'italic ' : ''}${a['font-weight'] === 'bold' ? 'bold ' : ''}${size}px ${a['font-family'] || 'sans-serif'}`;
        ctx.fillStyle = a.fill;
        ctx.textAlign = a['text-anchor'] === 'middle' ? 'center' : a['text-anchor'] === 'end' ? 'right' : 'left';
        ctx.textBaseline = 'alphabetic';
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
  ctx.restore();
}
