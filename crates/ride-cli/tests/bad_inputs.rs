//! The data-driven bad-input suite (issue 14): every directory under `tests/bad_inputs/` is one
//! case.
//!
//! - `args`: the command line, one argument per line; `{fixtures}` is the repository's
//!   `fixtures/` folder.
//! - `expect`: the exit code on the first line, then substrings the error must contain.
//! - `in/`: input files, copied into an empty working directory where the command runs.
//! - `modes` (`FILE OCTAL` per line) and `links` (`LINK TARGET` per line): set up after the copy.
//!
//! Each case must exit with its code, without a panic, with every substring on stderr, and must
//! leave the working directory exactly as it found it: no output created, none changed.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Every entry under `dir` (not following symlinks): relative path → contents (files), the link
/// target (symlinks) or nothing (folders), with the permission bits.
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, (Option<Vec<u8>>, u32)> {
    fn walk(base: &Path, dir: &Path, out: &mut BTreeMap<PathBuf, (Option<Vec<u8>>, u32)>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            let m = std::fs::symlink_metadata(&p).unwrap();
            let rel = p.strip_prefix(base).unwrap().to_path_buf();
            let mode = mode_of(&m);
            if m.file_type().is_symlink() {
                let t = std::fs::read_link(&p).unwrap();
                out.insert(rel, (Some(t.to_string_lossy().as_bytes().to_vec()), mode));
            } else if m.is_dir() {
                out.insert(rel, (None, mode));
                walk(base, &p, out);
            } else {
                out.insert(rel, (Some(std::fs::read(&p).unwrap()), mode));
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

#[cfg(unix)]
fn mode_of(m: &std::fs::Metadata) -> u32 {
    std::os::unix::fs::PermissionsExt::mode(&m.permissions()) & 0o7777
}

#[cfg(not(unix))]
fn mode_of(_: &std::fs::Metadata) -> u32 {
    0
}

fn copy_dir(from: &Path, to: &Path) {
    for e in std::fs::read_dir(from).unwrap() {
        let p = e.unwrap().path();
        let dest = to.join(p.file_name().unwrap());
        if p.is_dir() {
            std::fs::create_dir_all(&dest).unwrap();
            copy_dir(&p, &dest);
        } else {
            std::fs::copy(&p, &dest).unwrap();
        }
    }
}

fn lines(p: &Path) -> Vec<String> {
    std::fs::read_to_string(p).map(|t| t.lines().map(str::to_string).collect()).unwrap_or_default()
}

/// Runs one case; the problems found, if any.
fn run_case(case: &Path) -> Vec<String> {
    let name = case.file_name().unwrap().to_string_lossy().into_owned();
    let work = tempfile::tempdir().unwrap();
    if case.join("in").is_dir() {
        copy_dir(&case.join("in"), work.path());
    }
    #[cfg(unix)]
    for l in lines(&case.join("modes")) {
        use std::os::unix::fs::PermissionsExt;
        let (f, m) = l.split_once(' ').unwrap();
        let mode = u32::from_str_radix(m, 8).unwrap();
        std::fs::set_permissions(work.path().join(f), std::fs::Permissions::from_mode(mode))
            .unwrap();
    }
    #[cfg(unix)]
    for l in lines(&case.join("links")) {
        let (link, target) = l.split_once(' ').unwrap();
        std::os::unix::fs::symlink(target, work.path().join(link)).unwrap();
    }
    let fixtures = root().join("fixtures").canonicalize().unwrap();
    let args: Vec<String> = lines(&case.join("args"))
        .iter()
        .map(|a| a.replace("{fixtures}", fixtures.to_str().unwrap()))
        .collect();
    let expect = lines(&case.join("expect"));
    let code: i32 = expect[0].parse().unwrap();
    let before = snapshot(work.path());
    let o = Command::new(env!("CARGO_BIN_EXE_ride"))
        .current_dir(work.path())
        .env_remove("RIDE_MAX_WORK")
        .args(&args)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    let mut bad = Vec::new();
    if o.status.code() != Some(code) {
        bad.push(format!("{name}: exit {:?}, expected {code}: {err}", o.status.code()));
    }
    if err.contains("panicked") || err.contains("internal error") {
        bad.push(format!("{name}: panic: {err}"));
    }
    if code != 0 && err.trim().is_empty() {
        bad.push(format!("{name}: no message"));
    }
    for needle in &expect[1..] {
        if !err.contains(needle.as_str()) {
            bad.push(format!("{name}: `{needle}` not in: {}", err.trim_end()));
        }
    }
    if snapshot(work.path()) != before {
        bad.push(format!("{name}: the working directory changed"));
    }
    bad
}

#[test]
fn every_bad_input_case_fails_cleanly_and_writes_nothing() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad_inputs");
    let mut cases: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_dir())
        .collect();
    cases.sort();
    assert!(cases.len() >= 80, "only {} cases", cases.len());
    // four at a time: each case is a process of its own
    let bad: Vec<String> = std::thread::scope(|s| {
        let handles: Vec<_> = cases
            .chunks(cases.len().div_ceil(4))
            .map(|chunk| {
                s.spawn(move || chunk.iter().flat_map(|c| run_case(c)).collect::<Vec<_>>())
            })
            .collect();
        handles.into_iter().flat_map(|h| h.join().unwrap()).collect()
    });
    assert!(bad.is_empty(), "{} problems:\n{}", bad.len(), bad.join("\n"));
}
