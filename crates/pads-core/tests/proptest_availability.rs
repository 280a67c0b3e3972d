//! Property tests: random and adversarial scenarios never panic, and every availability result
//! satisfies its invariants.
//!
//! Scenario values are drawn both inside and far outside their valid ranges (including NaN and
//! infinities, which JSON cannot carry but the wasm API can). `resolve` must return Ok or a
//! validation error naming a real field; when Ok, availability must return sightings that are
//! sorted, inside the gimbal freedom, outside the sun and earth exclusions, brighter than the
//! limit, with gaps summing to 360°.

use pads_core::Scenario;
use pads_core::availability;
use pads_core::catalog::Catalog;
use pads_core::scenario::{OrbitInput, TrackerInput, all_rules};
use proptest::prelude::*;

/// A value that is usually plausible but sometimes wild.
fn value(lo: f64, hi: f64) -> impl Strategy<Value = Option<f64>> {
    prop_oneof![
        3 => Just(None),
        6 => (lo..hi).prop_map(Some),
        1 => prop_oneof![
            Just(Some(f64::NAN)),
            Just(Some(f64::INFINITY)),
            Just(Some(-1e300)),
            Just(Some(1e300)),
            Just(Some(0.0)),
            Just(Some(-0.0)),
            any::<f64>().prop_map(Some),
        ],
    ]
}

fn scenario() -> impl Strategy<Value = Scenario> {
    let orbit = (
        value(100.0, 500_000.0),
        value(-10.0, 190.0),
        value(-10.0, 370.0),
    )
        .prop_map(|(alt, inc, raan)| OrbitInput {
            preset: None,
            altitude_km: alt,
            radius_km: None,
            inclination_deg: inc,
            raan_deg: raan,
        });
    let tracker = (
        value(-200.0, 200.0),
        value(-200.0, 200.0),
        value(-200.0, 200.0),
        value(-3.0, 8.0),
        value(-10.0, 190.0),
        value(-10.0, 100.0),
        value(-1.0, 4000.0),
    )
        .prop_map(|(b, gmin, gmax, mag, sun, earth, noise)| TrackerInput {
            boresight_deg: b,
            gimbal_min_deg: gmin,
            gimbal_max_deg: gmax,
            mag_limit: mag,
            sun_exclusion_deg: sun,
            earth_margin_deg: earth,
            noise_arcsec: noise,
            ..TrackerInput::default()
        });
    (orbit, tracker, value(-10.0, 370.0)).prop_map(|(orbit, tracker, sun)| Scenario {
        orbit: Some(orbit),
        tracker: Some(tracker),
        sun_longitude_deg: sun,
        catalog: Some(pads_core::catalog::CatalogName::Seed1974),
        ..Scenario::default()
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn resolve_and_availability_never_panic_and_keep_invariants(s in scenario()) {
        match s.resolve() {
            Err(errors) => {
                prop_assert!(!errors.errors().is_empty());
                let known: Vec<String> = all_rules().iter().map(|r| r.field.to_string()).collect();
                for e in errors.errors() {
                    // Every error names a documented field (array indices aside).
                    let base = e.field.split('[').next().unwrap_or(&e.field);
                    prop_assert!(
                        known.iter().any(|k| k.starts_with(base)) || e.field == "name",
                        "undocumented field {}", e.field
                    );
                    prop_assert!(!e.allowed.is_empty());
                }
            }
            Ok(r) => {
                let cat = Catalog::seed1974();
                let res = availability::compute(&r.availability_input(), &cat.prepare(None));
                let t = &r.tracker;
                for w in res.sightings.windows(2) {
                    prop_assert!(w[0].orbit_angle_deg <= w[1].orbit_angle_deg);
                }
                for x in &res.sightings {
                    prop_assert!(x.margins.gimbal_deg >= -1e-9, "{:?}", x);
                    prop_assert!(x.margins.sun_deg >= -1e-9, "{:?}", x);
                    prop_assert!(x.margins.earth_deg >= -1e-9, "{:?}", x);
                    prop_assert!(x.star.mag <= t.mag_limit);
                    prop_assert!(x.t_s >= 0.0 && x.t_s < res.orbit_period_s);
                    prop_assert!((0.0..360.0).contains(&x.orbit_angle_deg));
                }
                if !res.sightings.is_empty() {
                    let total: f64 = res.sightings.iter().map(|x| x.gap_after_deg).sum();
                    prop_assert!((total - 360.0).abs() < 1e-6);
                }
                prop_assert!(res.gaps.max_deg <= 360.0 + 1e-9);
                let counted = res.sightings.len() + res.rejections.gimbal + res.rejections.earth;
                let stars = cat.stars.len() - res.rejections.magnitude - res.rejections.sun
                    - res.rejections.on_orbit_normal;
                prop_assert_eq!(counted, 2 * stars);
            }
        }
    }
}

/// Degenerate geometry, each case explicitly: a star on the orbit normal, the sun in the orbit
/// plane, polar and retrograde orbits, 160 km and lunar distance.
#[test]
fn degenerate_geometry() {
    let cases = [
        r#"{"catalog": "seed1974", "orbit": {"altitude_km": 160, "inclination_deg": 90}}"#,
        r#"{"catalog": "seed1974", "orbit": {"altitude_km": 384000, "inclination_deg": 180}}"#,
        r#"{"catalog": "seed1974", "orbit": {"altitude_km": 800, "inclination_deg": 98.6, "raan_deg": 359.999}}"#,
        r#"{"catalog": "seed1974", "sun_longitude_deg": 359.9999, "tracker": {"sun_exclusion_deg": 179.99}}"#,
        r#"{"catalog": "seed1974", "tracker": {"gimbal_min_deg": -180, "gimbal_max_deg": 180, "earth_margin_deg": 90}}"#,
        r#"{"catalog": "seed1974", "tracker": {"gimbal_min_deg": -0.001, "gimbal_max_deg": 0.001}}"#,
    ];
    for text in cases {
        let r = Scenario::from_json(text).unwrap().resolve().unwrap();
        let cat = Catalog::seed1974();
        let res = availability::compute(&r.availability_input(), &cat.prepare(None));
        assert!(res.gaps.max_deg <= 360.0);
        assert!(res.orbit_period_s.is_finite() && res.orbit_period_s > 0.0);
    }
    // A star exactly on the orbit normal of an equatorial orbit (the celestial pole) is counted,
    // not sighted.
    let pole = Catalog::from_csv("ra_deg,dec_deg,vmag\n0,90,1\n0,-90,1\n", "t").unwrap();
    let r = Scenario::default().resolve().unwrap();
    let res = availability::compute(&r.availability_input(), &pole.prepare(None));
    assert_eq!(res.rejections.on_orbit_normal, 2);
    assert!(res.sightings.is_empty());
    assert_eq!(res.gaps.max_deg, 360.0);
}
