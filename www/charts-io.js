// Shared by the page's sections (app.js, encoder.js): charts shown as images of their SVG,
// notes in place of a chart, and the downloads (files, CSV cells, SVG/PNG of a chart).

/** A chart view over the boxes `#chart-<name>`, keeping the SVG on screen in `svgs`. */
export function chartView(svgs) {
  const urls = {};
  /** Shows a chart as an image of its SVG (decoded and painted by the browser off the script's
   *  path; an inline SVG of a thousand stars costs tens of ms of style and layout). */
  function showSvg(name, svg) {
    const box = document.getElementById(`chart-${name}`);
    // The same chart as on screen: nothing to do.
    if (svgs[name] === svg && box.querySelector('img')) return;
    svgs[name] = svg;
    let img = box.querySelector('img');
    if (!img) {
      box.textContent = '';
      img = document.createElement('img');
      img.alt = box.getAttribute('aria-label');
      box.appendChild(img);
    }
    // The previous image's URL is released once the new one has loaded (or failed).
    const previous = urls[name];
    urls[name] = URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' }));
    if (previous) {
      const release = () => URL.revokeObjectURL(previous);
      img.addEventListener('load', release, { once: true });
      img.addEventListener('error', release, { once: true });
    }
    const [w, h] = [svg.match(/width="(\d+)"/), svg.match(/height="(\d+)"/)];
    if (w && h) {
      img.width = Number(w[1]);
      img.height = Number(h[1]);
    }
    img.src = urls[name];
  }
  /** A note (as text) in place of the chart. */
  function showNote(name, text) {
    delete svgs[name];
    if (urls[name]) URL.revokeObjectURL(urls[name]);
    delete urls[name];
    const box = document.getElementById(`chart-${name}`);
    box.textContent = '';
    const p = document.createElement('p');
    p.className = 'note';
    p.textContent = text;
    box.appendChild(p);
  }
  return { showSvg, showNote };
}

/** Saves `data` (text or Blob) as the file `name`. */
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

/** One CSV cell (quoted when it holds a quote, comma or newline). */
export function csvCell(v) {
  const s = v === null || v === undefined ? '' : String(v);
  return /[",\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

/** Downloads the chart SVG `svg` as `pads-<name>.svg`, or as a PNG at twice its size. */
export function downloadChart(svg, name, format) {
  if (!svg) return;
  if (format === 'svg') {
    download(`pads-${name}.svg`, 'image/svg+xml', svg);
    return;
  }
  const [w, h] = [Number(svg.match(/width="(\d+)"/)[1]), Number(svg.match(/height="(\d+)"/)[1])];
  const img = new Image();
  const url = URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' }));
  img.onload = () => {
    const canvas = document.createElement('canvas');
    canvas.width = w * 2;
    canvas.height = h * 2;
    const ctx = canvas.getContext('2d');
    ctx.scale(2, 2);
    ctx.drawImage(img, 0, 0);
    URL.revokeObjectURL(url);
    canvas.toBlob((b) => download(`pads-${name}.png`, 'image/png', b), 'image/png');
  };
  img.src = url;
}
