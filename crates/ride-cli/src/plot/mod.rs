//! A small SVG renderer for the toolkit's two kinds of plot: lines (with optional error bars
//! and markers, linear or log axes) and heat maps with a colour bar. It writes plain SVG 1.1
//! text elements, so it needs no font files.
//!
//! The canvas grows to fit its legend: every series is listed, with its whole name, inside the
//! canvas, however many there are.

mod axis;
mod heatmap;
mod lines;
mod panels;

use axis::Axis;

use ride::table::{Figure, Plot, Scale};
use std::fmt::Write;

/// Default canvas width and height, px.
const W: f64 = 860.0;
const H: f64 = 480.0;
/// Margins: left, right (legend or colour bar), top, bottom, px.
const L: f64 = 80.0;
const R: f64 = 260.0;
const T: f64 = 50.0;
const B: f64 = 60.0;
/// Approximate advance of one character at font size 12, px: a generous average for sans-serif
/// digits and lower case (DejaVu Sans, the widest common default, measured about 7.3).
const CHAR: f64 = 7.6;

/// The size of the canvas, px: at least the default, more where the legend needs it.
#[derive(Debug, Clone, Copy)]
struct Canvas {
    w: f64,
    h: f64,
}

impl Canvas {
    /// The plotting area's width and height.
    fn plot_size(&self) -> (f64, f64) {
        (W - L - R, self.h - T - B)
    }
}

/// A tick label of `axis`: a log axis spanning more than 0.01–1000 labels every decade in one
/// scientific form (1e-4, 1e0, 1e2), not a mix of plain and scientific.
fn tick_label(axis: &Axis, v: f64) -> String {
    if axis.scale == Scale::Log && (axis.lo < 1e-2 || axis.hi > 1e3) {
        format!("{v:.0e}")
    } else {
        label(v)
    }
}

/// A tick label.
fn label(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.abs() >= 1e5 || v.abs() < 1e-3 {
        format!("{v:.0e}")
    } else {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// Text escaped for SVG.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// The SVG header, the title, the grid with tick labels, the frame and the axis labels.
fn frame(
    s: &mut String,
    c: Canvas,
    title: &str,
    xa: &Axis,
    ya: &Axis,
    x_label: &str,
    y_label: &str,
    x_ticks: Option<&[(f64, String)]>,
) {
    let (pw, ph) = c.plot_size();
    let (w, h) = (c.w, c.h);
    let _ = write!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="12">"#
    );
    let _ = write!(s, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
    write_title(s, c, title);
    grid_and_ticks(s, c, xa, ya, x_ticks);
    let _ = write!(
        s,
        r#"<rect x="{L}" y="{T}" width="{pw}" height="{ph}" fill="none" stroke="black"/>"#
    );
    let _ = write!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
        L + pw / 2.0,
        h - 18.0,
        esc(x_label)
    );
    let mid = T + ph / 2.0;
    let _ = write!(
        s,
        r#"<text x="20" y="{mid}" text-anchor="middle" transform="rotate(-90 20 {mid})">{}</text>"#,
        esc(y_label)
    );
}

/// The title: a long one is set smaller and centred on the canvas, so that it stays inside it.
fn write_title(s: &mut String, c: Canvas, title: &str) {
    let (pw, _) = c.plot_size();
    let chars = title.chars().count() as f64;
    let (tx, size) = if 0.55 * 14.0 * chars <= pw + 2.0 * L {
        (L + pw / 2.0, 14.0)
    } else {
        (c.w / 2.0, (((c.w - 20.0) / (0.55 * chars)).min(14.0) * 10.0).floor() / 10.0)
    };
    let _ = write!(
        s,
        r#"<text x="{tx}" y="24" text-anchor="middle" font-size="{size}">{}</text>"#,
        esc(title)
    );
}

/// The grid lines and tick labels of both axes; `x_ticks` names the x ticks where given.
fn grid_and_ticks(
    s: &mut String,
    c: Canvas,
    xa: &Axis,
    ya: &Axis,
    x_ticks: Option<&[(f64, String)]>,
) {
    let (pw, ph) = c.plot_size();
    let x_ticks: Vec<(f64, String)> = match x_ticks {
        Some(named) => named.to_vec(),
        None => xa.ticks().into_iter().map(|t| (t, tick_label(xa, t))).collect(),
    };
    for (t, name) in x_ticks {
        let x = L + xa.frac(t) * pw;
        let _ = write!(
            s,
            r##"<line x1="{x:.1}" y1="{T}" x2="{x:.1}" y2="{}" stroke="#e0e0e0"/>"##,
            T + ph
        );
        let _ = write!(
            s,
            r#"<text x="{x:.1}" y="{}" text-anchor="middle">{}</text>"#,
            // 18 px below the frame: clear of a bottom y tick label's descent at the corner
            T + ph + 18.0,
            esc(&name)
        );
    }
    for t in ya.ticks() {
        let y = T + ph - ya.frac(t) * ph;
        let _ = write!(
            s,
            r##"<line x1="{L}" y1="{y:.1}" x2="{}" y2="{y:.1}" stroke="#e0e0e0"/>"##,
            L + pw
        );
        let _ = write!(
            s,
            r#"<text x="{}" y="{:.1}" text-anchor="end">{}</text>"#,
            L - 6.0,
            y + 4.0,
            tick_label(ya, t)
        );
    }
}

/// The right y axis: its ticks, tick labels and rotated label, in `room` px beside the plot.
fn right_axis(s: &mut String, ya: &Axis, (pw, ph): (f64, f64), label: &str, room: f64) {
    let x = L + pw;
    for t in ya.ticks() {
        let y = T + ph - ya.frac(t) * ph;
        let _ = write!(
            s,
            r#"<line x1="{x}" y1="{y:.1}" x2="{}" y2="{y:.1}" stroke="black"/><text x="{}" y="{:.1}" text-anchor="start">{}</text>"#,
            x + 4.0,
            x + 6.0,
            y + 4.0,
            tick_label(ya, t)
        );
    }
    let (lx, mid) = (x + room - 8.0, T + ph / 2.0);
    let _ = write!(
        s,
        r#"<text x="{lx}" y="{mid}" text-anchor="middle" transform="rotate(90 {lx} {mid})">{}</text>"#,
        esc(label)
    );
}

/// Renders a figure as SVG text.
pub fn render(fig: &Figure) -> String {
    match &fig.plot {
        Plot::Lines { x, series, x_label, y_label, x_scale, y_scale, y2_label, x_ticks, marks } => {
            lines::render(
                &fig.title,
                &fig.table,
                (x, series, marks),
                (x_label, y_label, y2_label.as_deref()),
                (*x_scale, *y_scale),
                x_ticks.as_deref(),
            )
        }
        Plot::Panels { x, x_label, panels } => {
            panels::render(&fig.title, &fig.table, x, x_label, panels)
        }
        Plot::Heatmap { x, y, z, x_label, y_label, z_label, z_scale } => heatmap::render(
            &fig.title,
            &fig.table,
            [x, y, z],
            [x_label, y_label, z_label],
            *z_scale,
        ),
    }
}

/// A line's pixel points reduced to what a screen shows: within each pixel column only the
/// first, lowest, highest and last points, in their order, so that peaks survive and a 10⁶-point
/// sweep draws as a few thousand points.
fn decimate(pts: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(pts.len().min(4096));
    let mut i = 0;
    while i < pts.len() {
        // pixel coordinates are finite and within the canvas: the column fits an i64
        let column = pts[i].0.floor() as i64;
        let mut j = i;
        let (mut lo, mut hi) = (i, i);
        while j < pts.len() && pts[j].0.floor() as i64 == column {
            if pts[j].1 < pts[lo].1 {
                lo = j;
            }
            if pts[j].1 > pts[hi].1 {
                hi = j;
            }
            j += 1;
        }
        let mut keep = [i, lo, hi, j - 1];
        keep.sort_unstable();
        for (n, &k) in keep.iter().enumerate() {
            if n == 0 || k != keep[n - 1] {
                out.push(pts[k]);
            }
        }
        i = j;
    }
    out
}

#[cfg(test)]
mod tests;
