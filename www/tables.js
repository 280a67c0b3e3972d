// @ts-check
// Small DOM helpers shared by the sections: element lookup, number formatting, and tables
// filled in place. Text only: no value ever reaches the DOM as markup.

/** The element with this id (the page's markup has every id the sections use).
 * @param {string} id @returns {any} */
export const $ = (id) => document.getElementById(id);

/** `v` with `d` decimals, or "—" when it is not a finite number.
 * @param {unknown} v @param {number} d */
export const fmt = (v, d) => (typeof v === 'number' && Number.isFinite(v) ? v.toFixed(d) : '—');

/**
 * A cell: a value (the text of a <td>) or {text, th, cls, note, colspan}.
 * @typedef {string | number | null | undefined | {text?: unknown, th?: boolean, cls?: string, note?: string | null, colspan?: number}} Cell
 */
/** A row: its cells, or {cls, cells}. @typedef {Cell[] | {cls?: string, cells: Cell[]}} Row */

/** Fills a tbody with rows, reusing the row and cell elements already there (a recompute
 *  changes texts, rarely the table's shape).
 * @param {HTMLTableSectionElement} tbody @param {Row[]} rows */
export function fillTable(tbody, rows) {
  const trs = tbody.rows;
  for (let i = 0; i < rows.length; i++) {
    const row = rows[i];
    const cells = Array.isArray(row) ? row : row.cells;
    const rowCls = Array.isArray(row) ? '' : (row.cls || '');
    const tr = trs[i] || tbody.insertRow();
    if (tr.className !== rowCls) tr.className = rowCls;
    for (let j = 0; j < cells.length; j++) {
      const raw = cells[j];
      const c = raw !== null && typeof raw === 'object' ? raw : { text: raw };
      const tag = c.th ? 'TH' : 'TD';
      let cell = /** @type {HTMLTableCellElement | undefined} */ (tr.cells[j]);
      if (!cell || cell.tagName !== tag) {
        const fresh = /** @type {HTMLTableCellElement} */ (document.createElement(tag));
        if (c.th) fresh.scope = 'row';
        if (cell) cell.replaceWith(fresh);
        else tr.appendChild(fresh);
        cell = fresh;
      }
      setCell(cell, c);
    }
    while (tr.cells.length > cells.length) tr.deleteCell(-1);
  }
  while (trs.length > rows.length) tbody.deleteRow(-1);
}

/** @param {HTMLTableCellElement} cell @param {Exclude<Cell, string | number | null | undefined>} c */
function setCell(cell, c) {
  const text = c.text === null || c.text === undefined ? '' : String(c.text);
  if (c.note) {
    cell.textContent = text;
    const span = document.createElement('span');
    span.className = 'row-note';
    span.textContent = c.note;
    cell.appendChild(span);
  } else if (cell.firstElementChild || cell.textContent !== text) {
    cell.textContent = text;
  }
  const cls = c.cls || '';
  if (cell.className !== cls) cell.className = cls;
  const span = c.colspan || 1;
  if (cell.colSpan !== span) cell.colSpan = span;
}

/** A CSV file's text: a header and one line per row. @param {string[]} head @param {unknown[][]} rows */
export function csvText(head, rows) {
  return [head.join(','), ...rows.map((r) => r.join(','))].join('\n') + '\n';
}

/** The column names of one quantity per axis: `prefix_roll`, `prefix_pitch`, `prefix_yaw`.
 * @param {string} prefix */
export const axisColumns = (prefix) => ['roll', 'pitch', 'yaw'].map((a) => `${prefix}_${a}`);

/**
 * Makes every table wrapper that may scroll sideways reachable by keyboard: focusable, a region
 * named after its table (the section's heading). Idempotent; new wrappers (pins) call it again.
 */
export function scrollableTables() {
  for (const w of /** @type {HTMLElement[]} */ ([...document.querySelectorAll('.table-wrap')])) {
    if (w.hasAttribute('tabindex')) continue;
    w.tabIndex = 0;
    w.setAttribute('role', 'region');
    const h = w.closest('section')?.querySelector('h2, h3')?.textContent || 'table';
    w.setAttribute('aria-label', `${h}: table (scrolls sideways)`);
  }
}
