//! The README's commands share one build: `cargo test --workspace` reuses what
//! `cargo xtask reproduce-figures` built for `ride-cli`, and `cargo run -p example-seat-damping`
//! reuses both (docs/performance.md, "Set-up"). Cargo resolves features per selection of
//! packages, so this holds only while those two manifests switch on every feature that the
//! workspace's tests add to a crate they use. These tests fail, naming the crate and the
//! features, when a new dependency changes that.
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

/// The packages whose features differ between the whole workspace's test build and `package`'s
/// own build, with the features by which they differ.
fn differences(package: &str) -> Vec<String> {
    let workspace = features(&["--workspace", "-e", "normal,build,dev"]);
    let own = features(&["-p", package, "-e", "normal,build"]);
    assert!(own.len() > 50, "{package}'s graph is read: {} packages", own.len());
    own.iter()
        .filter_map(|(package, own)| {
            let all = workspace.get(package)?;
            (all != own).then(|| {
                let extra: Vec<_> = all.difference(own).collect();
                let fewer: Vec<_> = own.difference(all).collect();
                format!("{package}: the workspace adds {extra:?}, the own build {fewer:?}")
            })
        })
        .collect()
}

#[test]
fn the_example_builds_with_the_test_builds_features() {
    let differ = differences("example-seat-damping");
    assert!(
        differ.is_empty(),
        "examples/seat-damping/Cargo.toml must switch on these features too, or \
         `cargo run -p example-seat-damping` compiles their crates again:\n{}",
        differ.join("\n")
    );
}

#[test]
fn the_figures_build_is_the_test_builds() {
    let differ = differences("ride-cli");
    assert!(
        differ.is_empty(),
        "crates/ride-cli/Cargo.toml must switch on these features too, or `cargo test` \
         compiles their crates again after `cargo xtask reproduce-figures`:\n{}",
        differ.join("\n")
    );
}
