//! The mounting map and the placement search against independent computations.
//!
//! - Equality: every sampled direction's figures are *equal* (not close) to the single-head
//!   analysis `fixed_head::availability` (what `pads availability` runs) for a head with that
//!   boresight — on GEO without an epoch, on a dated sun-synchronous LEO with the moon
//!   exclusion, and on an inclined orbit; over several dates each date equals the single-head
//!   analysis on that date's orbit (J₂-moved node), sun and epoch, and the aggregates are the
//!   mean / min / max of those.
//! - Physics: a nadir boresight, and every direction within the earth's angular radius plus the
//!   margin of nadir, is blinded all orbit; the anti-sun side near the orbit normal of a
//!   dawn–dusk orbit is available ≥ 99 % of the time on every date of a year (the J₂ node keeps
//!   the orbit dawn–dusk); the symmetries of a circular orbit's map (see each test).
//! - Workers: the map of a subset of directions is the matching part of the whole map; a
//!   progress callback that returns false cancels.

use pads_core::analysis::mounting::{mount_inputs, run_start};
use pads_core::catalog::{Catalog, PreparedCatalog};
use pads_core::mounting::grid::{self, angle_between_deg};
use pads_core::mounting::map::MountSky;
use pads_core::mounting::{self, MapArgs, MountDate, MountInputs, NodeMotion, mount_map};
use pads_core::tracker::fixed_head::{self, HeadAvailability, HeadConfig, HeadScratch};
use pads_core::{ResolvedScenario, Scenario};

fn scenario(json: &str) -> ResolvedScenario {
    Scenario::from_json(json).unwrap().resolve().unwrap()
}

/// The single-head analysis for the head of `inputs` at boresight `b` on `date`.
fn single(
    inputs: &MountInputs,
    date: &MountDate,
    b: [f64; 3],
    prepared: &PreparedCatalog,
) -> HeadAvailability {
    let head = HeadConfig {
        boresight_body: b,
        ..inputs.head.clone()
    };
    let r = fixed_head::availability(
        &date.orbit,
        &[head],
        &nalgebra::Vector3::from(date.sun),
        date.epoch.as_ref(),
        prepared,
    );
    r.heads.into_iter().next().unwrap()
}

/// Sampled directions: every 41st of the 4° grid, plus the named directions.
fn samples() -> Vec<[f64; 3]> {
    let mut d: Vec<[f64; 3]> = grid::fibonacci_directions(2578)
        .into_iter()
        .step_by(41)
        .collect();
    d.extend([
        [0.0, 0.0, 1.0],
        [0.0, 0.0, -1.0],
        [0.0, 1.0, 0.0],
        [0.0, -1.0, 0.0],
        [1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0],
        grid::normalised([0.0, -1.0, -1.0]),
    ]);
    d
}

#[test]
fn every_direction_equals_the_single_head_analysis() {
    let cases = [
        ("{}", 1.0),
        (
            r#"{"orbit": {"preset": "leo500", "raan_deg": 120}, "epoch_utc": "2026-01-07T03:00:00Z",
                "tracker": {"heads": [{"moon_exclusion_deg": 25, "min_stars": 4, "fov_deg": 16}]}}"#,
            1.0,
        ),
        (
            r#"{"orbit": {"altitude_km": 1200, "inclination_deg": 63.4, "raan_deg": 200},
                "sun_longitude_deg": 130, "catalog": "seed1974",
                "tracker": {"heads": [{"mag_limit": 3, "min_stars": 2, "fov_deg": 40, "sun_exclusion_deg": 60}]}}"#,
            1.0,
        ),
    ];
    let mut checked = 0;
    for (json, _) in cases {
        let s = scenario(json);
        let inputs = mount_inputs(&s, &MapArgs::default());
        let cat = Catalog::by_name(s.catalog, None).unwrap();
        let prepared = cat.prepare(s.epoch.as_ref());
        let dirs = samples();
        let map = mount_map(&inputs, &prepared, &dirs, &mut |_, _| true).unwrap();
        assert_eq!(map.directions.len(), dirs.len());
        for (d, &b) in map.directions.iter().zip(&dirs) {
            let h = single(&inputs, &inputs.dates[0], b, &prepared);
            assert_eq!(d.boresight_body, b);
            assert_eq!(d.available_fraction, h.available_fraction, "{json} {b:?}");
            assert_eq!(d.worst_available_fraction, h.available_fraction);
            assert_eq!(d.max_outage_s, h.max_outage_s, "{json} {b:?}");
            assert_eq!(d.outage_by_cause, h.outage_by_cause, "{json} {b:?}");
            assert_eq!(d.mean_stars_in_fov, h.mean_stars_in_fov, "{json} {b:?}");
            checked += 1;
        }
        // The cases exercise every cause somewhere.
        let any = |f: &dyn Fn(&mounting::MountDirection) -> bool| map.directions.iter().any(f);
        assert!(any(&|d| d.outage_by_cause.earth_s > 0.0));
        assert!(any(&|d| d.outage_by_cause.sun_s > 0.0));
        assert!(any(
            &|d| d.available_fraction > 0.0 && d.available_fraction < 1.0
        ));
        if s.epoch.is_some() {
            assert!(
                any(&|d| d.outage_by_cause.moon_s > 0.0),
                "{json}: no moon outage"
            );
        }
        if s.catalog == pads_core::catalog::CatalogName::Seed1974 {
            assert!(any(&|d| d.outage_by_cause.too_few_stars_s > 0.0));
        }
    }
    assert!(checked > 200);
}

/// Over 6 dates of a year with the J₂ node: date k's figures are the single-head analysis on
/// date k (orbit with the node moved, sun and moon of that date, catalog prepared once at the
/// start); the map's figures are their mean (fractions, outage times, stars), min (worst date)
/// and max (longest outage) — summed in date order, so equal.
#[test]
fn dates_aggregate_the_single_head_analysis_of_each_date() {
    let s = scenario(
        r#"{"orbit": {"preset": "leo500"}, "epoch_utc": "2026-03-20T06:00:00Z",
            "tracker": {"heads": [{"moon_exclusion_deg": 20}]}}"#,
    );
    let args = MapArgs {
        dates: 6,
        ..MapArgs::default()
    };
    let inputs = mount_inputs(&s, &args);
    assert_eq!(inputs.dates.len(), 6);
    // The node moves at the sun-synchronous rate: ~60° per 2 months.
    let moved = inputs.dates[1].orbit.raan_deg - inputs.dates[0].orbit.raan_deg;
    assert!((moved - 365.0 / 6.0 * 0.9856).abs() < 0.5, "{moved}");
    let prepared = Catalog::hipparcos().prepare(s.epoch.as_ref());
    let dirs: Vec<[f64; 3]> = samples().into_iter().step_by(3).collect();
    let map = mount_map(&inputs, &prepared, &dirs, &mut |_, _| true).unwrap();
    for (d, &b) in map.directions.iter().zip(&dirs) {
        let per: Vec<HeadAvailability> = inputs
            .dates
            .iter()
            .map(|date| single(&inputs, date, b, &prepared))
            .collect();
        let n = per.len() as f64;
        let mean =
            |f: &dyn Fn(&HeadAvailability) -> f64| per.iter().map(f).fold(0.0, |a, x| a + x) / n;
        assert_eq!(d.available_fraction, mean(&|h| h.available_fraction));
        assert_eq!(d.mean_stars_in_fov, mean(&|h| h.mean_stars_in_fov));
        assert_eq!(d.outage_by_cause.sun_s, mean(&|h| h.outage_by_cause.sun_s));
        assert_eq!(
            d.outage_by_cause.moon_s,
            mean(&|h| h.outage_by_cause.moon_s)
        );
        let worst = per
            .iter()
            .map(|h| h.available_fraction)
            .fold(f64::INFINITY, f64::min);
        assert_eq!(d.worst_available_fraction, worst);
        assert_eq!(per[d.worst_date].available_fraction, worst);
        let longest = per.iter().map(|h| h.max_outage_s).fold(0.0, f64::max);
        assert_eq!(d.max_outage_s, longest);
    }
}

/// Nadir, and every grid direction closer to nadir than the earth's angular radius plus the
/// margin, is blinded by the earth all orbit (available 0, the whole period charged to the
/// earth); every direction farther is not blinded by the earth at all. GEO (ρ_E = 8.7°) and
/// 500 km (ρ_E = 68.0°).
#[test]
fn the_earth_blinds_exactly_the_cap_around_nadir() {
    for json in [r#"{}"#, r#"{"orbit": {"preset": "leo500"}}"#] {
        let s = scenario(json);
        let inputs = mount_inputs(&s, &MapArgs::default());
        let prepared = Catalog::hipparcos().prepare(None);
        let mut dirs = grid::fibonacci_directions(grid::direction_count(10.0));
        dirs.push([0.0, 0.0, 1.0]);
        let map = mount_map(&inputs, &prepared, &dirs, &mut |_, _| true).unwrap();
        let period = s.orbit.period_s();
        let cap_deg = s.orbit.earth_angular_radius_deg() + inputs.head.earth_margin_deg;
        let nadir = map.directions.last().unwrap();
        assert_eq!(nadir.available_fraction, 0.0);
        assert_eq!(nadir.outage_by_cause.earth_s, period);
        assert_eq!(nadir.max_outage_s, period);
        let mut inside = 0;
        for d in &map.directions {
            let from_nadir = angle_between_deg(d.boresight_body, [0.0, 0.0, 1.0]);
            if from_nadir < cap_deg - 1e-9 {
                inside += 1;
                assert_eq!(d.available_fraction, 0.0);
                assert_eq!(d.outage_by_cause.earth_s, period);
            } else if from_nadir > cap_deg + 1e-9 {
                assert_eq!(d.outage_by_cause.earth_s, 0.0);
            }
        }
        assert!(inside >= 1);
    }
}

/// A dawn–dusk orbit (500 km, 97.4°, node at 270° at the March equinox: the orbit normal
/// within 7.4° of the anti-sun direction) seen from the side away from the sun: every grid
/// direction within 20° of +y (orbit normal, ≈ anti-sun) and above the local horizontal is available
/// ≥ 99 % of the time on every one of 12 dates over a year — the J₂ node drift keeps the plane
/// facing the sun; the field there (V ≤ 6, 20°) always holds ≥ 3 stars. With the plane held
/// fixed in inertial space the sun comes round into the exclusion of some of those directions
/// within the year — the reason the node drifts by default.
#[test]
fn anti_sun_near_the_orbit_normal_of_a_dawn_dusk_orbit_is_almost_always_available() {
    let s = scenario(
        r#"{"orbit": {"preset": "leo500", "raan_deg": 270}, "epoch_utc": "2026-03-20T14:46:00Z"}"#,
    );
    let sun = s.sun_direction();
    let n = s.orbit.normal();
    assert!(
        n.dot(&sun) < -(7.5f64.to_radians().cos()),
        "dawn–dusk: normal away from the sun"
    );
    let dirs: Vec<[f64; 3]> = grid::fibonacci_directions(grid::direction_count(2.0))
        .into_iter()
        .filter(|&b| angle_between_deg(b, [0.0, 1.0, 0.0]) <= 20.0 && b[2] <= 0.0)
        .collect();
    assert!(dirs.len() > 20, "{}", dirs.len());
    let prepared = Catalog::hipparcos().prepare(s.epoch.as_ref());
    let map_for = |node| {
        let args = MapArgs {
            dates: 12,
            node,
            ..MapArgs::default()
        };
        mount_map(&mount_inputs(&s, &args), &prepared, &dirs, &mut |_, _| true).unwrap()
    };
    let j2 = map_for(NodeMotion::J2);
    for d in &j2.directions {
        assert!(d.worst_available_fraction >= 0.99, "{d:?}");
    }
    let fixed = map_for(NodeMotion::Fixed);
    let worst = fixed
        .directions
        .iter()
        .map(|d| d.worst_available_fraction)
        .fold(f64::INFINITY, f64::min);
    assert!(worst < 0.9, "fixed plane, worst date: {worst}");
}

/// Mirror symmetry x → −x (ram ↔ anti-ram), on GEO (equatorial) and on an inclined LEO, one
/// orbit, no moon: the boresights (b₁, b₂, b₃) and (−b₁, b₂, b₃) are the same body direction
/// turned about the orbit normal y, and a body-fixed direction turned about y sweeps the same
/// inertial cone shifted in orbit angle (u(α) = b₂ n + ρ[N cos(α − θ) + M sin(α − θ)], θ the
/// boresight's angle about y); the stars and the sun are fixed over the orbit and the earth test
/// depends on b₃ only, so every figure — available fraction, longest outage (through the node
/// or not), outage time by cause (charged instant by instant, not by outage), mean stars — is
/// the same. Not bit for bit: the arcs' ends go through different rounding, so to 1e-9 (1e-9 of
/// an orbit, 0.1 ms at GEO). The moon, which moves during the orbit, breaks it.
#[test]
fn ram_and_anti_ram_see_the_same_sky() {
    for json in [
        r#"{}"#,
        r#"{"orbit": {"altitude_km": 800, "inclination_deg": 51.6, "raan_deg": 40}}"#,
    ] {
        let s = scenario(json);
        let inputs = mount_inputs(&s, &MapArgs::default());
        let prepared = Catalog::hipparcos().prepare(None);
        let dirs: Vec<[f64; 3]> = grid::fibonacci_directions(400)
            .into_iter()
            .flat_map(|b| [b, [-b[0], b[1], b[2]]])
            .collect();
        let map = mount_map(&inputs, &prepared, &dirs, &mut |_, _| true).unwrap();
        let period = s.orbit.period_s();
        for pair in map.directions.chunks(2) {
            let (a, b) = (&pair[0], &pair[1]);
            let close = |x: f64, y: f64, scale: f64| (x - y).abs() <= 1e-9 * scale;
            assert!(
                close(a.available_fraction, b.available_fraction, 1.0),
                "{a:?} {b:?}"
            );
            assert!(close(a.max_outage_s, b.max_outage_s, period), "{a:?} {b:?}");
            let (ca, cb) = (a.outage_by_cause, b.outage_by_cause);
            assert!(close(ca.sun_s, cb.sun_s, period) && close(ca.earth_s, cb.earth_s, period));
            assert!(close(ca.too_few_stars_s, cb.too_few_stars_s, period));
            assert!(close(
                a.mean_stars_in_fov,
                b.mean_stars_in_fov,
                a.mean_stars_in_fov
            ));
        }
    }
}

/// The symmetry particular to an equatorial orbit, y → −y (orbit normal ↔ anti-normal), with a
/// sky symmetric about the equator: a catalog holding every 1974-list star and its mirror
/// (declination negated) and the sun at the equinox (1, 0, 0). The reflection z → −z of
/// inertial space maps the equatorial orbit onto itself (positions, velocities, so nadir and
/// x_r) and the orbit normal +z onto −z, so it maps the body direction (b₁, b₂, b₃) onto
/// (b₁, −b₂, b₃); it maps the mirrored catalog and this sun onto themselves and keeps every
/// angle. So the two boresights see mirror images of one sky at every instant: equal figures
/// (to 1e-12: the products b₂·(s·n) are the same numbers with both signs flipped).
#[test]
fn an_equatorial_orbit_in_a_mirrored_sky_is_symmetric_about_the_orbit_plane() {
    let seed = Catalog::seed1974();
    let mut csv = String::from("ra_deg,dec_deg,vmag\n");
    for st in &seed.stars {
        csv.push_str(&format!("{},{},{}\n", st.ra_deg, st.dec_deg, st.mag));
        csv.push_str(&format!("{},{},{}\n", st.ra_deg, -st.dec_deg, st.mag));
    }
    let cat = Catalog::from_csv(&csv, "mirrored").unwrap();
    let prepared = cat.prepare(None);
    let s = scenario(r#"{"orbit": {"preset": "geo"}, "sun_longitude_deg": 0}"#);
    assert_eq!(s.sun_direction(), nalgebra::Vector3::new(1.0, 0.0, 0.0));
    let mut inputs = mount_inputs(&s, &MapArgs::default());
    inputs.head.mag_limit = 4.0;
    inputs.head.min_stars = 2;
    let dirs: Vec<[f64; 3]> = grid::fibonacci_directions(300)
        .into_iter()
        .flat_map(|b| [b, [b[0], -b[1], b[2]]])
        .collect();
    let map = mount_map(&inputs, &prepared, &dirs, &mut |_, _| true).unwrap();
    let mut partial = 0;
    for pair in map.directions.chunks(2) {
        let (a, b) = (&pair[0], &pair[1]);
        assert!(
            (a.available_fraction - b.available_fraction).abs() < 1e-12,
            "{a:?} {b:?}"
        );
        assert!((a.max_outage_s - b.max_outage_s).abs() < 1e-12 * s.orbit.period_s());
        assert!((a.mean_stars_in_fov - b.mean_stars_in_fov).abs() < 1e-12);
        if a.available_fraction > 0.0 && a.available_fraction < 1.0 {
            partial += 1;
        }
    }
    assert!(partial > 50, "{partial}");
}

/// A map computed in shares (as Web Workers would) is the whole map, direction by direction;
/// the summary of the concatenation is the whole map's.
#[test]
fn a_map_in_parts_is_the_whole_map() {
    let s = scenario(r#"{"catalog": "seed1974"}"#);
    let inputs = mount_inputs(&s, &MapArgs::default());
    let prepared = Catalog::seed1974().prepare(None);
    let dirs = grid::fibonacci_directions(300);
    let whole = mount_map(&inputs, &prepared, &dirs, &mut |_, _| true).unwrap();
    let mut parts = Vec::new();
    for chunk in dirs.chunks(77) {
        parts.extend(
            mount_map(&inputs, &prepared, chunk, &mut |_, _| true)
                .unwrap()
                .directions,
        );
    }
    assert_eq!(parts, whole.directions);
    assert_eq!(mounting::map::summarise(&parts), whole.summary);
    // And one direction at a time through the prepared sky.
    let sky = MountSky::new(&inputs, &prepared);
    let mut scratch = HeadScratch::default();
    assert_eq!(
        sky.direction(dirs[123], &mut scratch),
        whole.directions[123]
    );
}

#[test]
fn progress_counts_every_direction_and_can_cancel() {
    let s = scenario(r#"{"catalog": "seed1974"}"#);
    let inputs = mount_inputs(&s, &MapArgs::default());
    let prepared = Catalog::seed1974().prepare(None);
    let dirs = grid::fibonacci_directions(50);
    let mut seen = Vec::new();
    mount_map(&inputs, &prepared, &dirs, &mut |d, t| {
        seen.push((d, t));
        true
    })
    .unwrap();
    assert_eq!(seen, (1..=50).map(|d| (d, 50)).collect::<Vec<_>>());
    let err = mount_map(&inputs, &prepared, &dirs, &mut |d, _| d < 20).unwrap_err();
    assert_eq!((err.done, err.total), (20, 50));
}

/// The arguments are checked against their rules, and the work bound is an error naming the
/// sizes, not a long run.
#[test]
fn map_arguments_are_validated() {
    let bad = |a: MapArgs| a.validate().unwrap_err()[0].field.clone();
    let ok = MapArgs::default();
    assert!(ok.validate().is_ok());
    assert_eq!(ok.directions().len(), 2578);
    assert_eq!(
        bad(MapArgs {
            resolution_deg: 0.5,
            ..ok
        }),
        "resolution_deg"
    );
    assert_eq!(
        bad(MapArgs {
            resolution_deg: f64::NAN,
            ..ok
        }),
        "resolution_deg"
    );
    assert_eq!(bad(MapArgs { dates: 0, ..ok }), "dates");
    assert_eq!(bad(MapArgs { dates: 400, ..ok }), "dates");
    assert_eq!(
        bad(MapArgs {
            span_days: 0.0,
            ..ok
        }),
        "span_days"
    );
    let big = MapArgs {
        resolution_deg: 1.0,
        dates: 12,
        ..ok
    };
    assert_eq!(bad(big), "(mount-map)");
    // The start of a dated run is the scenario's.
    let s = scenario(r#"{"epoch_utc": "2026-06-21T00:00:00Z"}"#);
    assert_eq!(run_start(&s).epoch, s.epoch);
}
