//! The README's library example runs on the build that `cargo test --workspace` made
//! (`cargo run -p example-seat-damping`, README "The library can be used directly"). Cargo
//! resolves features per selection of packages, so this holds only while the example's manifest
//! switches on every feature that the workspace's tests add to a crate the example uses. This test
//! fails, naming the crate and the features, when a new dev-dependency changes that.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;
use std::process::Command;

/// Each package (`name vX.Y.Z`) of the resolved graph with its enabled features, from
/// `cargo tree` with the selection `args`.
fn features(args: &[&str]) -> BTreeMap<String, BTreeSet<String>> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let out = Command::new(env!("CARGO"))
        .current_dir(root)
        .args(["tree", "--locked", "--prefix", "none", "--no-dedupe", "--format", "{p}|{f}"])
        .args(args)
        .output()
        .expect("cargo tree runs");
    assert!(out.status.success(), "cargo tree failed: {}", String::from_utf8_lossy(&out.stderr));
    let mut map: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for line in String::from_utf8(out.stdout).unwrap().lines() {
        let Some((package, list)) = line.split_once('|') else { continue };
        // `name vX.Y.Z (/path)` for workspace members, `(*)` for a repeat: keep name and version
        let package = package.split(" (").next().unwrap().trim().to_string();
        let entry = map.entry(package).or_default();
        entry.extend(list.split(',').filter(|f| !f.is_empty()).map(str::to_string));
    }
    map
}

#[test]
fn the_example_builds_with_the_test_builds_features() {
    let workspace = features(&["--workspace", "-e", "normal,build,dev"]);
    let example = features(&["-p", "example-seat-damping", "-e", "normal,build"]);
    assert!(example.len() > 50, "the example's graph is read: {} packages", example.len());
    let differ: Vec<String> = example
        .iter()
        .filter_map(|(package, own)| {
            let all = workspace.get(package)?;
            (all != own).then(|| {
                let extra: Vec<_> = all.difference(own).collect();
                let fewer: Vec<_> = own.difference(all).collect();
                format!("{package}: the workspace adds {extra:?}, the example adds {fewer:?}")
            })
        })
        .collect();
    assert!(
        differ.is_empty(),
        "examples/seat-damping/Cargo.toml must switch on these features too, or \
         `cargo run -p example-seat-damping` compiles their crates again:\n{}",
        differ.join("\n")
    );
}
