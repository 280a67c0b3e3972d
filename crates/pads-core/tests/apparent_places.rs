//! Apparent places (`"apparent_places": true`): the annual aberration applied to the catalog
//! when it is prepared for the epoch, compared with ERFA.
//!
//! Reference: `tests/data/erfa_aberration.json`, written by `scripts/erfa-reference.sh`
//! (PyPI `pyerfa`: `eraEpv00` for the earth's barycentric velocity, `eraAb` for the proper
//! direction) for 17 directions (poles, the ecliptic every 45°, bright stars) at 8 dates
//! 1980–2049. pads prepares the same directions (no proper motion, J2000) for each date and
//! rotates its mean-of-date result back with the transpose of its own precession matrix, so
//! only the aberration is compared.
//!
//! Tolerance: pads' earth velocity is the derivative of the Almanac's low-precision sun
//! (heliocentric, no moon or planets): its error is ~1e-4 of the 30 km/s — the sun's
//! barycentric motion (≤ 13 m/s, mostly Jupiter) and the earth's motion about the earth–moon
//! barycentre (12.5 m/s) — i.e. ≤ 0.02″ in the ~20″ displacement; the truncated equation of
//! centre and the 20″ aberration folded into the Almanac's λ add < 0.005″. Bound: 0.05″.

use nalgebra::Vector3;
use pads_core::astro::precession::precession_matrix;
use pads_core::astro::time::{Epoch, J2000_JD};
use pads_core::catalog::{Catalog, MagnitudeSystem, Star};
use pads_core::units::ARCSEC_PER_RAD;
use std::sync::Arc;

struct Row {
    epoch_utc: String,
    star: String,
    ra_deg: f64,
    dec_deg: f64,
    proper: Vector3<f64>,
    aberration_arcsec: f64,
}

fn reference() -> Vec<Row> {
    let doc: serde_json::Value =
        serde_json::from_str(include_str!("data/erfa_aberration.json")).unwrap();
    doc["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| Row {
            epoch_utc: r["epoch_utc"].as_str().unwrap().to_string(),
            star: r["star"].as_str().unwrap().to_string(),
            ra_deg: r["ra_deg"].as_f64().unwrap(),
            dec_deg: r["dec_deg"].as_f64().unwrap(),
            proper: Vector3::from_iterator(
                r["proper"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|c| c.as_f64().unwrap()),
            ),
            aberration_arcsec: r["aberration_arcsec"].as_f64().unwrap(),
        })
        .collect()
}

/// A J2000 catalog of the given directions (magnitudes increasing, so the prepared order is
/// the input order).
fn catalog(directions: &[(f64, f64)]) -> Arc<Catalog> {
    Arc::new(Catalog {
        name: "erfa".into(),
        description: "reference directions".into(),
        id_prefix: String::new(),
        magnitude_system: MagnitudeSystem::Unspecified,
        position_epoch_jd_tt: J2000_JD,
        equinox_jd_tt: J2000_JD,
        stars: directions
            .iter()
            .enumerate()
            .map(|(i, &(ra_deg, dec_deg))| Star {
                id: i as u32,
                ra_deg,
                dec_deg,
                pm_ra_mas_per_yr: 0.0,
                pm_dec_mas_per_yr: 0.0,
                mag: i as f64,
                bv: None,
                name: None,
                hd: None,
            })
            .collect(),
    })
}

fn angle_arcsec(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    a.cross(b).norm().atan2(a.dot(b)) * ARCSEC_PER_RAD
}

/// pads' aberrated directions agree with ERFA's to 0.05″ (see the header), for displacements
/// up to 20.8″; without aberration pads would be off by the whole displacement (the mean place
/// rotated back is checked to be ERFA's natural direction, so the comparison can fail).
#[test]
fn annual_aberration_matches_erfa() {
    let rows = reference();
    assert_eq!(rows.len(), 136);
    let mut worst = 0.0f64;
    let mut largest = 0.0f64;
    let mut epochs: Vec<&str> = rows.iter().map(|r| r.epoch_utc.as_str()).collect();
    epochs.dedup();
    for date in epochs {
        let at: Vec<&Row> = rows.iter().filter(|r| r.epoch_utc == date).collect();
        let cat = catalog(&at.iter().map(|r| (r.ra_deg, r.dec_deg)).collect::<Vec<_>>());
        let epoch = Epoch::parse_iso8601(date).unwrap();
        let back = precession_matrix(J2000_JD, epoch.jd_tt()).transpose();
        let apparent = cat.prepare_apparent(Some(&epoch), true);
        let mean = cat.prepare(Some(&epoch));
        for (k, r) in at.iter().enumerate() {
            assert_eq!(apparent.star_index[k] as usize, k);
            let natural = back * mean.unit(k);
            let pads = back * apparent.unit(k);
            let err = angle_arcsec(&pads, &r.proper);
            let shift = angle_arcsec(&natural, &r.proper);
            // The mean place rotated back is the catalog direction: only aberration differs.
            assert!(
                (shift - r.aberration_arcsec).abs() < 1e-4,
                "{date} {}: {shift} vs {}",
                r.star,
                r.aberration_arcsec
            );
            largest = largest.max(shift);
            assert!(
                err < 0.05,
                "{date} {}: pads vs ERFA {err}″ of {shift}″",
                r.star
            );
            worst = worst.max(err);
        }
    }
    assert!(largest > 20.0, "{largest}″");
    eprintln!(
        "worst pads − ERFA annual aberration: {worst:.4}″ (largest displacement {largest:.2}″)"
    );
}

/// With the option off, or without an epoch, the prepared catalog is `prepare`'s bit for bit
/// (the existing analyses do not move).
#[test]
fn off_is_bit_identical() {
    let cat = Catalog::hipparcos();
    let epoch = Epoch::parse_iso8601("2026-03-20T12:00:00Z").unwrap();
    for e in [None, Some(&epoch)] {
        let a = cat.prepare(e);
        let b = cat.prepare_apparent(e, false);
        assert_eq!(a.x, b.x);
        assert_eq!(a.y, b.y);
        assert_eq!(a.z, b.z);
        assert_eq!(a.star_index, b.star_index);
    }
    let a = cat.prepare(None);
    let b = cat.prepare_apparent(None, true);
    assert_eq!((a.x, a.y, a.z), (b.x, b.y, b.z));
}

/// The scenario option: accepted with `epoch_utc`, an error naming the field without it, and
/// it reaches the analysis — the sightings of a GEO orbit move in time by the aberration's
/// effect — a star at ρ from the orbit normal sweeps past the scan at ω₀ sin ρ, so a
/// displacement of ≤ 21″ moves its crossing by ≤ 21″/(ω₀ sin ρ) (bounded with a 10 % margin for
/// the J2000 ρ used), not all zero — and the star set is unchanged.
#[test]
fn the_scenario_option() {
    let bad = pads_core::Scenario::from_json(r#"{"apparent_places": true}"#)
        .unwrap()
        .resolve()
        .unwrap_err();
    let e = &bad.errors()[0];
    assert_eq!(e.field, "apparent_places");
    assert!(e.reason.contains("epoch_utc"), "{e:?}");

    let text =
        |on: bool| format!(r#"{{"epoch_utc": "2026-03-20T12:00:00Z", "apparent_places": {on}}}"#);
    let cat = Catalog::hipparcos();
    let mut normal = Vector3::zeros();
    let mut rate = 0.0;
    let mut run = |on: bool| {
        let r = pads_core::Scenario::from_json(&text(on))
            .unwrap()
            .resolve()
            .unwrap();
        assert_eq!(r.apparent_places, on);
        normal = r.orbit.normal();
        rate = r.orbit.rate_rad_s();
        pads_core::availability::compute(&r.availability_input(), &r.prepare_catalog(&cat))
    };
    let (off, on) = (run(false), run(true));
    assert_eq!(off.sightings.len(), on.sightings.len());
    let mut largest = 0.0f64;
    for (a, b) in off.sightings.iter().zip(&on.sightings) {
        assert_eq!(a.star.id, b.star.id);
        let dt = (a.t_s - b.t_s).abs();
        let star = &cat.stars[a.star.catalog_index as usize];
        let u = pads_core::catalog::unit_vector(star.ra_deg, star.dec_deg);
        let sin_rho = u.cross(&normal).norm();
        let bound = 1.1 * 21.0 / ARCSEC_PER_RAD / (rate * sin_rho);
        assert!(dt <= bound, "HIP {}: {dt} s > {bound} s", a.star.id);
        largest = largest.max(dt);
    }
    assert!(largest > 0.1, "aberration moved no sighting: {largest} s");
}
