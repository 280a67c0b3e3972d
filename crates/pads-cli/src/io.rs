//! Reading scenarios and catalogs, writing results, and reporting errors.

use pads_core::catalog::Catalog;
use pads_core::catalog::CatalogName;
use pads_core::error::PadsError;
use pads_core::scenario::{ResolvedScenario, Scenario};
use serde::Serialize;
use std::io::Read;
use std::path::Path;
use std::process::ExitCode;
use std::sync::Arc;

/// A failed command: bad input (exit 2, JSON errors on stderr) or an internal/IO failure (1).
#[derive(Debug)]
pub enum CliError {
    /// The user's input is invalid.
    Input(PadsError),
    /// A file could not be read or written, or another failure outside the analysis.
    Io(String),
}

impl CliError {
    /// Prints the error on standard error and returns the exit code.
    pub fn report(&self) -> ExitCode {
        match self {
            CliError::Input(e) => {
                let doc = serde_json::json!({ "error": e, "message": e.to_string() });
                eprintln!("{}", serde_json::to_string_pretty(&doc).unwrap_or_default());
                ExitCode::from(2)
            }
            CliError::Io(msg) => {
                eprintln!("pads: {msg}");
                ExitCode::from(1)
            }
        }
    }
}

impl From<PadsError> for CliError {
    fn from(e: PadsError) -> Self {
        CliError::Input(e)
    }
}

/// Reads text from a file, or standard input for `None` / `-`.
pub fn read_text(path: Option<&Path>) -> Result<String, CliError> {
    match path {
        Some(p) if p.as_os_str() != "-" => std::fs::read_to_string(p)
            .map_err(|e| CliError::Io(format!("cannot read {}: {e}", p.display()))),
        _ => {
            let mut s = String::new();
            std::io::stdin()
                .read_to_string(&mut s)
                .map_err(|e| CliError::Io(format!("cannot read standard input: {e}")))?;
            Ok(s)
        }
    }
}

/// Reads and parses a scenario document (empty input = the default scenario).
pub fn read_scenario(path: Option<&Path>) -> Result<Scenario, CliError> {
    let text = read_text(path)?;
    if text.trim().is_empty() {
        return Ok(Scenario::default());
    }
    Scenario::from_json(&text).map_err(|e| CliError::Input(e.into()))
}

/// Reads, parses and resolves a scenario.
pub fn read_resolved(path: Option<&Path>) -> Result<ResolvedScenario, CliError> {
    read_scenario(path)?
        .resolve()
        .map_err(|e| CliError::Input(e.into()))
}

/// Reads a user catalog CSV, if a path is given.
pub fn read_user_catalog(path: Option<&Path>) -> Result<Option<Arc<Catalog>>, CliError> {
    match path {
        None => Ok(None),
        Some(p) => {
            let text = read_text(Some(p))?;
            let name = p
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "user".into());
            Catalog::from_csv(&text, &name)
                .map(Some)
                .map_err(|e| CliError::Input(e.into()))
        }
    }
}

/// The catalog a scenario names.
pub fn catalog_for(
    name: CatalogName,
    user: Option<&Arc<Catalog>>,
) -> Result<Arc<Catalog>, CliError> {
    Catalog::by_name(name, user).map_err(CliError::Input)
}

/// Prints a value as pretty JSON on standard output.
pub fn print_json<T: Serialize>(value: &T) -> Result<(), CliError> {
    let text = serde_json::to_string_pretty(value)
        .map_err(|e| CliError::Io(format!("cannot serialise the result: {e}")))?;
    write_stdout(&format!("{text}\n"))
}

/// Writes to standard output; a closed pipe (`pads rules | head`) ends the output quietly.
pub fn write_stdout(text: &str) -> Result<(), CliError> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(CliError::Io(format!("cannot write standard output: {e}"))),
    }
}

/// Output formats of tabular commands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum OutputFormat {
    /// Pretty JSON.
    Json,
    /// Comma-separated values with a header line.
    Csv,
    /// A Markdown table.
    Markdown,
}

fn csv_cell(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// Prints rows as CSV or a Markdown table.
pub fn write_csv(
    format: OutputFormat,
    header: &[&str],
    rows: impl Iterator<Item = Vec<String>>,
) -> Result<(), CliError> {
    let mut out = String::new();
    match format {
        OutputFormat::Markdown => {
            out.push_str(&format!("| {} |\n", header.join(" | ")));
            out.push_str(&format!("|{}\n", "---|".repeat(header.len())));
            for r in rows {
                out.push_str(&format!("| {} |\n", r.join(" | ")));
            }
        }
        _ => {
            out.push_str(&header.join(","));
            out.push('\n');
            for r in rows {
                let cells: Vec<String> = r.iter().map(|c| csv_cell(c)).collect();
                out.push_str(&cells.join(","));
                out.push('\n');
            }
        }
    }
    write_stdout(&out)
}
