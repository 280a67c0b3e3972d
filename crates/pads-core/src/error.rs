//! Errors are data: every failure a user can cause is a value with structured, unit-named
//! context, rendered the same way by the CLI, the wasm API and the page.
//!
//! - [`ScenarioError`]: one invalid scenario field (`field`, `value`, `allowed`).
//! - [`ValidationErrors`]: all invalid fields of one scenario document.
//! - [`CatalogError`]: a malformed row of a user catalog (line, column, value).
//! - [`PadsError`]: the union, returned by analyses.

use serde::Serialize;

/// One invalid input field.
///
/// `field` is the dotted path in the scenario document (`"tracker.gimbal_max_deg"`), `value` the
/// offending value as the user wrote it (JSON text), `allowed` a human-readable description of the
/// allowed values or range (`"-180 ≤ x ≤ 180 deg, > tracker.gimbal_min_deg"`).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, thiserror::Error)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[error("{field} = {value}: {reason} (allowed: {allowed})")]
#[non_exhaustive]
pub struct ScenarioError {
    /// Dotted path of the field in the scenario document.
    pub field: String,
    /// The offending value, as JSON text.
    pub value: String,
    /// The allowed values or range, human-readable.
    pub allowed: String,
    /// What is wrong, in a few words ("out of range", "unknown field", "not a number").
    pub reason: String,
}

impl ScenarioError {
    /// A new error for `field` with the offending `value`, the `allowed` range and the `reason`.
    pub fn new(
        field: impl Into<String>,
        value: impl Into<String>,
        allowed: impl Into<String>,
        reason: impl Into<String>,
    ) -> Self {
        Self {
            field: field.into(),
            value: value.into(),
            allowed: allowed.into(),
            reason: reason.into(),
        }
    }
}

/// All invalid fields of one scenario, in document order. Never empty when returned as an error.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, thiserror::Error)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(transparent)]
pub struct ValidationErrors(pub Vec<ScenarioError>);

impl std::fmt::Display for ValidationErrors {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (i, e) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{e}")?;
        }
        Ok(())
    }
}

impl From<ScenarioError> for ValidationErrors {
    fn from(e: ScenarioError) -> Self {
        Self(vec![e])
    }
}

impl ValidationErrors {
    /// The errors, in document order.
    pub fn errors(&self) -> &[ScenarioError] {
        &self.0
    }
}

/// A malformed user catalog.
///
/// `line` is 1-based (the header is line 1), `column` the header name of the offending column
/// (or its 1-based index when the header is missing), `value` the text found.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, thiserror::Error)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[error("catalog line {line}, column {column}: {reason} (value {value:?}; expected {expected})")]
#[non_exhaustive]
pub struct CatalogError {
    /// 1-based line number in the file (header = line 1); 0 for whole-file problems.
    pub line: usize,
    /// Column name from the header (or position).
    pub column: String,
    /// The text found in the cell.
    pub value: String,
    /// What was expected there.
    pub expected: String,
    /// What is wrong, in a few words.
    pub reason: String,
}

impl CatalogError {
    /// A new catalog error.
    pub fn new(
        line: usize,
        column: impl Into<String>,
        value: impl Into<String>,
        expected: impl Into<String>,
        reason: impl Into<String>,
    ) -> Self {
        Self {
            line,
            column: column.into(),
            value: value.into(),
            expected: expected.into(),
            reason: reason.into(),
        }
    }
}

/// Any error an analysis can return.
#[derive(Debug, Clone, PartialEq, Serialize, thiserror::Error)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(tag = "kind", content = "details", rename_all = "snake_case")]
#[non_exhaustive]
pub enum PadsError {
    /// The scenario has invalid fields.
    #[error("invalid input:\n{0}")]
    Validation(ValidationErrors),
    /// A user catalog could not be read.
    #[error("{0}")]
    Catalog(CatalogError),
    /// The scenario asks for a user catalog but none was supplied.
    #[error("scenario uses catalog \"user\" but no user catalog was loaded")]
    NoUserCatalog,
    /// A long analysis was cancelled by its progress callback.
    #[error("cancelled")]
    Cancelled,
}

impl From<ValidationErrors> for PadsError {
    fn from(e: ValidationErrors) -> Self {
        Self::Validation(e)
    }
}

impl From<ScenarioError> for PadsError {
    fn from(e: ScenarioError) -> Self {
        Self::Validation(e.into())
    }
}

impl From<CatalogError> for PadsError {
    fn from(e: CatalogError) -> Self {
        Self::Catalog(e)
    }
}
