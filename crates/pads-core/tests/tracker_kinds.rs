//! The tracker kinds (issue: two-axis gimbal, fixed heads, tracking passes) against
//! independent computations: finite differences of the exact LOS rotation, the single gimbal
//! as the two-axis tracker with its inner gimbal locked, Farrenkopf's steady state per axis for
//! a fixed head, and the pass geometry against the orbit frame.

use nalgebra::{DMatrix, DVector, Rotation3, Vector3};
use pads_core::analysis::compare;
use pads_core::catalog::Catalog;
use pads_core::covariance::engine::{self, CorrectedInputs};
use pads_core::covariance::farrenkopf::steady_state;
use pads_core::covariance::measurement::{
    GimbalLos, HeadFrame, MeasurementModel, SingleGimbal, TrackerModel, gimbal_los,
};
use pads_core::covariance::schedule::pass_angles_deg;
use pads_core::covariance::{self, RunOptions, Schedule, ScheduleSource, ScheduledSighting};
use pads_core::orbit::Orbit;
use pads_core::scenario::ResolvedScenario;
use pads_core::tracker::kinds::TrackerKind;
use pads_core::{Scenario, availability};

fn scenario(json: &str) -> ResolvedScenario {
    Scenario::from_json(json).unwrap().resolve().unwrap()
}

/// A small deterministic generator (no test-only dependency needed for a few hundred draws).
struct Lcg(u64);
impl Lcg {
    fn uniform(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
}

/// The star's LOS in the body after the body turns by δθ (exact rotation, spec §5: δa ≈ a × δθ).
fn rotated(a: &Vector3<f64>, dtheta: &Vector3<f64>) -> Vector3<f64> {
    Rotation3::from_scaled_axis(-dtheta) * a
}

/// Gimbal rows vs finite differences of the gimbal angles read from the exactly rotated LOS:
/// ε = asin(a₁), γ = atan2(a₂, −a₃); the measured on-sky angles are Δε and cos ε·Δγ. With
/// |δθ| = 1e-6 rad the second-order remainder is ~|δθ|²·tan ε ≲ 1e-12·2, so 1e-11 absolute on
/// values of ~1e-6 tests the rows to 1e-5 relative.
#[test]
fn gimbal_rows_are_the_finite_differences_of_the_exact_los_rotation() {
    let model = GimbalLos {
        noise_cross_scan_arcsec: 1.0,
        noise_along_scan_arcsec: 1.0,
        extra_variance_arcsec2: 0.0,
    };
    let mut rng = Lcg(7);
    for _ in 0..500 {
        let g = rng.range(-180.0, 180.0);
        let e = rng.range(-60.0, 60.0);
        let s = ScheduledSighting {
            inner_deg: Some(e),
            ..ScheduledSighting::at(0.0, g)
        };
        let rows = model.rows(&s);
        assert_eq!(rows.len(), 2);
        let [a, _, _] = gimbal_los(g, e);
        let d = Vector3::new(
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        )
        .normalize()
            * 1e-6;
        let b = rotated(&a, &d);
        let (e0, g0) = (a.x.asin(), a.y.atan2(-a.z));
        let (e1, g1) = (b.x.asin(), b.y.atan2(-b.z));
        let mut dg = g1 - g0;
        if dg > std::f64::consts::PI {
            dg -= std::f64::consts::TAU;
        } else if dg < -std::f64::consts::PI {
            dg += std::f64::consts::TAU;
        }
        let z = [e1 - e0, e0.cos() * dg];
        for (row, zi) in rows.iter().zip(z) {
            let h = row.h_theta;
            let predicted = h[0] * d.x + h[1] * d.y + h[2] * d.z;
            assert!(
                (predicted - zi).abs() < 1e-11,
                "γ {g} ε {e}: row {h:?} gives {predicted}, finite difference {zi}"
            );
        }
    }
}

/// A head's rows vs a small-angle attitude solution from its stars: stars in the field are
/// rotated exactly, resolved in the head frame, and the rotation about the head axes is solved
/// by least squares from δa = a × φ. 1e-11 absolute on ~1e-6 values as above.
#[test]
fn head_rows_are_the_attitude_solved_from_rotated_stars() {
    let mut rng = Lcg(11);
    for _ in 0..200 {
        let b = Vector3::new(
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        );
        if b.norm() < 0.1 {
            continue;
        }
        let head = HeadFrame::new(&b, 5.0, 35.0);
        let [u1, u2, bs] = head.axes;
        // Orthonormal and right-handed.
        assert!((u1.cross(&u2) - bs).norm() < 1e-12);
        assert!((u1.norm() - 1.0).abs() < 1e-12 && u1.dot(&bs).abs() < 1e-12);
        let d = Vector3::new(
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        )
        .normalize()
            * 1e-6;
        // Four stars within 8° of the boresight, in the head frame.
        let to_head = |v: &Vector3<f64>| Vector3::new(v.dot(&u1), v.dot(&u2), v.dot(&bs));
        let mut m = DMatrix::zeros(12, 3);
        let mut y = DVector::zeros(12);
        for (k, (x, yy)) in [(0.1, 0.0), (0.0, 0.12), (-0.08, -0.05), (0.03, -0.1)]
            .iter()
            .enumerate()
        {
            let a = (bs + u1 * *x + u2 * *yy).normalize();
            let ah = to_head(&a);
            let da = to_head(&rotated(&a, &d)) - ah;
            // δa = a × φ = (a₂φ₃ − a₃φ₂, a₃φ₁ − a₁φ₃, a₁φ₂ − a₂φ₁).
            let cross = nalgebra::Matrix3::new(
                0.0, -ah.z, ah.y, //
                ah.z, 0.0, -ah.x, //
                -ah.y, ah.x, 0.0,
            );
            for r in 0..3 {
                for c in 0..3 {
                    m[(3 * k + r, c)] = cross[(r, c)];
                }
                y[3 * k + r] = da[r];
            }
        }
        let phi = m.svd(true, true).solve(&y, 1e-15).unwrap();
        let rows = head.rows(0.0);
        assert_eq!(rows.len(), 3);
        for (i, row) in rows.iter().enumerate() {
            let h = row.h_theta;
            let predicted = h[0] * d.x + h[1] * d.y + h[2] * d.z;
            assert!(
                (predicted - phi[i]).abs() < 1e-11,
                "axis {i}: {predicted} vs {}",
                phi[i]
            );
        }
        assert_eq!(rows[0].variance_arcsec2, 25.0);
        assert_eq!(rows[2].variance_arcsec2, 35.0 * 35.0);
    }
}

/// The single gimbal is the two-axis tracker with its inner gimbal locked: the single-gimbal
/// availability schedule of the default scenario, rebuilt as two-axis sightings from the
/// catalog star and the orbit frame at each sighting time (ε = asin(s·x_r) ≈ 0, γ from the
/// frame), run through the gimbal model with the physical coupling sign, gives the σ of the
/// single-gimbal run (spec coupling sign) to 1e-9 relative (the rebuilt angles agree to ~1e-12
/// rad; σ invariance under the sign is exact).
#[test]
fn two_axis_with_locked_inner_gimbal_is_the_single_gimbal() {
    let s = scenario("{}");
    let catalog = Catalog::hipparcos();
    let prepared = catalog.prepare(s.epoch.as_ref());
    let avail = availability::compute(&s.availability_input(), &prepared);
    let single = Schedule::from_availability(&avail);
    let w0 = s.orbit.rate_rad_s();
    // Look each sighted star up by id in the prepared catalog.
    let ids: Vec<_> = (0..prepared.len()).map(|k| prepared.star(k).id).collect();
    let sightings: Vec<ScheduledSighting> = avail
        .sightings
        .iter()
        .map(|x| {
            let k = ids.iter().position(|id| *id == x.star.id).unwrap();
            let u = prepared.unit(k);
            let [xr, yr, zr] = s.orbit.reference_frame_at(x.t_s * w0);
            let a = Vector3::new(u.dot(&xr), u.dot(&yr), u.dot(&zr));
            assert!(a.x.abs() < 1e-9, "a star at the scan plane: {}", a.x);
            ScheduledSighting {
                inner_deg: Some(a.x.asin().to_degrees()),
                ..ScheduledSighting::at(x.t_s, a.y.atan2(-a.z).to_degrees())
            }
        })
        .collect();
    let two_axis = Schedule {
        period_s: single.period_s,
        sightings,
        source: ScheduleSource::Availability,
    };
    assert!(!covariance::is_scan_plane_schedule(&two_axis));
    let opts = RunOptions {
        dense_points: 0,
        ..Default::default()
    };
    let a = pads_core::analysis::covariance(&s, &single, &opts).unwrap();
    let b = pads_core::analysis::covariance(&s, &two_axis, &opts).unwrap();
    assert_eq!(a.updates, b.updates);
    for (x, y) in a.history.iter().zip(&b.history) {
        for i in 0..3 {
            let rel =
                (x.post_sigma_arcsec[i] - y.post_sigma_arcsec[i]).abs() / x.post_sigma_arcsec[i];
            assert!(rel < 1e-9, "t {}: axis {i}: {x:?} vs {y:?}", x.t_s);
        }
    }
    // And the model itself: ε = 0 rows are the report's single-gimbal rows.
    let m = SingleGimbal {
        noise_cross_scan_arcsec: 3.0,
        noise_along_scan_arcsec: 2.0,
        extra_variance_arcsec2: 0.0,
    };
    for g in [-129.47, -90.0, 0.0, 45.0] {
        let locked = ScheduledSighting {
            inner_deg: Some(0.0),
            ..ScheduledSighting::at(0.0, g)
        };
        assert_eq!(m.rows(&locked), m.rows(&ScheduledSighting::at(0.0, g)));
    }
}

/// A fixed head with its boresight on the pitch axis, an attitude every T: pitch (about the
/// boresight, NEA_roll) is exactly Farrenkopf's single-axis filter at any orbit rate; roll and
/// yaw (NEA⊥) are too when the orbit rate is zero (otherwise the ω₀ coupling mixes them).
/// Relative 1e-9 over the ~1e-13 rounding of both computations, after convergence.
#[test]
fn fixed_head_matches_the_farrenkopf_steady_state_per_axis() {
    for &(nea_c, nea_r, sv, su, t) in &[
        (5.0, 35.0, 0.115, 3.33e-5, 10.0),
        (1.0, 8.0, 0.05, 3.2e-5, 1.0),
        (20.0, 100.0, 0.5, 1e-3, 60.0),
    ] {
        let head = HeadFrame::new(&Vector3::y(), nea_c, nea_r);
        let model = TrackerModel {
            gimbal: GimbalLos {
                noise_cross_scan_arcsec: 1.0,
                noise_along_scan_arcsec: 1.0,
                extra_variance_arcsec2: 0.0,
            },
            heads: vec![head],
        };
        let schedule = Schedule {
            period_s: t,
            sightings: vec![ScheduledSighting {
                head: Some(0),
                ..ScheduledSighting::at(0.5 * t, 0.0)
            }],
            source: ScheduleSource::User,
        };
        for w0 in [0.0, 7.29e-5] {
            let d = pads_core::covariance::dynamics::Dynamics {
                sigma_v: sv,
                sigma_u: su,
                orbit_rate_rad_s: w0,
                coupling_sign: -1.0,
            };
            let mut p0 = [[0.0; 6]; 6];
            for i in 0..3 {
                p0[2 * i][2 * i] = 100.0;
                p0[2 * i + 1][2 * i + 1] = 0.05f64.powi(2);
            }
            let inp = CorrectedInputs {
                dynamics: d,
                model: &model,
                p0,
                duration_s: 40_000.0 * t,
                settle_s: 0.5 * 40_000.0 * t,
            };
            let run = engine::run_corrected(&inp, &schedule, 0, false);
            let last = run.records.last().unwrap();
            let rel = |a: f64, b: f64| (a - b).abs() / b;
            let axes: &[(usize, f64)] = if w0 == 0.0 {
                &[(0, nea_c), (1, nea_r), (2, nea_c)]
            } else {
                &[(1, nea_r)]
            };
            for &(axis, nea) in axes {
                let ss = steady_state(nea, sv, su, t);
                assert!(
                    rel(last.pre_sigma_arcsec[axis], ss.pre_attitude_sigma_arcsec) < 1e-9,
                    "w0 {w0} axis {axis}: pre {} vs {}",
                    last.pre_sigma_arcsec[axis],
                    ss.pre_attitude_sigma_arcsec
                );
                assert!(
                    rel(last.post_sigma_arcsec[axis], ss.post_attitude_sigma_arcsec) < 1e-9,
                    "w0 {w0} axis {axis}: post"
                );
                assert!(
                    rel(
                        last.post_bias_sigma_deg_per_h[axis],
                        ss.post_bias_sigma_arcsec_per_s
                    ) < 1e-9,
                    "w0 {w0} axis {axis}: bias"
                );
            }
        }
    }
}

/// The pass geometry: the LOS of a star τ after its scan-plane crossing, from the closed form,
/// equals the star resolved in the orbit frame at α + ω₀τ (to 1e-9°, rounding of angles
/// near 1e2°).
#[test]
fn pass_angles_follow_the_orbit_frame() {
    let orbit = Orbit::circular(7000.0, 51.6, 30.0);
    let w0 = orbit.rate_rad_s();
    let mut rng = Lcg(3);
    for _ in 0..200 {
        let s = pads_core::catalog::unit_vector(rng.range(0.0, 360.0), rng.range(-80.0, 80.0));
        // The crossing: s·x_r(α) = 0 with −s·z_r > 0 or any sign — bisect on the sign change.
        let f = |alpha: f64| s.dot(&orbit.reference_frame_at(alpha)[0]);
        let (mut lo, mut hi) = (0.0, 0.0);
        let n = 720;
        for k in 0..n {
            let (a, b) = (
                k as f64 * std::f64::consts::TAU / n as f64,
                (k + 1) as f64 * std::f64::consts::TAU / n as f64,
            );
            if f(a) <= 0.0 && f(b) > 0.0 {
                (lo, hi) = (a, b);
                break;
            }
        }
        if hi == 0.0 {
            continue;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if f(mid) <= 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let alpha = 0.5 * (lo + hi);
        let at = |alpha: f64| {
            let [x, y, z] = orbit.reference_frame_at(alpha);
            Vector3::new(s.dot(&x), s.dot(&y), s.dot(&z))
        };
        let a0 = at(alpha);
        let gamma = a0.y.atan2(-a0.z).to_degrees();
        for tau in [-120.0, -30.0, 0.0, 45.0, 200.0] {
            let a = at(alpha + w0 * tau);
            let (g, e) = pass_angles_deg(gamma, w0 * tau);
            assert!((e - a.x.asin().to_degrees()).abs() < 1e-9, "ε at τ {tau}");
            let mut dg = g - a.y.atan2(-a.z).to_degrees();
            dg -= 360.0 * (dg / 360.0).round();
            assert!(dg.abs() < 1e-9, "γ at τ {tau}: {dg}");
        }
    }
}

/// Tracking passes: n measurements per crossing, centred on it and inside the field, and they
/// lower the attitude σ on every axis (more independent measurements of the same stars).
#[test]
fn passes_multiply_measurements_and_lower_sigma() {
    let base = scenario(r#"{"tracker": {"cross_scan_fov_deg": 2}}"#);
    let passes = scenario(r#"{"tracker": {"cross_scan_fov_deg": 2, "measurements_per_pass": 5}}"#);
    let cat = Catalog::hipparcos();
    let s1 = pads_core::analysis::schedule(&base, &cat);
    let s5 = pads_core::analysis::schedule(&passes, &cat);
    assert_eq!(s5.sightings.len(), 5 * s1.sightings.len());
    assert!(s5.sightings.windows(2).all(|w| w[0].t_s <= w[1].t_s));
    // Every measurement within half the field of the scan plane (|ε| ≤ 1° + rounding).
    for m in &s5.sightings {
        assert!(m.inner_deg.unwrap().abs() <= 1.0 + 1e-9, "{m:?}");
    }
    let opts = RunOptions {
        dense_points: 0,
        ..Default::default()
    };
    let r1 = pads_core::analysis::covariance(&base, &s1, &opts).unwrap();
    let r5 = pads_core::analysis::covariance(&passes, &s5, &opts).unwrap();
    for i in 0..3 {
        assert!(
            r5.mean_sigma_arcsec[i] < r1.mean_sigma_arcsec[i],
            "axis {i}: {:?} vs {:?}",
            r5.mean_sigma_arcsec,
            r1.mean_sigma_arcsec
        );
    }
    // A pass interval wider than the field keeps only the measurements inside it.
    let wide = scenario(
        r#"{"tracker": {"cross_scan_fov_deg": 0.5, "measurements_per_pass": 3, "pass_interval_s": 3600}}"#,
    );
    let sw = pads_core::analysis::schedule(&wide, &cat);
    let sb = pads_core::analysis::schedule(
        &scenario(r#"{"tracker": {"cross_scan_fov_deg": 0.5}}"#),
        &cat,
    );
    assert!(sw.sightings.len() >= sb.sightings.len());
    assert!(sw.sightings.len() < 3 * sb.sightings.len());
}

/// `compare`: the single-gimbal entry is the ordinary pipeline's availability and covariance;
/// the fixed head's schedule is its heads' update times; every kind has measurements and finite
/// σ on the default scenario.
#[test]
fn compare_summarises_each_kind_with_the_ordinary_pipeline() {
    let s = scenario("{}");
    let cat = Catalog::hipparcos();
    let c = compare::compare(&s, &cat, 0).unwrap();
    let kinds: Vec<_> = c.kinds.iter().map(|k| k.kind).collect();
    assert_eq!(kinds, TrackerKind::ALL.to_vec());
    let prepared = cat.prepare(None);
    let avail = availability::compute(&s.availability_input(), &prepared);
    let single = &c.kinds[0];
    assert_eq!(single.sightings_per_orbit, avail.sightings.len());
    assert!((single.max_gap_deg - avail.gaps.max_deg).abs() < 1e-9);
    let cov = pads_core::covariance::run(
        &s.covariance_config(),
        &pads_core::analysis::schedule(&s, &cat),
    )
    .unwrap();
    assert_eq!(single.mean_sigma_arcsec, cov.mean_sigma_arcsec);
    let fh = pads_core::tracker::fixed_head::availability(
        &s.orbit,
        &s.tracker_kinds.heads,
        &s.sun_direction(),
        None,
        &prepared,
    );
    assert_eq!(
        c.kinds[2].sightings_per_orbit,
        fh.heads[0].update_times_s.len()
    );
    // The two-axis tracker takes a star every update period with a candidate.
    let slots = pads_core::tracker::two_axis::update_slots(
        &s.orbit,
        &s.tracker_kinds.two_axis,
        &s.sun_direction(),
        None,
        &prepared,
    );
    assert_eq!(
        c.kinds[1].sightings_per_orbit,
        slots.iter().filter(|x| !x.candidates.is_empty()).count()
    );
    for k in &c.kinds {
        assert!(k.sightings_per_orbit > 0, "{k:?}");
        assert!(
            k.mean_sigma_arcsec
                .iter()
                .all(|x| x.is_finite() && *x > 0.0)
        );
    }
}

/// The best-conditioned two-axis policy picks, at each update, the candidate that most lowers
/// the attitude trace, so over the run its attitude is no worse than the brightest-star policy's
/// (compared on the RSS of the per-axis mean σ).
#[test]
fn best_conditioned_policy_beats_brightest() {
    let cat = Catalog::hipparcos();
    let rss = |json: &str| {
        let s = scenario(json);
        let sch = pads_core::analysis::schedule(&s, &cat);
        let r = pads_core::covariance::run(&s.covariance_config(), &sch).unwrap();
        r.mean_sigma_arcsec
            .iter()
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt()
    };
    let bright = rss(r#"{"tracker": {"kind": "two_axis"}}"#);
    let best =
        rss(r#"{"tracker": {"kind": "two_axis", "two_axis": {"selection": "best_conditioned"}}}"#);
    assert!(best < bright, "best {best} vs brightest {bright}");
}

/// Bad kind inputs are validation errors naming the field.
#[test]
fn kind_fields_are_validated() {
    let err = |json: &str| {
        Scenario::from_json(json)
            .and_then(|s| s.resolve().map(|_| ()))
            .unwrap_err()
            .errors()[0]
            .field
            .clone()
    };
    assert_eq!(
        err(r#"{"tracker": {"measurements_per_pass": 3}}"#),
        "tracker.measurements_per_pass"
    );
    assert_eq!(
        err(r#"{"tracker": {"cross_scan_fov_deg": 1, "measurements_per_pass": 2.5}}"#),
        "tracker.measurements_per_pass"
    );
    assert_eq!(
        err(r#"{"tracker": {"heads": [{"boresight_body": [0, 0, 0]}]}}"#),
        "tracker.heads[0].boresight_body"
    );
    assert_eq!(
        err(r#"{"tracker": {"heads": [{}, {"fov_deg": 0}]}}"#),
        "tracker.heads[1].fov_deg"
    );
    assert_eq!(err(r#"{"tracker": {"heads": []}}"#), "tracker.heads");
    assert_eq!(
        err(r#"{"tracker": {"two_axis": {"inner_max_deg": 90}}}"#),
        "tracker.two_axis.inner_max_deg"
    );
    assert_eq!(
        err(r#"{"fidelity": "seed1974", "tracker": {"kind": "fixed_head"}}"#),
        "tracker.kind"
    );
    assert!(err(r#"{"tracker": {"kind": "three_axis"}}"#).starts_with("tracker"));
    assert!(err(r#"{"tracker": {"two_axis": {"inner": 3}}}"#).starts_with("tracker.two_axis"));
}
