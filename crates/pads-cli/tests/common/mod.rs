//! Helpers shared by the CLI tests: run the `pads` binary, parse its JSON output.
#![allow(dead_code)] // each test file uses what it needs

use serde_json::Value;
use std::io::Write;
use std::process::{Command, Output, Stdio};

/// Runs `pads ARGS` with `stdin` on standard input.
pub fn pads(args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_pads"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("pads runs");
    // A command that rejects its arguments may exit before reading: a closed pipe is fine.
    if let Err(e) = child
        .stdin
        .take()
        .expect("stdin")
        .write_all(stdin.as_bytes())
    {
        assert_eq!(e.kind(), std::io::ErrorKind::BrokenPipe, "{e}");
    }
    child.wait_with_output().expect("pads finishes")
}

/// Standard output as JSON, after checking the command succeeded.
pub fn json(out: &Output) -> Value {
    assert!(
        out.status.success(),
        "exit {:?}: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}
