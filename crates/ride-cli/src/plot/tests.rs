//! Rendering checks: every text element inside the canvas, legends complete, markers counted.

use super::*;
use ride::table::{Series, Table};

fn fig(table: Table, plot: Plot) -> Figure {
    Figure { id: "t".into(), title: "t".into(), table, plot }
}

#[test]
fn empty_tables_render_without_panicking() {
    // regression: an empty heat map indexed its first value and panicked
    let t = Table::new(&["x", "y", "z"]);
    let heat = Plot::Heatmap {
        x: "x".into(),
        y: "y".into(),
        z: "z".into(),
        x_label: "".into(),
        y_label: "".into(),
        z_label: "".into(),
        z_scale: Scale::Log,
    };
    assert!(render(&fig(t.clone(), heat)).ends_with("</svg>\n"));
    let lines = Plot::lines("x", vec![Series::line("y", "y")], "", "", Scale::Log, Scale::Log);
    assert!(render(&fig(t, lines)).ends_with("</svg>\n"));
}

/// The `height` attribute of an SVG.
fn attr(svg: &str, name: &str) -> f64 {
    let k = svg.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
    svg[k..].split('"').next().unwrap().parse().unwrap()
}

#[test]
fn the_legend_of_many_series_stays_inside_the_canvas() {
    // regression: the legend ran off the canvas after about 20 series
    let names: Vec<String> =
        (0..60).map(|i| format!("a rather long series name number {i}")).collect();
    let mut cols = vec!["x"];
    cols.extend(names.iter().map(String::as_str));
    let mut t = Table::new(&cols);
    t.push(vec![1.0; 61]);
    let series = names.iter().map(|n| Series::line(n, n)).collect();
    let svg = render(&fig(t, Plot::lines("x", series, "", "", Scale::Linear, Scale::Linear)));
    assert_text_inside(&svg);
    assert!(svg.contains("number 59"), "every name is listed");
}

/// Asserts that every text element starts and (estimated at [`CHAR`] px per character) ends
/// inside the canvas.
fn assert_text_inside(svg: &str) {
    let (w, h) = (attr(svg, "width"), attr(svg, "height"));
    for part in svg.split("<text ").skip(1) {
        let x: f64 = part.split("x=\"").nth(1).unwrap().split('"').next().unwrap().parse().unwrap();
        let y: f64 = part.split("y=\"").nth(1).unwrap().split('"').next().unwrap().parse().unwrap();
        let text = part.split('>').nth(1).unwrap().split('<').next().unwrap();
        let end =
            if part.contains("text-anchor") { x } else { x + CHAR * text.chars().count() as f64 };
        assert!(y <= h && end <= w, "`{text}` at ({x}, {y}) outside {w} × {h}");
    }
}

#[test]
fn a_right_axis_and_flagged_points_stay_inside_the_canvas() {
    let mut t = Table::new(&["x", "m", "rad", "bad"]);
    for i in 1..20 {
        let x = f64::from(i);
        t.push(vec![x, x * 1e-3, x * 1e-5, f64::from(i % 3 == 0)]);
    }
    let series = vec![
        Series { flag: Some("bad".into()), ..Series::line("m", "translation") },
        Series { right_axis: true, ..Series::line("rad", "a rotation with a long name") },
    ];
    let plot =
        Plot::lines("x", series, "x", "m/m", Scale::Log, Scale::Log).with_right_axis("rad/m");
    let svg = render(&fig(t, plot));
    assert_text_inside(&svg);
    assert!(svg.contains("(right axis)") && svg.contains(">rad/m<"), "right axis drawn");
    // 6 of the 19 points are flagged: 6 hollow markers and one key
    assert_eq!(svg.matches(r#"fill="white" stroke="#).count(), 6 + 1);
    assert!(svg.contains("flagged (see the flags column)"));
}

#[test]
fn coinciding_markers_stay_visible_and_named_ticks_replace_numbers() {
    // regression: decompose drew its input under the reconstruction, and ticked wheel 1.5, 2.5
    let mut t = Table::new(&["wheel", "input", "fit"]);
    for w in 1..=4 {
        t.push(vec![f64::from(w), 0.01 * f64::from(w % 2), 0.01 * f64::from(w % 2)]);
    }
    let series = vec![
        Series { markers: true, ..Series::line("input", "input") },
        Series { markers: true, ..Series::line("fit", "fit") },
    ];
    let ticks =
        ["FL", "RL", "RR", "FR"].iter().zip(1..).map(|(n, i)| (f64::from(i), n.to_string()));
    let plot = Plot::lines("wheel", series, "", "", Scale::Linear, Scale::Linear)
        .with_x_ticks(ticks.collect());
    let svg = render(&fig(t, plot));
    assert_text_inside(&svg);
    // four larger circles under the fit's points, one legend circle at the base size
    assert_eq!(svg.matches(r#"r="5""#).count(), 4);
    let squares = svg.matches("<rect x=").count();
    assert_eq!(squares, 4 + 1 + 1, "the fit's squares, its legend entry and the frame");
    assert!(svg.contains(">RR<") && !svg.contains(">1.5<"));
}

#[test]
fn a_single_point_sits_in_the_middle_of_the_plot() {
    // regression: calibrate with one target drew its point in the corner of a 2.1–3.1 Hz frame
    let a = Axis::new([2.1].into_iter(), Scale::Linear);
    assert!((a.frac(2.1) - 0.5).abs() < 1e-12, "{}", a.frac(2.1));
    let z = Axis::new([0.0].into_iter(), Scale::Linear);
    assert!((z.frac(0.0) - 0.5).abs() < 1e-12);
}

#[test]
fn a_log_x_axis_follows_the_data_with_1_2_5_ticks() {
    // the issue 27 trial: data over 0.5–30 Hz was drawn in a 0.1–100 Hz frame
    let a = Axis::x([0.5, 3.0, 30.0].into_iter(), Scale::Log);
    assert_eq!((a.lo, a.hi), (0.5, 30.0));
    assert!(a.frac(0.5).abs() < 1e-12 && (a.frac(30.0) - 1.0).abs() < 1e-12);
    assert_eq!(a.ticks(), [0.5, 1.0, 2.0, 5.0, 10.0, 20.0]);
    // over more than three decades only the decades are ticked
    let wide = Axis::x([0.01, 1000.0].into_iter(), Scale::Log);
    assert_eq!(wide.ticks().len(), 6);
    // a linear x axis keeps its padding, and negative values
    let lin = Axis::x([-1.0, 1.0].into_iter(), Scale::Linear);
    assert!(lin.lo < -1.0 && lin.hi > 1.0);
}

#[test]
fn a_marked_design_is_a_black_diamond_with_its_legend_entry() {
    let mut t = Table::new(&["k", "y"]);
    for (k, y) in [(1.0, 1.0), (2.0, 4.0), (3.0, 9.0)] {
        t.push(vec![k, y]);
    }
    let fig = Figure {
        id: "s".into(),
        title: "sweep".into(),
        table: t,
        plot: Plot::lines(
            "k",
            vec![Series::line("y", "y")],
            "k (m)",
            "y (m)",
            Scale::Linear,
            Scale::Linear,
        ),
    }
    .with_mark("this file's design (k = 2.5 m)", 2.5, 6.25);
    let svg = render(&fig);
    assert_text_inside(&svg);
    assert_eq!(svg.matches(r#"fill="black" stroke="black""#).count(), 2, "the mark and its key");
    assert!(svg.contains(">this file's design (k = 2.5 m)<"));
}

#[test]
fn no_two_of_the_first_32_series_look_alike() {
    // regression: colour k % 8 and dash k % 4 made series k and k + 8 identical
    use super::lines::{COLOURS, dash};
    let style = |k: usize| (k % COLOURS.len(), dash(k));
    for a in 0..32 {
        for b in a + 1..32 {
            assert_ne!(style(a), style(b), "series {a} and {b}");
        }
    }
}

#[test]
fn decimation_keeps_each_pixel_columns_extremes_in_order() {
    // 1000 points over 10 pixel columns: a sine with a spike in column 4
    let pts: Vec<(f64, f64)> = (0..1000)
        .map(|i| {
            let x = i as f64 / 100.0;
            let y = if i == 437 { 500.0 } else { (x * 3.0).sin() * 100.0 };
            (x, y)
        })
        .collect();
    let d = super::decimate(&pts);
    assert!(d.len() <= 40, "{} points", d.len());
    assert!(d.contains(&pts[437]), "the spike is lost");
    assert_eq!((d[0], d[d.len() - 1]), (pts[0], pts[999]));
    assert!(d.windows(2).all(|w| w[0].0 < w[1].0), "order lost");
    for c in 0..10 {
        let col: Vec<f64> = pts.iter().filter(|p| p.0.floor() as i64 == c).map(|p| p.1).collect();
        let kept: Vec<f64> = d.iter().filter(|p| p.0.floor() as i64 == c).map(|p| p.1).collect();
        let (lo, hi) =
            col.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
        assert!(kept.contains(&lo) && kept.contains(&hi), "column {c}");
    }
}
