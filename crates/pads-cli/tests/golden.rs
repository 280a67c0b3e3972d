//! Golden outputs: every command's output on a fixed set of scenarios is byte-for-byte what it
//! was when the set was recorded.
//!
//! What is compared: standard output, standard error and the exit status of `pads` for each case
//! of [`cases`] — the analysis commands on each scenario of `tests/golden/scenarios/` (the
//! default, the report's cases, every tracker kind, passes, a user schedule, calibration, custom
//! budget, encoder noise, custom orbits, an invalid document and six random valid ones drawn once
//! from the field rules), plus the scenario-free commands. A refactor must leave every byte
//! unchanged; a change of results is a deliberate act: re-record with
//! `PADS_BLESS=1 cargo test -p pads-cli --test golden` and say why in the commit.
//!
//! `tests/golden/manifest.json` holds the SHA-256 digest and length of each output (the
//! covariance histories run to 0.5 MB each: 17 MB of text, 4 MB compressed, are not worth
//! keeping in the repository); outputs up to [`KEEP_TEXT_BYTES`] are also kept as text under
//! `tests/golden/out/`, so a failing small case shows its first differing line. Every actual
//! output of a failing run is written to `target/golden-actual/` for a full diff against a
//! recording made at an earlier commit.

use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Outputs up to this size are kept as text beside their digest.
const KEEP_TEXT_BYTES: usize = 24 * 1024;

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

/// One recorded invocation: a name and the arguments (`{S}` = the scenario file).
struct Case {
    name: String,
    args: Vec<String>,
}

/// The commands run on every scenario file; `{S}` is replaced by its path.
const PER_SCENARIO: &[(&str, &[&str])] = &[
    ("validate", &["validate", "--scenario", "{S}"]),
    ("availability", &["availability", "--scenario", "{S}"]),
    ("covariance", &["covariance", "--scenario", "{S}"]),
    ("budget", &["budget", "--scenario", "{S}"]),
    ("budget-md", &["budget", "--scenario", "{S}", "--markdown"]),
    ("compare", &["compare", "--scenario", "{S}"]),
    ("calibration", &["calibration", "--scenario", "{S}"]),
    ("sweep", &["sweep", "--scenario", "{S}", "--days", "3"]),
    ("chart-sky", &["chart", "sky", "--scenario", "{S}"]),
    (
        "chart-attitude",
        &["chart", "attitude", "--scenario", "{S}"],
    ),
];

/// Monte-Carlo on the scenarios whose runs are short enough for a debug build.
const MONTECARLO: &[&str] = &[
    "01-default",
    "02-report-b2-case1",
    "04-two-axis-brightest",
    "06-fixed-heads",
    "10-calibration",
];

/// Commands that take no scenario file (or a fixed one).
const FIXED: &[(&str, &[&str])] = &[
    ("scenario-default", &["scenario", "--default"]),
    ("rules", &["rules"]),
    ("rules-md", &["rules", "--markdown"]),
    ("table31", &["table31"]),
    ("seed-report", &["seed-report"]),
    ("trade", &["trade"]),
    (
        "trade-csv",
        &[
            "trade",
            "--boresights",
            "S,45S,-70",
            "--gimbals",
            "30,60",
            "--mags",
            "3.5",
            "--seasons",
            "spring,100",
            "--format",
            "csv",
        ],
    ),
    (
        "mount-map-leo",
        &[
            "mount-map",
            "--scenario",
            "scenarios/08-leo-dated-moon.json",
            "--resolution-deg",
            "15",
            "--dates",
            "2",
        ],
    ),
    (
        "mount-map-csv",
        &["mount-map", "--resolution-deg", "20", "--format", "csv"],
    ),
    (
        "place-heads",
        &[
            "place-heads",
            "--scenario",
            "scenarios/06-fixed-heads.json",
            "--heads",
            "3",
            "--fixed",
            "0,-1,-1",
            "--min-separation-deg",
            "30",
            "--exclude",
            "0,0,-1,20",
            "--resolution-deg",
            "20",
        ],
    ),
    ("encoder-default", &["encoder", "--compact"]),
    ("encoder-rules", &["encoder", "--rules"]),
    (
        "catalog-seed1974",
        &["catalog", "--name", "seed1974", "--format", "json"],
    ),
    (
        "catalog-hipparcos-bright",
        &[
            "catalog",
            "--name",
            "hipparcos",
            "--mag-limit",
            "2",
            "--format",
            "csv",
        ],
    ),
];

fn cases() -> Vec<Case> {
    let mut scenarios: Vec<PathBuf> = std::fs::read_dir(golden_dir().join("scenarios"))
        .expect("tests/golden/scenarios")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    scenarios.sort();
    let mut out = Vec::new();
    for path in &scenarios {
        let stem = path.file_stem().unwrap().to_string_lossy().to_string();
        // Relative to the golden directory (the working directory of every run), so that no
        // output can depend on where the repository is checked out.
        let file = format!("scenarios/{}", path.file_name().unwrap().to_string_lossy());
        let subst = |args: &[&str]| -> Vec<String> {
            args.iter()
                .map(|a| {
                    if *a == "{S}" {
                        file.clone()
                    } else {
                        a.to_string()
                    }
                })
                .collect()
        };
        for (cmd, args) in PER_SCENARIO {
            out.push(Case {
                name: format!("{stem}.{cmd}"),
                args: subst(args),
            });
        }
        if MONTECARLO.contains(&stem.as_str()) {
            out.push(Case {
                name: format!("{stem}.montecarlo"),
                args: subst(&[
                    "montecarlo",
                    "--scenario",
                    "{S}",
                    "--runs",
                    "12",
                    "--seed",
                    "7",
                ]),
            });
        }
    }
    for (name, args) in FIXED {
        out.push(Case {
            name: name.to_string(),
            args: args.iter().map(|a| a.to_string()).collect(),
        });
    }
    out
}

/// The recorded form of one run: exit status and the two streams.
fn record(case: &Case) -> Vec<u8> {
    let out = Command::new(env!("CARGO_BIN_EXE_pads"))
        .args(&case.args)
        .current_dir(golden_dir())
        .stdin(std::process::Stdio::null())
        .output()
        .expect("pads runs");
    let mut bytes = format!("exit {}\n--- stdout\n", out.status.code().unwrap_or(-1)).into_bytes();
    bytes.extend_from_slice(&out.stdout);
    bytes.extend_from_slice(b"\n--- stderr\n");
    bytes.extend_from_slice(&out.stderr);
    bytes
}

fn digest(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// Runs every case on two threads (the machines that run this have two cores).
fn run_all(cases: &[Case]) -> Vec<Vec<u8>> {
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results = std::sync::Mutex::new(vec![Vec::new(); cases.len()]);
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    if i >= cases.len() {
                        break;
                    }
                    let r = record(&cases[i]);
                    results.lock().unwrap()[i] = r;
                }
            });
        }
    });
    results.into_inner().unwrap()
}

fn first_difference(expected: &str, actual: &str) -> String {
    for (n, (e, a)) in expected.lines().zip(actual.lines()).enumerate() {
        if e != a {
            return format!("line {}:\n  recorded: {e}\n  now:      {a}", n + 1);
        }
    }
    format!(
        "one is a prefix of the other ({} vs {} lines)",
        expected.lines().count(),
        actual.lines().count()
    )
}

#[test]
fn every_output_is_unchanged() {
    let cases = cases();
    let outputs = run_all(&cases);
    let dir = golden_dir();
    let manifest_path = dir.join("manifest.json");
    let text_dir = dir.join("out");
    if std::env::var_os("PADS_BLESS").is_some() {
        let mut manifest = BTreeMap::new();
        std::fs::remove_dir_all(&text_dir).ok();
        std::fs::create_dir_all(&text_dir).unwrap();
        for (case, bytes) in cases.iter().zip(&outputs) {
            manifest.insert(
                case.name.clone(),
                serde_json::json!({"sha256": digest(bytes), "bytes": bytes.len()}),
            );
            if bytes.len() <= KEEP_TEXT_BYTES {
                std::fs::write(text_dir.join(format!("{}.txt", case.name)), bytes).unwrap();
            }
        }
        let text = serde_json::to_string_pretty(&manifest).unwrap() + "\n";
        std::fs::write(&manifest_path, text).unwrap();
        eprintln!("recorded {} golden outputs", cases.len());
        return;
    }
    let manifest: BTreeMap<String, serde_json::Value> = serde_json::from_str(
        &std::fs::read_to_string(&manifest_path).expect("tests/golden/manifest.json"),
    )
    .expect("manifest JSON");
    let names: Vec<&String> = cases.iter().map(|c| &c.name).collect();
    assert_eq!(
        manifest.keys().collect::<Vec<_>>(),
        {
            let mut n = names.clone();
            n.sort();
            n
        },
        "the recorded cases and the cases of this test differ: re-record (PADS_BLESS=1)"
    );
    let actual_dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/golden-actual");
    let mut failures = Vec::new();
    for (case, bytes) in cases.iter().zip(&outputs) {
        let want = &manifest[&case.name];
        if want["sha256"] == digest(bytes) {
            continue;
        }
        std::fs::create_dir_all(&actual_dir).unwrap();
        std::fs::write(actual_dir.join(format!("{}.txt", case.name)), bytes).unwrap();
        let detail = match std::fs::read_to_string(text_dir.join(format!("{}.txt", case.name))) {
            Ok(expected) => first_difference(&expected, &String::from_utf8_lossy(bytes)),
            Err(_) => format!(
                "{} bytes recorded, {} now (digest only; output in target/golden-actual/)",
                want["bytes"],
                bytes.len()
            ),
        };
        failures.push(format!(
            "{} (pads {}): {detail}",
            case.name,
            case.args.join(" ")
        ));
    }
    assert!(
        failures.is_empty(),
        "{} of {} golden outputs changed:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}
