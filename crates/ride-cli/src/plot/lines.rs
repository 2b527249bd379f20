//! Line plots: lines or markers of y columns against an x column, with optional error bars.

use super::{Axis, B, CHAR, Canvas, H, R, T, W, esc, frame};
use ride::table::{Mark, Scale, Series, Table};
use std::fmt::Write;

pub(super) const COLOURS: [&str; 8] =
    ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"];
const DASHES: [&str; 4] = ["", "8,4", "2,3", "10,3,2,3"];
/// Height of one legend entry, px.
const ENTRY: f64 = 20.0;
/// The legend's key of hollow markers.
const FLAG_KEY: &str = "flagged (see the flags column)";
/// Room for a right axis's tick labels and label, px.
const RIGHT: f64 = 70.0;

/// The dash of series `k`: the dash cycles at a different rate from the colour, so that no two
/// of the first 32 series share both.
pub(super) fn dash(k: usize) -> &'static str {
    DASHES[(k + k / COLOURS.len()) % DASHES.len()]
}

fn col(t: &Table, name: &str) -> Vec<f64> {
    t.column(name).unwrap_or_default()
}

/// The canvas that holds the plot, a right axis of `shift` px and a legend of these labels, each
/// on its own line.
fn canvas(labels: &[&str], shift: f64) -> Canvas {
    let longest = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0) as f64;
    let w = (W + shift).max(W - R + shift + 12.0 + 34.0 + CHAR * longest + 10.0);
    let h = H.max(T + 16.0 + ENTRY * labels.len() as f64 + B);
    Canvas { w, h }
}

/// The y values of a series, widened by its error bars.
fn span(t: &Table, s: &Series) -> Vec<f64> {
    let y = col(t, &s.column);
    let e = s.error.as_ref().map(|e| col(t, e)).unwrap_or_else(|| vec![0.0; y.len()]);
    y.iter().zip(&e).flat_map(|(a, b)| [a - b, a + b]).collect()
}

/// Renders a line plot.
pub(super) fn render(
    title: &str,
    t: &Table,
    (x, series, marks): (&str, &[Series], &[Mark]),
    (x_label, y_label, y2_label): (&str, &str, Option<&str>),
    (xs, ys): (Scale, Scale),
    x_ticks: Option<&[(f64, String)]>,
) -> String {
    let xv = col(t, x);
    // a right axis only when asked for and used; otherwise every series is on the left
    let two = y2_label.is_some() && series.iter().any(|s| s.right_axis);
    let on_right = |s: &Series| two && s.right_axis;
    let left_y = series
        .iter()
        .filter(|s| !on_right(s))
        .flat_map(|s| span(t, s))
        .chain(marks.iter().map(|m| m.y));
    let right_y = series.iter().filter(|s| on_right(s)).flat_map(|s| span(t, s));
    let xa = Axis::x(xv.iter().copied().chain(marks.iter().map(|m| m.x)), xs);
    let ya = Axis::new(left_y, ys);
    let ya2 = Axis::new(right_y, ys);
    let shift = if two { RIGHT } else { 0.0 };
    let flagged_any = series.iter().any(|s| s.flag.is_some());
    let mut labels: Vec<String> = series
        .iter()
        .map(|s| if on_right(s) { format!("{} (right axis)", s.label) } else { s.label.clone() })
        .collect();
    labels.extend(marks.iter().map(|m| m.label.clone()));
    if flagged_any {
        labels.push(FLAG_KEY.into());
    }
    let c = canvas(&labels.iter().map(String::as_str).collect::<Vec<_>>(), shift);
    let (pw, ph) = c.plot_size();
    let mut s = String::new();
    frame(&mut s, c, title, &xa, &ya, x_label, y_label, x_ticks);
    if let (true, Some(label)) = (two, y2_label) {
        super::right_axis(&mut s, &ya2, (pw, ph), label, RIGHT);
    }
    let p = Px { xa: &xa, pw, ph };
    let axis_of = |se: &Series| if on_right(se) { &ya2 } else { &ya };
    let shapes = marker_shapes(t, series, &axis_of, ph);
    let mut flagged_drawn = false;
    for (k, se) in series.iter().enumerate() {
        let colour = COLOURS[se.colour.unwrap_or(k) % COLOURS.len()];
        flagged_drawn |=
            draw_series(&mut s, &p, axis_of(se), (t, &xv), se, (k, colour, &shapes[k]));
        legend_entry(&mut s, (k, (shapes[k].0, 3.0)), se, &labels[k], colour, shift);
    }
    for (j, m) in marks.iter().enumerate() {
        // a black diamond, larger than any series' marker, over everything
        let at = (p.x(m.x), p.y(&ya, m.y));
        marker(&mut s, (2, 6.0), at, "black", "black");
        let ly = T + 16.0 + ENTRY * (series.len() + j) as f64;
        let lx = W - R + shift + 12.0;
        marker(&mut s, (2, 6.0), (lx + 14.0, ly), "black", "black");
        let _ = write!(s, r#"<text x="{}" y="{}">{}</text>"#, lx + 34.0, ly + 4.0, esc(&m.label));
    }
    if flagged_drawn {
        // the key of the hollow markers, below the last legend entry
        let ly = T + 16.0 + ENTRY * (series.len() + marks.len()) as f64;
        let lx = W - R + shift + 12.0;
        marker(&mut s, (0, 3.5), (lx + 14.0, ly), "white", "black");
        let _ = write!(s, r#"<text x="{}" y="{}">{FLAG_KEY}</text>"#, lx + 34.0, ly + 4.0);
    }
    s.push_str("</svg>\n");
    s
}

/// Pixel positions of data on the plot area.
struct Px<'a> {
    xa: &'a Axis,
    pw: f64,
    ph: f64,
}

impl Px<'_> {
    fn x(&self, v: f64) -> f64 {
        super::L + self.xa.frac(v).clamp(-0.01, 1.01) * self.pw
    }

    fn y(&self, axis: &Axis, v: f64) -> f64 {
        T + self.ph - axis.frac(v).clamp(-0.01, 1.01) * self.ph
    }
}

/// Each series' marker shape and per-point radius. Marker series differ in shape; a point that
/// later series cover (an input and its reconstruction) is drawn larger, by 2 px per covering
/// series, so both stay visible.
fn marker_shapes<'a>(
    t: &Table,
    series: &'a [Series],
    axis_of: &dyn Fn(&'a Series) -> &'a Axis,
    ph: f64,
) -> Vec<(usize, Vec<f64>)> {
    let marked: Vec<usize> = (0..series.len()).filter(|k| series[*k].markers).collect();
    let pixels: Vec<Vec<f64>> = marked
        .iter()
        .map(|k| {
            col(t, &series[*k].column).iter().map(|v| axis_of(&series[*k]).frac(*v) * ph).collect()
        })
        .collect();
    let mut shapes = vec![(0, vec![]); series.len()];
    for (j, k) in marked.iter().enumerate() {
        let radii = (0..pixels[j].len())
            .map(|i| {
                let covered = (j + 1..marked.len())
                    .filter(|m| pixels[*m].get(i).is_some_and(|b| (pixels[j][i] - b).abs() < 3.0))
                    .count();
                3.0 + covered.min(3) as f64 * 2.0
            })
            .collect();
        shapes[*k] = (j, radii);
    }
    shapes
}

/// Draws series `k` against `axis`: its markers or line, hollow markers on its flagged points
/// and its error bars. Returns whether a flagged point was drawn.
fn draw_series(
    s: &mut String,
    p: &Px,
    axis: &Axis,
    (t, xv): (&Table, &[f64]),
    se: &Series,
    (k, colour, (shape, radii)): (usize, &str, &(usize, Vec<f64>)),
) -> bool {
    let yv = col(t, &se.column);
    let flags = se.flag.as_ref().map(|f| col(t, f)).unwrap_or_default();
    let flagged = |i: usize| flags.get(i).is_some_and(|f| *f != 0.0);
    let mut flagged_drawn = false;
    for (i, (a, b)) in xv.iter().zip(&yv).enumerate() {
        if !(a.is_finite() && b.is_finite()) {
            // no value here (a marked design's row, a gap): nothing to draw
            continue;
        }
        let at = (p.x(*a), p.y(axis, *b));
        if se.markers {
            let fill = if flagged(i) { "white" } else { colour };
            flagged_drawn |= flagged(i);
            marker(s, (*shape, radii.get(i).copied().unwrap_or(3.0)), at, fill, colour);
        } else if flagged(i) && b.is_finite() {
            // a flagged point on a line gets a hollow marker
            flagged_drawn = true;
            marker(s, (0, 3.5), at, "white", colour);
        }
    }
    if !se.markers {
        // a value a log axis cannot show (≤ 0, or below its floor) breaks the line instead of
        // being drawn flat along the axis
        let shown =
            |v: f64| v.is_finite() && (axis.scale == Scale::Linear || (v > 0.0 && v >= axis.lo));
        let mut runs: Vec<Vec<(f64, f64)>> = vec![vec![]];
        for (a, b) in xv.iter().zip(&yv) {
            if shown(*b) {
                if let Some(r) = runs.last_mut() {
                    r.push((p.x(*a), p.y(axis, *b)));
                }
            } else if runs.last().is_some_and(|r| !r.is_empty()) {
                runs.push(vec![]);
            }
        }
        for run in runs.iter().filter(|r| !r.is_empty()) {
            let pts: Vec<String> =
                super::decimate(run).iter().map(|(x, y)| format!("{x:.1},{y:.1}")).collect();
            let _ = write!(
                s,
                r#"<polyline fill="none" stroke="{colour}" stroke-width="1.5" stroke-dasharray="{}" points="{}"/>"#,
                dash(k),
                pts.join(" ")
            );
        }
    }
    if let Some(e) = &se.error {
        for ((a, b), d) in xv.iter().zip(&yv).zip(col(t, e)) {
            let _ = write!(
                s,
                r#"<line x1="{0:.1}" y1="{1:.1}" x2="{0:.1}" y2="{2:.1}" stroke="{colour}"/>"#,
                p.x(*a),
                p.y(axis, b - d),
                p.y(axis, b + d)
            );
        }
    }
    flagged_drawn
}

/// A marker of shape `j % 4` (circle, square, diamond, triangle) and radius `r` at (x, y).
fn marker(s: &mut String, (j, r): (usize, f64), (x, y): (f64, f64), fill: &str, stroke: &str) {
    let _ = match j % 4 {
        0 => write!(
            s,
            r#"<circle cx="{x:.1}" cy="{y:.1}" r="{r}" fill="{fill}" stroke="{stroke}"/>"#
        ),
        1 => write!(
            s,
            r#"<rect x="{:.1}" y="{:.1}" width="{}" height="{}" fill="{fill}" stroke="{stroke}"/>"#,
            x - r,
            y - r,
            2.0 * r,
            2.0 * r
        ),
        2 => write!(
            s,
            r#"<polygon points="{x:.1},{:.1} {:.1},{y:.1} {x:.1},{:.1} {:.1},{y:.1}" fill="{fill}" stroke="{stroke}"/>"#,
            y - 1.3 * r,
            x + 1.3 * r,
            y + 1.3 * r,
            x - 1.3 * r
        ),
        _ => write!(
            s,
            r#"<polygon points="{x:.1},{:.1} {:.1},{:.1} {:.1},{:.1}" fill="{fill}" stroke="{stroke}"/>"#,
            y - 1.3 * r,
            x + 1.2 * r,
            y + 0.8 * r,
            x - 1.2 * r,
            y + 0.8 * r
        ),
    };
}

/// The legend entry of series `k`: its line or marker and its whole label.
fn legend_entry(
    s: &mut String,
    (k, shape): (usize, (usize, f64)),
    se: &Series,
    label: &str,
    colour: &str,
    shift: f64,
) {
    let ly = T + 16.0 + ENTRY * k as f64;
    let lx = W - R + shift + 12.0;
    if se.markers {
        marker(s, shape, (lx + 14.0, ly), colour, colour);
    } else {
        let _ = write!(
            s,
            r#"<line x1="{lx}" y1="{ly}" x2="{}" y2="{ly}" stroke="{colour}" stroke-width="2" stroke-dasharray="{}"/>"#,
            lx + 28.0,
            dash(k)
        );
    }
    let _ = write!(s, r#"<text x="{}" y="{}">{}</text>"#, lx + 34.0, ly + 4.0, esc(label));
}
