//! The `budget` section: the goal and the rows (replacing report Table 3-2's list), resolved
//! into a [`BudgetConfig`].

use crate::budget::{
    AxisValues, BudgetConfig, BudgetRowInput, default_rows, default_rows_calibrated,
};
use crate::error::ScenarioError;
use crate::rules::{FieldRule, check_or_default};
use serde::{Deserialize, Serialize};

/// `budget.goal_arcsec`.
pub const GOAL: FieldRule = FieldRule::range(
    "budget.goal_arcsec",
    "arcsec",
    0.0,
    36_000.0,
    "3.6",
    "1σ per-axis attitude goal (report: 0.001° = 3.6″)",
)
.exclusive_min();
/// `budget.rows[].sigma_arcsec`.
pub const ROW_SIGMA: FieldRule = FieldRule::range(
    "budget.rows[].sigma_arcsec",
    "arcsec",
    0.0,
    36_000.0,
    "—",
    "1σ contribution, one value for every axis or [roll, pitch, yaw]; or from_covariance",
);

/// The rules of the budget section.
pub const RULES: &[&FieldRule] = &[&GOAL, &ROW_SIGMA];

/// Largest number of budget rows.
pub const MAX_ROWS: usize = 200;
/// Longest row name or note, characters.
pub const MAX_TEXT_CHARS: usize = 200;

/// The budget section of a scenario.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct BudgetInput {
    /// 1σ per-axis goal, arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub goal_arcsec: Option<f64>,
    /// The rows; replaces the default (report Table 3-2) list.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub rows: Option<Vec<BudgetRowInput>>,
}

impl BudgetInput {
    /// Validates the section and applies defaults; errors are pushed to `errors`.
    pub fn resolve(&self, errors: &mut Vec<ScenarioError>) -> BudgetConfig {
        self.resolve_with(false, errors)
    }

    /// [`Self::resolve`] for a scenario with (`calibrated`) or without a `calibration`
    /// section: the default rows are then [`default_rows_calibrated`], and rows with a
    /// calibration term need the section.
    pub fn resolve_with(&self, calibrated: bool, errors: &mut Vec<ScenarioError>) -> BudgetConfig {
        let goal_arcsec = check_or_default(&GOAL, self.goal_arcsec, 3.6, errors);
        let rows = match &self.rows {
            None if calibrated => default_rows_calibrated(),
            None => default_rows(),
            Some(rows) => {
                if rows.len() > MAX_ROWS {
                    errors.push(ScenarioError::new(
                        "budget.rows",
                        format!("{} rows", rows.len()),
                        format!("at most {MAX_ROWS} rows"),
                        "too many rows",
                    ));
                }
                for (i, r) in rows.iter().enumerate() {
                    let path = format!("budget.rows[{i}]");
                    match (&r.sigma_arcsec, r.from_covariance) {
                        (Some(v), None) => {
                            for (a, x) in v.values().iter().enumerate() {
                                let p = match v {
                                    AxisValues::All(_) => format!("{path}.sigma_arcsec"),
                                    AxisValues::PerAxis(_) => format!("{path}.sigma_arcsec[{a}]"),
                                };
                                if let Err(e) = ROW_SIGMA.check_at(&p, *x) {
                                    errors.push(e);
                                }
                            }
                        }
                        (None, Some(t)) => {
                            if t.needs_calibration() && !calibrated {
                                errors.push(ScenarioError::new(
                                    format!("{path}.from_covariance"),
                                    serde_json::to_string(&t).unwrap_or_default(),
                                    "a calibration term only with a calibration section",
                                    "needs the calibration section",
                                ));
                            }
                        }
                        _ => errors.push(ScenarioError::new(
                            path.clone(),
                            r.name.clone(),
                            "exactly one of sigma_arcsec and from_covariance",
                            "a row needs one value",
                        )),
                    }
                    for (field, text) in [("name", Some(&r.name)), ("note", r.note.as_ref())] {
                        if text.is_some_and(|t| t.chars().count() > MAX_TEXT_CHARS) {
                            errors.push(ScenarioError::new(
                                format!("{path}.{field}"),
                                "(long text)",
                                format!("at most {MAX_TEXT_CHARS} characters"),
                                "too long",
                            ));
                        }
                    }
                }
                rows.clone()
            }
        };
        BudgetConfig { goal_arcsec, rows }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_validated() {
        let input: BudgetInput = serde_json::from_str(
            r#"{"goal_arcsec": 0, "rows": [{"group": "computation", "name": "x"},
                {"group": "star_tracker", "name": "y", "sigma_arcsec": [1, -2, 3]}]}"#,
        )
        .unwrap();
        let mut errors = vec![];
        input.resolve(&mut errors);
        let fields: Vec<&str> = errors.iter().map(|e| e.field.as_str()).collect();
        assert_eq!(
            fields,
            [
                "budget.goal_arcsec",
                "budget.rows[0]",
                "budget.rows[1].sigma_arcsec[1]"
            ]
        );
    }
}
