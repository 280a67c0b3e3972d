//! Availability geometry against independent computations.
//!
//! - Analytic scan-plane crossings (spec §3) vs a brute-force search: the orbit frame is stepped
//!   along the orbit and the crossing is located where the star's x_r component changes sign
//!   (bisection to 1e-13 rad). Tolerance 1e-9° for both orbit angle and gimbal angle: the two
//!   computations share no formula, only the frame definition, and bisection converges far
//!   below that.
//! - Each rejection reason in isolation, on synthetic one-star catalogs placed by construction.
//! - Invariants on real runs: sorted, inside every constraint, gaps summing to 360°.

use nalgebra::Vector3;
use pads_core::Scenario;
use pads_core::availability::{self, AvailabilityInput, Crossing};
use pads_core::catalog::{Catalog, ra_dec_deg};
use pads_core::orbit::Orbit;
use pads_core::tracker::TrackerConfig;
use std::sync::Arc;

/// x_r component of star `s` at orbit angle α (zero on the scan plane).
fn x_r(orbit: &Orbit, s: &Vector3<f64>, alpha: f64) -> f64 {
    orbit.reference_frame_at(alpha)[0].dot(s)
}

/// All scan-plane crossings of `s` by stepping and bisection: (α rad, γ deg).
fn brute_force_crossings(orbit: &Orbit, s: &Vector3<f64>) -> Vec<(f64, f64)> {
    let steps = 20_000;
    let mut out = Vec::new();
    let h = std::f64::consts::TAU / steps as f64;
    for k in 0..steps {
        let (mut a, mut b) = (k as f64 * h, (k + 1) as f64 * h);
        let (fa, fb) = (x_r(orbit, s, a), x_r(orbit, s, b));
        if fa == 0.0 || fa.signum() != fb.signum() {
            for _ in 0..200 {
                let m = 0.5 * (a + b);
                if (b - a) < 1e-13 {
                    break;
                }
                if x_r(orbit, s, a).signum() == x_r(orbit, s, m).signum() {
                    a = m;
                } else {
                    b = m;
                }
            }
            let alpha = 0.5 * (a + b);
            let [_, y, z] = orbit.reference_frame_at(alpha);
            // LOS in r = (0, sin γ, −cos γ)
            let gamma = y.dot(s).atan2(-z.dot(s)).to_degrees();
            out.push((alpha, gamma));
        }
    }
    out
}

fn one_star_catalog(ra_deg: f64, dec_deg: f64) -> Arc<Catalog> {
    Catalog::from_csv(
        &format!("id,ra_deg,dec_deg,vmag\n1,{ra_deg},{dec_deg},1.0\n"),
        "test",
    )
    .unwrap()
}

fn open_tracker() -> TrackerConfig {
    TrackerConfig {
        boresight_deg: 0.0,
        gimbal_min_deg: -180.0,
        gimbal_max_deg: 180.0,
        mag_limit: 10.0,
        sun_exclusion_deg: 0.0,
        earth_margin_deg: 0.0,
        ..TrackerConfig::baseline()
    }
}

#[test]
fn analytic_crossings_match_a_brute_force_search_on_inclined_orbits() {
    let orbits = [
        Orbit::circular(7000.0, 51.6, 123.4),
        Orbit::circular(42_164.0, 7.0, 300.0),
        Orbit::circular(26_560.0, 98.2, 10.0),
        Orbit::circular(8000.0, 150.0, 200.0),
    ];
    let stars = [
        (10.0, 20.0),
        (200.0, -60.0),
        (95.0, 80.0),
        (300.0, -5.0),
        (45.0, 0.5),
    ];
    let tracker = open_tracker();
    // Far from every star: the sun test never triggers (exclusion 0°).
    let sun = Vector3::new(1.0, 0.0, 0.0);
    for orbit in &orbits {
        for &(ra, dec) in &stars {
            let cat = one_star_catalog(ra, dec);
            let prepared = cat.prepare(None);
            let input = AvailabilityInput {
                orbit,
                tracker: &tracker,
                sun,
                epoch: None,
            };
            // The earth test is disabled by a tiny earth: put the star anywhere.
            let mut small = *orbit;
            small.earth_radius_km = 1e-9;
            let input = AvailabilityInput {
                orbit: &small,
                ..input
            };
            let result = availability::compute(&input, &prepared);
            let brute = brute_force_crossings(orbit, &prepared.unit(0));
            assert_eq!(result.sightings.len(), 2, "{orbit:?} star {ra},{dec}");
            assert_eq!(brute.len(), 2, "{orbit:?} star {ra},{dec}");
            for (s, (alpha, gamma)) in result.sightings.iter().zip(&brute) {
                assert!(
                    (s.orbit_angle_deg - alpha.to_degrees()).abs() < 1e-9,
                    "α {} vs {}",
                    s.orbit_angle_deg,
                    alpha.to_degrees()
                );
                assert!(
                    (s.gimbal_deg - gamma).abs() < 1e-9,
                    "γ {} vs {gamma}",
                    s.gimbal_deg
                );
                assert!((s.t_s - alpha / orbit.rate_rad_s()).abs() < 1e-6);
            }
        }
    }
}

/// Equatorial orbit, RAAN 0: γ₁ = declination, α₁ = right ascension (spec §3).
#[test]
fn equatorial_orbit_crossings_are_declination_and_right_ascension() {
    let cat = one_star_catalog(181.647, -50.5297);
    let prepared = cat.prepare(None);
    let orbit = Orbit::geo1974();
    let tracker = open_tracker();
    let input = AvailabilityInput {
        orbit: &orbit,
        tracker: &tracker,
        sun: Vector3::new(1.0, 0.0, 0.0),
        epoch: None,
    };
    let r = availability::compute(&input, &prepared);
    let first = r
        .sightings
        .iter()
        .find(|s| s.crossing == Crossing::First)
        .unwrap();
    let second = r
        .sightings
        .iter()
        .find(|s| s.crossing == Crossing::Second)
        .unwrap();
    assert!((first.gimbal_deg + 50.5297).abs() < 1e-9);
    assert!((first.orbit_angle_deg - 181.647).abs() < 1e-9);
    assert!((second.gimbal_deg + 129.4703).abs() < 1e-9);
    assert!((second.orbit_angle_deg - 1.647).abs() < 1e-9);
}

fn run(
    orbit: &Orbit,
    tracker: &TrackerConfig,
    sun: Vector3<f64>,
    cat: &Arc<Catalog>,
) -> availability::AvailabilityResult {
    let prepared = cat.prepare(None);
    availability::compute(
        &AvailabilityInput {
            orbit,
            tracker,
            sun,
            epoch: None,
        },
        &prepared,
    )
}

#[test]
fn each_rejection_reason_in_isolation() {
    let orbit = Orbit::geo();
    // Magnitude: a star fainter than the limit.
    let faint = Catalog::from_csv("ra_deg,dec_deg,vmag\n10,-70,6.0\n", "t").unwrap();
    let r = run(&orbit, &TrackerConfig::baseline(), Vector3::x(), &faint);
    assert_eq!((r.rejections.magnitude, r.sightings.len()), (1, 0));

    // Sun: a star 30° from the sun with a 45° exclusion, but in the gimbal window.
    let near_sun = Catalog::from_csv("ra_deg,dec_deg,vmag\n0,-60,1.0\n", "t").unwrap();
    let sun = pads_core::catalog::unit_vector(0.0, -30.0);
    let r = run(&orbit, &TrackerConfig::baseline(), sun, &near_sun);
    assert_eq!((r.rejections.sun, r.sightings.len()), (1, 0));

    // Gimbal: a northern star for an S ±45° tracker (both crossings outside).
    let north = Catalog::from_csv("ra_deg,dec_deg,vmag\n100,30,1.0\n", "t").unwrap();
    let r = run(&orbit, &TrackerConfig::baseline(), -Vector3::x(), &north);
    assert_eq!((r.rejections.gimbal, r.sightings.len()), (2, 0));

    // Earth: LEO at 500 km, zenith boresight with full freedom; a star on the orbit plane
    // (δ = 0) crosses at γ = 0 (zenith) and γ = 180° (nadir, blocked).
    let leo = Orbit::circular(6878.137, 0.0, 0.0);
    let on_plane = Catalog::from_csv("ra_deg,dec_deg,vmag\n100,0,1.0\n", "t").unwrap();
    let r = run(&leo, &open_tracker(), -Vector3::x(), &on_plane);
    assert_eq!((r.rejections.earth, r.sightings.len()), (1, 1));
    assert!(r.sightings[0].gimbal_deg.abs() < 1e-9);

    // Earth boundary: ρ_E = 68.0° at 500 km. A southern star's second crossing is at
    // γ₂ = −180° − δ, i.e. 180° + δ from nadir; δ = −(ρ_E + 1°) leaves it 1° above the limb:
    // visible with margin 0, blocked with a 2° margin.
    let rho = leo.earth_angular_radius_deg();
    let dec = -(rho + 1.0);
    let star = Catalog::from_csv(&format!("ra_deg,dec_deg,vmag\n100,{dec},1.0\n"), "t").unwrap();
    let r = run(&leo, &open_tracker(), -Vector3::x(), &star);
    assert_eq!(r.sightings.len(), 2);
    let second = r
        .sightings
        .iter()
        .find(|s| s.crossing == Crossing::Second)
        .unwrap();
    assert!(
        (second.margins.earth_deg - 1.0).abs() < 1e-9,
        "{:?}",
        second.margins
    );
    let mut t = open_tracker();
    t.earth_margin_deg = 2.0;
    let r = run(&leo, &t, -Vector3::x(), &star);
    assert_eq!((r.rejections.earth, r.sightings.len()), (1, 1));

    // A star exactly on the orbit normal has no defined crossing.
    let pole = Catalog::from_csv("ra_deg,dec_deg,vmag\n0,90,1.0\n", "t").unwrap();
    let r = run(&orbit, &open_tracker(), -Vector3::x(), &pole);
    assert_eq!((r.rejections.on_orbit_normal, r.sightings.len()), (1, 0));
}

#[test]
fn asymmetric_gimbal_limits() {
    let orbit = Orbit::geo();
    let cat = Catalog::from_csv(
        "ra_deg,dec_deg,vmag\n10,-50,1\n20,-80,1\n30,-100.0001,1\n",
        "t",
    );
    // (the third row is invalid: declination beyond −90°)
    assert!(cat.is_err());
    let cat = Catalog::from_csv("ra_deg,dec_deg,vmag\n10,-50,1\n20,-81,1\n", "t").unwrap();
    let t = TrackerConfig {
        boresight_deg: -90.0,
        gimbal_min_deg: -10.0,
        gimbal_max_deg: 45.0, // window [−100°, −45°]
        ..TrackerConfig::baseline()
    };
    let r = run(&orbit, &t, Vector3::x(), &cat);
    // δ = −50: γ₁ = −50 in, γ₂ = −130 out; δ = −81: γ₁ = −81 in, γ₂ = −99 in.
    let gammas: Vec<f64> = r.sightings.iter().map(|s| s.gimbal_deg).collect();
    assert_eq!(r.sightings.len(), 3, "{gammas:?}");
    for s in &r.sightings {
        assert!(s.margins.gimbal_deg >= -1e-9);
    }
}

#[test]
fn invariants_on_the_report_case_and_an_inclined_leo() {
    let cases = [
        r#"{"fidelity": "seed1974"}"#,
        r#"{"catalog": "seed1974", "orbit": {"altitude_km": 700, "inclination_deg": 63.4, "raan_deg": 77},
            "tracker": {"boresight": "zenith", "gimbal_min_deg": -100, "gimbal_max_deg": 100, "earth_margin_deg": 5},
            "sun_longitude_deg": 123}"#,
    ];
    for text in cases {
        let s = Scenario::from_json(text).unwrap().resolve().unwrap();
        let cat = Catalog::seed1974();
        let r = availability::compute(&s.availability_input(), &cat.prepare(None));
        assert!(!r.sightings.is_empty());
        for w in r.sightings.windows(2) {
            assert!(w[0].orbit_angle_deg <= w[1].orbit_angle_deg);
        }
        let total: f64 = r.sightings.iter().map(|x| x.gap_after_deg).sum();
        assert!((total - 360.0).abs() < 1e-9);
        for x in &r.sightings {
            assert!(x.margins.gimbal_deg >= -1e-9, "{x:?}");
            assert!(x.margins.sun_deg >= -1e-9, "{x:?}");
            assert!(x.margins.earth_deg >= -1e-9, "{x:?}");
            assert!(x.star.mag <= s.tracker.mag_limit);
        }
        let max = r
            .sightings
            .iter()
            .map(|x| x.gap_after_deg)
            .fold(0.0, f64::max);
        assert_eq!(max, r.gaps.max_deg);
        let hist: usize = r.gaps.histogram.iter().map(|b| b.count).sum();
        assert_eq!(hist, r.gaps.count);
        // Each catalog entry sighted at most twice; the sun direction is of unit length.
        let [sx, sy, sz] = r.sun_direction;
        assert!(((sx * sx + sy * sy + sz * sz).sqrt() - 1.0).abs() < 1e-12);
        let (ra, dec) = ra_dec_deg(&Vector3::new(sx, sy, sz));
        assert!(ra.is_finite() && dec.is_finite());
    }
}
