//! The validation rules of every numeric scenario field, in one table.
//!
//! Each section of the scenario declares its rules as [`FieldRule`] constants and checks values
//! with [`FieldRule::check`], so the error a user sees and the table in the README
//! (`pads rules --markdown`, checked by a test) come from the same place.

use crate::error::{ScenarioError, ValidationErrors};
use serde::Serialize;

/// How a bound applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum Bound {
    /// x ≥ bound (or ≤ for the upper bound).
    Inclusive,
    /// x > bound (or <).
    Exclusive,
}

/// The rule for one numeric field.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct FieldRule {
    /// Dotted path in the scenario document; `[]` marks array elements.
    pub field: &'static str,
    /// Unit of the value ("deg", "arcsec", "s", "" for dimensionless).
    pub unit: &'static str,
    /// Lower bound.
    pub min: f64,
    /// Whether the lower bound is inclusive.
    pub min_bound: Bound,
    /// Upper bound.
    pub max: f64,
    /// Whether the upper bound is inclusive.
    pub max_bound: Bound,
    /// Whether the value must be a whole number.
    pub integer: bool,
    /// The default, as text (JSON value or a description).
    pub default: &'static str,
    /// What the field means, and any cross-field rule.
    pub description: &'static str,
    /// Whether the field is a JSON boolean (`true`/`false`; the numeric bounds then unused).
    #[serde(skip_serializing_if = "is_false")]
    #[cfg_attr(feature = "ts", ts(optional = nullable))]
    pub boolean: bool,
}

fn is_false(b: &bool) -> bool {
    !*b
}

fn fmt_bound(v: f64) -> String {
    if v == f64::INFINITY {
        "∞".into()
    } else if v == f64::NEG_INFINITY {
        "−∞".into()
    } else {
        let s = format!("{v}");
        s.replace('-', "−")
    }
}

impl FieldRule {
    /// An inclusive range rule `min ≤ x ≤ max`.
    pub const fn range(
        field: &'static str,
        unit: &'static str,
        min: f64,
        max: f64,
        default: &'static str,
        description: &'static str,
    ) -> Self {
        Self {
            field,
            unit,
            min,
            min_bound: Bound::Inclusive,
            max,
            max_bound: Bound::Inclusive,
            integer: false,
            default,
            description,
            boolean: false,
        }
    }

    /// A rule for a JSON boolean field (`true` or `false`).
    pub const fn flag(
        field: &'static str,
        default: &'static str,
        description: &'static str,
    ) -> Self {
        let mut r = Self::range(field, "", 0.0, 1.0, default, description);
        r.integer = true;
        r.boolean = true;
        r
    }

    /// The same rule with an exclusive lower bound (`min < x`).
    pub const fn exclusive_min(mut self) -> Self {
        self.min_bound = Bound::Exclusive;
        self
    }

    /// The same rule with an exclusive upper bound (`x < max`).
    pub const fn exclusive_max(mut self) -> Self {
        self.max_bound = Bound::Exclusive;
        self
    }

    /// The same rule for whole numbers only.
    pub const fn whole(mut self) -> Self {
        self.integer = true;
        self
    }

    /// The allowed range as text, e.g. `"0 < x ≤ 3600 arcsec"`.
    pub fn allowed(&self) -> String {
        if self.boolean {
            return "`true` or `false`".into();
        }
        let lo = match self.min_bound {
            Bound::Inclusive => "≤",
            Bound::Exclusive => "<",
        };
        let hi = match self.max_bound {
            Bound::Inclusive => "≤",
            Bound::Exclusive => "<",
        };
        let mut s = if self.min == f64::NEG_INFINITY {
            format!("x {hi} {}", fmt_bound(self.max))
        } else if self.max == f64::INFINITY {
            format!(
                "x {} {}",
                if lo == "≤" { "≥" } else { ">" },
                fmt_bound(self.min)
            )
        } else {
            format!(
                "{} {lo} x {hi} {}",
                fmt_bound(self.min),
                fmt_bound(self.max)
            )
        };
        if self.integer {
            s.push_str(", whole number");
        }
        if !self.unit.is_empty() {
            s.push(' ');
            s.push_str(self.unit);
        }
        s
    }

    /// Checks `value` for the field at `path` (normally `self.field`, with array indices filled
    /// in). Returns the value or an error naming the field, the value and the allowed range.
    pub fn check_at(&self, path: &str, value: f64) -> Result<f64, ScenarioError> {
        let err =
            |reason: &str| ScenarioError::new(path, json_number(value), self.allowed(), reason);
        if !value.is_finite() {
            return Err(err("not a finite number"));
        }
        let below = match self.min_bound {
            Bound::Inclusive => value < self.min,
            Bound::Exclusive => value <= self.min,
        };
        let above = match self.max_bound {
            Bound::Inclusive => value > self.max,
            Bound::Exclusive => value >= self.max,
        };
        if below || above {
            return Err(err("out of range"));
        }
        if self.integer && value.fract() != 0.0 {
            return Err(err("not a whole number"));
        }
        Ok(value)
    }

    /// Checks `value` for this rule's own field path.
    pub fn check(&self, value: f64) -> Result<f64, ScenarioError> {
        self.check_at(self.field, value)
    }
}

/// JSON text of a number (finite values as JSON would print them; others as words).
pub fn json_number(v: f64) -> String {
    if v.is_finite() {
        serde_json::to_string(&v).unwrap_or_else(|_| v.to_string())
    } else {
        v.to_string()
    }
}

/// Checks an optional field: `None` gives `default`. Errors are pushed to `errors` and the
/// default is returned in their place so that validation can go on and report every field.
pub fn check_or_default(
    rule: &FieldRule,
    value: Option<f64>,
    default: f64,
    errors: &mut Vec<ScenarioError>,
) -> f64 {
    match value {
        None => default,
        Some(v) => rule.check(v).unwrap_or_else(|e| {
            errors.push(e);
            default
        }),
    }
}

/// The rules as a Markdown table (for the README).
pub fn markdown_table(rules: &[&FieldRule]) -> String {
    let mut s = String::from("| field | allowed | default | meaning |\n|---|---|---|---|\n");
    let cell = |t: &str| t.replace('|', "\\|");
    for r in rules {
        s.push_str(&format!(
            "| `{}` | {} | {} | {} |\n",
            r.field,
            cell(&r.allowed()),
            cell(r.default),
            cell(r.description)
        ));
    }
    s
}

/// Converts a serde error with its path (of any JSON document: the scenario, the encoder
/// configuration) into a [`ScenarioError`]: the field is the path, the
/// reason a short phrase with the position in the text, the allowed values those serde lists.
pub(crate) fn path_error(e: serde_path_to_error::Error<serde_json::Error>) -> ValidationErrors {
    path_error_located(e, true)
}

/// [`path_error`] for a document the user did not write (a trade point's scenario, assembled by
/// pads): the field path only, no line and column of the generated text.
pub(crate) fn path_error_unlocated(
    e: serde_path_to_error::Error<serde_json::Error>,
) -> ValidationErrors {
    path_error_located(e, false)
}

fn path_error_located(
    e: serde_path_to_error::Error<serde_json::Error>,
    with_location: bool,
) -> ValidationErrors {
    let path = e.path().to_string();
    let inner = e.into_inner();
    let location = if with_location && inner.line() > 0 {
        format!(" at line {} column {}", inner.line(), inner.column())
    } else {
        String::new()
    };
    let full = inner.to_string();
    // serde_json appends " at line L column C"; strip it, the location is kept separately.
    let msg = full.split(" at line ").next().unwrap_or(&full).to_string();
    let value = msg
        .split('`')
        .nth(1)
        .map(str::to_string)
        .unwrap_or_default();
    let (value, reason, allowed) = if let Some(rest) = msg.strip_prefix("invalid type: ") {
        let (found, expected) = rest
            .split_once(", expected ")
            .unwrap_or((rest, "another type"));
        let expected = match expected {
            "f64" | "f32" => "a number",
            "u32" | "u64" | "usize" | "i32" | "i64" => "a whole number",
            other => other,
        };
        (
            found.to_string(),
            "wrong type".to_string(),
            expected.to_string(),
        )
    } else {
        let (r, a) = reason_and_allowed(&msg);
        (value, r, a)
    };
    let field = if path == "." || path.is_empty() {
        "(document)".to_string()
    } else {
        path
    };
    ScenarioError::new(field, value, allowed, format!("{reason}{location}")).into()
}

/// Splits a serde message "head, expected X" into a short reason and the allowed values.
fn reason_and_allowed(msg: &str) -> (String, String) {
    if let Some((head, expected)) = msg.split_once(", expected ") {
        let head = if head.starts_with("unknown field") {
            "unknown field"
        } else if head.starts_with("unknown variant") {
            "unknown value"
        } else {
            head
        };
        // serde lists two names as "`a` or `b`" and more as "one of `a`, `b`, `c`": one form.
        let expected = match expected.split_once("` or `") {
            Some((a, b)) if !expected.starts_with("one of") => format!("one of {a}`, `{b}"),
            _ => expected.to_string(),
        };
        (head.to_string(), expected)
    } else if let Some((head, expected)) = msg.split_once(" expected ") {
        (head.trim_end_matches(',').to_string(), expected.to_string())
    } else {
        (
            msg.to_string(),
            "valid JSON of the scenario schema".to_string(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const R: FieldRule =
        FieldRule::range("tracker.noise_arcsec", "arcsec", 0.0, 3600.0, "3", "noise")
            .exclusive_min();

    #[test]
    fn check_names_field_value_and_range() {
        assert_eq!(R.check(3.0), Ok(3.0));
        let e = R.check(0.0).unwrap_err();
        assert_eq!(e.field, "tracker.noise_arcsec");
        assert_eq!(e.value, "0.0");
        assert_eq!(e.allowed, "0 < x ≤ 3600 arcsec");
        assert_eq!(e.reason, "out of range");
        assert!(R.check(f64::NAN).is_err());
        assert!(R.check(3600.5).is_err());
        assert!(R.check(3600.0).is_ok());
    }

    #[test]
    fn whole_numbers() {
        let r = FieldRule::range("x.days", "", 1.0, 3660.0, "365", "").whole();
        assert!(r.check(2.5).is_err());
        assert_eq!(r.allowed(), "1 ≤ x ≤ 3660, whole number");
    }
}
