//! Star catalogs: the shipped Hipparcos extract, the report's 1974 list, and user CSV files.
//!
//! A [`Catalog`] holds stars as published: right ascension and declination in degrees in the
//! catalog's equinox at its position epoch, proper motions, a magnitude *in the catalog's own
//! magnitude system* ([`MagnitudeSystem`]: a tracker's limit is in its detector's system, and the
//! 1974 list carries S-20 photocathode magnitudes, not V), and names where known.
//!
//! [`Catalog::prepare`] turns it into a [`PreparedCatalog`] for one run: unit vectors in the mean
//! equator and equinox of the run's epoch (proper motion, then IAU 1976 precession; spec §2–3),
//! sorted by magnitude so that a magnitude limit is a prefix. Without an epoch (runs given a sun
//! longitude) positions are used as printed, as LOOK1 did. [`Catalog::prepare_apparent`] adds
//! the annual aberration of the epoch (apparent places, spec §3).
//!
//! - [`csv`]: the CSV reader for user catalogs and the 1974 list.
//! - `binary.rs`: the compact embedded form of the Hipparcos extract.

internal_mod!(binary);
pub mod csv;

use crate::astro::aberration::{SPEED_OF_LIGHT_AU_PER_DAY, aberrate};
use crate::astro::precession::precession_matrix;
use crate::astro::sun::earth_velocity_au_per_day;
use crate::astro::time::{DAYS_PER_JULIAN_YEAR, Epoch, J2000_JD};
use crate::error::CatalogError;
use crate::units::RAD_PER_MAS;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use std::sync::{Arc, OnceLock};

/// A catalog by name: the shipped ones, or the one a user loaded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum CatalogName {
    /// The shipped Hipparcos extract (V magnitudes, every star to V = 8.0).
    Hipparcos,
    /// The report's 1974 list (S-20 magnitudes).
    Seed1974,
    /// A catalog the user loaded (CSV), supplied alongside the scenario.
    User,
}

/// The photometric system a catalog's magnitudes are in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum MagnitudeSystem {
    /// Johnson V.
    JohnsonV,
    /// The S-20 photocathode instrument magnitude of the 1974 report's tracker.
    S20,
    /// Hipparcos Hp.
    HipparcosHp,
    /// Not stated by the source.
    Unspecified,
}

impl MagnitudeSystem {
    /// Short label for tables and charts ("V", "S-20", "Hp", "mag").
    pub fn label(&self) -> &'static str {
        match self {
            Self::JohnsonV => "V",
            Self::S20 => "S-20",
            Self::HipparcosHp => "Hp",
            Self::Unspecified => "mag",
        }
    }
}

/// One catalog star as published.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Star {
    /// Catalog number (HIP for Hipparcos, HR for the 1974 Yale list, the user's id otherwise).
    pub id: u32,
    /// Right ascension at the catalog's position epoch and equinox, degrees.
    pub ra_deg: f64,
    /// Declination at the catalog's position epoch and equinox, degrees.
    pub dec_deg: f64,
    /// Proper motion in right ascension, μα* = μα·cos δ, mas/yr.
    pub pm_ra_mas_per_yr: f64,
    /// Proper motion in declination, mas/yr.
    pub pm_dec_mas_per_yr: f64,
    /// Magnitude in the catalog's [`MagnitudeSystem`].
    pub mag: f64,
    /// B − V colour index, where known.
    pub bv: Option<f64>,
    /// Display name: proper name, Bayer/Flamsteed designation with constellation, or `None`.
    pub name: Option<String>,
    /// Henry Draper number, where known.
    pub hd: Option<u32>,
}

/// A star catalog.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Catalog {
    /// Short name ("hipparcos", "seed1974", or a user's name).
    pub name: String,
    /// One-line provenance.
    pub description: String,
    /// Prefix of star numbers in names ("HIP", "HR", "").
    pub id_prefix: String,
    /// Photometric system of `Star::mag`.
    pub magnitude_system: MagnitudeSystem,
    /// Epoch of the positions (zero point of proper motion), Julian date TT.
    pub position_epoch_jd_tt: f64,
    /// Equinox of the coordinates, Julian date TT.
    pub equinox_jd_tt: f64,
    /// The stars, in catalog order.
    pub stars: Vec<Star>,
}

/// Julian date (TT) of the equinox the 1974 list is given in: epoch 1966.0 (report App. A.2,
/// `catalog/README.md`).
pub const SEED1974_EQUINOX_JD: f64 = J2000_JD - 34.0 * DAYS_PER_JULIAN_YEAR;

/// The report's star list (App. A.2) as reconstructed, bundled (see `catalog/README.md`).
const SEED1974_CSV: &str = include_str!("../../data/seed1974.csv");

/// Summary of a catalog for result documents.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CatalogInfo {
    /// Catalog name.
    pub name: String,
    /// Magnitude system of every `mag` in the results.
    pub magnitude_system: MagnitudeSystem,
    /// Number of stars in the catalog.
    pub star_count: usize,
}

impl Catalog {
    /// The 1974 report's star list (251 rows, 250 usable: row 9 is unidentified), S-20
    /// magnitudes, epoch ≈ 1966, no proper motions.
    pub fn seed1974() -> Arc<Catalog> {
        static CAT: OnceLock<Arc<Catalog>> = OnceLock::new();
        CAT.get_or_init(|| {
            let mut c = csv::parse_csv(SEED1974_CSV, "seed1974")
                .expect("bundled seed1974.csv is valid (tested)");
            c.description = "PADS 1974 report App. A.2 (Yale Bright Star list, S-20 magnitudes, \
                             epoch ~1966), reconstructed"
                .into();
            c.id_prefix = "HR".into();
            c.position_epoch_jd_tt = SEED1974_EQUINOX_JD;
            c.equinox_jd_tt = SEED1974_EQUINOX_JD;
            Arc::new(c)
        })
        .clone()
    }

    /// The shipped Hipparcos extract (every star to V = 8.0, J2000/ICRS), decoded on first use.
    pub fn hipparcos() -> Arc<Catalog> {
        static CAT: OnceLock<Arc<Catalog>> = OnceLock::new();
        CAT.get_or_init(|| Arc::new(binary::embedded_hipparcos()))
            .clone()
    }

    /// The catalog a scenario names; `user` is the catalog the user loaded, if any.
    pub fn by_name(
        name: CatalogName,
        user: Option<&Arc<Catalog>>,
    ) -> Result<Arc<Catalog>, crate::error::PadsError> {
        match name {
            CatalogName::Hipparcos => Ok(Catalog::hipparcos()),
            CatalogName::Seed1974 => Ok(Catalog::seed1974()),
            CatalogName::User => user.cloned().ok_or(crate::error::PadsError::NoUserCatalog),
        }
    }

    /// Reads a user catalog from CSV text (see [`csv`] for the columns), shared like the
    /// shipped catalogs (ready for [`Catalog::prepare`]).
    pub fn from_csv(text: &str, name: &str) -> Result<Arc<Catalog>, CatalogError> {
        csv::parse_csv(text, name).map(Arc::new)
    }

    /// Summary for result documents.
    pub fn info(&self) -> CatalogInfo {
        CatalogInfo {
            name: self.name.clone(),
            magnitude_system: self.magnitude_system,
            star_count: self.stars.len(),
        }
    }

    /// Display name of a star: its name if known, else "`id_prefix` `id`".
    pub fn display_name(&self, star: &Star) -> String {
        match &star.name {
            Some(n) => n.clone(),
            None if self.id_prefix.is_empty() => format!("#{}", star.id),
            None => format!("{} {}", self.id_prefix, star.id),
        }
    }

    /// Positions for a run at `epoch` (or as printed when `None`), sorted by magnitude. The
    /// prepared catalog shares the catalog (for its star records).
    pub fn prepare(self: &Arc<Self>, epoch: Option<&Epoch>) -> PreparedCatalog {
        self.prepare_apparent(epoch, false)
    }

    /// [`Catalog::prepare`], with `apparent_places` (and an epoch) the directions also moved by
    /// the annual aberration of the epoch: the earth's velocity about the sun
    /// ([`earth_velocity_au_per_day`], mean equator and equinox of date) applied to the precessed
    /// direction ([`aberrate`]). Off, or without an epoch, the result is [`Catalog::prepare`]'s,
    /// bit for bit.
    pub fn prepare_apparent(
        self: &Arc<Self>,
        epoch: Option<&Epoch>,
        apparent_places: bool,
    ) -> PreparedCatalog {
        let beta = epoch
            .filter(|_| apparent_places)
            .map(|e| earth_velocity_au_per_day(e) / SPEED_OF_LIGHT_AU_PER_DAY);
        let transform = epoch.map(|e| {
            let jd_tt = e.jd_tt();
            (
                (jd_tt - self.position_epoch_jd_tt) / DAYS_PER_JULIAN_YEAR,
                precession_matrix(self.equinox_jd_tt, jd_tt),
            )
        });
        // Sort compact (magnitude, id, index) keys rather than indices into the star records:
        // contiguous and cache-friendly; the index breaks ties, so the order is deterministic.
        let mut keys: Vec<(f64, u32, u32)> = self
            .stars
            .iter()
            .enumerate()
            .map(|(i, s)| (s.mag, s.id, i as u32))
            .collect();
        keys.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
        let order: Vec<u32> = keys.into_iter().map(|k| k.2).collect();
        let n = order.len();
        let mut prepared = PreparedCatalog {
            catalog: Arc::clone(self),
            x: Vec::with_capacity(n),
            y: Vec::with_capacity(n),
            z: Vec::with_capacity(n),
            mag: Vec::with_capacity(n),
            star_index: order,
        };
        for &i in &prepared.star_index {
            let star = &self.stars[i as usize];
            let u = match &transform {
                None => unit_vector(star.ra_deg, star.dec_deg),
                Some((years, p)) => p * position_at(star, *years),
            };
            let u = match &beta {
                Some(b) => aberrate(&u, b),
                None => u,
            };
            prepared.x.push(u.x);
            prepared.y.push(u.y);
            prepared.z.push(u.z);
            prepared.mag.push(star.mag);
        }
        prepared
    }
}

/// Unit vector of right ascension and declination in degrees.
pub fn unit_vector(ra_deg: f64, dec_deg: f64) -> Vector3<f64> {
    let (sa, ca) = ra_deg.to_radians().sin_cos();
    let (sd, cd) = dec_deg.to_radians().sin_cos();
    Vector3::new(cd * ca, cd * sa, sd)
}

/// Right ascension in [0, 360) and declination of a unit vector, degrees.
pub fn ra_dec_deg(u: &Vector3<f64>) -> (f64, f64) {
    let ra = u.y.atan2(u.x).to_degrees().rem_euclid(360.0);
    let dec = u.z.clamp(-1.0, 1.0).asin().to_degrees();
    (ra, dec)
}

/// A star's unit vector moved by its proper motion over `years` from the position epoch
/// (linear motion on the tangent plane, renormalised; radial velocity and parallax are
/// neglected — below 0.1″ over a century for every star of the shipped catalog except a handful
/// of nearby ones). One sin/cos pair per angle serves both the position and the tangent axes.
fn position_at(star: &Star, years: f64) -> Vector3<f64> {
    let (sa, ca) = star.ra_deg.to_radians().sin_cos();
    let (sd, cd) = star.dec_deg.to_radians().sin_cos();
    let u = Vector3::new(cd * ca, cd * sa, sd);
    if star.pm_ra_mas_per_yr == 0.0 && star.pm_dec_mas_per_yr == 0.0 {
        return u;
    }
    let east = Vector3::new(-sa, ca, 0.0);
    let north = Vector3::new(-sd * ca, -sd * sa, cd);
    let moved =
        u + (east * star.pm_ra_mas_per_yr + north * star.pm_dec_mas_per_yr) * (RAD_PER_MAS * years);
    moved.normalize()
}

/// A catalog ready for one run: unit vectors at the run's epoch, sorted by magnitude (brightest
/// first), in structure-of-arrays form for fast scanning.
#[derive(Debug, Clone)]
pub struct PreparedCatalog {
    /// The catalog the positions come from.
    pub catalog: Arc<Catalog>,
    /// x components of the unit vectors (mean equator and equinox of the run's epoch).
    pub x: Vec<f64>,
    /// y components.
    pub y: Vec<f64>,
    /// z components.
    pub z: Vec<f64>,
    /// Magnitudes, ascending.
    pub mag: Vec<f64>,
    /// Index of each entry in `catalog.stars`.
    pub star_index: Vec<u32>,
}

impl PreparedCatalog {
    /// Number of stars.
    pub fn len(&self) -> usize {
        self.mag.len()
    }

    /// Whether there are no stars.
    pub fn is_empty(&self) -> bool {
        self.mag.is_empty()
    }

    /// Number of leading entries with magnitude ≤ `mag_limit` (the entries a magnitude test
    /// accepts).
    pub fn count_brighter_than(&self, mag_limit: f64) -> usize {
        self.mag.partition_point(|&m| m <= mag_limit)
    }

    /// Unit vector of entry `k`.
    pub fn unit(&self, k: usize) -> Vector3<f64> {
        Vector3::new(self.x[k], self.y[k], self.z[k])
    }

    /// The catalog star of entry `k`.
    pub fn star(&self, k: usize) -> &Star {
        &self.catalog.stars[self.star_index[k] as usize]
    }
}
