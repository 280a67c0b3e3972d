//! Report App. B.2: the printed PADSCO covariance histories of the eight test cases, and their
//! recomputation in the 1974-fidelity and corrected modes (spec §6).
//!
//! The printed rows (`crates/pads-core/data/b2-rows.json`, parsed from the report OCR with the report
//! line of each row) give, per sighting, S1..S3 (pre-update) and T1..T3 (post-update) 1σ
//! attitude error in arcsec, printed to 0.1″. A row is `*_validated` when its printed RSS
//! columns agree with its components, i.e. the OCR read it correctly.
//!
//! All cases: geosynchronous equatorial orbit (the report's constants), boresight S, ±45°,
//! S-20 mag ≤ 3.5, spring; the sighting sequence is LOOK1's, in orbit-angle order, repeated
//! every orbit — `{"fidelity": "seed1974"}` with the case's gyro, filter and noise. The
//! corrected recomputation runs the same sighting sequence with the corrected arithmetic
//! (σ_n on both angles).

use crate::catalog::Catalog;
use crate::covariance::{RunOptions, Schedule, UpdateRecord};
use crate::error::PadsError;
use crate::fidelity::Fidelity;
use crate::scenario::{ResolvedScenario, Scenario};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// The printed rows, as bundled.
const B2_ROWS_JSON: &str = include_str!("../../../data/b2-rows.json");

/// A case's parameters, as printed in the B.2 case table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[allow(non_snake_case)]
pub struct B2Params {
    /// Initial roll σ, arcsec.
    pub T1: f64,
    /// Initial pitch σ, arcsec.
    pub T2: f64,
    /// Initial yaw σ, arcsec.
    pub T3: f64,
    /// Initial bias σ, °/h.
    pub Wb: f64,
    /// Tracker noise σ_n, arcsec.
    pub SN: f64,
    /// σ_v, arcsec/s^½.
    pub SV: f64,
    /// σ_u, arcsec/s^{3/2}.
    pub SU: f64,
}

/// One printed row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[allow(non_snake_case)]
pub struct B2Row {
    /// Printed time, s.
    pub t: f64,
    /// 1-based position in the 104-sighting sequence (absent where the OCR left it ambiguous
    /// between the two entries of a double star).
    pub idx: Option<usize>,
    /// Printed pre-update σ (roll, pitch, yaw), arcsec.
    pub S1: Option<f64>,
    /// See `S1`.
    pub S2: Option<f64>,
    /// See `S1`.
    pub S3: Option<f64>,
    /// Printed post-update σ, arcsec.
    pub T1: Option<f64>,
    /// See `T1`.
    pub T2: Option<f64>,
    /// See `T1`.
    pub T3: Option<f64>,
    /// Whether the S columns were read correctly.
    pub S_validated: bool,
    /// Whether the T columns were read correctly.
    pub T_validated: bool,
    /// Line of the row in the report OCR text.
    pub seed_line: usize,
}

impl B2Row {
    /// Printed pre-update σ, if all three were read.
    pub fn pre(&self) -> Option<[f64; 3]> {
        Some([self.S1?, self.S2?, self.S3?])
    }

    /// Printed post-update σ, if all three were read.
    pub fn post(&self) -> Option<[f64; 3]> {
        Some([self.T1?, self.T2?, self.T3?])
    }
}

/// One printed case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct B2Case {
    /// "C1" .. "C8".
    pub case: String,
    /// Its parameters.
    pub params: B2Params,
    /// Its printed rows.
    pub rows: Vec<B2Row>,
}

#[derive(Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[cfg_attr(feature = "ts", ts(optional_fields))]
struct B2File {
    cases: Vec<B2Case>,
}

/// The eight printed cases.
pub fn cases() -> &'static [B2Case] {
    static CASES: OnceLock<Vec<B2Case>> = OnceLock::new();
    CASES.get_or_init(|| {
        serde_json::from_str::<B2File>(B2_ROWS_JSON)
            .expect("bundled b2-rows.json is valid (tested)")
            .cases
    })
}

impl B2Case {
    /// The case as a scenario: `{"fidelity": "seed1974"}` with its gyro, filter and noise.
    pub fn scenario(&self, fidelity: Fidelity) -> Result<ResolvedScenario, PadsError> {
        params_scenario(&self.params, fidelity)
    }
}

/// The report's orbit, catalog and tracker with the given case parameters, resolved.
pub fn params_scenario(p: &B2Params, fidelity: Fidelity) -> Result<ResolvedScenario, PadsError> {
    let doc = serde_json::json!({
        "fidelity": "seed1974",
        "gyro": {"sigma_v_arcsec_per_sqrt_s": p.SV, "sigma_u_arcsec_per_s3_2": p.SU},
        "filter": {
            "initial_attitude_sigma_arcsec": [p.T1, p.T2, p.T3],
            "initial_bias_sigma_deg_per_h": p.Wb,
            "duration_s": 86_400.0,
            "settle_s": 21_600.0
        },
        "tracker": {"noise_arcsec": p.SN}
    });
    let mut r = Scenario::from_json(&doc.to_string())?.resolve()?;
    r.fidelity = fidelity;
    Ok(r)
}

/// The report's sighting sequence (LOOK1 with the 1974 list, orbit and obliquity).
pub fn seed_schedule() -> Result<Schedule, PadsError> {
    let s = Scenario::from_json(r#"{"fidelity": "seed1974"}"#)?.resolve()?;
    Ok(crate::analysis::schedule(&s, &Catalog::seed1974()))
}

/// A printed row beside the two recomputations.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct B2RowComparison {
    /// The printed row.
    pub printed: B2Row,
    /// The 1974-mode record of the same sighting.
    pub seed1974: Option<UpdateRecord>,
    /// The corrected record of the same sighting.
    pub corrected: Option<UpdateRecord>,
}

impl B2RowComparison {
    /// Validated printed values and their 1974-mode values: (printed, computed) pairs.
    pub fn validated_pairs(&self) -> Vec<(f64, f64)> {
        let mut v = Vec::new();
        let Some(rec) = &self.seed1974 else { return v };
        if self.printed.S_validated {
            if let Some(pre) = self.printed.pre() {
                v.extend(pre.iter().zip(&rec.pre_sigma_arcsec).map(|(a, b)| (*a, *b)));
            }
        }
        if self.printed.T_validated {
            if let Some(post) = self.printed.post() {
                v.extend(
                    post.iter()
                        .zip(&rec.post_sigma_arcsec)
                        .map(|(a, b)| (*a, *b)),
                );
            }
        }
        v
    }
}

/// Agreement of the 1974 mode with the validated printed values of a case.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct B2Agreement {
    /// Number of validated printed values compared.
    pub values: usize,
    /// Fraction within 0.05″ (the printed rounding).
    pub fraction_within_0_05: f64,
    /// Largest |computed − printed|, arcsec.
    pub worst_arcsec: f64,
}

/// One case, printed and recomputed.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct B2Comparison {
    /// The case.
    pub case: String,
    /// Its parameters.
    pub params: B2Params,
    /// Rows.
    pub rows: Vec<B2RowComparison>,
    /// 1974-mode agreement over the validated values.
    pub agreement: B2Agreement,
}

/// The record of `history` at printed time `t` and 1-based sequence index `idx`. When `idx`
/// is unknown (a double star), the entry at that time closest to the printed values.
fn find<'a>(history: &'a [UpdateRecord], row: &B2Row) -> Option<&'a UpdateRecord> {
    let candidates = history.iter().filter(|r| {
        (r.t_s - row.t).abs() <= 0.06 && row.idx.is_none_or(|i| r.sighting_index + 1 == i)
    });
    let distance = |r: &UpdateRecord| {
        let mut d = 0.0f64;
        if let Some(p) = row.pre() {
            d = (0..3)
                .map(|i| (r.pre_sigma_arcsec[i] - p[i]).abs())
                .fold(d, f64::max);
        }
        if let Some(p) = row.post() {
            d = (0..3)
                .map(|i| (r.post_sigma_arcsec[i] - p[i]).abs())
                .fold(d, f64::max);
        }
        d
    };
    candidates.min_by(|a, b| distance(a).total_cmp(&distance(b)))
}

/// Recomputes one case on `schedule` (normally [`seed_schedule`]).
pub fn compare_case(case: &B2Case, schedule: &Schedule) -> Result<B2Comparison, PadsError> {
    let options = RunOptions {
        dense_points: 0,
        ..RunOptions::default()
    };
    let seed =
        crate::analysis::covariance(&case.scenario(Fidelity::Seed1974)?, schedule, &options)?;
    let corr =
        crate::analysis::covariance(&case.scenario(Fidelity::Corrected)?, schedule, &options)?;
    let rows: Vec<B2RowComparison> = case
        .rows
        .iter()
        .map(|row| B2RowComparison {
            printed: row.clone(),
            seed1974: find(&seed.history, row).cloned(),
            corrected: row
                .idx
                .and_then(|i| {
                    corr.history
                        .iter()
                        .find(|r| r.sighting_index + 1 == i && (r.t_s - row.t).abs() <= 0.06)
                })
                .or_else(|| find(&corr.history, row))
                .cloned(),
        })
        .collect();
    let pairs: Vec<(f64, f64)> = rows.iter().flat_map(|r| r.validated_pairs()).collect();
    let within = pairs
        .iter()
        .filter(|(a, b)| (a - b).abs() <= 0.05 + 1e-9)
        .count();
    let worst = pairs.iter().map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    Ok(B2Comparison {
        case: case.case.clone(),
        params: case.params,
        agreement: B2Agreement {
            values: pairs.len(),
            fraction_within_0_05: if pairs.is_empty() {
                0.0
            } else {
                within as f64 / pairs.len() as f64
            },
            worst_arcsec: worst,
        },
        rows,
    })
}

fn triple(v: Option<[f64; 3]>) -> String {
    match v {
        Some(v) => format!("{:.1}/{:.1}/{:.1}", v[0], v[1], v[2]),
        None => "—".into(),
    }
}

/// The comparisons as Markdown: one table per case, printed / 1974 mode / corrected.
pub fn markdown(comparisons: &[B2Comparison]) -> String {
    let mut s = String::new();
    for c in comparisons {
        let p = &c.params;
        s.push_str(&format!(
            "### App. B.2 case {} — initial {}/{}/{}″, {} °/h; σ_n = {}″, σ_v = {}, σ_u = {:e}\n\n",
            &c.case[1..],
            p.T1,
            p.T2,
            p.T3,
            p.Wb,
            p.SN,
            p.SV,
            p.SU
        ));
        s.push_str(&format!(
            "1974 mode vs validated printed values: {} values, {:.1} % within 0.05″, worst {:.2}″.\n\n",
            c.agreement.values,
            100.0 * c.agreement.fraction_within_0_05,
            c.agreement.worst_arcsec
        ));
        s.push_str(
            "| t (s) | # | pre S1/S2/S3 printed | 1974 mode | corrected | post T1/T2/T3 printed | 1974 mode | corrected | report line |\n|---|---|---|---|---|---|---|---|---|\n",
        );
        for r in &c.rows {
            let pre = |x: &Option<UpdateRecord>| triple(x.as_ref().map(|r| r.pre_sigma_arcsec));
            let post = |x: &Option<UpdateRecord>| triple(x.as_ref().map(|r| r.post_sigma_arcsec));
            s.push_str(&format!(
                "| {:.1} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                r.printed.t,
                r.printed.idx.map_or("?".into(), |i| i.to_string()),
                triple(r.printed.pre()),
                pre(&r.seed1974),
                pre(&r.corrected),
                triple(r.printed.post()),
                post(&r.seed1974),
                post(&r.corrected),
                r.printed.seed_line
            ));
        }
        s.push('\n');
    }
    s
}
