//! `cargo xtask bench-compare [--runs N]`: `ride sweep` against the numpy implementation of the
//! same sweep in `bench/numpy/sweep.py`, as whole processes, in one run (issue 11); then
//! `ride optimize` and `ride pareto` against scipy's SLSQP on the independent numpy model of
//! `bench/numpy/optimize.py` (issue 24).
//!
//! It builds `ride` in release mode, makes a Python virtual environment with numpy and scipy in
//! `target/bench-venv` (once), checks that the two programs give the same results (the Python
//! scripts compare them), then times each case, alternating the programs: each sweep `--runs`
//! times (default 15), each optimisation 3 times (scipy's front takes seconds a run), and
//! prints the medians and their ratios as Markdown tables.
//!
//! Timing is this driver's only job: the numbers, and their agreement, come from the two
//! programs.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

/// numpy as pinned for the comparison in `docs/performance.md`.
const NUMPY: &str = "numpy==2.4.6";

/// scipy as pinned for the optimiser comparison in `docs/performance.md`.
const SCIPY: &str = "scipy==1.17.1";

/// The optimiser cases: a name, and the argument list both `ride` and `optimize.py` take.
const OPTIMA: [(&str, &[&str]); 3] = [
    (
        "quarter-car optimum of docs/design.md (damping, travel ≤ 10 mm)",
        &[
            "optimize",
            "fixtures/vehicles/quarter-car-maxwell.toml",
            "--free",
            "suspension.damping=300:6000",
            "--objective",
            "seat_accel_rms",
            "--constraint",
            "suspension_travel_rms<=0.01",
            "--class",
            "C",
            "--speed",
            "20",
        ],
    ),
    (
        "the same over issue 24's three conditions, weights 0.3, 0.5, 0.2",
        &[
            "optimize",
            "fixtures/vehicles/quarter-car-maxwell.toml",
            "--free",
            "suspension.damping=300:6000",
            "--objective",
            "seat_accel_rms",
            "--constraint",
            "suspension_travel_rms<=0.01",
            "--condition",
            "class=C,speed=15",
            "--condition",
            "class=C,speed=25",
            "--condition",
            "class=B,speed=35",
            "--weights",
            "0.3,0.5,0.2",
        ],
    ),
    (
        "quarter-car front, damping and spring, seat against travel, 10 designs",
        &[
            "pareto",
            "fixtures/vehicles/quarter-car-maxwell.toml",
            "--free",
            "suspension.damping=300:6000",
            "--free",
            "suspension.stiffness=20000:80000",
            "--objectives",
            "seat_accel_rms,suspension_travel_rms",
            "--designs",
            "10",
            "--class",
            "C",
            "--speed",
            "20",
        ],
    ),
];

struct Case {
    name: &'static str,
    model: &'static str,
    param: &'static str,
    output: &'static str,
}

const CASES: [Case; 2] = [
    Case {
        name: "full vehicle (10 DOF, 4 Maxwell corners)",
        model: "fixtures/vehicles/full-vehicle.toml",
        param: "front.damping=500:6000:10",
        output: "seat_bounce",
    },
    Case {
        name: "quarter car (3 DOF, Maxwell corner)",
        model: "fixtures/vehicles/quarter-car-maxwell.toml",
        param: "suspension.damping=500:6000:10",
        output: "seat",
    },
];

/// The grid of issue 11's sweep.
const GRID: [&str; 6] = ["--f-min", "0.5", "--f-max", "30", "--points", "2000"];

pub fn run(root: &Path, args: &[String]) -> Result<(), String> {
    let runs = parse_runs(args)?;
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    status(
        Command::new(cargo).current_dir(root).args([
            "build",
            "--quiet",
            "--release",
            "-p",
            "ride-cli",
        ]),
        "cargo build --release -p ride-cli",
    )?;
    let tools = Tools {
        root: root.to_path_buf(),
        ride: target.join("release/ride"),
        python: venv(&target.join("bench-venv"))?,
        script: root.join("bench/numpy/sweep.py"),
        scratch: target.join("bench-compare"),
    };
    std::fs::create_dir_all(&tools.scratch)
        .map_err(|e| format!("{}: {e}", tools.scratch.display()))?;
    println!(
        "| sweep (551 variants × 2000 frequencies, peak refined) | ride, 2 threads | ride, 1 thread | numpy | numpy, compute only | numpy ÷ ride (2 threads) | 2 threads ÷ 1 |"
    );
    println!("|---|---|---|---|---|---|---|");
    for case in &CASES {
        let m = compare(&tools, case, runs)?;
        println!(
            "| {} | {:.3} s | {:.3} s | {:.3} s | {:.3} s | {:.1}× | {:.2}× |",
            case.name,
            m.two,
            m.one,
            m.numpy,
            m.numpy_compute,
            m.numpy / m.two,
            m.one / m.two
        );
    }
    println!(
        "\nMedians of {runs} runs each, whole processes (start-up, file reading and output included); \
         numpy's compute-only time is the script's own, after its imports and the file reading."
    );
    let script = tools.root.join("bench/numpy/optimize.py");
    println!(
        "\n| optimisation | ride | scipy SLSQP | SLSQP, compute only | scipy ÷ ride | compute only ÷ ride |"
    );
    println!("|---|---|---|---|---|---|");
    for (name, args) in OPTIMA {
        let m = compare_optimum(&tools, &script, args)?;
        println!(
            "| {name} | {:.3} s | {:.3} s | {:.3} s | {:.1}× | {:.1}× |",
            m.ride,
            m.scipy,
            m.scipy_compute,
            m.scipy / m.ride,
            m.scipy_compute / m.ride
        );
    }
    println!(
        "\nMedians of {OPTIMISATION_RUNS} runs each, whole processes; SLSQP's compute-only time is \
         the script's own, after its imports."
    );
    Ok(())
}

/// Runs of each optimiser case.
const OPTIMISATION_RUNS: usize = 3;

/// Median times of one optimiser case, seconds.
struct OptimumMedians {
    ride: f64,
    scipy: f64,
    scipy_compute: f64,
}

/// Checks that ride and `optimize.py` agree on one optimiser case, then times them.
fn compare_optimum(t: &Tools, script: &Path, args: &[&str]) -> Result<OptimumMedians, String> {
    let ext = if args[0] == "pareto" { "csv" } else { "json" };
    let out = t.scratch.join(format!("{}-{}.{ext}", args[0], args.len()));
    let out = out.display().to_string();
    let ride_args: Vec<&str> = args.iter().copied().chain(["--out", out.as_str()]).collect();
    let scipy_args: Vec<String> = std::iter::once(script.display().to_string())
        .chain(args.iter().map(|a| a.to_string()))
        .chain(["--check-against".to_string(), out.clone()])
        .collect();
    time(Command::new(&t.ride).current_dir(&t.root).args(&ride_args))?;
    let check = Command::new(&t.python)
        .current_dir(&t.root)
        .args(&scipy_args)
        .stdout(Stdio::null())
        .output()
        .map_err(|e| format!("cannot run {}: {e}", t.python.display()))?;
    let said = String::from_utf8_lossy(&check.stderr);
    eprintln!(
        "{}: {}",
        args[0],
        said.lines().find(|l| l.starts_with("agreement")).unwrap_or(&said)
    );
    if !check.status.success() {
        return Err(format!("`ride {}`: ride and scipy disagree", args.join(" ")));
    }
    let (mut two, mut np, mut np_compute) = (vec![], vec![], vec![]);
    for _ in 0..OPTIMISATION_RUNS {
        two.push(time(Command::new(&t.ride).current_dir(&t.root).args(&ride_args))?.0);
        let (wall, stderr) = time(Command::new(&t.python).current_dir(&t.root).args(&scipy_args))?;
        np.push(wall);
        np_compute.push(
            stderr
                .lines()
                .find_map(|l| l.strip_prefix("compute_s=")?.trim().parse::<f64>().ok())
                .ok_or("the scipy script did not report compute_s")?,
        );
    }
    Ok(OptimumMedians { ride: median(two), scipy: median(np), scipy_compute: median(np_compute) })
}

/// `--runs N`, default 15 (medians of fewer runs move by ±15 % on this shared machine).
fn parse_runs(args: &[String]) -> Result<usize, String> {
    let mut runs = 15usize;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--runs" => {
                runs = it
                    .next()
                    .and_then(|n| n.parse().ok())
                    .filter(|&n| n >= 1)
                    .ok_or("--runs needs a whole number ≥ 1")?
            }
            other => return Err(format!("bench-compare: unknown argument `{other}`")),
        }
    }
    Ok(runs)
}

/// The programs and folders of one comparison.
struct Tools {
    root: PathBuf,
    ride: PathBuf,
    python: PathBuf,
    script: PathBuf,
    scratch: PathBuf,
}

/// Median times of one case, seconds.
struct Medians {
    two: f64,
    one: f64,
    numpy: f64,
    numpy_compute: f64,
}

/// Checks that the two programs agree on `case`, then times them.
fn compare(t: &Tools, case: &Case, runs: usize) -> Result<Medians, String> {
    let ride_args: Vec<String> = ["sweep", case.model, "--param", case.param, "--input", "heave"]
        .into_iter()
        .chain(["--output", case.output, "--reduce", "peak"])
        .chain(GRID)
        .map(String::from)
        .collect();
    let numpy_args: Vec<String> = [t.script.display().to_string(), case.model.into()]
        .into_iter()
        .chain(["--param", case.param, "--output", case.output].map(String::from))
        .chain(GRID.map(String::from))
        .collect();
    // agreement first: ride's CSV, checked by the numpy script against its own result
    let csv = t.scratch.join(format!("{}.csv", case.output));
    let out = Command::new(&t.ride)
        .current_dir(&t.root)
        .args(&ride_args)
        .args(["--out", &csv.display().to_string()])
        .output()
        .map_err(|e| format!("cannot run {}: {e}", t.ride.display()))?;
    if !out.status.success() {
        return Err(format!("ride sweep failed: {}", String::from_utf8_lossy(&out.stderr)));
    }
    let check = Command::new(&t.python)
        .current_dir(&t.root)
        .args(&numpy_args)
        .args(["--check-against", &csv.display().to_string()])
        .stdout(Stdio::null())
        .output()
        .map_err(|e| format!("cannot run {}: {e}", t.python.display()))?;
    let said = String::from_utf8_lossy(&check.stderr);
    eprintln!(
        "{}: {}",
        case.name,
        said.lines().find(|l| l.starts_with("agreement")).unwrap_or(&said)
    );
    if !check.status.success() {
        return Err(format!("{}: ride and numpy disagree", case.name));
    }
    let (mut two, mut one, mut np, mut np_compute) = (vec![], vec![], vec![], vec![]);
    for _ in 0..runs {
        two.push(time(Command::new(&t.ride).current_dir(&t.root).args(&ride_args))?.0);
        one.push(
            time(
                Command::new(&t.ride)
                    .current_dir(&t.root)
                    .args(&ride_args)
                    .env("RAYON_NUM_THREADS", "1"),
            )?
            .0,
        );
        let (wall, stderr) = time(Command::new(&t.python).current_dir(&t.root).args(&numpy_args))?;
        np.push(wall);
        // the script reports its own compute time as `compute_s=<seconds>`
        let compute = stderr
            .lines()
            .find_map(|l| l.strip_prefix("compute_s=")?.trim().parse::<f64>().ok())
            .ok_or("the numpy script did not report compute_s")?;
        np_compute.push(compute);
    }
    Ok(Medians {
        two: median(two),
        one: median(one),
        numpy: median(np),
        numpy_compute: median(np_compute),
    })
}

/// The virtual environment's python, with numpy and scipy installed in it (once).
fn venv(dir: &Path) -> Result<PathBuf, String> {
    let python = dir.join("bin/python");
    if !python.exists() {
        status(Command::new("python3").args(["-m", "venv"]).arg(dir), "python3 -m venv")?;
    }
    // the pinned versions, not whatever an older venv holds
    let pinned = format!(
        "import numpy, scipy, sys; sys.exit((numpy.__version__, scipy.__version__) != ('{}', '{}'))",
        NUMPY.trim_start_matches("numpy=="),
        SCIPY.trim_start_matches("scipy==")
    );
    let has_numpy = Command::new(&python)
        .args(["-c", &pinned])
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !has_numpy {
        status(
            Command::new(&python).args(["-m", "pip", "install", "--quiet", NUMPY, SCIPY]),
            "pip install numpy scipy",
        )?;
    }
    Ok(python)
}

fn status(cmd: &mut Command, what: &str) -> Result<(), String> {
    match cmd.status() {
        Ok(s) if s.success() => Ok(()),
        Ok(s) => Err(format!("`{what}` failed ({s})")),
        Err(e) => Err(format!("cannot run `{what}`: {e}")),
    }
}

/// Wall time of one whole run, seconds, and what it wrote on stderr; stdout is discarded.
fn time(cmd: &mut Command) -> Result<(f64, String), String> {
    let start = Instant::now();
    let out = cmd.stdout(Stdio::null()).stderr(Stdio::piped()).output();
    let elapsed = start.elapsed().as_secs_f64();
    match out {
        Ok(o) if o.status.success() => Ok((elapsed, String::from_utf8_lossy(&o.stderr).into())),
        Ok(o) => Err(format!("{cmd:?} failed ({})", o.status)),
        Err(e) => Err(format!("cannot run {cmd:?}: {e}")),
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}
