//! Every plot the tool draws, rendered to PNG with resvg: nothing is painted outside the canvas,
//! every label's glyphs lie inside it, and no two labels overlap.
//!
//! The glyphs are laid out with a real font (DejaVu Sans, the default sans-serif of most Linux
//! desktops and one of the widest), so this measures what the plot writer only estimates. The
//! PNGs are kept in `target/render/` for a look.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Arc;

use resvg::tiny_skia::{Pixmap, Transform};
use resvg::usvg::{self, Group, Node, Rect};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn out_dir() -> PathBuf {
    let d = root().join("target/render");
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The font database, with a sans-serif face that exists on this machine.
fn fonts() -> Arc<usvg::fontdb::Database> {
    let mut db = usvg::fontdb::Database::new();
    db.load_system_fonts();
    let family = ["DejaVu Sans", "Liberation Sans", "Arial", "Helvetica"]
        .into_iter()
        .find(|f| db.faces().any(|face| face.families.iter().any(|(n, _)| n == f)))
        .expect(
            "no sans-serif font on this machine: install one (Debian: fonts-dejavu-core) \
             so that the plots' text can be laid out",
        );
    db.set_sans_serif_family(family);
    Arc::new(db)
}

fn texts(g: &Group, out: &mut Vec<(String, Rect)>) {
    for node in g.children() {
        match node {
            Node::Group(g) => texts(g, out),
            Node::Text(t) => {
                let s: String = t.chunks().iter().map(|c| c.text()).collect();
                out.push((s, t.abs_bounding_box()));
            }
            _ => {}
        }
    }
}

/// Renders `svg` with a margin around its canvas and lists what was painted where it should not be.
fn check(name: &str, svg: &str, db: &Arc<usvg::fontdb::Database>) -> Vec<String> {
    let mut bad = Vec::new();
    let opt = usvg::Options { fontdb: db.clone(), ..Default::default() };
    let tree = usvg::Tree::from_str(svg, &opt).unwrap_or_else(|e| panic!("{name}: {e}"));
    let (w, h) = (tree.size().width(), tree.size().height());
    let pad = 200u32;
    let mut pm = Pixmap::new(w.ceil() as u32 + 2 * pad, h.ceil() as u32 + 2 * pad).unwrap();
    resvg::render(&tree, Transform::from_translate(pad as f32, pad as f32), &mut pm.as_mut());
    // 1. not one pixel outside the canvas
    let width = pm.width();
    let outside = pm
        .pixels()
        .iter()
        .enumerate()
        .filter(|(i, p)| {
            let (x, y) = ((*i as u32 % width) as f32, (*i as u32 / width) as f32);
            let inside = x >= pad as f32
                && y >= pad as f32
                && x < pad as f32 + w.ceil()
                && y < pad as f32 + h.ceil();
            p.alpha() > 0 && !inside
        })
        .count();
    // the crop is what a viewer shows; keep it for a look
    let crop = pm.clone_rect(
        usvg::tiny_skia_path::IntRect::from_xywh(
            pad as i32,
            pad as i32,
            w.ceil() as u32,
            h.ceil() as u32,
        )
        .unwrap(),
    );
    crop.unwrap().save_png(out_dir().join(format!("{name}.png"))).unwrap();
    if outside > 0 {
        bad.push(format!("{name}: {outside} pixels painted outside the {w}×{h} canvas"));
    }
    // 2. every label inside the canvas, and 3. no two labels overlapping
    let mut labels = Vec::new();
    texts(tree.root(), &mut labels);
    assert!(!labels.is_empty(), "{name}: no text laid out");
    for (s, r) in &labels {
        if r.left() < 0.0 || r.top() < 0.0 || r.right() > w || r.bottom() > h {
            bad.push(format!("{name}: `{s}` at {r:?} leaves the {w}×{h} canvas"));
        }
    }
    for (i, (a, ra)) in labels.iter().enumerate() {
        for (b, rb) in &labels[i + 1..] {
            // glyph boxes include the line's ascent and descent: allow them to touch by 1 px
            let dx = ra.right().min(rb.right()) - ra.left().max(rb.left());
            let dy = ra.bottom().min(rb.bottom()) - ra.top().max(rb.top());
            if dx > 1.0 && dy > 1.0 {
                bad.push(format!("{name}: `{a}` {ra:?} overlaps `{b}` {rb:?}"));
            }
        }
    }
    bad
}

#[test]
fn every_figure_of_the_paper_renders_inside_its_canvas() {
    let db = fonts();
    let dir = root().join("docs/figures");
    let (mut n, mut bad) = (0, Vec::new());
    for entry in std::fs::read_dir(&dir).unwrap() {
        let p = entry.unwrap().path();
        if p.extension().is_some_and(|e| e == "svg") {
            let name = p.file_stem().unwrap().to_string_lossy().into_owned();
            bad.extend(check(&name, &std::fs::read_to_string(&p).unwrap(), &db));
            n += 1;
        }
    }
    // the paper's figures 4–13, Table 3, the ISO 2631 weightings and the class C road
    assert!(n >= 19, "only {n} figures in docs/figures");
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

const MX: &str = "fixtures/vehicles/quarter-car-maxwell.toml";
const FV: &str = "fixtures/vehicles/full-vehicle.toml";

#[test]
fn every_command_plot_renders_inside_its_canvas() {
    let db = fonts();
    let tmp = tempfile::tempdir().unwrap();
    let profile = tmp.path().join("bump.csv");
    let profile = profile.to_str().unwrap();
    let study = root().join("fixtures/studies/seat-variants.toml");
    let study = study.to_str().unwrap();
    let cases: &[(&str, &[&str])] = &[
        ("frf", &["frf", FV, "--points", "200"]),
        ("frf_log", &["frf", FV, "--points", "200", "--spacing", "log", "--log-y"]),
        ("frf_quarter", &["frf", MX, "--points", "200"]),
        (
            "frf_channels",
            &[
                "frf",
                FV,
                "--points",
                "200",
                "--spacing",
                "log",
                "--f-min",
                "0.5",
                "--f-max",
                "30",
                "--channels",
                "tyre_force_fl,seat_accel",
            ],
        ),
        (
            "sweep_metric",
            &[
                "sweep",
                MX,
                "--param",
                "suspension.damping=500:4000:250",
                "--reduce",
                "seat_accel_rms",
                "--speed",
                "20",
                "--points",
                "200",
            ],
        ),
        (
            "sweep",
            &["sweep", FV, "--param", "front.damping=500:6000:500", "--output", "seat_bounce"],
        ),
        ("modes", &["modes", FV]),
        (
            "calibrate",
            &["calibrate", FV, "--free", "seat.mount_half_spacing_y", "--target", "seat_roll=4"],
        ),
        ("fit_stevens", &["fit-stevens", "fixtures/stevens/synthetic-ratings.csv"]),
        ("iso2631", &["iso2631", "weighting", "--curve", "Wk", "--spacing", "log"]),
        (
            "decompose",
            &[
                "decompose",
                "0.01",
                "0.02",
                "0.005",
                "-0.004",
                "--track",
                "1.5",
                "--wheelbase",
                "2.7",
            ],
        ),
        ("random_road", &["random-road", FV, "--class", "C", "--speed", "20"]),
        (
            "predict",
            &[
                "predict",
                FV,
                "--input",
                "heave",
                "--stevens",
                "fixtures/stevens/synthetic-params.csv",
            ],
        ),
        ("study", &["study", study]),
        (
            "pareto",
            &[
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
            ],
        ),
        (
            "profile",
            &[
                "profile", "--kind", "bump", "--height", "0.05", "--width", "1", "--at", "10",
                "--length", "40", "--dx", "0.02", "--out", profile,
            ],
        ),
        ("simulate", &["simulate", FV, "--profile", profile, "--speed", "10"]),
        (
            "simulate_window",
            &["simulate", MX, "--profile", profile, "--speed", "10", "--window", "0.9:2.2"],
        ),
        ("road15", &["random-road", FV, "--speed", "15", "--format", "csv"]),
        ("road35", &["random-road", FV, "--speed", "35", "--format", "csv"]),
    ];
    let mut bad = Vec::new();
    for (name, args) in cases {
        let svg = tmp.path().join(format!("{name}.svg"));
        let out = tmp.path().join(format!("{name}.out"));
        let mut full: Vec<&str> = args.to_vec();
        if *name != "profile" {
            full.extend(["--out", out.to_str().unwrap()]);
        }
        full.extend(["--plot", svg.to_str().unwrap()]);
        let o = Command::new(env!("CARGO_BIN_EXE_ride"))
            .current_dir(root())
            .args(&full)
            .output()
            .unwrap();
        assert!(o.status.success(), "ride {full:?}: {}", String::from_utf8_lossy(&o.stderr));
        bad.extend(check(name, &std::fs::read_to_string(&svg).unwrap(), &db));
    }
    // `ride plot` overlays two of the results above, read back from their CSV
    let (a, b) = (tmp.path().join("road15.out"), tmp.path().join("road35.out"));
    let svg = tmp.path().join("overlay.svg");
    let o = Command::new(env!("CARGO_BIN_EXE_ride"))
        .current_dir(root())
        .args(["plot", a.to_str().unwrap(), b.to_str().unwrap()])
        .args(["--x", "freq_hz", "--y", "seat_accel_psd_m2s-4_per_hz", "--labels", "15 m/s,35 m/s"])
        .args(["--log-x", "--log-y", "--out", svg.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success(), "ride plot: {}", String::from_utf8_lossy(&o.stderr));
    let overlay = std::fs::read_to_string(&svg).unwrap();
    assert!(overlay.contains(">15 m/s<") && overlay.contains(">35 m/s<"));
    assert!(overlay.contains(">seat_accel_psd_m2s-4_per_hz ((m/s²)²/Hz)<"));
    bad.extend(check("plot_overlay", &overlay, &db));
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn the_check_sees_text_off_the_canvas_and_overlapping_labels() {
    let db = fonts();
    let svg = |body: &str| {
        format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="100" height="50" viewBox="0 0 100 50" font-family="sans-serif" font-size="12">{body}</svg>"#
        )
    };
    assert!(check("self_ok", &svg(r#"<text x="5" y="20">fits</text>"#), &db).is_empty());
    let off = check("self_off", &svg(r#"<text x="80" y="20">runs off the edge</text>"#), &db);
    assert_eq!(off.len(), 2, "{off:?}"); // painted pixels outside, and the label's box
    let overlap = check(
        "self_overlap",
        &svg(r#"<text x="5" y="20">one</text><text x="12" y="24">two</text>"#),
        &db,
    );
    assert_eq!(overlap.len(), 1, "{overlap:?}");
    assert!(overlap[0].contains("overlaps"));
}
