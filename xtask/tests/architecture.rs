//! The invariants of `docs/architecture.md`, checked on the workspace's manifests and sources:
//! each test fails if the invariant it names is broken.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The library crates, lowest layer first, as `docs/architecture.md` lists them.
const LAYERS: [&str; 6] =
    ["ride-solver", "ride-model", "ride-psycho", "ride-road", "ride", "ride-paper"];

/// The `[dependencies]` section of a crate's manifest (not its dev-dependencies).
fn dependencies(krate: &str) -> Vec<String> {
    let text =
        std::fs::read_to_string(root().join("crates").join(krate).join("Cargo.toml")).unwrap();
    let mut deps = vec![];
    let mut on = false;
    for line in text.lines() {
        let l = line.trim();
        if l.starts_with('[') {
            on = l == "[dependencies]";
        } else if on && !l.is_empty() && !l.starts_with('#') {
            deps.push(l.split(['.', '=', ' ']).next().unwrap_or("").to_string());
        }
    }
    deps
}

/// The Rust sources under `dir`, without their `#[cfg(test)]` modules, and with comments dropped.
fn sources(dir: &Path) -> Vec<(PathBuf, String)> {
    let mut out = vec![];
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                let text = std::fs::read_to_string(&p).unwrap();
                let code = text.split("#[cfg(test)]").next().unwrap_or("");
                let code: String = code
                    .lines()
                    .filter(|l| !l.trim_start().starts_with("//"))
                    .collect::<Vec<_>>()
                    .join("\n");
                out.push((p, code));
            }
        }
    }
    out
}

#[test]
fn each_crate_depends_only_on_lower_layers() {
    for (k, krate) in LAYERS.iter().enumerate() {
        for dep in dependencies(krate) {
            if let Some(j) = LAYERS.iter().position(|l| *l == dep) {
                assert!(j < k, "{krate} depends on {dep}, which is not below it");
            }
        }
    }
    // perception and road inputs know nothing of vehicles
    for krate in ["ride-psycho", "ride-road"] {
        let deps = dependencies(krate);
        assert!(!deps.iter().any(|d| d == "ride-model" || d == "ride"), "{krate}: {deps:?}");
    }
}

#[test]
fn only_ride_solver_names_faer() {
    for krate in LAYERS.iter().chain(&["ride-cli"]).filter(|k| **k != "ride-solver") {
        assert!(!dependencies(krate).iter().any(|d| d == "faer"), "{krate} depends on faer");
        for (p, code) in sources(&root().join("crates").join(krate).join("src")) {
            assert!(!code.contains("faer::"), "{} names faer", p.display());
        }
    }
}

#[test]
fn the_library_crates_never_write_a_file() {
    for krate in LAYERS {
        for (p, code) in sources(&root().join("crates").join(krate).join("src")) {
            for w in ["fs::write", "File::create", "OpenOptions", "create_dir", "persist("] {
                assert!(!code.contains(w), "{} writes files ({w})", p.display());
            }
        }
    }
}

#[test]
fn only_the_cli_speaks_of_flags() {
    // a library message names keys (`f_min`), never flags (`--f-min`)
    for krate in LAYERS {
        for (p, code) in sources(&root().join("crates").join(krate).join("src")) {
            for lit in code.split('"').skip(1).step_by(2) {
                let flag = lit.match_indices("--").any(|(i, _)| {
                    lit[i + 2..].chars().next().is_some_and(|c| c.is_ascii_lowercase())
                });
                assert!(!flag, "{}: message names a flag: \"{lit}\"", p.display());
            }
        }
    }
}

#[test]
fn the_input_pattern_signs_have_one_owner() {
    // the pitch and roll sign patterns are written in ride_road::pattern and nowhere else
    for krate in LAYERS.iter().chain(&["ride-cli"]) {
        for (p, code) in sources(&root().join("crates").join(krate).join("src")) {
            if p.ends_with("ride-road/src/pattern.rs") {
                continue;
            }
            let flat: String = code.split_whitespace().collect();
            for pattern in ["[-1.0,1.0,1.0,-1.0]", "[1.0,1.0,-1.0,-1.0]"] {
                assert!(!flat.contains(pattern), "{} writes the pattern {pattern}", p.display());
            }
        }
    }
}

#[test]
fn xtask_does_no_numerics() {
    // it has no dependencies at all: it drives `ride figures`, it computes nothing
    let text = std::fs::read_to_string(root().join("xtask/Cargo.toml")).unwrap();
    let deps = text.split("[dependencies]").nth(1).unwrap_or("");
    let deps = deps.split('[').next().unwrap_or("");
    assert!(deps.lines().all(|l| l.trim().is_empty() || l.trim().starts_with('#')), "{deps}");
}

#[test]
fn no_file_of_the_cli_is_over_300_lines() {
    for (p, _) in sources(&root().join("crates/ride-cli/src")) {
        let n = std::fs::read_to_string(&p).unwrap().lines().count();
        assert!(n <= 300, "{} has {n} lines", p.display());
    }
}
