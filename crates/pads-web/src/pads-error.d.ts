// ---- The error every API function throws. It is built in src/lib.rs (`js_error`, a JS `Error`
// ---- with properties), not a Rust type, so it is declared here by hand; its `errors` are the
// ---- generated `ScenarioError`s of src/pads.d.ts.

/** What every API function throws: a JS `Error` named "PadsError", never a wasm trap. */
export interface PadsError extends Error {
  name: "PadsError";
  /** What failed ("internal": a result could not be converted — a bug). */
  kind: "validation" | "catalog" | "no_user_catalog" | "pads" | "chart" | "argument" | "cancelled" | "internal";
  /** The first invalid field's document path (validation, chart and argument errors). */
  field?: string;
  /** Its value, as JSON text (a user catalog's error: the cell's text). */
  value?: string;
  /** What the field allows, in words. */
  allowed?: string;
  /** Why the value is refused. */
  reason?: string;
  /** A user catalog's error: the line (1-based), the column's name and what was expected. */
  line?: number;
  column?: string;
  expected?: string;
  /** Every invalid field, first one first (empty for other kinds). */
  errors: ScenarioError[];
}
