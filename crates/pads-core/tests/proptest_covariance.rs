//! Property tests of the covariance analysis over random scenarios and star schedules.
//!
//! For random gyro grades (σ_v 1e-4–50 ″/√s, σ_u 1e-8–5e-3 ″/s^{3/2}, doubled within the valid ranges), tracker noise
//! (0.01″ to 1800″, doubled),
//! initial uncertainties, orbits and user schedules (including a star on the orbit normal,
//! γ = ±90°), the analysis must return a result (never panic) whose every σ is finite and
//! non-negative, with post-update σ ≤ pre-update σ on every axis; and, as Kalman theory says
//! (the Riccati recursion is monotone in Q and R), doubling σ_n, σ_v or σ_u may not decrease any
//! post-update σ. Tolerances: 1e-9 relative (rounding over a few hundred updates), plus 1e-12″
//! absolute; the monotonicity check adds the update's conditioning: a scalar update that shrinks
//! a variance by a factor (pre/post)² loses that many units of rounding (64 ε (pre/post)²), and
//! the extremes drawn here reach factors of 1e8.

use pads_core::Scenario;
use pads_core::covariance::RunOptions;
use proptest::prelude::*;

#[derive(Debug, Clone)]
struct Case {
    sigma_v: f64,
    sigma_u: f64,
    noise: f64,
    initial_arcsec: f64,
    altitude_km: f64,
    period_s: f64,
    sightings: Vec<(f64, f64)>,
}

fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..hi.ln()).prop_map(f64::exp)
}

fn case() -> impl Strategy<Value = Case> {
    (
        log_uniform(1e-4, 50.0),
        log_uniform(1e-8, 5e-3),
        log_uniform(0.01, 1800.0),
        log_uniform(0.1, 3600.0),
        prop_oneof![Just(500.0), Just(35_786.0), 200.0..400_000.0f64],
        log_uniform(600.0, 86_400.0),
        prop::collection::vec(
            (
                0.0..1.0f64,
                prop_oneof![Just(90.0), Just(-90.0), -180.0..180.0f64],
            ),
            1..20,
        ),
    )
        .prop_map(|(sv, su, n, p0, alt, period, raw)| {
            let mut times: Vec<(f64, f64)> = raw
                .into_iter()
                .map(|(f, g)| (f * period * 0.999, g))
                .collect();
            times.sort_by(|a, b| a.0.total_cmp(&b.0));
            Case {
                sigma_v: sv,
                sigma_u: su,
                noise: n,
                initial_arcsec: p0,
                altitude_km: alt,
                period_s: period,
                sightings: times,
            }
        })
}

fn scenario(c: &Case, noise_scale: f64, sv_scale: f64, su_scale: f64) -> String {
    let sightings: Vec<String> = c
        .sightings
        .iter()
        .map(|(t, g)| format!(r#"{{"t_s": {t}, "gimbal_deg": {g}}}"#))
        .collect();
    format!(
        r#"{{"orbit": {{"altitude_km": {alt}}},
            "gyro": {{"sigma_v_arcsec_per_sqrt_s": {sv}, "sigma_u_arcsec_per_s3_2": {su}}},
            "tracker": {{"noise_arcsec": {n}}},
            "filter": {{"initial_attitude_sigma_arcsec": [{p0}, {p0}, {p0}],
                        "duration_s": {dur}, "settle_s": 0}},
            "sightings": [{list}], "repeat_period_s": {period}}}"#,
        alt = c.altitude_km,
        sv = c.sigma_v * sv_scale,
        su = c.sigma_u * su_scale,
        n = c.noise * noise_scale,
        p0 = c.initial_arcsec,
        dur = (3.0 * c.period_s).min(172_800.0),
        list = sightings.join(","),
        period = c.period_s,
    )
}

fn run(text: &str) -> Vec<([f64; 3], [f64; 3])> {
    let s = Scenario::from_json(text).unwrap().resolve().unwrap();
    let schedule = pads_core::analysis::schedule_by_name(&s, None).unwrap();
    let opts = RunOptions {
        dense_points: 0,
        ..RunOptions::default()
    };
    let r = pads_core::analysis::covariance(&s, &schedule, &opts).unwrap();
    for v in r
        .mean_sigma_arcsec
        .iter()
        .chain(&r.final_bias_sigma_deg_per_h)
    {
        assert!(v.is_finite() && *v >= 0.0, "{v}");
    }
    r.history
        .iter()
        .map(|h| (h.pre_sigma_arcsec, h.post_sigma_arcsec))
        .collect()
}

fn not_below(a: f64, b: f64) -> bool {
    not_below_with(a, b, 0.0)
}

/// `a ≥ b` up to rounding, with `extra` relative tolerance.
fn not_below_with(a: f64, b: f64, extra: f64) -> bool {
    a >= b * (1.0 - 1e-9 - extra) - 1e-12
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn covariance_is_sane_and_monotone_in_every_noise(c in case()) {
        let base = run(&scenario(&c, 1.0, 1.0, 1.0));
        prop_assert!(!base.is_empty());
        for (pre, post) in &base {
            for i in 0..3 {
                prop_assert!(pre[i].is_finite() && post[i].is_finite());
                prop_assert!(post[i] >= 0.0);
                prop_assert!(not_below(pre[i], post[i]), "pre {:?} post {:?}", pre, post);
            }
        }
        for (scale, what) in [((2.0, 1.0, 1.0), "σ_n"), ((1.0, 2.0, 1.0), "σ_v"), ((1.0, 1.0, 2.0), "σ_u")] {
            let more = run(&scenario(&c, scale.0, scale.1, scale.2));
            prop_assert_eq!(more.len(), base.len());
            for ((pre, a), (_, b)) in base.iter().zip(&more) {
                for i in 0..3 {
                    let conditioning = 64.0 * f64::EPSILON * (pre[i] / a[i].max(1e-300)).powi(2);
                    prop_assert!(
                        not_below_with(b[i], a[i], conditioning),
                        "doubling {} lowered σ: {:?} → {:?}", what, a, b
                    );
                }
            }
        }
    }
}
