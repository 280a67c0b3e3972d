//! Property tests of the tracker kinds over random scenarios: two-axis gimbals (inner limits,
//! update period, policy), fixed heads (random boresights including the orbit normal, nadir
//! and zenith, fields of view, NEAs, update periods) and single-gimbal tracking passes, on
//! random orbits from 200 km to lunar distance. The analysis returns a result or a validation
//! error, never panics; every σ is finite and non-negative; post-update σ ≤ pre-update σ on
//! every axis (1e-9 relative + 1e-12″: rounding over the run's updates); schedules are in time
//! order within one period. The 1974 list keeps each case fast (the geometry code is the same).

use pads_core::Scenario;
use pads_core::catalog::Catalog;
use pads_core::covariance::RunOptions;
use proptest::prelude::*;

fn head() -> impl Strategy<Value = String> {
    (
        prop_oneof![
            Just([0.0, 1.0, 0.0]),
            Just([0.0, 0.0, 1.0]),
            Just([0.0, 0.0, -1.0]),
            (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64).prop_map(|(a, b, c)| [a, b, c + 0.01]),
        ],
        1.0..60.0f64,
        1.0..8.0f64,
        1u32..6,
        0.5..100.0f64,
        5.0..600.0f64,
    )
        .prop_map(|(b, fov, mag, k, nea, period)| {
            format!(
                r#"{{"boresight_body": [{}, {}, {}], "fov_deg": {fov}, "mag_limit": {mag},
                    "min_stars": {k}, "nea_cross_arcsec": {nea}, "nea_roll_arcsec": {},
                    "update_period_s": {period}}}"#,
                b[0],
                b[1],
                b[2],
                nea * 7.0
            )
        })
}

fn tracker() -> impl Strategy<Value = String> {
    prop_oneof![
        (-60.0..0.0f64, 0.0..60.0f64, 10.0..3000.0f64, any::<bool>()).prop_map(
            |(lo, hi, period, best)| format!(
                r#"{{"kind": "two_axis", "two_axis": {{"inner_min_deg": {lo}, "inner_max_deg": {hi},
                    "update_period_s": {period}, "selection": "{}"}}}}"#,
                if best {
                    "best_conditioned"
                } else {
                    "brightest"
                }
            )
        ),
        prop::collection::vec(head(), 1..4)
            .prop_map(|h| format!(r#"{{"kind": "fixed_head", "heads": [{}]}}"#, h.join(","))),
        (0.1..30.0f64, 2u32..8).prop_map(|(fov, n)| format!(
            r#"{{"cross_scan_fov_deg": {fov}, "measurements_per_pass": {n}}}"#
        )),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn every_kind_gives_a_sane_covariance(
        t in tracker(),
        altitude in prop_oneof![Just(500.0), Just(35_786.0), 200.0..380_000.0f64],
        inclination in 0.0..180.0f64,
        sun in 0.0..360.0f64,
    ) {
        let text = format!(
            r#"{{"catalog": "seed1974", "orbit": {{"altitude_km": {altitude}, "inclination_deg": {inclination}}},
                "sun_longitude_deg": {sun}, "tracker": {t}, "filter": {{"duration_s": 20000, "settle_s": 5000}}}}"#
        );
        let s = Scenario::from_json(&text).and_then(|s| s.resolve());
        let Ok(s) = s else { return Ok(()) };
        let schedule = pads_core::analysis::schedule(&s, &Catalog::seed1974());
        prop_assert!(schedule.sightings.windows(2).all(|w| w[0].t_s <= w[1].t_s));
        prop_assert!(schedule.sightings.iter().all(|x| x.t_s >= 0.0 && x.t_s < schedule.period_s));
        let options = RunOptions { dense_points: 0, ..Default::default() };
        match pads_core::analysis::covariance(&s, &schedule, &options) {
            Err(e) => prop_assert!(!e.to_string().is_empty()),
            Ok(r) => {
                for x in r.mean_sigma_arcsec.iter().chain(&r.final_bias_sigma_deg_per_h) {
                    prop_assert!(x.is_finite() && *x >= 0.0, "{x}");
                }
                for u in &r.history {
                    for i in 0..3 {
                        prop_assert!(u.post_sigma_arcsec[i] <= u.pre_sigma_arcsec[i] * (1.0 + 1e-9) + 1e-12,
                            "{u:?}");
                    }
                }
            }
        }
    }
}
