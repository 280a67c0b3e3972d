//! The two-axis `best_conditioned` policy never does worse with more candidates.
//!
//! Property: for random scenarios (orbit GEO or 500 km, boresight, inner and outer freedom,
//! update period, sun longitude) and two magnitude limits m₁ < m₂ on the policy's 0.5-mag grid,
//! the covariance analysis of the m₂ schedule has an RSS of the time-averaged σ (the quantity
//! the policy minimises, √Σ mean_σ²) no larger than the m₁ schedule's. The candidates of m₂
//! contain m₁'s (the magnitude limit is a prefix of the brightness-sorted catalog), and the
//! policy keeps the greedy schedule of every grid cut as an alternative, so m₁'s choice is
//! always among m₂'s. Tolerance 1e-9 relative: the same schedule evaluated twice is
//! bit-identical, so any excess is a real violation.
//!
//! A seeded loop (24 cases, deterministic), not proptest: each case runs the selection and two
//! covariance runs, and shrinking would add nothing to a counterexample's printed scenario.

use pads_core::Scenario;
use pads_core::analysis;
use pads_core::catalog::Catalog;
use rand::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

fn rss(json: &str) -> (f64, [f64; 3]) {
    let s = Scenario::from_json(json).unwrap().resolve().unwrap();
    let schedule = analysis::schedule(&s, &Catalog::hipparcos());
    let r = analysis::covariance(&s, &schedule, &Default::default()).unwrap();
    let m = r.mean_sigma_arcsec;
    ((m[0] * m[0] + m[1] * m[1] + m[2] * m[2]).sqrt(), m)
}

#[test]
fn more_candidates_never_do_worse() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(15);
    let mut improved = 0;
    for case in 0..24 {
        let leo = rng.random_bool(0.3);
        let orbit = if leo { "leo500" } else { "geo" };
        let boresight = rng.random_range(-90.0f64..=0.0).round();
        let outer = rng.random_range(20.0f64..60.0).round();
        let inner = rng.random_range(3.0f64..20.0).round();
        let period = [120.0, 300.0, 600.0][rng.random_range(0..3)];
        let sun = rng.random_range(0.0f64..360.0).round();
        let m1 = [2.5, 3.0, 3.5, 4.0][rng.random_range(0..4)];
        let m2 = m1 + [0.5, 1.0, 1.5][rng.random_range(0..3)];
        let doc = |m: f64| {
            format!(
                r#"{{"orbit": {{"preset": "{orbit}"}}, "sun_longitude_deg": {sun},
                    "tracker": {{"kind": "two_axis", "boresight_deg": {boresight},
                                 "gimbal_min_deg": -{outer}, "gimbal_max_deg": {outer}, "mag_limit": {m},
                                 "two_axis": {{"selection": "best_conditioned", "inner_min_deg": -{inner},
                                               "inner_max_deg": {inner}, "update_period_s": {period}}}}},
                    "filter": {{"duration_s": {d}, "settle_s": {w}}}}}"#,
                d = if leo { 17_000 } else { 172_000 },
                w = if leo { 5_700 } else { 86_000 },
            )
        };
        let (a, sa) = rss(&doc(m1));
        let (b, sb) = rss(&doc(m2));
        eprintln!(
            "case {case}: m {m1} → {m2}: RSS σ {a:.4}″ → {b:.4}″ (per axis {sa:.3?} → {sb:.3?})"
        );
        assert!(
            b <= a * (1.0 + 1e-9) || !a.is_finite(),
            "case {case}: {} gave {b}″ > {a}″ with m = {m1}",
            doc(m2)
        );
        if b < a * (1.0 - 1e-6) {
            improved += 1;
        }
    }
    // Not vacuous: more candidates usually help.
    assert!(improved >= 6, "{improved} of 24 improved");
}
