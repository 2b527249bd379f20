//! `ride study --shard` and `ride study merge`: the merge of every shard is byte for byte the
//! unsharded run's output, for a tolerance study and for a variant study.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn ride(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ride"))
        .current_dir(root())
        .args(args)
        .output()
        .expect("run ride")
}

fn ok(args: &[&str]) {
    let o = ride(args);
    assert!(o.status.success(), "ride {args:?} failed: {}", String::from_utf8_lossy(&o.stderr));
}

/// Exit code and stderr of a command that must fail without a panic.
fn fails(args: &[&str]) -> (i32, String) {
    let o = ride(args);
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert!(!o.status.success() && !err.contains("panicked"), "ride {args:?}: {err}");
    (o.status.code().unwrap(), err)
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ride-cli-shard-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A small tolerance study of the quarter car.
fn tolerance_study(dir: &Path) -> PathBuf {
    let r = root().join("fixtures");
    let text = format!(
        "[study]\nvehicle = \"{}\"\nstevens = \"{}\"\nf_min = 2.0\nf_max = 6.0\npoints = 5\n\
         metrics = [\"seat_accel_rms_wk\"]\n[study.road]\nclass = \"B\"\nspeed = 25.0\n\
         [study.monte_carlo]\nsamples = 31\nseed = 5\n\
         [[study.tolerance]]\nkey = \"suspension.damping\"\ndistribution = \"lognormal\"\nsd = 0.1\n\
         [[study.tolerance]]\nkey = \"seat.stiffness\"\ndistribution = \"normal\"\nsd = 2000.0\nrelative = false\n",
        r.join("vehicles/quarter-car-kelvin-voigt.toml").display(),
        r.join("stevens/synthetic-params.csv").display(),
    );
    let p = dir.join("tolerance.toml");
    std::fs::write(&p, text).unwrap();
    p
}

/// Runs `study` whole and in `n` shards merged in reverse order; every output must be equal.
fn check_merge(study: &Path, dir: &Path, n: usize, format: &str) {
    let s = study.to_str().unwrap();
    let at = |f: &str| dir.join(f).to_str().unwrap().to_string();
    ok(&[
        "study",
        s,
        "--summary",
        &at("whole.json"),
        "--out",
        &at("whole.out"),
        "--format",
        format,
        "--plot",
        &at("whole.svg"),
    ]);
    let mut shards = vec![];
    for k in (1..=n).rev() {
        let f = at(&format!("shard{k}.json"));
        ok(&["study", s, "--shard", &format!("{k}/{n}"), "--out", &f]);
        shards.push(f);
    }
    let mut args =
        vec!["study", "merge", &at("merged.out")].into_iter().map(String::from).collect::<Vec<_>>();
    args.extend(shards);
    args.extend(
        ["--summary", &at("merged.json"), "--format", format, "--plot", &at("merged.svg")]
            .map(String::from),
    );
    ok(&args.iter().map(String::as_str).collect::<Vec<_>>());
    for (a, b) in
        [("whole.json", "merged.json"), ("whole.out", "merged.out"), ("whole.svg", "merged.svg")]
    {
        let (x, y) = (std::fs::read(dir.join(a)).unwrap(), std::fs::read(dir.join(b)).unwrap());
        assert!(!x.is_empty() && x == y, "{a} and {b} differ ({format}, {n} shards)");
    }
}

#[test]
fn merged_shards_equal_the_unsharded_run_byte_for_byte() {
    let dir = tmp("merge");
    let study = tolerance_study(&dir);
    check_merge(&study, &dir, 4, "csv");
    let csv = std::fs::read_to_string(dir.join("whole.out")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 31);
    assert!(csv.starts_with(
        "sample,suspension.damping,seat.stiffness,mean_dci,peak_dci,seat_accel_rms_wk\n"
    ));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("whole.json")).unwrap()).unwrap();
    let st = &summary["monte_carlo"]["statistics"]["seat_accel_rms_wk"];
    assert!(st["p5"].as_f64().unwrap() < st["p50"].as_f64().unwrap());
    assert!(st["src"]["suspension.damping"].is_number());
    check_merge(&study, &dir, 1, "json");
    let variants = dir.join("variants");
    std::fs::create_dir_all(&variants).unwrap();
    check_merge(&root().join("fixtures/studies/seat-variants.toml"), &variants, 2, "csv");
}

#[test]
fn shard_flags_a_shard_cannot_honour_are_refused_before_the_work() {
    let dir = tmp("flags");
    let study = tolerance_study(&dir);
    let s = study.to_str().unwrap();
    for (extra, needle) in [
        (vec!["--summary", "x.json", "--out", "y.json"], "--summary"),
        (vec!["--plot", "x.svg", "--out", "y.json"], "--plot"),
        (vec!["--format", "csv", "--out", "y.json"], "--format"),
        (vec![], "--out FILE.json"),
    ] {
        let mut args = vec!["study", s, "--shard", "2/3"];
        args.extend(extra);
        let (code, err) = fails(&args);
        assert!(code == 2 && err.contains(needle), "{args:?}: {err}");
    }
    let (code, err) = fails(&["study", s, "--shard", "0/3", "--out", "y.json"]);
    assert!(code == 2 && err.contains("expected K/N"), "{err}");
    assert!(!dir.join("y.json").exists());
}

#[test]
fn a_bad_merge_names_the_shard_file() {
    let dir = tmp("bad");
    let study = tolerance_study(&dir);
    let s = study.to_str().unwrap();
    let f = |k: usize| dir.join(format!("s{k}.json")).to_str().unwrap().to_string();
    for k in 1..=2 {
        ok(&["study", s, "--shard", &format!("{k}/2"), "--out", &f(k)]);
    }
    let out = dir.join("m.csv");
    let o = out.to_str().unwrap();
    let (code, err) = fails(&["study", "merge", o, &f(2)]);
    assert!(code == 1 && err.contains("shards missing: 1/2"), "{err}");
    std::fs::write(f(3), "{\"info\": 1}").unwrap();
    let (code, err) = fails(&["study", "merge", o, &f(1), &f(3)]);
    assert!(code == 1 && err.contains(&f(3)) && err.contains("not a shard file"), "{err}");
    let (code, err) = fails(&["study", "merge", o, &f(1), &f(1), &f(2)]);
    assert!(code == 1 && err.contains("is also"), "{err}");
    assert!(!out.exists(), "a failed merge writes nothing");
}
