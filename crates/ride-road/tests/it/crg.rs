//! The OpenCRG reader on the ASAM sample roads (fixtures/roads/asam, README there) and on
//! hand-made bad files.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::float_cmp)] // tests

use ride_road::crg::Crg;
use std::path::Path;

fn read(name: &str) -> Crg {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/roads/asam").join(name);
    Crg::parse(&std::fs::read(p).unwrap()).unwrap()
}

#[test]
fn the_straight_sample_reads_with_its_grid_and_missing_values_filled() {
    let c = read("handmade_straight.crg");
    assert_eq!(c.format, "LRFI");
    assert_eq!(c.u.len(), 23);
    assert_eq!((c.u[0], c.u[22]), (0.0, 22.0));
    assert_eq!(c.v, vec![-1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5]);
    // the file's second row: 0.0111111 on the reference line only
    assert_eq!(c.z[1], vec![0.0, 0.0, 0.0, 0.0111111, 0.0, 0.0, 0.0]);
    // rows 8 and 9 have three *missing* values at the borders: each takes its neighbour's
    assert_eq!(c.filled, 3);
    assert_eq!(c.z[7][0], 0.0111111);
    assert_eq!(c.z[7][6], 0.0222222);
    assert_eq!(c.z[8][0], 0.0111111);
    // a track 0.25 m left of the reference line: halfway between v = 0 and 0.5
    let (s, z) = c.track(0.25).unwrap();
    assert_eq!(s[22], 22.0);
    assert!((z[1] - 0.5 * 0.0111111).abs() < 1e-15);
    assert!(c.track(1.6).unwrap_err().to_string().contains("-1.5 to 1.5 m"));
}

#[test]
fn minimalist_and_double_precision_files_are_the_same_road() {
    let (a, b, d) = (
        read("handmade_straight.crg"),
        read("handmade_straight_minimalist.crg"),
        read("handmade_straight_double.crg"),
    );
    assert_eq!(d.format, "LDFI");
    for other in [&b, &d] {
        assert_eq!((&a.u, &a.v, &a.z, a.filled), (&other.u, &other.v, &other.z, other.filled));
    }
}

#[test]
fn a_curved_reference_line_shortens_its_inner_tracks() {
    // the heading rises by 0.011 rad per metre to 0.11 rad at u = 11 m and falls back: a track
    // v m to the left runs Σ (Δu − v·Δφ), 11 − 1.5·0.11 m at u = 11 for v = 1.5
    let c = read("handmade_curved.crg");
    assert_eq!(c.v, vec![-1.5, -1.25, -1.0, 0.0, 1.0, 1.25, 1.5]);
    assert!((c.phi[11] - 0.11).abs() < 1e-15 && c.phi[0] == 0.0);
    let (left, _) = c.track(1.5).unwrap();
    let (right, _) = c.track(-1.5).unwrap();
    assert!((left[11] - (11.0 - 1.5 * 0.11)).abs() < 1e-12, "{}", left[11]);
    assert!((right[11] - (11.0 + 1.5 * 0.11)).abs() < 1e-12, "{}", right[11]);
    assert!((left[22] - 22.0).abs() < 1e-12, "back to the start heading: the same length");
}

#[test]
fn slope_and_banking_move_the_elevation() {
    // sloped: the reference line rises by Σ slope·Δu; banked: a track at v rises by banking·v
    let s = read("handmade_sloped.crg");
    let (_, z) = s.track(0.0).unwrap();
    assert!((z[2] - (s.z[2][3] + 0.011 * 1.0)).abs() < 1e-12, "{}", z[2]);
    assert!((s.line_z[3] - (0.011 + 0.022)).abs() < 1e-12);
    let b = read("handmade_banked.crg");
    let (_, l) = b.track(1.5).unwrap();
    let (_, r) = b.track(-1.5).unwrap();
    let want = (b.z[2][6] - b.z[2][0]) + 3.0 * b.banking[2];
    assert!((l[2] - r[2] - want).abs() < 1e-12 && b.banking[2] == 0.011);
}

#[test]
fn binary_single_precision_is_the_text_of_the_same_values() {
    // the cropped Belgian block: KRBI (f32) against LDFI text of the same f32 values
    let (k, t) = (read("belgian_block_crop_krbi.crg"), read("belgian_block_crop_ldfi.crg"));
    assert_eq!((k.format.as_str(), t.format.as_str()), ("KRBI", "LDFI"));
    assert_eq!((k.u.len(), k.v.len()), (90, 41));
    assert!((k.v[0] + 1.0).abs() < 1e-12 && (k.v[40] - 1.0).abs() < 1e-12);
    assert_eq!(k.filled, t.filled);
    for (a, b) in k.z.iter().flatten().zip(t.z.iter().flatten()) {
        assert_eq!(*a as f32, *b as f32);
    }
    for (a, b) in k.phi.iter().zip(&t.phi) {
        assert_eq!(*a as f32, *b as f32);
    }
    // a measured road: elevations of about 2.1 m above its datum, a heading of 2.65 rad
    let (lo, hi) =
        k.z.iter().flatten().fold((f64::MAX, f64::MIN), |(a, b), z| (a.min(*z), b.max(*z)));
    assert!(lo > 1.5 && hi < 3.0, "{lo} {hi}");
    assert!((k.phi[1] - 2.6528).abs() < 1e-3);
}

#[test]
fn bad_files_are_refused_with_the_line_or_row() {
    let straight = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../fixtures/roads/asam/handmade_straight.crg"),
    )
    .unwrap();
    for (text, needle) in [
        ("distance_m,left_m\n0,0\n".to_string(), "not an OpenCRG file"),
        (straight.replace("#:LRFI", "#:XXXX"), "format #:XXXX"),
        (
            straight.replace(
                " 0.0111111 0.0000000 0.0000000 0.0000000\n",
                " 0.011x111 0.0000000 0.0000000 0.0000000\n",
            ),
            "data row 2, value 4",
        ),
        (
            straight.replace("REFERENCE_LINE_INCREMENT = 1.0", "REFERENCE_LINE_INCREMENT = abc"),
            "line ",
        ),
        (
            straight.replace("REFERENCE_LINE_END_U     = 22.0", "REFERENCE_LINE_END_U     = 40.0"),
            "REFERENCE_LINE_END_U asks for 41",
        ),
        (straight.replace("$ROAD_CRG ", "$ROAD_CRG_FILE "), "another file"),
    ] {
        let e = Crg::parse(text.as_bytes()).unwrap_err().to_string();
        assert!(e.contains(needle), "{needle}: {e}");
    }
    // a binary file cut short
    let k = std::fs::read(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../fixtures/roads/asam/belgian_block_crop_krbi.crg"),
    )
    .unwrap();
    let e = Crg::parse(&k[..k.len() - 4000]).unwrap_err().to_string();
    assert!(e.contains("the data ends inside row") && e.contains("of its 42 values"), "{e}");
}

#[test]
fn kernel_double_precision_reads_as_its_text() {
    // the straight sample rewritten by hand as KDBI: 7 channels of f64 big-endian, 10 to a
    // record, the last record filled with NaN
    let a = read("handmade_straight.crg");
    let mut bytes = b"$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 1.0\nLONG_SECTION_V_INCREMENT = 0.5\n$\n$KD_Definition\n#:KDBI\n".to_vec();
    for k in 1..=7 {
        bytes.extend(format!("D:long section {k},m\n").as_bytes());
    }
    bytes.extend(b"$\n$$$$\n");
    let mut vals: Vec<f64> = a.z.iter().flatten().copied().collect();
    vals[7 * 7] = f64::NAN; // a missing value, as the binary forms write it
    while !vals.len().is_multiple_of(10) {
        vals.push(f64::NAN);
    }
    for v in &vals {
        bytes.extend(v.to_be_bytes());
    }
    let k = Crg::parse(&bytes).unwrap();
    assert_eq!(k.format, "KDBI");
    assert_eq!((&k.u, &k.v, &k.z), (&a.u, &a.v, &a.z));
    assert_eq!(k.filled, 1);
}

#[test]
fn tracks_read_in_windows_equal_the_whole_grid() {
    use ride_road::crg::read_tracks;
    for name in [
        "handmade_straight.crg",
        "handmade_curved.crg",
        "handmade_sloped.crg",
        "handmade_banked.crg",
        "belgian_block_crop_krbi.crg",
        "belgian_block_crop_ldfi.crg",
    ] {
        let path =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/roads/asam").join(name);
        let whole = read(name);
        let vs = [0.6, -0.9, 0.0];
        let file = std::io::BufReader::new(std::fs::File::open(&path).unwrap());
        let (s, z, filled) = read_tracks(file, 0.3, &vs).unwrap();
        assert_eq!(s, whole.track(0.3).unwrap().0, "{name}");
        for (zk, v) in z.iter().zip(vs) {
            assert_eq!(*zk, whole.track(v).unwrap().1, "{name} at v = {v}");
        }
        assert_eq!(filled, whole.filled);
    }
}
