// @ts-check
// Downloads, shared by the page's sections: files, CSV cells, and a chart's SVG as SVG or PNG.

import { svgSize } from './svg-canvas.js';

/** Saves `data` (text or Blob) as the file `name`.
 * @param {string} name @param {string} type @param {string | Blob} data */
export function download(name, type, data) {
  const url = URL.createObjectURL(data instanceof Blob ? data : new Blob([data], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** One CSV cell (quoted when it holds a quote, comma or newline). @param {unknown} v */
export function csvCell(v) {
  const s = v === null || v === undefined ? '' : String(v);
  return /[",\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

/** Downloads the chart SVG `svg` as `pads-<name>.svg`, or as a PNG at twice its size.
 * @param {string} svg @param {string} name @param {string} format */
export function downloadChart(svg, name, format) {
  if (!svg) return;
  if (format === 'svg') {
    download(`pads-${name}.svg`, 'image/svg+xml', svg);
    return;
  }
  const { width: w, height: h } = svgSize(svg);
  const img = new Image();
  const url = URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' }));
  img.onload = () => {
    const canvas = document.createElement('canvas');
    canvas.width = w * 2;
    canvas.height = h * 2;
    const ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d'));
    ctx.scale(2, 2);
    ctx.drawImage(img, 0, 0);
    URL.revokeObjectURL(url);
    canvas.toBlob((b) => { if (b) download(`pads-${name}.png`, 'image/png', b); }, 'image/png');
  };
  img.src = url;
}
