//! Output guarantees (issue 14, classes 2–5 and 8; `docs/reliability.md`, "Outputs"): special
//! files are written into, existing files keep their protection, a failed run writes none of its
//! outputs, signals leave no temporaries, `-` is stdout.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report
#![cfg(unix)]

use std::os::unix::fs::{MetadataExt, PermissionsExt};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn ride(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ride")).current_dir(root()).args(args).output().unwrap()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

const MX: &str = "fixtures/vehicles/quarter-car-maxwell.toml";
const FV: &str = "fixtures/vehicles/full-vehicle.toml";

/// The names in `dir`, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn failed(o: &Output, needle: &str) {
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains(needle), "`{needle}` not in {err}");
}

#[test]
fn class2_special_files_are_written_into_not_replaced() {
    let d = tempfile::tempdir().unwrap();
    // a FIFO: its reader gets the CSV, and it is still a FIFO
    let fifo = d.path().join("pipe");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    // the reader is a process with a time limit: were the FIFO replaced, it would wait forever
    let reader = Command::new("timeout")
        .args(["20", "cat", s(&fifo)])
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let o = ride(&["frf", MX, "--freqs", "1,2", "--out", s(&fifo)]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let read = reader.wait_with_output().unwrap();
    assert!(String::from_utf8_lossy(&read.stdout).starts_with("freq_hz,"), "{read:?}");
    assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo_like());
    // a symlink to /dev/stdout: the output reaches stdout, and the link stays a link
    let link = d.path().join("out-link");
    std::os::unix::fs::symlink("/dev/stdout", &link).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_ride"))
        .current_dir(root())
        .args(["frf", MX, "--freqs", "1,2", "--out", s(&link)])
        .stdout(Stdio::piped())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).starts_with("freq_hz,"));
    assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
    // /dev/full: the write error is an error, and the device is still a device
    if Path::new("/dev/full").exists() {
        failed(&ride(&["frf", MX, "--freqs", "1,2", "--out", "/dev/full"]), "/dev/full");
        assert!(!std::fs::metadata("/dev/full").unwrap().is_file());
    }
    // a folder is not a file name
    failed(&ride(&["frf", MX, "--freqs", "1", "--out", s(d.path())]), "is a folder");
}

trait FifoLike {
    fn is_fifo_like(&self) -> bool;
}
impl FifoLike for std::fs::FileType {
    fn is_fifo_like(&self) -> bool {
        std::os::unix::fs::FileTypeExt::is_fifo(self)
    }
}

#[test]
fn class3_existing_outputs_keep_their_protection() {
    let d = tempfile::tempdir().unwrap();
    // read-only: refused, unchanged
    let ro = d.path().join("ro.csv");
    std::fs::write(&ro, "keep\n").unwrap();
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o444)).unwrap();
    failed(&ride(&["frf", MX, "--freqs", "1", "--out", s(&ro)]), "read-only");
    assert_eq!(std::fs::read_to_string(&ro).unwrap(), "keep\n");
    // private: replaced, still private
    let private = d.path().join("private.csv");
    std::fs::write(&private, "old\n").unwrap();
    std::fs::set_permissions(&private, std::fs::Permissions::from_mode(0o600)).unwrap();
    assert!(ride(&["frf", MX, "--freqs", "1", "--out", s(&private)]).status.success());
    let m = std::fs::metadata(&private).unwrap();
    assert_eq!(m.mode() & 0o777, 0o600);
    assert!(std::fs::read_to_string(&private).unwrap().starts_with("freq_hz,"));
    // hard-linked: both names see the new contents
    let a = d.path().join("a.csv");
    let b = d.path().join("b.csv");
    std::fs::write(&a, "old\n").unwrap();
    std::fs::hard_link(&a, &b).unwrap();
    assert!(ride(&["frf", MX, "--freqs", "1", "--out", s(&a)]).status.success());
    assert!(std::fs::read_to_string(&b).unwrap().starts_with("freq_hz,"));
    assert_eq!(std::fs::metadata(&a).unwrap().ino(), std::fs::metadata(&b).unwrap().ino());
    // a symlink to a regular file: the file is replaced, the link kept
    let target = d.path().join("target.csv");
    let link = d.path().join("link.csv");
    std::fs::write(&target, "old\n").unwrap();
    std::os::unix::fs::symlink(&target, &link).unwrap();
    assert!(ride(&["frf", MX, "--freqs", "1", "--out", s(&link)]).status.success());
    assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
    assert!(std::fs::read_to_string(&target).unwrap().starts_with("freq_hz,"));
}

#[test]
fn class4_a_failed_run_writes_none_of_its_outputs() {
    let d = tempfile::tempdir().unwrap();
    // an --out that cannot be written: a path under a regular file
    let blocker = d.path().join("file");
    std::fs::write(&blocker, "").unwrap();
    let bad = blocker.join("out.csv");
    let (plot, w, summary) =
        (d.path().join("p.svg"), d.path().join("w.toml"), d.path().join("s.json"));
    // make-fixtures and figures get one output that cannot be written (a folder in its place)
    let fx = d.path().join("fx");
    std::fs::create_dir_all(fx.join("synthetic-params.csv")).unwrap();
    let figs = d.path().join("figs");
    std::fs::create_dir_all(figs.join("report.md")).unwrap();
    let before = listing(d.path());
    failed(&ride(&["frf", MX, "--freqs", "1", "--plot", s(&plot), "--out", s(&bad)]), "file");
    let cal = [
        "calibrate",
        FV,
        "--free",
        "seat.mount_half_spacing_y",
        "--target",
        "seat_roll=4",
        "--write",
        s(&w),
        "--out",
        s(&bad),
    ];
    failed(&ride(&cal), "file");
    let study = root().join("fixtures/studies/seat-variants.toml");
    failed(&ride(&["study", s(&study), "--summary", s(&summary), "--out", s(&bad)]), "file");
    failed(&ride(&["make-fixtures", "--out-dir", s(&fx)]), "synthetic-params.csv");
    failed(&ride(&["figures", "--out-dir", s(&figs)]), "report.md");
    assert_eq!(listing(d.path()), before);
    assert_eq!(listing(&fx), ["synthetic-params.csv"]);
    assert_eq!(listing(&figs), ["report.md"]);
}

#[test]
fn class5_signals_leave_no_temporaries() {
    let d = tempfile::tempdir().unwrap();
    let profile = d.path().join("road.csv");
    let o = ride(&[
        "profile",
        "--kind",
        "iso8608",
        "--class",
        "C",
        "--length",
        "4000",
        "--dx",
        "0.05",
        "--seed",
        "7",
        "--out",
        s(&profile),
    ]);
    assert!(o.status.success());
    let out_dir = d.path().join("out");
    std::fs::create_dir(&out_dir).unwrap();
    // a temporary of a process killed with SIGKILL (a pid that cannot run) is removed by the
    // next run that writes into the folder
    let stale = out_dir.join(".ride-tmp-4294967295-abc123");
    std::fs::write(&stale, "debris").unwrap();
    let out = out_dir.join("sim.csv");
    let mut child = Command::new(env!("CARGO_BIN_EXE_ride"))
        .current_dir(root())
        .args(["simulate", FV, "--profile", s(&profile), "--speed", "20", "--duration", "150"])
        .args(["--format", "csv", "--out", s(&out)])
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    // wait for the run to start writing its temporary, then SIGTERM it
    let tmp = loop {
        let ours = |n: &String| n.starts_with(".ride-tmp-") && n != ".ride-tmp-4294967295-abc123";
        if let Some(n) = listing(&out_dir).into_iter().find(ours) {
            break n;
        }
        assert!(child.try_wait().unwrap().is_none(), "the run ended before it could be stopped");
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    assert!(!stale.exists(), "the stale temporary is still there");
    assert!(tmp.starts_with(&format!(".ride-tmp-{}-", child.id())), "{tmp}");
    let killed = Command::new("kill").args(["-TERM", &child.id().to_string()]).status().unwrap();
    assert!(killed.success());
    let status = child.wait().unwrap();
    assert!(!status.success());
    assert!(listing(&out_dir).is_empty(), "{:?}", listing(&out_dir));
}

#[test]
fn class8_dash_is_stdout_and_two_outputs_need_two_files() {
    let d = tempfile::tempdir().unwrap();
    let o = ride(&["frf", MX, "--freqs", "1", "--out", "-"]);
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stdout).starts_with("freq_hz,"));
    assert!(!root().join("-").exists(), "a file named `-` was created");
    let x = d.path().join("x.svg");
    failed(
        &ride(&["frf", MX, "--freqs", "1", "--out", s(&x), "--plot", s(&x)]),
        "each output needs its own file",
    );
    assert!(!x.exists());
    // a plot is SVG: another extension is a usage error, not an SVG under a PNG's name
    let png = d.path().join("p.png");
    let o = ride(&["frf", MX, "--freqs", "1", "--plot", s(&png)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("plots are SVG"));
    assert!(!png.exists());
}
