//! The shipped Hipparcos extract (`catalog/hipparcos8.bin`) against its manifest and against
//! independently published values.
//!
//! Reference values (cited per test):
//! - SIMBAD (CDS) basic data, ICRS J2000 coordinates and proper motions, which for these stars are
//!   the Hipparcos new reduction (van Leeuwen 2007, CDS I/311) propagated to J2000.0 by SIMBAD.
//!   Positions are printed to 0.00001 s in RA (≤ 0.15 mas) and 0.0001″ in Dec (0.05 mas); ours
//!   are quantised to 2⁻³² turn (≤ 0.15 mas per axis); SIMBAD's and our propagation differ by
//!   far less than 1 mas over 8.75 years. Tolerance: 1 mas total angular separation.
//! - SIMBAD quotes the catalogue's proper motion at its epoch J1991.25; ours is rotated to the
//!   J2000 position (the local east/north basis turns by Δα·sin δ while the star moves), which
//!   changes a component by up to |μ|·|μα*|·t·|tan δ| (rad) with t = 8.75 yr (≈ 1 mas/yr for
//!   α Cen A, 0.02 mas/yr for Sirius), plus 0.005 mas/yr rounding of the stored value.
//! - V magnitudes: the Hipparcos Catalogue (ESA 1997, SP-1200) field H5, Johnson V, printed to
//!   0.01 mag (this is what d3-celestial's XHIP-derived `mag` carries; SIMBAD's V for Sirius is
//!   −1.46, for Canopus −0.74: other photometry). Tolerance 0.005 mag (stored to 0.01 mag).

use pads_core::catalog::binary::{EMBEDDED_HIPPARCOS_BIN, decode};
use pads_core::catalog::{Catalog, MagnitudeSystem, Star, unit_vector};
use sha2::{Digest, Sha256};

const MANIFEST: &str = include_str!("../data/hipparcos8.manifest.json");
const MAS_PER_DEG: f64 = 3.6e6;

fn manifest() -> serde_json::Value {
    serde_json::from_str(MANIFEST).expect("manifest is JSON")
}

fn star(hip: u32) -> Star {
    let c = Catalog::hipparcos();
    let i = c
        .stars
        .binary_search_by_key(&hip, |s| s.id)
        .unwrap_or_else(|_| panic!("HIP {hip} is in the catalog"));
    c.stars[i].clone()
}

/// Right ascension h m s and declination ° ′ ″ to degrees.
fn ra_hms(h: f64, m: f64, s: f64) -> f64 {
    15.0 * (h + m / 60.0 + s / 3600.0)
}
fn dec_dms(sign: f64, d: f64, m: f64, s: f64) -> f64 {
    sign * (d + m / 60.0 + s / 3600.0)
}

fn separation_mas(s: &Star, ra_deg: f64, dec_deg: f64) -> f64 {
    let a = unit_vector(s.ra_deg, s.dec_deg);
    let b = unit_vector(ra_deg, dec_deg);
    // atan2(|a×b|, a·b) is accurate at tiny angles.
    a.cross(&b).norm().atan2(a.dot(&b)).to_degrees() * MAS_PER_DEG
}

// The embedded bytes are the file the build script wrote: same sha256 and size as its manifest.
#[test]
fn embedded_bytes_match_the_manifest() {
    let m = manifest();
    let digest = Sha256::digest(EMBEDDED_HIPPARCOS_BIN);
    let hex: String = digest.iter().map(|b| format!("{b:02x}")).collect();
    assert_eq!(hex, m["sha256"].as_str().unwrap());
    assert_eq!(
        EMBEDDED_HIPPARCOS_BIN.len() as u64,
        m["bytes"].as_u64().unwrap()
    );
}

// Decoded row count, named rows, HD count, B−V count and fallbacks equal the manifest's counts.
#[test]
fn decoded_counts_match_the_manifest() {
    let m = manifest();
    let c = Catalog::hipparcos();
    assert_eq!(c.stars.len() as u64, m["rows"].as_u64().unwrap());
    let counts = &m["counts"];
    let named = c.stars.iter().filter(|s| s.name.is_some()).count() as u64;
    assert_eq!(named, counts["named_total"].as_u64().unwrap());
    let hd = c.stars.iter().filter(|s| s.hd.is_some()).count() as u64;
    assert_eq!(hd, counts["with_hd"].as_u64().unwrap());
    let bv = c.stars.iter().filter(|s| s.bv.is_some()).count() as u64;
    assert_eq!(bv, counts["with_bv"].as_u64().unwrap());
    // Fallback stars carry no proper motion (d3-celestial has none).
    for hip in m["astrometry_fallback_hip"].as_array().unwrap() {
        let s = star(hip.as_u64().unwrap() as u32);
        assert_eq!((s.pm_ra_mas_per_yr, s.pm_dec_mas_per_yr), (0.0, 0.0));
    }
}

// Catalog metadata: what the rest of the library relies on.
#[test]
fn catalog_metadata() {
    let c = Catalog::hipparcos();
    assert_eq!(c.name, "hipparcos");
    assert_eq!(c.id_prefix, "HIP");
    assert_eq!(c.magnitude_system, MagnitudeSystem::JohnsonV);
    assert_eq!(c.position_epoch_jd_tt, 2_451_545.0);
    assert_eq!(c.equinox_jd_tt, 2_451_545.0);
    // Rows in strictly ascending HIP order (the decoder's invariant; binary search relies on it).
    assert!(c.stars.windows(2).all(|w| w[0].id < w[1].id));
}

// Every star is brighter than the stated limit, and the catalog is complete to it in the sense
// that about 41 400 stars are present (Hipparcos has ≈ 41 000 stars with V ≤ 8).
#[test]
fn every_star_is_v_8_or_brighter() {
    let c = Catalog::hipparcos();
    assert!(c.stars.iter().all(|s| s.mag <= 8.0));
    assert!((41_000..42_000).contains(&c.stars.len()));
    // Values are plausible everywhere (decoder range checks passed, positions in range).
    for s in &c.stars {
        assert!((0.0..360.0).contains(&s.ra_deg) && (-90.0..=90.0).contains(&s.dec_deg));
        assert!(s.pm_ra_mas_per_yr.abs() < 11_000.0 && s.pm_dec_mas_per_yr.abs() < 11_000.0);
    }
    // The brightest is Sirius, V = −1.44 (ESA 1997 H5).
    let brightest = c
        .stars
        .iter()
        .min_by(|a, b| a.mag.total_cmp(&b.mag))
        .unwrap();
    assert_eq!(brightest.id, 32349);
}

// Positions vs SIMBAD ICRS J2000 (see header; tolerance 1 mas).
#[test]
fn positions_match_simbad() {
    let cases = [
        // HIP, name, RA h m s, Dec sign ° ′ ″ (SIMBAD)
        (
            32349,
            "Sirius",
            (6.0, 45.0, 8.91728),
            (-1.0, 16.0, 42.0, 58.0171),
        ),
        (
            30438,
            "Canopus",
            (6.0, 23.0, 57.10988),
            (-1.0, 52.0, 41.0, 44.3810),
        ),
        (
            11767,
            "Polaris",
            (2.0, 31.0, 49.09456),
            (1.0, 89.0, 15.0, 50.7923),
        ),
        (
            91262,
            "Vega",
            (18.0, 36.0, 56.33635),
            (1.0, 38.0, 47.0, 1.2802),
        ),
        (
            69673,
            "Arcturus",
            (14.0, 15.0, 39.67207),
            (1.0, 19.0, 10.0, 56.6730),
        ),
    ];
    for (hip, name, (h, m, s), (sg, d, dm, ds)) in cases {
        let st = star(hip);
        let sep = separation_mas(&st, ra_hms(h, m, s), dec_dms(sg, d, dm, ds));
        assert!(sep < 1.0, "{name}: {sep} mas from SIMBAD");
    }
}

// Proper motions vs SIMBAD (hip2 values at J1991.25; tolerance from the basis rotation, header).
#[test]
fn proper_motions_match_simbad() {
    let cases = [
        (32349, "Sirius", -546.01f64, -1223.07f64),
        (30438, "Canopus", 19.93, 23.24),
        (11767, "Polaris", 44.48, -11.85),
        (69673, "Arcturus", -1093.39, -2000.06),
        (71683, "α Cen A", -3679.25, 473.67),
    ];
    let t_yr = 8.75;
    let mas_to_rad = (1.0f64 / MAS_PER_DEG).to_radians();
    for (hip, name, pm_ra, pm_dec) in cases {
        let s = star(hip);
        let mu = pm_ra.hypot(pm_dec);
        let turn_rad = pm_ra.abs() * mas_to_rad * t_yr * s.dec_deg.to_radians().tan().abs();
        let tol = mu * turn_rad + 0.006;
        assert!(
            (s.pm_ra_mas_per_yr - pm_ra).abs() <= tol,
            "{name} μα* {} vs {pm_ra} (tol {tol})",
            s.pm_ra_mas_per_yr
        );
        assert!(
            (s.pm_dec_mas_per_yr - pm_dec).abs() <= tol,
            "{name} μδ {} vs {pm_dec} (tol {tol})",
            s.pm_dec_mas_per_yr
        );
    }
    // Barnard's star (HIP 87937, μ = 10.3″/yr) is V = 9.5: below the limit, so not shipped; the
    // fastest shipped stars are Groombridge 1830 (HIP 57939) and Lacaille 9352 (HIP 114046),
    // 7.1″/yr and 6.9″/yr (ESA 1997).
    let c = Catalog::hipparcos();
    assert!(c.stars.binary_search_by_key(&87937, |s| s.id).is_err());
    let fastest = c
        .stars
        .iter()
        .max_by(|a, b| {
            let ma = a.pm_ra_mas_per_yr.hypot(a.pm_dec_mas_per_yr);
            let mb = b.pm_ra_mas_per_yr.hypot(b.pm_dec_mas_per_yr);
            ma.total_cmp(&mb)
        })
        .unwrap();
    assert_eq!(fastest.id, 57939);
    let mu = fastest.pm_ra_mas_per_yr.hypot(fastest.pm_dec_mas_per_yr);
    assert!((7000.0..7100.0).contains(&mu), "{mu}");
}

// V magnitudes vs the Hipparcos Catalogue field H5 (ESA 1997), tolerance 0.005 mag.
#[test]
fn magnitudes_match_hipparcos_h5() {
    for (hip, v) in [
        (32349, -1.44),
        (30438, -0.62),
        (11767, 1.97),
        (91262, 0.03),
        (69673, -0.05),
        (24436, 0.18),
    ] {
        let s = star(hip);
        assert!((s.mag - v).abs() < 0.005, "HIP {hip}: V {} vs {v}", s.mag);
    }
}

// Display names: proper name, else Bayer (Greek, with superscript index), else Flamsteed.
#[test]
fn display_names() {
    let c = Catalog::hipparcos();
    assert_eq!(star(32349).name.as_deref(), Some("Sirius"));
    assert_eq!(star(30438).name.as_deref(), Some("Canopus"));
    assert_eq!(star(11767).name.as_deref(), Some("Polaris"));
    assert_eq!(star(32349).hd, Some(48915)); // Sirius = HD 48915
    assert_eq!(star(11767).hd, Some(8890)); // Polaris = HD 8890
    // 61 Cyg A: Flamsteed designation (no Bayer letter, no proper name in the source).
    assert_eq!(star(104214).name.as_deref(), Some("61 Cyg"));
    // Greek Bayer letter + IAU constellation abbreviation (SIMBAD: HIP 765 = ε Phe, HIP 2484 =
    // β¹ Tuc with its superscript index), and a Latin-letter Bayer star (HIP 7751 = p Eri).
    assert_eq!(star(765).name.as_deref(), Some("ε Phe"));
    assert_eq!(star(2484).name.as_deref(), Some("β¹ Tuc"));
    assert_eq!(star(7751).name.as_deref(), Some("p Eri"));
    // Greek-letter Bayer designations with constellation abbreviation exist and read "x Con".
    let greek = c
        .stars
        .iter()
        .filter_map(|s| s.name.as_deref())
        .filter(|n| n.chars().next().is_some_and(|ch| ('α'..='ω').contains(&ch)))
        .count();
    assert!(greek > 1000, "{greek}");
    // A star without a designation shows "HIP n".
    let unnamed = c.stars.iter().find(|s| s.name.is_none()).unwrap();
    assert_eq!(c.display_name(unnamed), format!("HIP {}", unnamed.id));
}

// Decoding time: measured and printed (`cargo test -- --nocapture`); criterion numbers are in
// BENCHMARKS.md. The bound only catches a pathological regression (debug builds are ~10× slower).
#[test]
fn decoding_time_is_reasonable() {
    let t0 = std::time::Instant::now();
    let c = decode(EMBEDDED_HIPPARCOS_BIN, "hipparcos", "HIP").unwrap();
    let dt = t0.elapsed();
    println!("decoded {} stars in {:?}", c.stars.len(), dt);
    assert!(dt.as_secs_f64() < 5.0, "{dt:?}");
}
