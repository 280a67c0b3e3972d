//! 1974-fidelity mode against report Table 3-5, one test per printed row (spec §6).
//!
//! Compared: the printed time-averaged attitude σ (roll/pitch/yaw, ″, over 21 600–86 400 s)
//! and final bias σ (°/h) with the 1974-mode performance measures of the same case (the
//! report's sighting sequence; initial 10″ and 0.05 °/h, report §3.3.2).
//!
//! Tolerances. Rows 5–8 (σ_n = 3, σ_u ≤ 3.2e-5): printed precision. The program printed the
//! mean with F5.2 and the biases with E10.3 (listing lines 01030–01040, reading the garbled OCR
//! "2PX, 17 5.2" as FORMAT(20X,2F5.2)) and the table rounds
//! those printouts again, so a value agrees when it is within half a unit of its last printed
//! digit plus half a unit of the program's printed digit (0.005″; 0.0000005–0.000005 °/h, half
//! the third significant digit). Rows 1–4 (σ_n = 2, or σ_u = 3.33e-5): the 1974 mode comes out
//! up to ~0.25″ and ~0.0005 °/h low; no printout of those runs exists and the cause is unknown
//! (the B.2 history of row 4's parameters, case 1, is itself reproduced), so they are checked
//! to 0.3″ and 0.0005 °/h, the bound the spec gives.

use pads_core::analysis::report1974::table_3_5::{self, Table35Comparison, parse_printed};

fn program_digit_attitude() -> f64 {
    0.005
}

fn program_digit_bias(value: f64) -> f64 {
    // Half the third significant digit of an E10.3 printout.
    0.5 * 10f64.powi(value.abs().log10().floor() as i32 - 2)
}

fn compare(row: usize) -> Table35Comparison {
    let schedule = pads_core::analysis::report1974::b2::seed_schedule().unwrap();
    let printed = &table_3_5::ROWS[row - 1];
    table_3_5::compare_row(printed, &schedule).unwrap()
}

fn check_exact(row: usize) {
    let c = compare(row);
    for i in 0..3 {
        let (p, half) = parse_printed(c.printed.attitude_printed[i]);
        let v = c.seed1974.attitude_mean_arcsec[i];
        assert!(
            (v - p).abs() <= half + program_digit_attitude() + 1e-12,
            "row {row} axis {i}: printed {p}, 1974 mode {v:.4}″"
        );
        let (p, half) = parse_printed(c.printed.bias_printed[i]);
        let v = c.seed1974.bias_deg_per_h[i];
        assert!(
            (v - p).abs() <= half + program_digit_bias(v) + 1e-12,
            "row {row} axis {i}: printed {p}, 1974 mode {v:.6} °/h"
        );
    }
}

fn check_unexplained(row: usize) {
    let c = compare(row);
    for i in 0..3 {
        let p = c.printed.attitude()[i];
        let v = c.seed1974.attitude_mean_arcsec[i];
        assert!(
            (v - p).abs() <= 0.3,
            "row {row} axis {i}: printed {p}, 1974 mode {v:.3}″"
        );
        let p = c.printed.bias()[i];
        let v = c.seed1974.bias_deg_per_h[i];
        assert!(
            (v - p).abs() <= 0.0005,
            "row {row} axis {i}: printed {p}, 1974 mode {v:.5} °/h"
        );
    }
}

#[test]
fn row_1_sn_2_sv_0_115_su_3_33e_5_within_0_3_arcsec() {
    check_unexplained(1);
}

#[test]
fn row_2_sn_2_sv_0_05_su_3_33e_5_within_0_3_arcsec() {
    check_unexplained(2);
}

#[test]
fn row_3_sn_2_sv_0_05_su_1_6e_5_within_0_3_arcsec() {
    check_unexplained(3);
}

#[test]
fn row_4_sn_3_sv_0_115_su_3_33e_5_within_0_3_arcsec() {
    check_unexplained(4);
}

#[test]
fn row_5_sn_3_sv_0_05_su_3_2e_5_to_printed_precision() {
    check_exact(5);
}

#[test]
fn row_6_sn_3_sv_0_05_su_1_6e_5_to_printed_precision() {
    check_exact(6);
}

#[test]
fn row_7_sn_3_sv_0_015_su_3_2e_5_to_printed_precision() {
    check_exact(7);
}

#[test]
fn row_8_sn_3_sv_0_015_su_1_6e_5_to_printed_precision() {
    check_exact(8);
}

#[test]
fn corrected_mode_does_not_meet_the_goal_the_1974_mode_claims() {
    // The erratum in numbers: with the correct measurement geometry the pitch σ of row 8 (the
    // report's best case) exceeds the 3.6″ goal that the 1974 arithmetic meets.
    let c = compare(8);
    assert!(c.seed1974.attitude_mean_arcsec.iter().all(|&s| s < 3.6));
    assert!(
        c.corrected.attitude_mean_arcsec[1] > 3.6,
        "{:?}",
        c.corrected.attitude_mean_arcsec
    );
}
