//! The sky moves during a run: with `epoch_utc`, a run longer than one orbit gets its schedule
//! rebuilt every `sky_update_orbits` orbits from the date (spec §3: sun and moon from the date).
//!
//! Compared: the run-long schedule of a 10-day GEO run against availability computed directly
//! at the date of the 10th day's ascending node (same sightings to rounding), the sightings of
//! day 1 against day 10 (different: the sun moves ~10°), a star that the sun excludes on day 1
//! and that is sighted on day 10 (its angle to the sun, from the solar formula at both dates,
//! crosses the 45° exclusion), and the fixed-sun (`sun_longitude_deg`) and
//! `sky_update_orbits: 0` runs, which repeat the first orbit. Runs up to 30 days are accepted,
//! longer ones refused naming the field.

use pads_core::analysis;
use pads_core::astro::sun::sun_direction;
use pads_core::availability;
use pads_core::catalog::Catalog;
use pads_core::scenario::Scenario;

fn resolve(json: &str) -> pads_core::ResolvedScenario {
    Scenario::from_json(json).unwrap().resolve().unwrap()
}

#[test]
fn the_schedule_follows_the_date_and_exclusions_open() {
    // A zenith tracker scanning ±60° about the equator: the sun's exclusion cone crosses the
    // scanned sky.
    let s = resolve(
        r#"{"epoch_utc": "2026-03-20T00:00:00Z", "filter": {"duration_s": 864000},
            "tracker": {"boresight": "zenith", "gimbal_min_deg": -60, "gimbal_max_deg": 60}}"#,
    );
    let cat = Catalog::hipparcos();
    let prepared = cat.prepare(s.epoch.as_ref());
    let schedule = analysis::schedule(&s, &cat);
    let period = s.orbit.period_s();
    assert!(
        schedule.period_s > s.filter.duration_s,
        "one run-long period"
    );
    let day = |k: f64| -> Vec<String> {
        let mut v: Vec<String> = schedule
            .sightings
            .iter()
            .filter(|x| x.t_s >= k * period && x.t_s < (k + 1.0) * period)
            .map(|x| x.star.clone().unwrap_or_default())
            .collect();
        v.sort();
        v
    };
    let (d1, d10) = (day(0.0), day(9.0));
    assert_ne!(d1, d10, "the sky moved");
    // Day 10 is availability at the date of the 10th orbit's node, shifted by nine orbits.
    let mut tenth = s.clone();
    tenth.epoch = s.epoch.map(|e| e.plus_seconds(9.0 * period));
    let direct = availability::compute(&tenth.availability_input(), &prepared);
    let mine: Vec<&pads_core::covariance::ScheduledSighting> = schedule
        .sightings
        .iter()
        .filter(|x| x.t_s >= 9.0 * period && x.t_s < 10.0 * period)
        .collect();
    assert_eq!(mine.len(), direct.sightings.len());
    for (a, b) in mine.iter().zip(&direct.sightings) {
        assert!((a.t_s - 9.0 * period - b.t_s).abs() < 1e-6 && a.gimbal_deg == b.gimbal_deg);
    }
    // A star excluded by the sun on day 1 and sighted on day 10: the exclusion opened.
    let first = availability::compute(&s.availability_input(), &prepared);
    let opened: Vec<&str> = d10
        .iter()
        .filter(|n| !d1.contains(n))
        .map(|n| n.as_str())
        .collect();
    assert!(!opened.is_empty());
    let sun1 = sun_direction(s.epoch.as_ref().unwrap());
    let sun10 = sun_direction(tenth.epoch.as_ref().unwrap());
    let by_sun = direct.sightings.iter().find(|x| {
        let u = prepared.unit(
            (0..prepared.len())
                .find(|&k| prepared.star_index[k] == x.star.catalog_index)
                .unwrap(),
        );
        u.dot(&sun1).acos().to_degrees() < 45.0 && u.dot(&sun10).acos().to_degrees() >= 45.0
    });
    assert!(
        by_sun.is_some(),
        "a star left the sun exclusion between day 1 and day 10"
    );
    assert!(first.rejections.sun != direct.rejections.sun);
}

#[test]
fn a_fixed_sun_or_no_update_repeats_the_first_orbit_and_runs_are_bounded() {
    let cat = Catalog::hipparcos();
    for json in [
        r#"{"sun_longitude_deg": 0, "filter": {"duration_s": 864000}}"#,
        r#"{"epoch_utc": "2026-03-20T00:00:00Z", "sky_update_orbits": 0, "filter": {"duration_s": 864000}}"#,
    ] {
        let s = resolve(json);
        let schedule = analysis::schedule(&s, &cat);
        assert!(
            (schedule.period_s - s.orbit.period_s()).abs() < 1e-9,
            "{json}"
        );
    }
    let s = resolve(r#"{"epoch_utc": "2026-03-20T00:00:00Z", "filter": {"duration_s": 2592000}}"#);
    let schedule = analysis::schedule(&s, &cat);
    let r = analysis::covariance(&s, &schedule, &Default::default()).unwrap();
    assert_eq!(r.updates, schedule.sightings.len());
    assert!(r.updates > 29 * 100);
    for (json, field) in [
        (
            r#"{"filter": {"duration_s": 2592001}}"#,
            "filter.duration_s",
        ),
        (r#"{"sky_update_orbits": 2}"#, "sky_update_orbits"),
    ] {
        let e = Scenario::from_json(json).unwrap().resolve().unwrap_err();
        assert_eq!(e.errors()[0].field, field, "{json}");
    }
}
