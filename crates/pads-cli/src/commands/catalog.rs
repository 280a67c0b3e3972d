//! `pads catalog`: print a star catalog (the shipped Hipparcos extract, the 1974 list, or a user
//! CSV file) as CSV or JSON, optionally cut at a magnitude limit, to inspect or export it.
//!
//! The CSV output uses the column names of the CSV reader (`pads_core::catalog::csv`), so it can
//! be edited and loaded back as a user catalog; the magnitude column is named after the
//! catalog's system (`vmag`, `mag_s20`, `hpmag` or `mag`). Positions are as stored (the catalog's
//! own epoch and equinox, given in the JSON header), not precessed.

use crate::io::{CliError, read_user_catalog};
use pads_core::ScenarioError;
use pads_core::catalog::{Catalog, MagnitudeSystem, Star};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::PathBuf;

/// The shipped catalogs.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShippedCatalog {
    /// Hipparcos to V = 8.0, J2000/ICRS (catalog/hipparcos8.bin).
    Hipparcos,
    /// The 1974 report's star list (App. A.2), S-20 magnitudes, epoch ≈ 1966.
    Seed1974,
}

/// Output formats.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// CSV with a header line, readable back as a user catalog.
    Csv,
    /// JSON: the catalog's metadata and its stars.
    Json,
}

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Which shipped catalog to print.
    #[arg(long, value_enum, default_value = "hipparcos", conflicts_with = "csv")]
    pub name: ShippedCatalog,
    /// Print a user catalog (CSV file) instead of a shipped one.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Only stars with magnitude ≤ this (in the catalog's own magnitude system).
    #[arg(long, value_name = "MAG", allow_negative_numbers = true)]
    pub mag_limit: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value = "csv")]
    pub format: Format,
}

/// Allowed magnitude limits (the CSV reader's magnitude range).
const MAG_LIMIT_RANGE: (f64, f64) = (-30.0, 30.0);

/// The JSON document printed by `--format json`.
#[derive(Serialize)]
struct CatalogDocument<'a> {
    name: &'a str,
    description: &'a str,
    id_prefix: &'a str,
    magnitude_system: MagnitudeSystem,
    position_epoch_jd_tt: f64,
    equinox_jd_tt: f64,
    mag_limit: Option<f64>,
    star_count: usize,
    stars: Vec<&'a Star>,
}

/// Checks the magnitude limit: finite and within [`MAG_LIMIT_RANGE`].
fn check_mag_limit(mag_limit: Option<f64>) -> Result<Option<f64>, CliError> {
    match mag_limit {
        Some(m) if !(m.is_finite() && (MAG_LIMIT_RANGE.0..=MAG_LIMIT_RANGE.1).contains(&m)) => {
            Err(CliError::Input(
                ScenarioError::new(
                    "--mag-limit",
                    m.to_string(),
                    format!("{} ≤ x ≤ {} mag", MAG_LIMIT_RANGE.0, MAG_LIMIT_RANGE.1),
                    "out of range",
                )
                .into(),
            ))
        }
        m => Ok(m),
    }
}

/// Name of the CSV magnitude column for a magnitude system (as the CSV reader expects it).
fn mag_column(system: MagnitudeSystem) -> &'static str {
    match system {
        MagnitudeSystem::JohnsonV => "vmag",
        MagnitudeSystem::S20 => "mag_s20",
        MagnitudeSystem::HipparcosHp => "hpmag",
        MagnitudeSystem::Unspecified => "mag",
    }
}

/// A CSV field, quoted as RFC 4180 requires when it holds a comma, quote or line break.
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

fn optional<T: std::fmt::Display>(v: Option<T>) -> String {
    v.map(|x| x.to_string()).unwrap_or_default()
}

/// The catalog's stars as CSV (numbers in shortest round-trip form: nothing is lost).
pub fn to_csv(catalog: &Catalog, stars: &[&Star]) -> String {
    let mut out = format!(
        "id,name,ra_deg,dec_deg,{},bv,pm_ra_mas_per_yr,pm_dec_mas_per_yr,hd\n",
        mag_column(catalog.magnitude_system)
    );
    for s in stars {
        // Writing into a String cannot fail.
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{}",
            s.id,
            csv_field(s.name.as_deref().unwrap_or("")),
            s.ra_deg,
            s.dec_deg,
            s.mag,
            optional(s.bv),
            s.pm_ra_mas_per_yr,
            s.pm_dec_mas_per_yr,
            optional(s.hd),
        );
    }
    out
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    let mag_limit = check_mag_limit(args.mag_limit)?;
    let user = read_user_catalog(args.csv.as_deref())?;
    let catalog = match (user, args.name) {
        (Some(c), _) => c,
        (None, ShippedCatalog::Hipparcos) => Catalog::hipparcos(),
        (None, ShippedCatalog::Seed1974) => Catalog::seed1974(),
    };
    let stars: Vec<&Star> = catalog
        .stars
        .iter()
        .filter(|s| mag_limit.is_none_or(|m| s.mag <= m))
        .collect();
    let text = match args.format {
        Format::Csv => to_csv(&catalog, &stars),
        Format::Json => json_document(&CatalogDocument {
            name: &catalog.name,
            description: &catalog.description,
            id_prefix: &catalog.id_prefix,
            magnitude_system: catalog.magnitude_system,
            position_epoch_jd_tt: catalog.position_epoch_jd_tt,
            equinox_jd_tt: catalog.equinox_jd_tt,
            mag_limit,
            star_count: stars.len(),
            stars,
        })?,
    };
    crate::io::write_stdout(&text)
}

fn json_document(doc: &CatalogDocument<'_>) -> Result<String, CliError> {
    serde_json::to_string_pretty(doc)
        .map(|t| t + "\n")
        .map_err(|e| CliError::Io(format!("cannot serialise the catalog: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    // The CSV output reads back through the CSV reader to the same stars (numbers are printed
    // in shortest round-trip form, so equality is exact), magnitude system included.
    #[test]
    fn csv_output_round_trips_through_the_reader() {
        for catalog in [Catalog::seed1974(), Catalog::hipparcos()] {
            let stars: Vec<&Star> = catalog.stars.iter().collect();
            let back = Catalog::from_csv(&to_csv(&catalog, &stars), "back").unwrap();
            assert_eq!(back.magnitude_system, catalog.magnitude_system);
            assert_eq!(back.stars.len(), catalog.stars.len());
            for (a, b) in catalog.stars.iter().zip(&back.stars) {
                assert_eq!(a, b);
            }
        }
    }

    #[test]
    fn fields_with_commas_and_quotes_are_quoted() {
        assert_eq!(csv_field("Sirius"), "Sirius");
        assert_eq!(csv_field("a, b"), "\"a, b\"");
        assert_eq!(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
    }

    #[test]
    fn magnitude_limit_is_validated() {
        assert_eq!(check_mag_limit(Some(6.5)).unwrap(), Some(6.5));
        assert_eq!(check_mag_limit(None).unwrap(), None);
        for bad in [f64::NAN, f64::INFINITY, 31.0, -31.0] {
            match check_mag_limit(Some(bad)) {
                Err(CliError::Input(e)) => assert!(e.to_string().contains("--mag-limit")),
                other => panic!("{bad}: {other:?}"),
            }
        }
    }
}
