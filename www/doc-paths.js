// @ts-check
// Dotted paths ("tracker.gimbal_max_deg") into JSON documents, shared by the page's sections
// (controls.js: the scenario; encoder.js: the encoder document).

/** The value at `path`, or undefined. @param {any} obj @param {string} path @returns {any} */
export function getPath(obj, path) {
  return path.split('.').reduce((o, k) => (o == null ? undefined : o[k]), obj);
}

/** Sets the value at `path`, creating the objects on the way.
 * @param {any} obj @param {string} path @param {unknown} value */
export function setPath(obj, path, value) {
  const keys = path.split('.');
  let o = obj;
  for (const k of keys.slice(0, -1)) {
    if (o[k] == null || typeof o[k] !== 'object') o[k] = {};
    o = o[k];
  }
  o[keys[keys.length - 1]] = value;
}

/** Removes the value at `path` and the sections it leaves empty. @param {any} obj @param {string} path */
export function deletePath(obj, path) {
  const keys = path.split('.');
  const stack = [obj];
  for (const k of keys.slice(0, -1)) {
    const next = stack[stack.length - 1][k];
    if (next == null || typeof next !== 'object') return;
    stack.push(next);
  }
  delete stack[stack.length - 1][keys[keys.length - 1]];
  // Prune sections left empty, so that "no input" is "no field".
  for (let i = keys.length - 2; i >= 0; i--) {
    if (Object.keys(stack[i + 1]).length === 0) delete stack[i][keys[i]];
  }
}
