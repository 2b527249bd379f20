//! End-to-end tests of the `ride` binary: outputs and error messages on bad input.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use std::f64::consts::PI;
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

fn ok(args: &[&str]) -> String {
    let o = ride(args);
    assert!(o.status.success(), "ride {args:?} failed: {}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout).unwrap()
}

/// Runs a command that must fail with exit code 1 (or 2 for usage), no panic, and a message
/// containing every `needle`.
fn fails(args: &[&str], needles: &[&str]) {
    let o = ride(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "ride {args:?} should fail");
    assert!(matches!(o.status.code(), Some(1 | 2)), "exit code {:?}: {err}", o.status.code());
    assert!(!err.contains("panicked") && !err.contains("internal error"), "panic: {err}");
    for n in needles {
        assert!(err.contains(n), "ride {args:?}: `{n}` not in {err}");
    }
}

/// The exit code of a failing command.
fn code(args: &[&str]) -> Option<i32> {
    ride(args).status.code()
}

#[test]
fn usage_errors_exit_2_and_input_errors_exit_1() {
    // a flag whose value cannot be used is a usage error, like an unknown flag
    for args in [
        &["frf", MX, "--nope"][..],
        &["frf", MX, "--input", "pitch"],
        &["frf", MX, "--f-min", "5", "--f-max", "1"],
        &["frf", MX, "--set", "novalue"],
        &["frf", MX, "--format", "xml"],
        &["sweep", MX, "--param", "suspension.damping=0:1e30:1", "--output", "wheel"],
        &["figures", "--only", "fig99"],
    ] {
        assert_eq!(code(args), Some(2), "ride {args:?}");
    }
    // `--out` is a file everywhere; the folder writers point to `--out-dir`
    fails(&["figures", "--out", "x"], &["--out-dir"]);
    fails(&["make-fixtures", "--out", "x"], &["--out-dir"]);
    // a file or a value in it that cannot be used, or a numerical failure, is exit 1
    for args in [
        &["frf", "fixtures/vehicles/none.toml"][..],
        &["frf", MX, "--set", "seat.mass=-1"],
        &["predict", MX, "--stevens", "fixtures/stevens/synthetic-params.csv", "--input", "roll"],
    ] {
        assert_eq!(code(args), Some(1), "ride {args:?}");
    }
}

#[test]
fn a_sweep_range_whose_count_overflows_is_a_clear_error() {
    // regression: `--param suspension.damping=0:1e30:1` overflowed the count and panicked
    fails(
        &["sweep", MX, "--param", "suspension.damping=0:1e30:1", "--output", "wheel"],
        &["--param", "at most 100000"],
    );
}

/// A study file of the Table 4 car with the synthetic Stevens parameters, a grid (`f_min`,
/// `f_max`, `points` lines) and full-factorial factors (key, comma-separated values), written in
/// a fresh temporary folder: (folder, file).
fn factor_study(
    name: &str,
    grid: &str,
    factors: &[(&str, &str)],
) -> (std::path::PathBuf, std::path::PathBuf) {
    let dir = std::env::temp_dir().join(format!("ride-cli-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let root = root();
    let mut text = format!(
        "[study]\nvehicle = \"{}\"\nstevens = \"{}\"\n{grid}\n",
        root.join(FV).display(),
        root.join("fixtures/stevens/synthetic-params.csv").display()
    );
    for (key, values) in factors {
        text.push_str(&format!("[[factor]]\nkey = \"{key}\"\nvalues = [{values}]\n"));
    }
    let study = dir.join(format!("{name}.toml"));
    std::fs::write(&study, text).unwrap();
    (dir, study)
}

#[test]
fn a_two_factor_study_writes_csv_that_readers_parse() {
    // regression: variant names `a=1,b=2` were written unquoted, breaking every CSV reader
    let (dir, study) = factor_study(
        "study2",
        "f_min = 2.0\nf_max = 4.0\npoints = 3",
        &[("front.damping", "3000.0, 4000.0"), ("seat.mount_damping", "300.0")],
    );
    // bare, stdout carries the summary; with --summary FILE, the per-frequency results
    let summary: serde_json::Value =
        serde_json::from_str(&ok(&["study", study.to_str().unwrap()])).unwrap();
    // the file as it is (the baseline), then the 2 × 1 combinations
    assert_eq!(summary["variants"].as_array().unwrap().len(), 3);
    let json = dir.join("two.json");
    let out = ok(&["study", study.to_str().unwrap(), "--summary", json.to_str().unwrap()]);
    assert!(json.exists());
    let mut rdr = csv::Reader::from_reader(out.as_bytes());
    let n = rdr.headers().unwrap().len();
    let names: Vec<String> = rdr
        .records()
        .map(|r| {
            let r = r.unwrap();
            assert_eq!(r.len(), n, "equal field counts");
            r[0].to_string()
        })
        .collect();
    assert!(names.iter().any(|v| v == "front.damping=3000,seat.mount_damping=300"), "{names:?}");
}

#[test]
fn road_holding_channels_metrics_and_optimisation() {
    // frf --channels adds <channel>_mag and _phase_deg per unit road input
    let s = ok(&["frf", MX, "--freqs", "0.01,13", "--channels", "tyre_force,suspension_travel"]);
    let (head, rows) = parse_csv(&s);
    let k = head.iter().position(|h| h == "tyre_force_mag").unwrap();
    // static limit: the whole corner moves with the road, the dynamic tyre force is m·ω² per m
    let m = 45.0 + 225.0 + 20.0;
    let expected = m * (2.0 * std::f64::consts::PI * 0.01f64).powi(2);
    assert!((rows[0][k] / expected - 1.0).abs() < 1e-3, "{} vs {expected}", rows[0][k]);
    assert!(head.contains(&"suspension_travel_phase_deg".to_string()));
    fails(
        &["frf", MX, "--channels", "tyre_force_fl"],
        &["--channels", "tyre_force_fl", "tyre_force"],
    );
    // random-road on both models, with the road-holding keys
    let q: serde_json::Value =
        serde_json::from_str(&ok(&["random-road", MX, "--speed", "20"])).unwrap();
    for key in [
        "seat_accel_rms",
        "seat_accel_rms_wk",
        "body_accel_rms",
        "suspension_travel_rms",
        "tyre_force_rms",
        "tyre_load_ratio",
    ] {
        assert!(q[key].as_f64().unwrap() > 0.0, "{key}");
    }
    let f: serde_json::Value =
        serde_json::from_str(&ok(&["random-road", FV, "--speed", "20", "--points", "400"]))
            .unwrap();
    for corner in ["fl", "rl", "rr", "fr"] {
        assert!(f["tyre_load_ratio"][corner].as_f64().unwrap() > 0.0, "{corner}");
    }
    // optimize and pareto
    let o: serde_json::Value = serde_json::from_str(&ok(&[
        "optimize",
        MX,
        "--free",
        "suspension.damping=300:6000",
        "--objective",
        "seat_accel_rms",
        "--constraint",
        "suspension_travel_rms<=0.01",
        "--speed",
        "20",
        "--points",
        "200",
    ]))
    .unwrap();
    // satisfied states its tolerance: value ≤ limit·(1 + rel_tolerance)
    let c = &o["constraints"][0];
    let (value, tol) = (c["value"].as_f64().unwrap(), c["rel_tolerance"].as_f64().unwrap());
    assert_eq!(c["satisfied"], true);
    assert!(value <= 0.01 * (1.0 + tol) && tol <= 1e-6, "{c}");
    assert!(o["values"]["suspension.damping"].as_f64().unwrap() > 300.0);
    let p = ok(&[
        "pareto",
        MX,
        "--free",
        "suspension.damping=300:6000",
        "--objectives",
        "seat_accel_rms,tyre_load_ratio",
        "--designs",
        "5",
        "--speed",
        "20",
        "--points",
        "200",
    ]);
    assert!(p.starts_with("suspension.damping,seat_accel_rms,tyre_load_ratio\n"), "{p}");
    fails(
        &[
            "optimize",
            MX,
            "--free",
            "suspension.nope=1:2",
            "--objective",
            "seat_accel_rms",
            "--speed",
            "20",
        ],
        &["suspension.nope"],
    );
    fails(
        &[
            "optimize",
            MX,
            "--free",
            "suspension.damping=2:1",
            "--objective",
            "seat_accel_rms",
            "--speed",
            "20",
        ],
        &["LO < HI"],
    );
    fails(
        &[
            "optimize",
            MX,
            "--free",
            "suspension.damping=1:2",
            "--objective",
            "comfort",
            "--speed",
            "20",
        ],
        &["metric `comfort`"],
    );
    fails(
        &[
            "optimize",
            MX,
            "--free",
            "suspension.damping=1:2",
            "--objective",
            "seat_accel_rms",
            "--constraint",
            "x<3",
            "--speed",
            "20",
        ],
        &["--constraint", "METRIC<=LIMIT"],
    );
    fails(
        &[
            "pareto",
            MX,
            "--free",
            "suspension.damping=1:2",
            "--objectives",
            "seat_accel_rms",
            "--speed",
            "20",
        ],
        &["--objectives", "exactly two"],
    );
}

const MX: &str = "fixtures/vehicles/quarter-car-maxwell.toml";
const FV: &str = "fixtures/vehicles/full-vehicle.toml";

fn tmp_model(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ride-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn parse_csv(s: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = s.lines();
    let head = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines.map(|l| l.split(',').map(|c| c.parse().unwrap()).collect()).collect();
    (head, rows)
}

#[test]
fn frf_prints_finite_magnitudes_and_set_changes_them() {
    let a = ok(&["frf", MX, "--input", "heave", "--freqs", "2,13"]);
    let (head, rows) = parse_csv(&a);
    assert_eq!(
        head,
        [
            "freq_hz",
            "wheel_mag",
            "wheel_phase_deg",
            "body_mag",
            "body_phase_deg",
            "seat_mag",
            "seat_phase_deg"
        ]
    );
    assert_eq!(rows.len(), 2);
    assert!(rows.iter().flatten().all(|v| v.is_finite()));
    let b =
        ok(&["frf", MX, "--input", "heave", "--freqs", "2,13", "--set", "suspension.damping=1000"]);
    let (_, rows_b) = parse_csv(&b);
    assert!((rows[0][3] - rows_b[0][3]).abs() > 1e-3, "damping must change the body response");
}

#[test]
fn a_streamed_frf_is_the_whole_result_byte_for_byte() {
    // CSV without --plot is computed and written 65 536 frequencies at a time; with --plot the
    // whole result is built first. 66 000 points cross one block boundary.
    let dir = tempfile::tempdir().unwrap();
    let (a, b, svg) =
        (dir.path().join("a.csv"), dir.path().join("b.csv"), dir.path().join("p.svg"));
    let grid = ["--points", "66000", "--spacing", "log", "--channels", "tyre_force"];
    ok(&[&["frf", MX, "--out", a.to_str().unwrap()], &grid[..]].concat());
    let plot = ["--out", b.to_str().unwrap(), "--plot", svg.to_str().unwrap()];
    ok(&[&["frf", MX], &plot[..], &grid[..]].concat());
    let (a, b) = (std::fs::read(a).unwrap(), std::fs::read(b).unwrap());
    assert_eq!(a.iter().filter(|&&c| c == b'\n').count(), 66001);
    assert!(a == b, "the streamed CSV differs from the whole result's");
    // to stdout, through the spool, the same text again
    assert!(ok(&[&["frf", MX], &grid[..]].concat()).as_bytes() == a.as_slice());
}

#[test]
fn frf_full_vehicle_dofs_and_json() {
    let a = ok(&["frf", FV, "--input", "roll", "--freqs", "1,5"]);
    let head = a.lines().next().unwrap();
    assert!(head.starts_with("freq_hz,seat_bounce_mag,seat_bounce_phase_deg,seat_pitch_mag"));
    assert!(head.ends_with("wheel_fr_mag,wheel_fr_phase_deg"));
    let j: serde_json::Value = serde_json::from_str(&ok(&[
        "frf", FV, "--input", "wheel_fl", "--freqs", "3", "--format", "json",
    ]))
    .unwrap();
    assert_eq!(j["dofs"].as_array().unwrap().len(), 10);
}

#[test]
fn sweep_gives_refined_peaks() {
    let s = ok(&[
        "sweep",
        MX,
        "--param",
        "suspension.damping=1000:3000:1000",
        "--input",
        "heave",
        "--output",
        "wheel",
        "--f-min",
        "5",
        "--f-max",
        "30",
        "--points",
        "26",
    ]);
    let (head, rows) = parse_csv(&s);
    assert_eq!(head, ["suspension.damping", "peak_mag", "peak_freq_hz"]);
    assert_eq!(rows.len(), 3);
    // refined: the peak frequency is not on the 1 Hz grid
    assert!(rows.iter().any(|r| (r[2] - r[2].round()).abs() > 1e-3));
}

#[test]
fn a_swept_road_metric_is_the_random_roads_by_default() {
    // one owner of the band: without band flags a sweep integrates over the random road's
    // (0.5–80 Hz, clipped to the road's temporal band), not over the FRF grid's 0.1–30 Hz, which
    // moves seat_accel_rms by 1.4e-4 relative here. What remains is random-road's quadrature
    // on its 4000 log-spaced points against the sweep's closed form (1.2e-7 here).
    let param = "suspension.damping=1500:1500:1";
    for metric in ["seat_accel_rms", "suspension_travel_rms"] {
        let sweep = ok(&["sweep", MX, "--param", param, "--reduce", metric, "--speed", "20"]);
        let (_, rows) = parse_csv(&sweep);
        let set = ["--set", "suspension.damping=1500"];
        let road =
            ok(&[&["random-road", MX, "--speed", "20", "--format", "json"][..], &set].concat());
        let want =
            serde_json::from_str::<serde_json::Value>(&road).unwrap()[metric].as_f64().unwrap();
        let got = rows[0][1];
        assert!((got - want).abs() <= 1e-6 * want, "{metric}: sweep {got}, random-road {want}");
    }
}

#[test]
fn modes_csv_sorted_with_dominant_dof() {
    let s = ok(&["modes", FV, "--format", "csv"]);
    let mut lines = s.lines();
    assert_eq!(
        lines.next().unwrap(),
        "mode,natural_freq_hz,damped_freq_hz,damping_ratio,dominant_dof,label"
    );
    let f: Vec<f64> = lines.map(|l| l.split(',').nth(1).unwrap().parse().unwrap()).collect();
    assert_eq!(f.len(), 10);
    assert!(f.windows(2).all(|w| w[0] <= w[1]));
    let j: serde_json::Value =
        serde_json::from_str(&ok(&["modes", FV, "--format", "json"])).unwrap();
    assert_eq!(j["real_roots"].as_array().unwrap().len(), 4);
    // --shapes: every mode's normalised shape per DOF
    let s = ok(&["modes", FV, "--shapes", "--format", "csv"]);
    assert!(s.starts_with("mode,label,dof,magnitude,phase_deg\n"));
    assert_eq!(s.lines().count(), 1 + 10 * 10);
}

#[test]
fn calibrate_reaches_table_3_occupant_modes() {
    let s = ok(&[
        "calibrate",
        FV,
        "--free",
        "seat.mount_half_spacing_x",
        "--free",
        "seat.mount_half_spacing_y",
        "--target",
        "seat_pitch=6.5",
        "--target",
        "seat_roll=4",
        "--format",
        "json",
    ]);
    let j: serde_json::Value = serde_json::from_str(&s).unwrap();
    assert!((j["achieved_hz"]["seat_pitch"].as_f64().unwrap() - 6.5).abs() < 0.01);
    assert!((j["achieved_hz"]["seat_roll"].as_f64().unwrap() - 4.0).abs() < 0.01);
    // the fixture records the identified values (to 1e-6 m)
    let text = std::fs::read_to_string(root().join(FV)).unwrap();
    for (k, key) in [
        ("seat.mount_half_spacing_x", "mount_half_spacing_x"),
        ("seat.mount_half_spacing_y", "mount_half_spacing_y"),
    ] {
        let fixture: f64 = text
            .lines()
            .find(|l| l.starts_with(key))
            .unwrap()
            .split('=')
            .nth(1)
            .unwrap()
            .split('#')
            .next()
            .unwrap()
            .trim()
            .parse()
            .unwrap();
        assert!((j["values"][k].as_f64().unwrap() - fixture).abs() < 1e-6, "{k}");
    }
    fails(
        &["calibrate", FV, "--free", "seat.mount_half_spacing_y", "--target", "seat_roll=400"],
        &["calibration failed", "not reached"],
    );
    // the front springs alone cannot take body heave below 1.935 Hz: the frequency has a
    // minimum near 19.5 kN/m (softer, the damper–top-mount branch carries the corner), and the
    // message says so, with the key and the target named
    fails(
        &["calibrate", FV, "--free", "front.spring_stiffness", "--target", "body_heave=1.3"],
        &[
            "free front.spring_stiffness, targets body_heave = 1.3 Hz",
            "give [1.935",
            "turning point",
        ],
    );
    fails(&["calibrate", FV, "--free", "seat.nope", "--target", "seat_roll=4"], &["seat.nope"]);
}

#[test]
fn bad_input_is_a_clear_error() {
    fails(&["frf", MX, "--set", "seat.mass=-1"], &["seat.mass = -1", "> 0 kg", MX]);
    fails(&["frf", MX, "--set", "wheel.mass=0"], &["wheel.mass = 0"]);
    fails(&["frf", MX, "--set", "seat.mass=nan"], &["seat.mass = NaN"]);
    fails(&["frf", MX, "--set", "seat.mass=inf"], &["seat.mass = inf"]);
    fails(&["frf", MX, "--set", "seat.mas=3"], &["seat.mas", "unknown field `mas`"]);
    fails(&["frf", MX, "--set", "nope.x=1"], &["no table `nope`"]);
    fails(&["frf", MX, "--set", "novalue"], &["KEY=VALUE"]);
    fails(
        &["frf", MX, "--f-min", "5", "--f-max", "1"],
        &["band = 5–1 Hz: expected f_min below f_max"],
    );
    fails(&["frf", MX, "--points", "0"], &["--points", "points = 0"]);
    fails(&["frf", MX, "--points", "100000000000"], &["--points", "points = 100000000000"]);
    fails(&["iso2631", "weighting", "--curve", "Wk", "--freqs", "1e300"], &["non-finite"]);
    fails(&["frf", MX, "--freqs", "3,-1"], &["--freqs"]);
    fails(&["frf", MX, "--input", "pitch"], &["--input", "input `pitch`", "heave"]);
    fails(&["frf", "fixtures/vehicles/none.toml"], &["none.toml"]);
    fails(
        &["sweep", MX, "--param", "suspension.damping=1:0:1", "--output", "wheel"],
        &["START ≤ STOP"],
    );
    fails(&["sweep", MX, "--param", "suspension.dampng=1:2:1", "--output", "wheel"], &["dampng"]);
    fails(
        &["sweep", MX, "--param", "suspension.damping=1:2:1", "--output", "tyre"],
        &["--output", "DOF `tyre`"],
    );
    let missing = tmp_model("missing.toml", "kind = \"quarter_car\"\n[tyre]\nstiffness = 1.6e5\n");
    fails(&["frf", missing.to_str().unwrap()], &["missing.toml", "missing field `wheel`"]);
    let nested = tmp_model(
        "nested.toml",
        &std::fs::read_to_string(root().join(MX)).unwrap().replace("stiffness = 2.84e4", ""),
    );
    fails(&["frf", nested.to_str().unwrap()], &["seat", "missing field `stiffness`"]);
    let unknown = tmp_model(
        "unknown.toml",
        &format!("{}\n[extra]\nx = 1\n", std::fs::read_to_string(root().join(MX)).unwrap()),
    );
    fails(&["frf", unknown.to_str().unwrap()], &["unknown field `extra`"]);
    let typed = tmp_model(
        "typed.toml",
        &std::fs::read_to_string(root().join(MX))
            .unwrap()
            .replace("mass = 45.0", "mass = \"heavy\""),
    );
    fails(&["frf", typed.to_str().unwrap()], &["wheel.mass", "expected f64"]);
    let nokind = tmp_model(
        "nokind.toml",
        &std::fs::read_to_string(root().join(MX)).unwrap().replace("kind = \"quarter_car\"", ""),
    );
    fails(&["frf", nokind.to_str().unwrap()], &["missing key `kind`"]);
    let badfv = tmp_model(
        "badfv.toml",
        &std::fs::read_to_string(root().join(FV))
            .unwrap()
            .replace("hub_mass = 35.0", "hub_mass = -35.0"),
    );
    fails(&["modes", badfv.to_str().unwrap()], &["rear.hub_mass = -35"]);
}

#[test]
fn failed_run_leaves_no_output_file() {
    let dir = std::env::temp_dir().join(format!("ride-cli-out-{}", std::process::id()));
    let out = dir.join("frf.csv");
    let plot = dir.join("frf.svg");
    fails(
        &[
            "frf",
            MX,
            "--set",
            "seat.mass=-1",
            "--out",
            out.to_str().unwrap(),
            "--plot",
            plot.to_str().unwrap(),
        ],
        &["seat.mass"],
    );
    assert!(!out.exists() && !plot.exists());
    ok(&[
        "frf",
        MX,
        "--freqs",
        "1,2",
        "--out",
        out.to_str().unwrap(),
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert!(std::fs::read_to_string(&out).unwrap().starts_with("freq_hz,"));
    assert!(std::fs::read_to_string(&plot).unwrap().starts_with("<svg"));
}

#[test]
fn fit_stevens_writes_the_parameter_file_and_rejects_bad_files() {
    let s = ok(&["fit-stevens", "fixtures/stevens/synthetic-ratings.csv"]);
    assert!(s.starts_with("motion,freq_hz,p,chi,r2,n,"));
    assert_eq!(s.lines().count(), 1 + 87);
    let j: serde_json::Value = serde_json::from_str(&ok(&[
        "fit-stevens",
        "fixtures/stevens/synthetic-ratings.csv",
        "--format",
        "json",
    ]))
    .unwrap();
    assert_eq!(j["summary"].as_array().unwrap().len(), 3);
    let cases: [(&str, &str, &[&str]); 6] = [
        ("nocol.csv", "motion,freq_hz,accel\nheave,1,2\n", &["missing column `dci`"]),
        ("text.csv", "motion,freq_hz,accel,dci\nheave,1,x,2\n", &["row 2", "accel = `x`"]),
        ("motion.csv", "motion,freq_hz,accel,dci\nsway,1,1,2\n", &["row 2", "motion = `sway`"]),
        ("zero.csv", "motion,freq_hz,accel,dci\nheave,1,1,0\n", &["row 2", "dci = 0"]),
        (
            "level.csv",
            "motion,freq_hz,accel,dci\nheave,4,1,2\nheave,4,1,3\nheave,4,1,2.5\n",
            &["group heave at 4 Hz", "equal"],
        ),
        ("empty.csv", "", &["empty"]),
    ];
    for (name, text, needles) in cases {
        let p = tmp_model(name, text);
        let mut n = vec![name];
        n.extend_from_slice(needles);
        fails(&["fit-stevens", p.to_str().unwrap()], &n);
    }
}

#[test]
fn iso2631_weighting_table() {
    let s = ok(&["iso2631", "weighting", "--curve", "Wk", "--freqs", "1,8"]);
    let (head, rows) = parse_csv(&s);
    assert_eq!(head, ["freq_hz", "magnitude", "phase_deg"]);
    // ISO 8041-1 Annex B: Wk(1 Hz) = 0.4825
    assert!((rows[0][1] - 0.4825).abs() < 1e-3 * 0.4825);
    fails(
        &["iso2631", "weighting", "--curve", "Wz", "--freqs", "1"],
        &["--curve: curve `Wz`: expected one of Wk"],
    );
    fails(&["iso2631", "weighting", "--curve", "Wd", "--freqs", "0"], &["--freqs"]);
}

#[test]
fn decompose_and_random_road() {
    let j: serde_json::Value = serde_json::from_str(&ok(&[
        "decompose",
        "--track",
        "1.5",
        "--wheelbase",
        "2.6",
        "0.02",
        "0.02",
        "0.02",
        "0.02",
    ]))
    .unwrap();
    assert!((j["heave"].as_f64().unwrap() - 0.02).abs() < 1e-15);
    assert_eq!(j["residual"].as_array().unwrap().len(), 4);
    let j: serde_json::Value =
        serde_json::from_str(&ok(&["random-road", FV, "--class", "C", "--speed", "20"])).unwrap();
    assert!(
        j["seat_accel_rms"].as_f64().unwrap() > 0.0
            && j["seat_accel_rms_wk"].as_f64().unwrap() > 0.0
    );
    let csv = ok(&[
        "random-road",
        FV,
        "--class",
        "C",
        "--speed",
        "20",
        "--points",
        "100",
        "--format",
        "csv",
    ]);
    assert!(
        csv.starts_with(
            "freq_hz,road_psd_m2_per_hz,seat_accel_psd_m2s-4_per_hz,body_accel_psd_m2s-4_per_hz,"
        ),
        "{}",
        &csv[..120]
    );
    fails(&["decompose", "--track", "0", "--wheelbase", "2.6", "0", "0", "0", "0"], &["track = 0"]);
    fails(
        &["random-road", FV, "--class", "Q", "--speed", "20"],
        &["--class: class `Q`: expected one of A, B"],
    );
    fails(&["random-road", FV, "--speed=-3"], &["--speed", "speed = -3"]);
    fails(
        &["random-road", FV, "--speed", "20", "--f-min", "60", "--f-max", "40"],
        &["--f-min, --f-max", "band = 60–40 Hz"],
    );
    fails(&["random-road", FV, "--speed", "nan"], &["--speed"]);
    // correlated tracks lie between the two bounds
    let rms = |t: &str| -> f64 {
        let j: serde_json::Value = serde_json::from_str(&ok(&[
            "random-road",
            FV,
            "--speed",
            "20",
            "--points",
            "800",
            "--tracks",
            t,
        ]))
        .unwrap();
        j["seat_accel_rms"].as_f64().unwrap()
    };
    let (lo, mid, hi) = (rms("independent"), rms("correlated=0.5"), rms("identical"));
    assert!(lo.min(hi) <= mid && mid <= lo.max(hi), "{lo} {mid} {hi}");
    fails(
        &["random-road", FV, "--speed", "20", "--tracks", "correlated=2"],
        &["--tracks: tracks `correlated=2`"],
    );
}

#[test]
fn predict_gives_two_root_a_for_a_constant_power_law() {
    let params = tmp_model(
        "p2.csv",
        "motion,freq_hz,p,chi\nheave,1,2,0.5\nheave,15,2,0.5\npitch,1,2,0.5\npitch,15,2,0.5\nroll,1,2,0.5\nroll,15,2,0.5\n",
    );
    let s = ok(&[
        "predict",
        FV,
        "--stevens",
        params.to_str().unwrap(),
        "--input",
        "all",
        "--f-min",
        "1",
        "--f-max",
        "15",
        "--points",
        "29",
    ]);
    let mut lines = s.lines();
    assert_eq!(
        lines.next().unwrap(),
        "input,freq_hz,accel,accel_rms,dci,dci_rounded,flags,accel_w"
    );
    let mut n = 0;
    for l in lines {
        let c: Vec<&str> = l.split(',').collect();
        let v = |k: usize| -> f64 { c[k].parse().unwrap() };
        let (a, a_rms, d, r) = (v(2), v(3), v(4), v(5));
        // the file declares no stimulus measure, so the r.m.s. is rated: DCI = 2·√(a/√2);
        // printed at full precision (shortest round trip)
        assert!((a_rms - a / 2f64.sqrt()).abs() <= 2e-9 * a, "{l}");
        assert!((d - 2.0 * a_rms.sqrt()).abs() <= 2e-9 * d, "{l}");
        assert!((r - d.round()).abs() < 1e-12);
        assert_eq!(c[6].contains("below_scale"), d < 1.0, "{l}");
        assert_eq!(c[6].contains("above_scale"), d > 5.0, "{l}");
        n += 1;
    }
    assert_eq!(n, 3 * 29);
    // parameters that declare amplitudes rate the amplitude: DCI = 2·√a
    let amp = tmp_model(
        "p2amp.csv",
        "motion,freq_hz,p,chi,stimulus\nheave,1,2,0.5,amplitude\nheave,15,2,0.5,amplitude\n",
    );
    let s = ok(&[
        "predict",
        FV,
        "--stevens",
        amp.to_str().unwrap(),
        "--input",
        "heave",
        "--freqs",
        "5",
    ]);
    let c: Vec<f64> =
        s.lines().nth(1).unwrap().split(',').skip(2).take(3).map(|x| x.parse().unwrap()).collect();
    assert!((c[2] - 2.0 * c[0].sqrt()).abs() <= 2e-9 * c[2], "{s}");
    // one input with a plot: the plot holds only that input (regression: the other two columns
    // were NaN, and the run refused to write)
    let plot = std::env::temp_dir().join(format!("ride-cli-p2-{}.svg", std::process::id()));
    ok(&[
        "predict",
        FV,
        "--stevens",
        params.to_str().unwrap(),
        "--input",
        "pitch",
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert!(std::fs::read_to_string(&plot).unwrap().contains("pitch input"));
}

#[test]
fn predict_and_study_errors_leave_no_output() {
    let dir = std::env::temp_dir().join(format!("ride-cli-pred-{}", std::process::id()));
    let out = dir.join("p.csv");
    let o = out.to_str().unwrap();
    let sp = "fixtures/stevens/synthetic-params.csv";
    fails(&["predict", FV, "--stevens", "fixtures/stevens/none.csv", "--out", o], &["none.csv"]);
    let bad = tmp_model("badp.csv", "motion,freq_hz,chi\nheave,1,0.5\n");
    fails(
        &["predict", FV, "--stevens", bad.to_str().unwrap(), "--out", o],
        &["badp.csv", "missing column `p`"],
    );
    fails(
        &["predict", FV, "--stevens", sp, "--f-min", "0.5", "--f-max", "10", "--out", o],
        &["0.5 Hz is outside", "--extrapolate"],
    );
    fails(&["predict", FV, "--stevens", sp, "--set", "seat.nope=1", "--out", o], &["seat.nope"]);
    fails(
        &["predict", FV, "--stevens", sp, "--velocity", "0", "--out", o],
        &["--velocity", "0: expected a finite velocity amplitude > 0"],
    );
    fails(
        &["predict", FV, "--stevens", sp, "--input", "yaw", "--out", o],
        &["--input: input `yaw`: expected one of heave, pitch, roll, all"],
    );
    // a rotation cannot be rated with a law fitted on m/s²; a wrong name lists the choices
    fails(
        &["predict", FV, "--stevens", sp, "--stimulus", "seat_pitch", "--out", o],
        &["seat_pitch", "rotational acceleration (rad/s2)", "unit = m/s2", "seat_bounce"],
    );
    fails(
        &["predict", FV, "--stevens", sp, "--stimulus", "seat", "--out", o],
        &["`seat`", "expected one of", "seat_bounce", "body_heave"],
    );
    // the quarter car: heave at its one wheel, `seat` by default, its own DOFs listed
    let q = ok(&["predict", MX, "--stevens", sp, "--freqs", "2,5", "--format", "json"]);
    let q: serde_json::Value = serde_json::from_str(&q).unwrap();
    assert_eq!(q["stimulus"], "seat");
    assert_eq!(q["weighting"], "Wk");
    assert_eq!(q["curves"].as_array().unwrap().len(), 1);
    fails(
        &["predict", MX, "--stevens", sp, "--stimulus", "seat_bounce", "--out", o],
        &["`seat_bounce`", "expected one of wheel, body, seat"],
    );
    fails(&["predict", MX, "--stevens", sp, "--input", "pitch", "--out", o], &["heave input only"]);
    assert!(!out.exists(), "a failed run leaves no output file");
    ok(&[
        "predict",
        FV,
        "--stevens",
        sp,
        "--f-min",
        "0.5",
        "--f-max",
        "10",
        "--extrapolate",
        "--out",
        o,
    ]);
    assert!(std::fs::read_to_string(&out).unwrap().contains("freq_outside_fit"));
    let study = tmp_model("s.toml", "[study]\nvehicle = \"x.toml\"\n");
    fails(
        &["study", study.to_str().unwrap(), "--out", dir.join("s.csv").to_str().unwrap()],
        &["s.toml", "missing field `stevens`"],
    );
    assert!(!dir.join("s.csv").exists());
    let s = ok(&[
        "study",
        "fixtures/studies/seat-variants.toml",
        "--summary",
        dir.join("s.json").to_str().unwrap(),
    ]);
    assert!(s.starts_with("variant,freq_hz,accel,accel_rms,accel_w,dci,dci_rounded,flags\n"));
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("s.json")).unwrap()).unwrap();
    assert_eq!(j["variants"].as_array().unwrap().len(), 3);
}

#[test]
fn calibrate_writes_a_commented_vehicle_file_that_hits_the_targets() {
    let dir = std::env::temp_dir().join(format!("ride-cli-cal-{}", std::process::id()));
    let out = dir.join("car.toml");
    let o = out.to_str().unwrap();
    let args = [
        "calibrate",
        FV,
        "--free",
        "seat.mount_half_spacing_y",
        "--target",
        "seat_roll=4.5",
        "--set",
        "seat.mass=90",
        "--write",
        o,
    ];
    ok(&args);
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(
        text.contains("# r_r, m (identified")
            && text.contains("calibration = \"seat.mount_half_spacing_y identified")
    );
    assert!(text.contains("mass = 90.0"), "the --set override is kept");
    let j: serde_json::Value =
        serde_json::from_str(&ok(&["modes", o, "--format", "json"])).unwrap();
    let roll = j["modes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["dominant_dof"] == "seat_roll")
        .unwrap()["natural_freq_hz"]
        .as_f64()
        .unwrap();
    assert!((roll - 4.5).abs() < 1e-3, "{roll}");
    let bad = dir.join("bad.toml");
    fails(
        &[
            "calibrate",
            FV,
            "--free",
            "seat.mount_half_spacing_y",
            "--target",
            "seat_roll=400",
            "--write",
            bad.to_str().unwrap(),
        ],
        &["not reached"],
    );
    assert!(!bad.exists());
}

#[test]
fn a_study_reports_road_metrics_per_variant() {
    let dir = std::env::temp_dir().join(format!("ride-cli-study-road-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let study = dir.join("road.toml");
    let root = root();
    std::fs::write(
        &study,
        format!(
            "[study]\nvehicle = \"{}\"\nstevens = \"{}\"\nf_min = 2.0\nf_max = 4.0\npoints = 3\nmetrics = [\"suspension_travel_rms.max\", \"tyre_load_ratio.fl\"]\n[study.road]\nclass = \"C\"\nspeed = 20.0\n[[factor]]\nkey = \"front.damping\"\nvalues = [2000.0, 6000.0]\n",
            root.join(FV).display(),
            root.join("fixtures/stevens/synthetic-params.csv").display()
        ),
    )
    .unwrap();
    let summary = dir.join("s.json");
    ok(&["study", study.to_str().unwrap(), "--summary", summary.to_str().unwrap()]);
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&summary).unwrap()).unwrap();
    let v = j["variants"].as_array().unwrap();
    assert_eq!(v.len(), 3);
    let travel = |k: usize| v[k]["metrics"]["suspension_travel_rms.max"].as_f64().unwrap();
    // more front damping, less front travel: the worst corner does not grow
    assert!(travel(2) <= travel(1) * 1.0001, "{} {}", travel(1), travel(2));
    std::fs::write(
        &study,
        std::fs::read_to_string(&study).unwrap().replace("tyre_load_ratio.fl", "grip"),
    )
    .unwrap();
    fails(&["study", study.to_str().unwrap()], &["study.metrics", "metric `grip`"]);
}

#[test]
fn iso2631_evaluate_measured_accelerations() {
    // a steady 4 Hz sine of amplitude 1.5 m/s² sampled at 1 kHz: a_w = |Wk(4 Hz)|·1.5/√2, and
    // the vibration total value of x, y, z
    let mut text = String::from("time_s,az,ax\n");
    for i in 0..20_000 {
        let t = i as f64 / 1000.0;
        let az = 1.5 * (2.0 * std::f64::consts::PI * 4.0 * t).sin();
        text.push_str(&format!("{t},{az},{}\n", 0.3 * az));
    }
    let p = tmp_model("acc.csv", &text);
    let j: serde_json::Value =
        serde_json::from_str(&ok(&["iso2631", "evaluate", p.to_str().unwrap(), "--column", "az"]))
            .unwrap();
    // ISO 8041-1 Annex B, band 6 (3.981 Hz): |Wk| = 0.9648; at 4 Hz within 1 %
    assert!((j["a_w"].as_f64().unwrap() / (0.9648 * 1.5 / 2f64.sqrt()) - 1.0).abs() < 0.01, "{j}");
    for k in ["peak", "crest_factor", "mtvv", "vdv", "duration_s", "fs_hz", "flags"] {
        assert!(!j[k].is_null(), "{k}");
    }
    let v: serde_json::Value = serde_json::from_str(&ok(&[
        "iso2631",
        "evaluate",
        p.to_str().unwrap(),
        "--column",
        "x=ax,z=az",
    ]))
    .unwrap();
    let (x, z) = (v["axes"][0]["a_w"].as_f64().unwrap(), v["axes"][1]["a_w"].as_f64().unwrap());
    assert!((v["a_v"].as_f64().unwrap() - (x * x + z * z).sqrt()).abs() < 1e-12);
    // bad input: a missing column, non-uniform time, too coarse a rate, shorter than τ
    fails(
        &["iso2631", "evaluate", p.to_str().unwrap(), "--column", "ay"],
        &["acc.csv", "no column `ay`"],
    );
    let gap = tmp_model("gap.csv", "time_s,az\n0,1\n0.001,1\n0.003,1\n0.004,1\n");
    fails(
        &["iso2631", "evaluate", gap.to_str().unwrap(), "--column", "az"],
        &["gap.csv", "uniform"],
    );
    let slow = tmp_model("slow.csv", "time_s,az\n0,1\n0.01,1\n0.02,1\n");
    fails(
        &["iso2631", "evaluate", slow.to_str().unwrap(), "--column", "az"],
        &["100 Hz", "200 Hz"],
    );
    let short = tmp_model("short.csv", &text.lines().take(300).collect::<Vec<_>>().join("\n"));
    fails(&["iso2631", "evaluate", short.to_str().unwrap(), "--column", "az"], &["shorter than"]);
}

#[test]
fn profiles_and_simulation_over_a_bump() {
    let dir = std::env::temp_dir().join(format!("ride-cli-sim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bump = dir.join("bump.csv");
    ok(&[
        "profile",
        "--kind",
        "bump",
        "--height",
        "0.05",
        "--width",
        "1",
        "--at",
        "5",
        "--length",
        "20",
        "--dx",
        "0.01",
        "--out",
        bump.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(&bump).unwrap();
    assert!(text.starts_with("distance_m,left_m,right_m\n") && text.lines().count() == 2002);
    let j: serde_json::Value = serde_json::from_str(&ok(&[
        "simulate",
        MX,
        "--profile",
        bump.to_str().unwrap(),
        "--speed",
        "10",
    ]))
    .unwrap();
    // the run lasts until the axle leaves the 20 m profile at 10 m/s
    assert!((j["duration_s"].as_f64().unwrap() - 2.0).abs() < 2e-3, "{j}");
    for k in ["a_w", "vdv", "mtvv", "crest_factor", "peak", "rms"] {
        assert!(j["seat_accel"][k].as_f64().unwrap() > 0.0, "{k}");
    }
    let csv = ok(&[
        "simulate",
        MX,
        "--profile",
        bump.to_str().unwrap(),
        "--speed",
        "10",
        "--format",
        "csv",
    ]);
    assert!(
        csv.starts_with(
            "time_s,wheel,body,seat,seat_accel,body_accel,floor_accel,suspension_travel,tyre_force,\
             contact\n"
        ),
        "{}",
        &csv[..80]
    );
    // an ISO 8608 road with its columns, and bad input
    let road = ok(&[
        "profile", "--kind", "iso8608", "--class", "C", "--length", "50", "--dx", "0.1", "--seed",
        "7",
    ]);
    assert_eq!(road.lines().count(), 502);
    let bad = tmp_model("bad-profile.csv", "distance_m,elevation_m\n0,0\n1,0\n0.5,0\n");
    fails(
        &["simulate", MX, "--profile", bad.to_str().unwrap(), "--speed", "10"],
        &["bad-profile.csv", "line 4", "does not increase"],
    );
    let cols = tmp_model("cols.csv", "x,z\n0,0\n1,0\n");
    fails(
        &["simulate", MX, "--profile", cols.to_str().unwrap(), "--speed", "10"],
        &["cols.csv", "distance_m"],
    );
    fails(
        &["simulate", MX, "--profile", bump.to_str().unwrap(), "--speed", "10", "--dt", "0.01"],
        &["--dt", "200 Hz"],
    );
    fails(
        &["simulate", MX, "--profile", bump.to_str().unwrap(), "--speed=-1"],
        &["--speed", "speed = -1"],
    );
}

#[test]
fn a_closed_pipe_ends_quietly() {
    // `ride frf … | head -1`: the reader closes the pipe; ride exits 0 with nothing on stderr
    use std::io::Read;
    let mut child = Command::new(env!("CARGO_BIN_EXE_ride"))
        .current_dir(root())
        .args(["frf", FV, "--points", "100000"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 16];
    child.stdout.take().unwrap().read_exact(&mut first).unwrap();
    // dropping stdout closes the pipe
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(out.stderr.is_empty(), "{}", String::from_utf8_lossy(&out.stderr));
}

#[test]
fn every_json_result_declares_its_units() {
    let sp = "fixtures/stevens/synthetic-params.csv";
    let runs: [&[&str]; 6] = [
        &["frf", FV, "--points", "5", "--format", "json"],
        &["modes", FV, "--format", "json"],
        &[
            "sweep",
            MX,
            "--param",
            "suspension.damping=1000:2000:500",
            "--output",
            "seat",
            "--points",
            "20",
            "--format",
            "json",
        ],
        &["predict", FV, "--stevens", sp, "--points", "5", "--format", "json"],
        &["decompose", "0.01", "0", "0", "0.01", "--track", "1.5", "--wheelbase", "2.7"],
        &["study", "fixtures/studies/seat-variants.toml"],
    ];
    for args in runs {
        let j: serde_json::Value = serde_json::from_str(&ok(args)).unwrap();
        let units = j["units"].as_object().unwrap_or_else(|| panic!("ride {args:?}: no units"));
        assert!(!units.is_empty(), "ride {args:?}");
        assert!(units.values().all(|u| !u.as_str().unwrap().is_empty()), "ride {args:?}");
    }
}

#[test]
fn a_study_of_many_variants_plots_its_summary() {
    // 5 × 3 combinations: peak and mean DCI against front.damping, one pair per seat damping
    let (dir, study) = factor_study(
        "study-plot",
        "f_min = 2.0\nf_max = 12.0\npoints = 6",
        &[
            ("front.damping", "2000.0, 3000.0, 4000.0, 5000.0, 6000.0"),
            ("seat.mount_damping", "200.0, 300.0, 500.0"),
        ],
    );
    let svg = dir.join("s.svg");
    ok(&["study", study.to_str().unwrap(), "--plot", svg.to_str().unwrap()]);
    let svg = std::fs::read_to_string(svg).unwrap();
    assert!(svg.contains("peak and mean DCI against front.damping"), "summary plot");
    for v in ["200", "300", "500"] {
        assert!(svg.contains(&format!("peak DCI, seat.mount_damping={v}<")), "{v}");
    }
    assert_eq!(svg.matches("<polyline").count(), 3, "one peak line per seat damping");
}

/// Issue 14, class 6: work and input are bounded, with the limit and how to raise it named.
#[test]
fn class6_work_and_input_are_bounded() {
    // 10⁵ values × 10⁶ frequencies = 10¹¹ solves: refused at once
    fails(
        &[
            "sweep",
            FV,
            "--param",
            "front.damping=1:100000:1",
            "--points",
            "1000000",
            "--output",
            "seat_bounce",
        ],
        &["1.000e11 solves", "limit of 2.000e8", "RIDE_MAX_WORK"],
    );
    let o = Command::new(env!("CARGO_BIN_EXE_ride"))
        .current_dir(root())
        .env("RIDE_MAX_WORK", "10")
        .args(["sweep", MX, "--param", "suspension.damping=1000:2000:500", "--output", "wheel"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("limit of 1.000e1"));
    // a plot shows what a screen can: 10⁵ frequencies of 10 DOFs draw in well under 1 MB (the
    // plot writer keeps each pixel column's extremes; it wrote 119 MB at 10⁶ points before)
    let d = tempfile::tempdir().unwrap();
    let (csv, svg) = (d.path().join("f.csv"), d.path().join("f.svg"));
    let args = ["frf", FV, "--points", "100000", "--out", csv.to_str().unwrap()];
    ok(&[&args[..], &["--plot", svg.to_str().unwrap()]].concat());
    let size = std::fs::metadata(&svg).unwrap().len();
    assert!(size < 1_000_000, "{size} bytes of SVG");
    // an endless input file fails after 512 MiB, not after memory runs out
    if Path::new("/dev/zero").exists() {
        fails(&["frf", "/dev/zero"], &["/dev/zero", "larger than 512 MiB"]);
    }
}

/// Issue 14, classes 7 and 8: values outside the physical range are refused with the range, and
/// numbers are printed as typed (1e308, not 309 digits); the phase of a weighting survives
/// underflow.
#[test]
fn class7_parameters_outside_the_physical_range_are_refused() {
    fails(
        &["modes", FV, "--set", "front.tyre_stiffness=1e20"],
        &["front.tyre_stiffness = 1e20", "at most 1e12 N/m"],
    );
    fails(&["frf", FV, "--set", "front.damping=1e308"], &["front.damping = 1e308", "1e9 N·s/m"]);
    fails(&["modes", FV, "--set", "seat.x=1e6"], &["seat.x = 1000000", "1e3 m"]);
    fails(
        &["decompose", "0.01", "0.02", "0.03", "0.04", "--track", "1e300", "--wheelbase", "2.7"],
        &["track = 1e300", "at most 1000 m"],
    );
    let w = ok(&["iso2631", "weighting", "--curve", "Wk", "--freqs", "1e-170"]);
    assert_eq!(w.lines().nth(1), Some("1e-170,0,180"), "{w}");
}

/// Issue 14, class 8: errors name the right thing, and a file that is not TOML is not echoed.
#[test]
fn class8_errors_name_the_key_and_echo_nothing() {
    let d = tempfile::tempdir().unwrap();
    let secret = d.path().join("secret.txt");
    std::fs::write(&secret, "root:x:0:0:secret-line\n").unwrap();
    let o = ride(&["study", secret.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("line 1, column 5") && err.contains("not valid TOML"), "{err}");
    assert!(!err.contains("secret-line"), "the file's text was echoed: {err}");
    fails(&["frf", secret.to_str().unwrap()], &["not valid TOML"]);
    fails(
        &["random-road", FV, "--speed", "20", "--gd-n0", "1e308"],
        &["--gd-n0", "gd_n0 = 1e308", "at most 1 m³"],
    );
    // a study's own keys are named as keys of its file, not as flags
    let st = d.path().join("study.toml");
    let text = std::fs::read_to_string(root().join("fixtures/studies/seat-variants.toml"))
        .unwrap()
        .replace("velocity = 0.05", "velocity = -1.0")
        .replace("../vehicles/", &format!("{}/fixtures/vehicles/", root().display()))
        .replace("../stevens/", &format!("{}/fixtures/stevens/", root().display()));
    std::fs::write(&st, text).unwrap();
    fails(&["study", st.to_str().unwrap()], &["study.toml: study.velocity = -1"]);
}

/// Issue 14, class 1: a file name that is not UTF-8 was a panic (exit 101) with JSON output.
#[cfg(unix)]
#[test]
fn class1_a_non_utf8_file_name_is_a_clean_error() {
    use std::os::unix::ffi::OsStrExt;
    let d = tempfile::tempdir().unwrap();
    let car = d.path().join(std::ffi::OsStr::from_bytes(b"\xff.toml"));
    std::fs::copy(root().join(FV), &car).unwrap();
    for cmd in [
        &["frf", "--freqs", "1"][..],
        &["predict", "--stevens", "fixtures/stevens/synthetic-params.csv", "--freqs", "2"],
        &["random-road", "--speed", "20", "--points", "50"],
    ] {
        let o = Command::new(env!("CARGO_BIN_EXE_ride"))
            .current_dir(root())
            .arg(cmd[0])
            .arg(&car)
            .args(&cmd[1..])
            .args(["--format", "json"])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{cmd:?}: {err}");
        assert!(err.contains("not valid UTF-8") && err.contains("--format csv"), "{err}");
    }
    // CSV has no file names in it: it works
    let o = Command::new(env!("CARGO_BIN_EXE_ride"))
        .current_dir(root())
        .args(["frf".as_ref(), car.as_os_str(), "--freqs".as_ref(), "1".as_ref()])
        .output()
        .unwrap();
    assert!(o.status.success());
}

/// Parallel over frequencies and designs, yet the same bytes whatever the thread count.
#[test]
fn output_bytes_are_identical_for_1_2_and_7_threads() {
    let runs: [&[&str]; 5] = [
        &["frf", FV, "--points", "2000", "--format", "json"],
        &[
            "sweep",
            FV,
            "--param",
            "front.damping=500:6000:500",
            "--points",
            "300",
            "--output",
            "seat_bounce",
        ],
        &["study", "fixtures/studies/seat-variants.toml"],
        &["random-road", FV, "--speed", "20", "--points", "400"],
        &["predict", FV, "--stevens", "fixtures/stevens/synthetic-params.csv", "--format", "json"],
    ];
    for args in runs {
        let out = |threads: &str| {
            let o = Command::new(env!("CARGO_BIN_EXE_ride"))
                .current_dir(root())
                .env("RAYON_NUM_THREADS", threads)
                .args(args)
                .output()
                .unwrap();
            assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
            o.stdout
        };
        let one = out("1");
        assert!(!one.is_empty());
        assert!(out("2") == one && out("7") == one, "{args:?} differs with the thread count");
    }
}

#[test]
fn static_reports_each_corner_and_warns_of_unit_slips() {
    let j: serde_json::Value = serde_json::from_str(&ok(&[
        "static",
        "fixtures/vehicles/full-vehicle-nonlinear.toml",
        "--format",
        "json",
    ]))
    .unwrap();
    let corners = j["corners"].as_array().unwrap();
    assert_eq!(corners.len(), 4);
    // Table 4's weight, (940 + 80 + 2·42 + 2·35)·9.81 N, shared by the four tyres
    let total: f64 = corners.iter().map(|c| c["wheel_load_n"].as_f64().unwrap()).sum();
    assert!((total - 1174.0 * 9.81).abs() < 1e-6 * total, "{total}");
    assert_eq!(corners[0]["bump_stop_clearance_m"].as_f64(), Some(0.04));
    assert!(j["warnings"].as_array().unwrap().is_empty());
    // a front spring typed in kN/m: ride frequency and sag warn, the command still answers
    let o = ride(&["static", FV, "--set", "front.spring_stiffness=28"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success() && err.contains("warning: fl: ride frequency 0.05 Hz"), "{err}");
}

#[test]
fn random_road_linearises_damper_curves_and_says_how() {
    let nl = "fixtures/vehicles/full-vehicle-nonlinear.toml";
    let o = ride(&["random-road", nl, "--class", "C", "--speed", "25", "--format", "json"]);
    assert!(o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("statistically linearised"), "{err}");
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let lin = &j["linearisation"];
    assert_eq!(lin["method"], "statistical");
    // the digressive curves give less than their 0.1 m/s secants at the road's rates
    let front = lin["c_eq"]["front"].as_f64().unwrap();
    assert!(front < lin["c_secant"]["front"].as_f64().unwrap() && front > 1000.0, "{lin}");
    assert!(lin["damper_velocity_rms"]["rl"].as_f64().unwrap() > 0.0);
    // an explicit --linearise-velocity takes the secant there, and the output has no block
    let o = ride(&[
        "random-road",
        nl,
        "--class",
        "C",
        "--speed",
        "25",
        "--linearise-velocity",
        "0.3",
        "--format",
        "json",
    ]);
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(j.get("linearisation").is_none());
    assert!(String::from_utf8_lossy(&o.stderr).contains("linearised at 0.3 m/s"));
}

#[test]
fn a_run_the_seat_never_feels_is_zeros_not_an_error() {
    // the quarter car runs on the left track: a bump on the right one never reaches it
    let p = tmp_model("right-bump.csv", "");
    let _ = std::fs::remove_file(&p);
    ok(&[
        "profile",
        "--kind",
        "bump",
        "--track",
        "right",
        "--length",
        "20",
        "--out",
        p.to_str().unwrap(),
    ]);
    let j: serde_json::Value = serde_json::from_str(&ok(&[
        "simulate",
        MX,
        "--profile",
        p.to_str().unwrap(),
        "--speed",
        "10",
    ]))
    .unwrap();
    let seat = &j["seat_accel"];
    for k in ["a_w", "peak", "peak_unweighted", "crest_factor", "vdv", "msdv"] {
        assert_eq!(seat[k].as_f64(), Some(0.0), "{k}: {seat}");
    }
    assert_eq!(seat["flags"]["crest_factor_above_9"], false);
}

#[test]
fn health_takes_the_dominant_axis_and_the_daily_exposure() {
    // x at 2 Hz, z at 6 Hz, 200 s at 500 Hz: 1.4·a_wx ≈ 0.70 beats a_wz ≈ 0.67
    let mut text = String::from("time_s,ax,az\n");
    for i in 0..100_000 {
        let t = i as f64 / 500.0;
        let (x, z) = (0.8 * (4.0 * PI * t).sin(), 0.9 * (12.0 * PI * t).sin());
        text.push_str(&format!("{t},{x},{z}\n"));
    }
    let p = tmp_model("health.csv", &text);
    let args = ["iso2631", "evaluate", p.to_str().unwrap(), "--column", "x=ax,z=az"];
    let j: serde_json::Value =
        serde_json::from_str(&ok(&[&args[..], &["--exposure-hours", "8"]].concat())).unwrap();
    let h = &j["health"];
    assert_eq!(h["dominant_axis"], "x");
    let ax = &j["axes"][0];
    assert_eq!(ax["k"].as_f64(), Some(1.4));
    // A(8) = 1.4·a_wx·√(8/8); the exposure's VDV = 1.4·VDV_x·(8 h / 200 s)^¼
    let a8 = h["exposure"]["a8"].as_f64().unwrap();
    assert!((a8 - 1.4 * ax["a_w"].as_f64().unwrap()).abs() < 1e-12);
    let vdv = h["exposure"]["vdv_exposure"].as_f64().unwrap();
    let want = 1.4 * ax["vdv"].as_f64().unwrap() * (8.0 * 3600.0 / 200.0_f64).powf(0.25);
    assert!((vdv - want).abs() < 1e-9 * want, "{vdv} vs {want}");
    assert_eq!(h["exposure"]["a8_above_action"], true);
    assert_eq!(h["exposure"]["a8_above_limit"], false);
    // health has no vector sum; comfort keeps k = 1 and a_v
    assert!(j.get("a_v").is_none());
    let c: serde_json::Value = serde_json::from_str(&ok(&args)).unwrap();
    assert!(c.get("health").is_none() && c["a_v"].as_f64().unwrap() > 0.0);
    assert_eq!(c["axes"][0]["k"].as_f64(), Some(1.0));
}

#[test]
fn seat_of_measured_records_is_the_ratio_of_the_two_a_w() {
    // a floor at 1 m/s² amplitude and a seat at 1.3 m/s², both at 5 Hz: SEAT 130 %
    let mut text = String::from("time_s,seat,floor\n");
    for i in 0..20_000 {
        let t = i as f64 / 500.0;
        let f = (10.0 * PI * t).sin();
        text.push_str(&format!("{t},{},{f}\n", 1.3 * f));
    }
    let p = tmp_model("seat-floor.csv", &text);
    let j: serde_json::Value = serde_json::from_str(&ok(&[
        "iso2631",
        "evaluate",
        p.to_str().unwrap(),
        "--seat",
        "seat",
        "--floor",
        "floor",
    ]))
    .unwrap();
    let seat = j["seat_effective_amplitude_transmissibility"].as_f64().unwrap();
    assert!((seat - 130.0).abs() < 1e-9, "{seat}");
    assert_eq!(j["axes"][0]["axis"], "seat");
    fails(&["iso2631", "evaluate", p.to_str().unwrap(), "--seat", "seat"], &["--floor"]);
}

#[test]
fn roughness_classifies_a_generated_road_and_plots_its_psd() {
    let dir = std::env::temp_dir().join(format!("ride-cli-rough-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let road = dir.join("d.csv");
    let r = road.to_str().unwrap();
    ok(&["profile", "--kind", "iso8608", "--class", "D", "--length", "1000", "--out", r]);
    let svg = dir.join("psd.svg");
    let j: serde_json::Value = serde_json::from_str(&ok(&[
        "roughness",
        r,
        "--format",
        "json",
        "--plot",
        svg.to_str().unwrap(),
    ]))
    .unwrap();
    for side in ["left", "right"] {
        let p = &j[side]["psd"];
        assert_eq!(p["class"], "D", "{side}: {j}");
        // class D: G_d(n0) = 1024e-6 m³ (ISO 8608 geometric mean), within 15 % on 1 km
        let gd = p["gd_n0_w2"].as_f64().unwrap();
        assert!((gd / 1024e-6 - 1.0).abs() < 0.15, "{side}: {gd}");
        assert!(j[side]["iri_m_per_km"].as_f64().unwrap() > 0.0);
    }
    assert_eq!(j["units"]["iri_m_per_km"], "m/km (ASTM E1926, 80 km/h)");
    assert!(std::fs::read_to_string(&svg).unwrap().contains("class D"));
    let table = ok(&["roughness", r]);
    assert!(table.starts_with("track") && table.lines().count() == 3, "{table}");
    // too short for the IRI: the error names the length and what is needed
    let short = dir.join("short.csv");
    std::fs::write(&short, "distance_m,elevation_m\n0,0\n1,0.01\n2,0\n").unwrap();
    fails(&["roughness", short.to_str().unwrap()], &["short.csv: profile length = 2", "11 m"]);
}

#[test]
fn an_opencrg_road_is_read_as_a_profile_and_driven() {
    let crg = "fixtures/roads/asam/handmade_straight.crg";
    let csv =
        ok(&["profile", "--from", crg, "--lateral-offsets", "0.5,1.0", "--track-offset", "0.25"]);
    let rows: Vec<Vec<f64>> =
        csv.lines().skip(1).map(|l| l.split(',').map(|c| c.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 23);
    // row 2 of the file: 0.0111111 at v = 0 only; the left track at v = 0.75 (halfway between
    // 0.5 and 1.0: 0), the right at v = −0.75 (0)
    assert_eq!(rows[1], vec![1.0, 0.0, 0.0]);
    // row 4: 0.0111111 from v = −1 to 1: both tracks on it
    assert_eq!(rows[3], vec![3.0, 0.0111111, 0.0111111]);
    let j: serde_json::Value = serde_json::from_str(&ok(&[
        "simulate",
        "fixtures/vehicles/quarter-car-kelvin-voigt.toml",
        "--road",
        crg,
        "--speed",
        "5",
    ]))
    .unwrap();
    assert!(j["seat_accel"]["a_w"].as_f64().unwrap() > 0.0);
    fails(
        &["profile", "--from", crg, "--lateral-offsets", "2,2"],
        &["handmade_straight.crg", "lateral offset = 2", "-1.5 to 1.5 m"],
    );
    fails(&["profile", "--from", "fixtures/vehicles/full-vehicle.toml"], &["not an OpenCRG file"]);
}

#[test]
fn plot_titles_name_the_vehicle_by_its_meta_name_not_its_path() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("modes.svg");
    let model = root().join("fixtures/vehicles/full-vehicle.toml");
    ok(&["modes", model.to_str().unwrap(), "--plot", svg.to_str().unwrap(), "--format", "csv"]);
    let text = std::fs::read_to_string(&svg).unwrap();
    // fixtures/vehicles/full-vehicle.toml: [meta] name
    assert!(text.contains("Table 4 vehicle with seat-occupant: modes"), "{text:.400}");
    assert!(!text.contains("full-vehicle.toml"));
}
