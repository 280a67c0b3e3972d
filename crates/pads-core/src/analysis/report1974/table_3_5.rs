//! Report Table 3-5 ("Table of Performance Results"): PADSCO's performance measures for eight
//! tracker-noise / gyro combinations, printed beside their recomputation (spec §6).
//!
//! Printed columns: tracker noise σ_n (″), gyro σ_v (″/s^½), σ_u (″/s^{3/2}); attitude
//! estimate σ_θ roll/pitch/yaw (″) — the time-averaged σ ("MEAN") over 21 600–86 400 s; gyro
//! bias estimate σ_b roll/pitch/yaw (°/h) at the end of the run. Footnote: all cases
//! geosynchronous, real stars brighter than m = +3.5, boresight South, ±45°. Initial conditions
//! are not printed; the report (§3.3.2) says the steady-state cases started from 10″ and
//! 0.05 °/h, which is what the recomputation uses.
//!
//! The values are kept as printed text (OCR lines 1746–1805 of the report text), so that the
//! comparison tolerance follows each value's printed precision. Our reading of the OCR: the
//! rows are given in the order of the three value columns, which agree with one another and
//! with App. B.2 (rows 4–8 are B.2 cases 1–5).
//!
//! Agreement: the 1974 mode reproduces rows 5–8 (σ_n = 3, σ_u ≤ 3.2e-5) to the printed
//! precision. Rows 1–4 (σ_n = 2, and σ_u = 3.33e-5) come out up to ~0.2″ and ~0.0005 °/h low;
//! no printout of those runs exists and the cause is unknown.

use super::b2::{B2Params, params_scenario, seed_schedule};
use crate::covariance::{RunOptions, Schedule};
use crate::error::PadsError;
use crate::fidelity::Fidelity;
use serde::Serialize;

/// One printed row of Table 3-5.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Table35Row {
    /// Row number, 1–8.
    pub row: usize,
    /// Tracker noise σ_n, arcsec.
    pub sigma_n_arcsec: f64,
    /// σ_v, arcsec/s^½.
    pub sigma_v: f64,
    /// σ_u, arcsec/s^{3/2}.
    pub sigma_u: f64,
    /// Printed attitude mean σ, roll/pitch/yaw (text as printed).
    pub attitude_printed: [&'static str; 3],
    /// Printed bias σ, °/h, roll/pitch/yaw (text as printed).
    pub bias_printed: [&'static str; 3],
    /// OCR line of the attitude value in the report text.
    pub seed_line: usize,
    /// Whether the 1974 mode is expected to reproduce the row to printed precision.
    pub reproduced_exactly: bool,
}

/// The eight rows as printed.
pub const ROWS: [Table35Row; 8] = [
    row(
        1,
        2.0,
        0.115,
        3.33e-5,
        ["4.6", "6.1", "6.2"],
        [".0024", ".0026", ".0025"],
        1746,
        false,
    ),
    row(
        2,
        2.0,
        0.05,
        3.33e-5,
        ["3.2", "4.2", "4.1"],
        [".002", ".0022", ".0021"],
        1748,
        false,
    ),
    row(
        3,
        2.0,
        0.05,
        1.6e-5,
        ["2.6", "3.1", "3.1"],
        [".0011", ".00121", ".0012"],
        1750,
        false,
    ),
    row(
        4,
        3.0,
        0.115,
        3.33e-5,
        ["5.0", "6.4", "6.5"],
        [".0024", ".0026", ".0025"],
        1752,
        false,
    ),
    row(
        5,
        3.0,
        0.05,
        3.2e-5,
        ["3.5", "4.4", "4.3"],
        [".0016", ".002", ".0018"],
        1754,
        true,
    ),
    row(
        6,
        3.0,
        0.05,
        1.6e-5,
        ["3.0", "3.5", "3.4"],
        [".001", ".0012", ".0011"],
        1756,
        true,
    ),
    row(
        7,
        3.0,
        0.015,
        3.2e-5,
        ["3.1", "3.8", "3.7"],
        [".0014", ".0018", ".0016"],
        1758,
        true,
    ),
    row(
        8,
        3.0,
        0.015,
        1.6e-5,
        ["2.5", "2.7", "2.7"],
        [".0009", ".001", ".0009"],
        1760,
        true,
    ),
];

#[allow(clippy::too_many_arguments)]
const fn row(
    row: usize,
    sigma_n_arcsec: f64,
    sigma_v: f64,
    sigma_u: f64,
    attitude_printed: [&'static str; 3],
    bias_printed: [&'static str; 3],
    seed_line: usize,
    reproduced_exactly: bool,
) -> Table35Row {
    Table35Row {
        row,
        sigma_n_arcsec,
        sigma_v,
        sigma_u,
        attitude_printed,
        bias_printed,
        seed_line,
        reproduced_exactly,
    }
}

/// A printed value and its precision: half a unit of its last printed digit.
pub fn parse_printed(text: &str) -> (f64, f64) {
    let value: f64 = text.parse().unwrap_or(f64::NAN);
    let decimals = text.split_once('.').map_or(0, |(_, d)| d.len());
    (value, 0.5 * 10f64.powi(-(decimals as i32)))
}

impl Table35Row {
    /// Printed attitude values, arcsec.
    pub fn attitude(&self) -> [f64; 3] {
        self.attitude_printed.map(|t| parse_printed(t).0)
    }

    /// Printed bias values, °/h.
    pub fn bias(&self) -> [f64; 3] {
        self.bias_printed.map(|t| parse_printed(t).0)
    }

    /// The row's parameters with the report's steady-state initial conditions.
    pub fn params(&self) -> B2Params {
        B2Params {
            T1: 10.0,
            T2: 10.0,
            T3: 10.0,
            Wb: 0.05,
            SN: self.sigma_n_arcsec,
            SV: self.sigma_v,
            SU: self.sigma_u,
        }
    }
}

/// Performance measures of one run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Measures {
    /// Mean σ per axis, arcsec.
    pub attitude_mean_arcsec: [f64; 3],
    /// Final bias σ per axis, °/h.
    pub bias_deg_per_h: [f64; 3],
}

/// A row printed and recomputed.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Table35Comparison {
    /// The printed row.
    pub printed: Table35Row,
    /// The 1974-mode measures.
    pub seed1974: Measures,
    /// The corrected measures (same sightings, σ_n on both angles).
    pub corrected: Measures,
}

/// Recomputes one row on `schedule` (normally the report's sequence, [`seed_schedule`]).
pub fn compare_row(row: &Table35Row, schedule: &Schedule) -> Result<Table35Comparison, PadsError> {
    let options = RunOptions {
        dense_points: 0,
        ..RunOptions::default()
    };
    let measure = |fidelity| -> Result<Measures, PadsError> {
        let r = crate::analysis::covariance(
            &params_scenario(&row.params(), fidelity)?,
            schedule,
            &options,
        )?;
        Ok(Measures {
            attitude_mean_arcsec: r.mean_sigma_arcsec,
            bias_deg_per_h: r.final_bias_sigma_deg_per_h,
        })
    };
    Ok(Table35Comparison {
        printed: *row,
        seed1974: measure(Fidelity::Seed1974)?,
        corrected: measure(Fidelity::Corrected)?,
    })
}

/// Every row recomputed on the report's sighting sequence.
pub fn compare_all() -> Result<Vec<Table35Comparison>, PadsError> {
    let schedule = seed_schedule()?;
    ROWS.iter().map(|r| compare_row(r, &schedule)).collect()
}

/// The comparisons as Markdown: printed / 1974 mode / corrected, per row.
pub fn markdown(rows: &[Table35Comparison]) -> String {
    let a = |v: &[f64; 3]| format!("{:.2}/{:.2}/{:.2}", v[0], v[1], v[2]);
    let b = |v: &[f64; 3]| format!("{:.5}/{:.5}/{:.5}", v[0], v[1], v[2]);
    let mut s = String::from(
        "| row | σ_n (″) | σ_v | σ_u | attitude σ printed (″) | 1974 mode | corrected | bias σ printed (°/h) | 1974 mode | corrected | note |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for c in rows {
        let p = &c.printed;
        s.push_str(&format!(
            "| {} | {} | {} | {:e} | {} | {} | {} | {} | {} | {} | {} |\n",
            p.row,
            p.sigma_n_arcsec,
            p.sigma_v,
            p.sigma_u,
            p.attitude_printed.join("/"),
            a(&c.seed1974.attitude_mean_arcsec),
            a(&c.corrected.attitude_mean_arcsec),
            p.bias_printed.join("/"),
            b(&c.seed1974.bias_deg_per_h),
            b(&c.corrected.bias_deg_per_h),
            if p.reproduced_exactly {
                "reproduced to printed precision"
            } else {
                "1974 mode ~0.1–0.25″ low; cause unknown (no printout of this run exists)"
            }
        ));
    }
    s
}
