//! Line plots: lines or markers of y columns against an x column, with optional error bars.

use super::{Axis, B, CHAR, Canvas, H, R, T, W, esc, frame};
use ride::table::{Scale, Series, Table};
use std::fmt::Write;

const COLOURS: [&str; 8] =
    ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"];
const DASHES: [&str; 4] = ["", "8,4", "2,3", "10,3,2,3"];
/// Height of one legend entry, px.
const ENTRY: f64 = 20.0;

/// The dash of series `k`: the dash cycles at a different rate from the colour, so that no two
/// of the first 32 series share both.
fn dash(k: usize) -> &'static str {
    DASHES[(k + k / COLOURS.len()) % DASHES.len()]
}

fn col(t: &Table, name: &str) -> Vec<f64> {
    t.column(name).unwrap_or_default()
}

/// The canvas that holds the plot and a legend of these labels, each on its own line.
fn canvas(labels: &[&str]) -> Canvas {
    let longest = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0) as f64;
    let w = W.max(W - R + 12.0 + 34.0 + CHAR * longest + 10.0);
    let h = H.max(T + 16.0 + ENTRY * labels.len() as f64 + B);
    Canvas { w, h }
}

/// Renders a line plot.
pub(super) fn render(
    title: &str,
    t: &Table,
    x: &str,
    series: &[Series],
    (x_label, y_label): (&str, &str),
    (xs, ys): (Scale, Scale),
) -> String {
    let xv = col(t, x);
    let all_y = series.iter().flat_map(|s| {
        let y = col(t, &s.column);
        let e = s.error.as_ref().map(|e| col(t, e)).unwrap_or_else(|| vec![0.0; y.len()]);
        y.iter().zip(&e).flat_map(|(a, b)| [a - b, a + b]).collect::<Vec<_>>()
    });
    let xa = Axis::new(xv.iter().copied(), xs);
    let ya = Axis::new(all_y, ys);
    let c = canvas(&series.iter().map(|s| s.label.as_str()).collect::<Vec<_>>());
    let (pw, ph) = c.plot_size();
    let mut s = String::new();
    frame(&mut s, c, title, &xa, &ya, x_label, y_label);
    let px = |v: f64| super::L + xa.frac(v).clamp(-0.01, 1.01) * pw;
    let py = |v: f64| T + ph - ya.frac(v).clamp(-0.01, 1.01) * ph;
    for (k, se) in series.iter().enumerate() {
        let colour = COLOURS[se.colour.unwrap_or(k) % COLOURS.len()];
        let yv = col(t, &se.column);
        if se.markers {
            for (a, b) in xv.iter().zip(&yv) {
                let _ = write!(
                    s,
                    r#"<circle cx="{:.1}" cy="{:.1}" r="3" fill="{colour}"/>"#,
                    px(*a),
                    py(*b)
                );
            }
        } else {
            // a value a log axis cannot show (≤ 0, or below its floor) breaks the line instead of
            // being drawn flat along the axis
            let shown = |v: f64| v.is_finite() && (ys == Scale::Linear || (v > 0.0 && v >= ya.lo));
            let mut runs: Vec<Vec<String>> = vec![vec![]];
            for (a, b) in xv.iter().zip(&yv) {
                if shown(*b) {
                    if let Some(r) = runs.last_mut() {
                        r.push(format!("{:.1},{:.1}", px(*a), py(*b)));
                    }
                } else if runs.last().is_some_and(|r| !r.is_empty()) {
                    runs.push(vec![]);
                }
            }
            for pts in runs.iter().filter(|r| !r.is_empty()) {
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
                    px(*a),
                    py(b - d),
                    py(b + d)
                );
            }
        }
        legend_entry(&mut s, k, se, colour);
    }
    s.push_str("</svg>\n");
    s
}

/// The legend entry of series `k`: its line or marker and its whole label.
fn legend_entry(s: &mut String, k: usize, se: &Series, colour: &str) {
    let ly = T + 16.0 + ENTRY * k as f64;
    let lx = W - R + 12.0;
    if se.markers {
        let _ = write!(s, r#"<circle cx="{}" cy="{ly}" r="3" fill="{colour}"/>"#, lx + 14.0);
    } else {
        let _ = write!(
            s,
            r#"<line x1="{lx}" y1="{ly}" x2="{}" y2="{ly}" stroke="{colour}" stroke-width="2" stroke-dasharray="{}"/>"#,
            lx + 28.0,
            dash(k)
        );
    }
    let _ = write!(s, r#"<text x="{}" y="{}">{}</text>"#, lx + 34.0, ly + 4.0, esc(&se.label));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_two_of_the_first_32_series_look_alike() {
        // regression: colour k % 8 and dash k % 4 made series k and k + 8 identical
        let style = |k: usize| (k % COLOURS.len(), dash(k));
        for a in 0..32 {
            for b in a + 1..32 {
                assert_ne!(style(a), style(b), "series {a} and {b}");
            }
        }
    }
}
