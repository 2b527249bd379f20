//! The invariants of `docs/architecture.md`, checked on the workspace's manifests and sources:
//! each test fails if the invariant it names is broken.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The library crates, lowest layer first, as `docs/architecture.md` lists them.
const LAYERS: [&str; 11] = [
    "ride-solver",
    "ride-model",
    "ride-psycho",
    "ride-road",
    "ride-core",
    "ride-spectral",
    "ride-time",
    "ride-optimize",
    "ride-study",
    "ride",
    "ride-paper",
];

/// The normal dependencies (not dev- or build-) of every workspace package, as `cargo metadata`
/// resolves them, by package name: what cargo builds, not a reading of the manifests' lines.
fn metadata() -> &'static std::collections::HashMap<String, Vec<String>> {
    static DEPS: std::sync::OnceLock<std::collections::HashMap<String, Vec<String>>> =
        std::sync::OnceLock::new();
    DEPS.get_or_init(|| {
        let out = std::process::Command::new(env!("CARGO"))
            .args(["metadata", "--format-version", "1", "--no-deps", "--offline"])
            .current_dir(root())
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let mut deps = std::collections::HashMap::new();
        for p in json["packages"].as_array().unwrap() {
            let normal = p["dependencies"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|d| d["kind"].is_null())
                .map(|d| d["name"].as_str().unwrap().to_string())
                .collect();
            deps.insert(p["name"].as_str().unwrap().to_string(), normal);
        }
        deps
    })
}

/// The normal dependencies of a workspace crate (not its dev-dependencies).
fn dependencies(krate: &str) -> Vec<String> {
    metadata().get(krate).unwrap_or_else(|| panic!("{krate} is not in the workspace")).clone()
}

/// Every file under `dir` whose name ends in `.{ext}`.
fn files(dir: &Path, ext: &str) -> Vec<PathBuf> {
    let mut out = vec![];
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == ext) {
                out.push(p);
            }
        }
    }
    out
}

/// The Rust sources under `dir`, without their `#[cfg(test)]` modules, and with comments dropped.
fn sources(dir: &Path) -> Vec<(PathBuf, String)> {
    files(dir, "rs")
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            let code = text.split("#[cfg(test)]").next().unwrap_or("");
            let code: String = code
                .lines()
                .filter(|l| !l.trim_start().starts_with("//"))
                .collect::<Vec<_>>()
                .join("\n");
            (p, code)
        })
        .collect()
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
        let vehicles = ["ride-model", "ride-core", "ride"];
        assert!(!deps.iter().any(|d| vehicles.contains(&d.as_str())), "{krate}: {deps:?}");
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

/// The sources of every crate that is not the model crate: the library layers above it, the
/// CLI and the Python face.
fn above_the_model() -> Vec<(PathBuf, String)> {
    LAYERS
        .iter()
        .filter(|k| **k != "ride-model")
        .chain(&["ride-cli", "ride-py"])
        .flat_map(|k| sources(&root().join("crates").join(k).join("src")))
        .collect()
}

#[test]
fn only_vehicle_computes_a_wheelbase() {
    // the model's own geometry (`Geometry::wheelbase`, `track`) is read above the model crate
    // only through `ride::vehicle::Vehicle`: nobody else adds l1 + l2 or b1 + b2
    for (p, code) in above_the_model() {
        for field in
            ["cg_to_front_axle", "cg_to_rear_axle", "cg_to_left_wheels", "cg_to_right_wheels"]
        {
            assert!(!code.contains(field), "{} reads geometry.{field}", p.display());
        }
        if !p.ends_with("ride-core/src/vehicle/mod.rs") {
            assert!(!code.contains("geometry.wheelbase()"), "{} computes a wheelbase", p.display());
            assert!(!code.contains("geometry.track()"), "{} computes a track", p.display());
        }
    }
}

#[test]
fn the_wheel_order_and_rear_rule_have_one_owner() {
    // which road input is a rear wheel, and which track a wheel runs in, is `ride_road::Wheel`'s
    // to say: no index arithmetic on wheel numbers elsewhere
    for (p, code) in above_the_model() {
        let flat: String = code.split_whitespace().collect();
        for rule in ["w==1||w==2", "t[0]+t[1]*", "t[3]+t[2]*", "profile.at(true,xr)"] {
            assert!(!flat.contains(rule), "{} spells the wheel rule `{rule}`", p.display());
        }
    }
}

#[test]
fn no_cli_module_matches_on_error_text() {
    // the CLI maps a library error to a flag by its typed key, in `errors.rs` alone; nothing in
    // the CLI reads an error's message to decide what it means
    for (p, code) in sources(&root().join("crates/ride-cli/src")) {
        let flat: String = code.split_whitespace().collect();
        for text_match in ["Error::Settings", "refm)ifm."] {
            assert!(
                !flat.contains(text_match),
                "{} inspects error text ({text_match})",
                p.display()
            );
        }
        if !p.ends_with("ride-cli/src/errors.rs") {
            // constructing the sink's stop signal is the one library error a command names
            let named = flat.matches("ride::Error::").count();
            let allowed = flat.matches("ride::Error::Interrupted").count();
            assert_eq!(
                named,
                allowed,
                "{} matches on library errors outside errors.rs",
                p.display()
            );
        }
    }
}

#[test]
fn no_code_reads_an_error_text() {
    // what an error means is its type or its typed fields (a key path, a variant), never a
    // search of its message: in every crate, the faces' and the libraries' alike
    for dir in std::fs::read_dir(root().join("crates")).unwrap() {
        let src = dir.unwrap().path().join("src");
        if !src.is_dir() {
            continue;
        }
        for (p, code) in sources(&src).into_iter().filter(|(p, _)| !p.ends_with("tests.rs")) {
            let flat: String = code.split_whitespace().collect();
            for text_match in [
                "to_string().contains(",
                "to_string().starts_with(",
                "message.contains(",
                "message.starts_with(",
                "\"unknownfield",
            ] {
                assert!(
                    !flat.contains(text_match),
                    "{} inspects error text ({text_match})",
                    p.display()
                );
            }
        }
    }
}

/// Whether a string literal of a face builds another face's syntax: a `KEY=LO:HI` range or a
/// `--flag` from a format argument.
fn builds_face_syntax(lit: &str) -> bool {
    let range = lit.match_indices("}:{").any(|(i, _)| lit[..i].contains("={"));
    range || lit.contains("--{")
}

#[test]
fn the_faces_build_specs_not_each_others_text() {
    // the CLI's flags, Python's keywords and the server's JSON each build a ride::spec value;
    // none formats a command line or a `KEY=LO:HI` string for another face to parse
    assert!(builds_face_syntax("{k}={lo}:{hi}") && builds_face_syntax("--{}"));
    assert!(!builds_face_syntax("{k}={}") && !builds_face_syntax("{a}:{b}"));
    let rust = ["crates/ride-cli/src", "crates/ride-py/src"].map(|d| sources(&root().join(d)));
    for (p, code) in rust.into_iter().flatten() {
        for lit in code.split('"').skip(1).step_by(2) {
            assert!(!builds_face_syntax(lit), "{}: \"{lit}\"", p.display());
        }
    }
    for p in files(&root().join("crates/ride-py/python"), "py") {
        let text = std::fs::read_to_string(&p).unwrap();
        for lit in text.split('"').skip(1).step_by(2) {
            assert!(!builds_face_syntax(lit), "{}: \"{lit}\"", p.display());
        }
    }
}

#[test]
fn each_library_crate_has_one_integration_test_binary() {
    // tests/it/main.rs and its modules (as matklad and nalgebra do): one link per crate, and the
    // tests sit beside the code they test
    for krate in LAYERS {
        let tests = root().join("crates").join(krate).join("tests");
        let Ok(entries) = std::fs::read_dir(&tests) else { continue };
        for e in entries {
            let p = e.unwrap().path();
            let stray = p.extension().is_some_and(|x| x == "rs");
            assert!(!stray, "{} is a test binary of its own: move it to tests/it/", p.display());
        }
        assert!(tests.join("it/main.rs").is_file(), "{krate} has tests but no tests/it/main.rs");
    }
}

#[test]
fn no_library_file_is_over_600_lines() {
    // one job per module
    for krate in LAYERS {
        for (p, code) in sources(&root().join("crates").join(krate).join("src")) {
            let n = code.lines().count();
            assert!(n <= 600, "{} has {n} lines outside its tests", p.display());
        }
    }
}

/// The line without its string and character literals, so that their braces are not counted.
fn without_literals(line: &str) -> String {
    let mut out = String::new();
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' => {
                while let Some(d) = chars.next() {
                    match d {
                        '\\' => {
                            chars.next();
                        }
                        '"' => break,
                        _ => {}
                    }
                }
            }
            '\'' if chars.clone().nth(1) == Some('\'') => {
                chars.next();
                chars.next();
            }
            _ => out.push(c),
        }
    }
    out
}

/// Each function of `code` (outside tests) as (first line, length in lines).
fn functions(code: &str) -> Vec<(usize, usize)> {
    let lines: Vec<&str> = code.lines().collect();
    let mut out = vec![];
    for (i, l) in lines.iter().enumerate() {
        let t = l.trim_start();
        let t = t.strip_prefix("pub ").or_else(|| t.strip_prefix("pub(crate) ")).unwrap_or(t);
        let t = t.strip_prefix("pub(super) ").unwrap_or(t);
        let t = t.strip_prefix("const ").unwrap_or(t);
        if !t.starts_with("fn ") {
            continue;
        }
        // from the signature to the brace that closes the body
        let (mut depth, mut opened) = (0i64, false);
        for (j, m) in lines[i..].iter().enumerate() {
            let m = without_literals(m);
            if !opened && m.contains(';') && !m.contains('{') {
                break; // a declaration without a body
            }
            for c in m.chars() {
                match c {
                    '{' => {
                        depth += 1;
                        opened = true;
                    }
                    '}' => depth -= 1,
                    _ => {}
                }
            }
            if opened && depth == 0 {
                out.push((i + 1, j + 1));
                break;
            }
        }
    }
    out
}

#[test]
fn the_function_length_counter_counts() {
    let code = "fn a() {\n    let s = \"{\";\n    if x { y }\n}\nfn b();\nfn c() { '}' }\n";
    assert_eq!(functions(code), vec![(1, 4), (6, 1)]);
}

#[test]
fn no_function_is_over_80_lines() {
    let crates = LAYERS.iter().chain(&["ride-cli", "ride-py"]);
    for krate in crates {
        for (p, code) in sources(&root().join("crates").join(krate).join("src")) {
            for (line, n) in functions(&code) {
                assert!(n <= 80, "{}:{line}: a function of {n} lines", p.display());
            }
        }
    }
}

#[test]
fn the_corner_damper_rule_has_one_owner() {
    // where a corner damper sits (Maxwell with a finite top mount, Kelvin-Voigt otherwise, none
    // without damping) is `ModelBuilder::corner_damper`'s: no builder adds a Maxwell element
    // itself
    for krate in LAYERS.iter().chain(&["ride-cli", "ride-py"]) {
        for (p, code) in sources(&root().join("crates").join(krate).join("src")) {
            if p.ends_with("ride-model/src/assembly.rs") {
                continue;
            }
            let flat: String = code.split_whitespace().collect();
            assert!(!flat.contains(".maxwell("), "{} adds a Maxwell element", p.display());
        }
    }
}

/// The top-level module of `path` in the crate whose sources are under `src`: `metrics` for
/// `src/metrics.rs`, `random_road` for `src/random_road/exact.rs`; `None` for `lib.rs`.
fn top_module(src: &Path, path: &Path) -> Option<String> {
    let rel = path.strip_prefix(src).ok()?;
    let first = rel.components().next()?.as_os_str().to_string_lossy().into_owned();
    let name = first.strip_suffix(".rs").unwrap_or(&first).to_string();
    (name != "lib" && name != "main").then_some(name)
}

/// The top-level modules a crate's module `code` names through `crate::NAME`.
fn named_modules(code: &str, modules: &[String]) -> Vec<String> {
    let mut out: Vec<String> = code
        .match_indices("crate::")
        .filter(|(i, _)| {
            // `ride_crate::` or `$crate::` are not this crate's paths
            !code[..*i].chars().next_back().is_some_and(|c| c.is_alphanumeric() || "_$".contains(c))
        })
        .flat_map(|(i, m)| {
            let rest = &code[i + m.len()..];
            match rest.strip_prefix('{') {
                // a group: `crate::{a::X, b}` names `a` and `b`
                Some(g) => g
                    .split('}')
                    .next()
                    .unwrap_or("")
                    .split(',')
                    .map(|p| p.trim().split("::").next().unwrap_or("").to_string())
                    .collect::<Vec<_>>(),
                None => {
                    vec![rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect()]
                }
            }
        })
        .filter(|n| modules.contains(n))
        .collect();
    out.sort();
    out.dedup();
    out
}

#[test]
fn no_module_cycle_in_a_crate() {
    // each crate's top-level modules form a DAG over their `crate::` paths (tests aside), so
    // that a module can become a crate of its own without a back-edge
    let crates: Vec<String> = std::fs::read_dir(root().join("crates"))
        .unwrap()
        .flatten()
        .filter(|e| e.path().join("src").is_dir())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    for krate in crates {
        let src = root().join("crates").join(&krate).join("src");
        let files = sources(&src);
        let mut modules: Vec<String> =
            files.iter().filter_map(|(p, _)| top_module(&src, p)).collect();
        modules.sort();
        modules.dedup();
        let mut edges: std::collections::BTreeMap<String, Vec<String>> = Default::default();
        for (p, code) in &files {
            let Some(m) = top_module(&src, p) else { continue };
            let e = edges.entry(m.clone()).or_default();
            e.extend(named_modules(code, &modules).into_iter().filter(|n| *n != m));
            e.sort();
            e.dedup();
        }
        // depth-first search for a back-edge, reporting the cycle it closes
        fn visit(
            m: &str,
            edges: &std::collections::BTreeMap<String, Vec<String>>,
            path: &mut Vec<String>,
            done: &mut Vec<String>,
        ) -> Option<Vec<String>> {
            if let Some(i) = path.iter().position(|p| p == m) {
                let mut cycle = path[i..].to_vec();
                cycle.push(m.to_string());
                return Some(cycle);
            }
            if done.iter().any(|d| d == m) {
                return None;
            }
            path.push(m.to_string());
            for n in edges.get(m).into_iter().flatten() {
                if let Some(c) = visit(n, edges, path, done) {
                    return Some(c);
                }
            }
            path.pop();
            done.push(m.to_string());
            None
        }
        let mut done = vec![];
        for m in &modules {
            if let Some(c) = visit(m, &edges, &mut vec![], &mut done) {
                panic!("{krate}: the modules {} form a cycle", c.join(" → "));
            }
        }
    }
}

#[test]
fn the_module_cycle_check_sees_paths_and_groups() {
    let modules: Vec<String> = ["metrics", "random_road", "simulate"].map(String::from).to_vec();
    let code = "use crate::metrics::Metric;\nuse crate::{random_road::RoadRms, Error};\nlet x = ride_crate::simulate::X;";
    assert_eq!(named_modules(code, &modules), ["metrics", "random_road"]);
}

#[test]
fn ride_holds_only_the_glue() {
    // the features are crates of their own; `ride` keeps the typed request specs and the
    // re-exports that let every face keep its paths
    let lines: usize = sources(&root().join("crates/ride/src"))
        .iter()
        .map(|(_, code)| code.lines().filter(|l| !l.trim().is_empty()).count())
        .sum();
    assert!(lines <= 1500, "crates/ride has {lines} lines of code outside its tests");
    for (p, _) in sources(&root().join("crates/ride/src")) {
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        assert!(["lib.rs", "spec.rs"].contains(&name.as_str()), "{} is not glue", p.display());
    }
}

#[test]
fn only_ride_optimize_depends_on_argmin_and_only_the_samplers_on_rand() {
    // the optimiser's dependency stays with the optimiser, and rand with the three seeded
    // generators: synthetic ratings (ride-psycho), road profiles (ride-road) and tolerance
    // samples (ride-study)
    for krate in LAYERS {
        let deps = dependencies(krate);
        if krate != "ride-optimize" {
            assert!(!deps.iter().any(|d| d.starts_with("argmin")), "{krate} depends on argmin");
        }
        if !["ride-psycho", "ride-road", "ride-study"].contains(&krate) {
            assert!(!deps.iter().any(|d| d.starts_with("rand")), "{krate} depends on rand");
        }
    }
}
