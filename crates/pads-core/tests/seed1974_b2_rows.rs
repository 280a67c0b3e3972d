//! 1974-fidelity mode against the printed PADSCO histories of report App. B.2 (spec §6).
//!
//! Compared: every validated printed value (S1..S3 pre-update, T1..T3 post-update σ, arcsec;
//! `tests/fixtures/b2-rows.json`, rows whose printed RSS columns confirm the OCR reading) with
//! the 1974-mode record of the same sighting, for the report's sighting sequence (LOOK1 with
//! `catalog/seed1974.csv`, orbit geo1974, spring) and the case's parameters.
//!
//! Tolerances: the values are printed to 0.1″, so an exact reproduction is within 0.05″ of
//! every value. Each value is asserted within 0.15″ — the few values beyond 0.05″ are OCR slips
//! (e.g. C1 line 3143, T3 printed "tbg", read 1.9 while its RT column implies 1.6–1.77) or sit
//! at sightings (idx 34/35) where the degrees-as-radians defect amplifies the 1e-5° rounding of
//! the reconstructed star positions about 57-fold; spec §6 reports the same worst case, 0.15″,
//! for its reference re-implementation. Per case, at least 98 % of the values must be within
//! 0.05″ (spec §6: 98–100 %), which a wrong model cannot meet.

use pads_core::analysis::report1974::b2::{self, B2Comparison};

fn check(case: &str) -> B2Comparison {
    let schedule = b2::seed_schedule().expect("the report's sighting sequence");
    assert_eq!(schedule.sightings.len(), 104);
    let c = b2::cases().iter().find(|c| c.case == case).expect("case");
    let cmp = b2::compare_case(c, &schedule).expect("runs");
    for row in &cmp.rows {
        let validated = row.printed.S_validated || row.printed.T_validated;
        if validated {
            assert!(
                row.seed1974.is_some(),
                "{case}: no update at printed t = {} (idx {:?})",
                row.printed.t,
                row.printed.idx
            );
        }
        for (printed, computed) in row.validated_pairs() {
            let d = (printed - computed).abs();
            if d > 0.05 {
                eprintln!(
                    "{case} t={} (line {}): printed {printed}, 1974 mode {computed:.3}",
                    row.printed.t, row.printed.seed_line
                );
            }
            assert!(
                d <= 0.15,
                "{case} t={} (report line {}): printed {printed}, 1974 mode {computed:.3}",
                row.printed.t,
                row.printed.seed_line
            );
        }
    }
    eprintln!(
        "{case}: {} values, {:.1} % within 0.05″, worst {:.3}″",
        cmp.agreement.values,
        100.0 * cmp.agreement.fraction_within_0_05,
        cmp.agreement.worst_arcsec
    );
    assert!(
        cmp.agreement.values >= 50,
        "{case}: too few validated values"
    );
    assert!(
        cmp.agreement.fraction_within_0_05 >= 0.98,
        "{case}: only {:.1} % within 0.05″",
        100.0 * cmp.agreement.fraction_within_0_05
    );
    cmp
}

#[test]
fn case_1_sv_0_115_su_3_33e_5() {
    let cmp = check("C1");
    // The first sighting (δ Cen, γ = −129.47°): printed post-update 3.0/13.8/17.5″.
    let first = cmp.rows[0].seed1974.as_ref().unwrap();
    assert!((first.post_sigma_arcsec[1] - 13.8).abs() < 0.05);
}

#[test]
fn case_2_sv_0_05_su_3_2e_5() {
    check("C2");
}

#[test]
fn case_3_sv_0_05_su_1_6e_5() {
    check("C3");
}

#[test]
fn case_4_sv_0_015_su_3_2e_5() {
    check("C4");
}

#[test]
fn case_5_sv_0_015_su_1_6e_5() {
    check("C5");
}

#[test]
fn case_6_initial_360_arcsec() {
    let cmp = check("C6");
    // Spec §6: the first update from 360″ prints 3.0/222.5/283.7″ only with the defect; the
    // corrected geometry gives ≈ 3.0/278/229″.
    let first = &cmp.rows[0];
    let s = first.seed1974.as_ref().unwrap();
    assert!(
        (s.post_sigma_arcsec[1] - 222.5).abs() < 0.05
            && (s.post_sigma_arcsec[2] - 283.7).abs() < 0.05
    );
    let c = first.corrected.as_ref().unwrap();
    assert!(
        (c.post_sigma_arcsec[1] - 278.0).abs() < 1.0,
        "{:?}",
        c.post_sigma_arcsec
    );
    assert!(
        (c.post_sigma_arcsec[2] - 229.0).abs() < 1.0,
        "{:?}",
        c.post_sigma_arcsec
    );
}

#[test]
fn case_7_initial_bias_0_1_deg_per_h() {
    check("C7");
}

#[test]
fn case_8_initial_360_arcsec_and_0_1_deg_per_h() {
    check("C8");
}
