//! Report Table 3-1, "Single-Axis Gimbal Tracker Star Availability (Geosynchronous Orbit)",
//! recomputed with the report's own star list and with the shipped Hipparcos catalog.
//!
//! The printed rows are transcribed from the OCR of the table (`pads-1974-report.txt`, §3.1).
//! Seasons are sun ecliptic longitudes: spring 0°, summer 90°, winter 270° (the report names
//! seasons only). Every row is an equatorial geosynchronous orbit, sun exclusion 45°, no earth
//! margin (the earth, 8.7° in radius, is never within reach of these gimbal windows); counts are
//! sightings (scan-plane crossings) per orbit, gaps are degrees of orbit angle.
//!
//! The magnitude limits are applied in each catalog's own system: S-20 for the 1974 list, V for
//! Hipparcos. The two systems differ by a colour term (red stars are brighter in S-20), so the
//! Hipparcos columns answer "what would a V-limited tracker see", not "what did 1974 see".

use crate::astro::sun::{LOOK1_OBLIQUITY_RAD, sun_direction_from_ecliptic_longitude};
use crate::availability::{AvailabilityInput, count_and_max_gap_deg, raw_sightings};
use crate::catalog::Catalog;
use crate::orbit::Orbit;
use crate::scenario::J2000_OBLIQUITY_DEG;
use crate::tracker::{BoresightPreset, TrackerConfig};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// A season of Table 3-1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum Season {
    /// Sun at ecliptic longitude 0°.
    Spring,
    /// Sun at 90°.
    Summer,
    /// Sun at 270°.
    Winter,
}

impl Season {
    /// Sun ecliptic longitude of the season, degrees.
    pub fn sun_longitude_deg(&self) -> f64 {
        match self {
            Self::Spring => 0.0,
            Self::Summer => 90.0,
            Self::Winter => 270.0,
        }
    }
}

/// One printed case of Table 3-1 (a row and season).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PrintedCase {
    /// Boresight mounting.
    pub boresight: BoresightPreset,
    /// Magnitude limit (S-20 in 1974).
    pub mag_limit: f64,
    /// Gimbal freedom ±G, degrees (the Zenith row gives none; ±45° is evaluated).
    pub gimbal_freedom_deg: f64,
    /// Season.
    pub season: Season,
    /// Printed star (sighting) count, where printed.
    pub printed_count: Option<usize>,
    /// Printed largest gap, degrees (the upper end of a printed "gaps of a–b°" range).
    pub printed_max_gap_deg: Option<f64>,
    /// The printed comment, as transcribed.
    pub printed_text: &'static str,
    /// Why the recomputation with the 1974 list differs from the printed values, where it
    /// does (checked by the tests of this module).
    pub explanation: &'static str,
}

const ROW9: &str = "row 9 of the 1974 list (S-20 mag 0.65-0.70) is lost in the OCR; one star at declination 30-45° explains this row's missing crossing and the N ±60° row's two, and leaves the N ±45° rows exact";
const ROW9_TWICE: &str = "the row-9 star lost in the OCR (see the 45°N rows) is seen on both crossings here; the largest gap is 0.6° over the printed range and would shrink with it";
const FAINT: &str = "the 1974 list as printed stops at S-20 mag 3.58, so a 4.0 limit cannot be reproduced from it; the Hipparcos column shows the V ≤ 4.0 case";
const S30: &str = "the count matches the printed 40, so the star set is the same (every star with declination ≤ -60° and S-20 mag ≤ 3.5); its gaps α TrA→α Pic (30.7°) and α Pic→β Car (36.2°) are inherent to that set, so the printed range 10-23° cannot be right for this row";

/// The printed cases of Table 3-1, in table order.
pub fn printed_cases() -> Vec<PrintedCase> {
    use BoresightPreset::*;
    use Season::*;
    let c = |boresight, mag_limit, gimbal_freedom_deg, season, count, gap, text| PrintedCase {
        boresight,
        mag_limit,
        gimbal_freedom_deg,
        season,
        printed_count: count,
        printed_max_gap_deg: gap,
        printed_text: text,
        explanation: "",
    };
    let why = |mut case: PrintedCase, explanation| {
        case.explanation = explanation;
        case
    };
    vec![
        c(
            Zenith,
            3.5,
            45.0,
            Spring,
            None,
            None,
            "Significant sun interference problem, particularly near equinoxes (no gimbal freedom printed)",
        ),
        why(
            c(
                FortyFiveNorth,
                3.5,
                30.0,
                Spring,
                Some(69),
                Some(40.0),
                "Spring - 69 stars, gap of 40° (about sun)",
            ),
            ROW9,
        ),
        why(
            c(
                FortyFiveNorth,
                3.5,
                30.0,
                Summer,
                Some(53),
                Some(119.0),
                "Summer - 53 stars, gap of 119° (about sun)",
            ),
            ROW9,
        ),
        why(
            c(
                FortyFiveNorth,
                3.5,
                45.0,
                Spring,
                Some(86),
                Some(40.0),
                "Spring - 86 stars, gap of 40°",
            ),
            ROW9,
        ),
        why(
            c(
                FortyFiveNorth,
                3.5,
                45.0,
                Summer,
                Some(67),
                Some(106.0),
                "Summer - 67 stars, gap of 106°",
            ),
            ROW9,
        ),
        c(
            North,
            3.5,
            45.0,
            Spring,
            Some(58),
            Some(27.0),
            "Spring - 58 stars, maximum gap of 27°",
        ),
        c(
            North,
            3.5,
            45.0,
            Summer,
            Some(48),
            Some(27.0),
            "Summer - 48 stars, maximum gap of 27°",
        ),
        why(
            c(
                North,
                3.5,
                60.0,
                Summer,
                Some(74),
                Some(15.0),
                "74 stars, few scattered gaps of 12-15°",
            ),
            ROW9_TWICE,
        ),
        why(
            c(
                North,
                4.0,
                45.0,
                Summer,
                Some(78),
                Some(12.0),
                "78 stars, scattered gaps of 10-12°",
            ),
            FAINT,
        ),
        c(
            FortyFiveSouth,
            3.5,
            30.0,
            Winter,
            Some(80),
            Some(75.0),
            "80 stars, maximum gap of 75° (about sun), other scattered gaps of 10-22°",
        ),
        c(
            FortyFiveSouth,
            3.5,
            45.0,
            Winter,
            Some(96),
            Some(71.0),
            "96 stars (OCR \"196\"), maximum gap of 71° (about sun), other scattered gaps of 10-22°",
        ),
        why(
            c(
                South,
                3.5,
                30.0,
                Spring,
                Some(40),
                Some(23.0),
                "All seasons: 40 stars, scattered gaps of 10-23°",
            ),
            S30,
        ),
        why(
            c(
                South,
                3.5,
                30.0,
                Summer,
                Some(40),
                Some(23.0),
                "All seasons: 40 stars, scattered gaps of 10-23°",
            ),
            S30,
        ),
        why(
            c(
                South,
                3.5,
                30.0,
                Winter,
                Some(40),
                Some(23.0),
                "All seasons: 40 stars, scattered gaps of 10-23°",
            ),
            S30,
        ),
        c(
            South,
            3.5,
            45.0,
            Spring,
            Some(104),
            Some(17.0),
            "104 stars, scattered gaps of 10-17°",
        ),
    ]
}

/// One catalog's recomputation of a case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Recomputed {
    /// Sightings per orbit.
    pub count: usize,
    /// Largest gap, degrees.
    pub max_gap_deg: f64,
}

/// A row of the side-by-side comparison.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct ComparisonRow {
    /// The printed case.
    pub case: PrintedCase,
    /// With the report's star list, S-20 magnitudes, LOOK1's obliquity.
    pub seed1974: Recomputed,
    /// With the Hipparcos extract, V magnitudes, J2000 obliquity.
    pub hipparcos: Recomputed,
    /// Why the 1974-list recomputation differs from the printed values, where it does.
    pub note: String,
}

fn recompute(case: &PrintedCase, catalog: &Arc<Catalog>, obliquity_rad: f64) -> Recomputed {
    let orbit = Orbit::geo1974();
    let tracker = TrackerConfig {
        boresight_deg: case.boresight.boresight_deg(),
        gimbal_min_deg: -case.gimbal_freedom_deg,
        gimbal_max_deg: case.gimbal_freedom_deg,
        mag_limit: case.mag_limit,
        ..TrackerConfig::baseline()
    };
    let input = AvailabilityInput {
        orbit: &orbit,
        tracker: &tracker,
        sun: sun_direction_from_ecliptic_longitude(case.season.sun_longitude_deg(), obliquity_rad),
        epoch: None,
    };
    let prepared = catalog.prepare(None);
    let mut raw = Vec::new();
    raw_sightings(&input, &prepared, &mut raw);
    let (count, max_gap_deg) = count_and_max_gap_deg(&raw);
    Recomputed { count, max_gap_deg }
}

/// Recomputes every printed case with both catalogs.
pub fn compare() -> Vec<ComparisonRow> {
    let seed = Catalog::seed1974();
    let hip = Catalog::hipparcos();
    printed_cases()
        .into_iter()
        .map(|case| {
            let s = recompute(&case, &seed, LOOK1_OBLIQUITY_RAD);
            let h = recompute(&case, &hip, J2000_OBLIQUITY_DEG.to_radians());
            let note = case.explanation.to_string();
            ComparisonRow {
                case,
                seed1974: s,
                hipparcos: h,
                note,
            }
        })
        .collect()
}

/// The comparison as a Markdown table.
pub fn markdown(rows: &[ComparisonRow]) -> String {
    let mut s = String::from(
        "| boresight | mag | gimbal | season | printed count | printed max gap | 1974 list count | 1974 list max gap | Hipparcos (V) count | Hipparcos max gap | note |\n\
         |---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let opt = |v: Option<String>| v.unwrap_or_else(|| "—".into());
        s.push_str(&format!(
            "| {} | {} | ±{}° | {:?} | {} | {} | {} | {:.1}° | {} | {:.1}° | {} |\n",
            r.case.boresight.name(),
            r.case.mag_limit,
            r.case.gimbal_freedom_deg,
            r.case.season,
            opt(r.case.printed_count.map(|c| c.to_string())),
            opt(r.case.printed_max_gap_deg.map(|g| format!("{g}°"))),
            r.seed1974.count,
            r.seed1974.max_gap_deg,
            r.hipparcos.count,
            r.hipparcos.max_gap_deg,
            r.note
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    //! Compared: availability with the report's own star list (S-20 magnitudes, LOOK1's
    //! obliquity, no precession) against the printed Table 3-1. Counts must match exactly where
    //! no explanation is recorded, and the largest gap to 1° (the table prints whole degrees
    //! and the positions are good to 0.05 s of orbit motion); each recorded explanation is
    //! checked to hold as stated.
    use super::*;

    fn seed(case: &PrintedCase) -> Recomputed {
        recompute(case, &Catalog::seed1974(), LOOK1_OBLIQUITY_RAD)
    }

    #[test]
    fn unexplained_rows_match_the_printed_counts_and_gaps() {
        for case in printed_cases().iter().filter(|c| c.explanation.is_empty()) {
            let r = seed(case);
            if let Some(pc) = case.printed_count {
                assert_eq!(r.count, pc, "{case:?}");
            }
            if let Some(pg) = case.printed_max_gap_deg {
                assert!((r.max_gap_deg - pg).abs() <= 1.0, "{case:?}: {r:?}");
            }
        }
    }

    #[test]
    fn the_lost_row_9_star_explains_the_45n_and_n60_rows() {
        for case in printed_cases() {
            let r = seed(&case);
            let (pc, pg) = (
                case.printed_count.unwrap_or(0),
                case.printed_max_gap_deg.unwrap_or(0.0),
            );
            if case.explanation == ROW9 {
                assert_eq!(r.count + 1, pc, "{case:?}");
                assert!((r.max_gap_deg - pg).abs() <= 1.0, "{case:?}: {r:?}");
            } else if case.explanation == ROW9_TWICE {
                assert_eq!(r.count + 2, pc, "{case:?}");
                assert!((r.max_gap_deg - pg).abs() <= 1.0, "{case:?}: {r:?}");
            } else if case.boresight == BoresightPreset::North && case.mag_limit == 3.5 {
                // The N ±45° rows see declinations ≥ 45° only: unaffected by the lost star.
                assert_eq!(r.count, pc, "{case:?}");
            }
        }
    }

    #[test]
    fn south_30_has_the_printed_count_but_larger_gaps() {
        for case in printed_cases().iter().filter(|c| c.explanation == S30) {
            let r = seed(case);
            assert_eq!(r.count, 40);
            assert!((r.max_gap_deg - 36.24).abs() < 0.01, "{r:?}");
        }
    }

    #[test]
    fn the_faint_row_cannot_be_reproduced_from_the_printed_list() {
        let max_mag = Catalog::seed1974()
            .stars
            .iter()
            .map(|s| s.mag)
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(max_mag < 3.6, "{max_mag}");
        let faint = printed_cases()
            .into_iter()
            .find(|c| c.explanation == FAINT)
            .unwrap();
        let at_35 = PrintedCase {
            mag_limit: 3.5,
            ..faint.clone()
        };
        assert!(seed(&faint).count - seed(&at_35).count <= 2);
    }
}
