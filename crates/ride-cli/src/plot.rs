//! A small SVG renderer for the toolkit's two kinds of plot: lines (with optional error bars
//! and markers, linear or log axes) and heat maps with a colour bar. It writes plain SVG 1.1
//! text elements, so it needs no font files.

use ride::table::{Figure, Plot, Scale, Table};
use std::fmt::Write;

const W: f64 = 860.0;
const H: f64 = 480.0;
const L: f64 = 80.0;
const R: f64 = 260.0;
const T: f64 = 50.0;
const B: f64 = 60.0;
const COLOURS: [&str; 8] =
    ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"];
const DASHES: [&str; 4] = ["", "8,4", "2,3", "10,3,2,3"];

struct Axis {
    lo: f64,
    hi: f64,
    scale: Scale,
}

impl Axis {
    fn new(values: impl Iterator<Item = f64>, scale: Scale) -> Self {
        let v: Vec<f64> =
            values.filter(|v| v.is_finite() && (scale == Scale::Linear || *v > 0.0)).collect();
        let (mut lo, mut hi) =
            v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(*x), b.max(*x)));
        if !lo.is_finite() {
            (lo, hi) = (0.0, 1.0);
        }
        match scale {
            Scale::Log => {
                lo = 10f64.powf(lo.log10().floor());
                hi = 10f64.powf(hi.log10().ceil());
                if hi <= lo {
                    hi = lo * 10.0;
                }
                // keep at most 8 decades so that small values do not squash the plot
                if hi / lo > 1e8 {
                    lo = hi / 1e8;
                }
            }
            Scale::Linear => {
                if hi <= lo {
                    hi = lo + 1.0;
                }
                let pad = 0.04 * (hi - lo);
                lo -= pad;
                hi += pad;
            }
        }
        Self { lo, hi, scale }
    }
    fn frac(&self, v: f64) -> f64 {
        match self.scale {
            Scale::Linear => (v - self.lo) / (self.hi - self.lo),
            Scale::Log => {
                (v.max(self.lo * 1e-3).log10() - self.lo.log10())
                    / (self.hi.log10() - self.lo.log10())
            }
        }
    }
    fn ticks(&self) -> Vec<f64> {
        match self.scale {
            Scale::Log => {
                let (a, b) = (self.lo.log10().round() as i32, self.hi.log10().round() as i32);
                (a..=b).map(|e| 10f64.powi(e)).collect()
            }
            Scale::Linear => {
                let span = self.hi - self.lo;
                let raw = span / 6.0;
                let mag = 10f64.powf(raw.log10().floor());
                let step = [1.0, 2.0, 2.5, 5.0, 10.0]
                    .iter()
                    .map(|m| m * mag)
                    .find(|s| span / s <= 8.0)
                    .unwrap_or(mag * 10.0);
                let start = (self.lo / step).ceil() as i64;
                let end = (self.hi / step).floor() as i64;
                (start..=end).map(|i| i as f64 * step).collect()
            }
        }
    }
}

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

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

fn frame(s: &mut String, title: &str, xa: &Axis, ya: &Axis, x_label: &str, y_label: &str) {
    let (pw, ph) = (W - L - R, H - T - B);
    let _ = write!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" font-family="sans-serif" font-size="12">"#
    );
    let _ = write!(s, r#"<rect width="{W}" height="{H}" fill="white"/>"#);
    let _ = write!(
        s,
        r#"<text x="{}" y="24" text-anchor="middle" font-size="14">{}</text>"#,
        L + pw / 2.0,
        esc(title)
    );
    for t in xa.ticks() {
        let x = L + xa.frac(t) * pw;
        let _ = write!(
            s,
            r##"<line x1="{x:.1}" y1="{T}" x2="{x:.1}" y2="{}" stroke="#e0e0e0"/>"##,
            T + ph
        );
        let _ = write!(
            s,
            r#"<text x="{x:.1}" y="{}" text-anchor="middle">{}</text>"#,
            T + ph + 16.0,
            label(t)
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
            label(t)
        );
    }
    let _ = write!(
        s,
        r#"<rect x="{L}" y="{T}" width="{pw}" height="{ph}" fill="none" stroke="black"/>"#
    );
    let _ = write!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
        L + pw / 2.0,
        H - 18.0,
        esc(x_label)
    );
    let _ = write!(
        s,
        r#"<text x="20" y="{}" text-anchor="middle" transform="rotate(-90 20 {})">{}</text>"#,
        T + ph / 2.0,
        T + ph / 2.0,
        esc(y_label)
    );
}

/// Renders a figure as SVG text.
pub fn render(fig: &Figure) -> String {
    match &fig.plot {
        Plot::Lines { x, series, x_label, y_label, x_scale, y_scale } => {
            lines(&fig.title, &fig.table, x, series, x_label, y_label, *x_scale, *y_scale)
        }
        Plot::Heatmap { x, y, z, x_label, y_label, z_label, z_scale } => {
            heatmap(&fig.title, &fig.table, x, y, z, x_label, y_label, z_label, *z_scale)
        }
    }
}

fn col(t: &Table, name: &str) -> Vec<f64> {
    t.column(name).unwrap_or_default()
}

fn lines(
    title: &str,
    t: &Table,
    x: &str,
    series: &[ride::table::Series],
    x_label: &str,
    y_label: &str,
    xs: Scale,
    ys: Scale,
) -> String {
    let xv = col(t, x);
    let all_y = series.iter().flat_map(|s| {
        let y = col(t, &s.column);
        let e = s.error.as_ref().map(|e| col(t, e)).unwrap_or_else(|| vec![0.0; y.len()]);
        y.iter().zip(&e).flat_map(|(a, b)| [a - b, a + b]).collect::<Vec<_>>()
    });
    let xa = Axis::new(xv.iter().copied(), xs);
    let ya = Axis::new(all_y, ys);
    let (pw, ph) = (W - L - R, H - T - B);
    let mut s = String::new();
    frame(&mut s, title, &xa, &ya, x_label, y_label);
    let px = |v: f64| L + xa.frac(v).clamp(-0.01, 1.01) * pw;
    let py = |v: f64| T + ph - ya.frac(v).clamp(-0.01, 1.01) * ph;
    for (k, se) in series.iter().enumerate() {
        let c = COLOURS[se.colour.unwrap_or(k) % COLOURS.len()];
        let yv = col(t, &se.column);
        if se.markers {
            for (a, b) in xv.iter().zip(&yv) {
                let _ = write!(
                    s,
                    r#"<circle cx="{:.1}" cy="{:.1}" r="3" fill="{c}"/>"#,
                    px(*a),
                    py(*b)
                );
            }
        } else {
            let pts: Vec<String> =
                xv.iter().zip(&yv).map(|(a, b)| format!("{:.1},{:.1}", px(*a), py(*b))).collect();
            let dash = DASHES[k % DASHES.len()];
            let _ = write!(
                s,
                r#"<polyline fill="none" stroke="{c}" stroke-width="1.5" stroke-dasharray="{dash}" points="{}"/>"#,
                pts.join(" ")
            );
        }
        if let Some(e) = &se.error {
            for ((a, b), d) in xv.iter().zip(&yv).zip(col(t, e)) {
                let _ = write!(
                    s,
                    r#"<line x1="{0:.1}" y1="{1:.1}" x2="{0:.1}" y2="{2:.1}" stroke="{c}"/>"#,
                    px(*a),
                    py(b - d),
                    py(b + d)
                );
            }
        }
        let ly = T + 16.0 + 20.0 * k as f64;
        let lx = W - R + 12.0;
        if se.markers {
            let _ = write!(s, r#"<circle cx="{}" cy="{ly}" r="3" fill="{c}"/>"#, lx + 14.0);
        } else {
            let _ = write!(
                s,
                r#"<line x1="{lx}" y1="{ly}" x2="{}" y2="{ly}" stroke="{c}" stroke-width="2" stroke-dasharray="{}"/>"#,
                lx + 28.0,
                DASHES[k % DASHES.len()]
            );
        }
        let _ = write!(s, r#"<text x="{}" y="{}">{}</text>"#, lx + 34.0, ly + 4.0, esc(&se.label));
    }
    s.push_str("</svg>\n");
    s
}

/// Viridis-like colour map through five anchors.
fn colour(u: f64) -> String {
    const A: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let u = u.clamp(0.0, 1.0) * 4.0;
    let i = (u.floor() as usize).min(3);
    let f = u - i as f64;
    let m = |a: f64, b: f64| (a + (b - a) * f).round() as u8;
    format!(
        "#{:02x}{:02x}{:02x}",
        m(A[i].0, A[i + 1].0),
        m(A[i].1, A[i + 1].1),
        m(A[i].2, A[i + 1].2)
    )
}

fn heatmap(
    title: &str,
    t: &Table,
    x: &str,
    y: &str,
    z: &str,
    x_label: &str,
    y_label: &str,
    z_label: &str,
    zs: Scale,
) -> String {
    let (xv, yv, zv) = (col(t, x), col(t, y), col(t, z));
    let mut ux: Vec<f64> = xv.clone();
    ux.sort_by(f64::total_cmp);
    ux.dedup();
    let mut uy: Vec<f64> = yv.clone();
    uy.sort_by(f64::total_cmp);
    uy.dedup();
    let xa = Axis { lo: ux[0], hi: *ux.last().unwrap_or(&1.0), scale: Scale::Linear };
    let ya = Axis { lo: uy[0], hi: *uy.last().unwrap_or(&1.0), scale: Scale::Linear };
    // a tight colour range: the data's own minimum and maximum
    let zpos = zv.iter().copied().filter(|v| v.is_finite() && (zs == Scale::Linear || *v > 0.0));
    let (zlo, zhi) =
        zpos.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    let za = if zlo < zhi {
        Axis { lo: zlo, hi: zhi, scale: zs }
    } else {
        Axis::new(zv.iter().copied(), zs)
    };
    let (pw, ph) = (W - L - R, H - T - B);
    let mut s = String::new();
    frame(&mut s, title, &xa, &ya, x_label, y_label);
    // At most 200 × 200 cells (every k-th x and y value), and one path per colour level out of
    // 64, so that a 35 000-point map stays a few hundred kilobytes.
    let sx = ux.len().div_ceil(200);
    let sy = uy.len().div_ceil(200);
    let (nx, ny) = (ux.len().div_ceil(sx), uy.len().div_ceil(sy));
    let (dx, dy) = (pw / nx as f64, ph / ny as f64);
    let mut levels: Vec<String> = vec![String::new(); 64];
    for ((a, b), c) in xv.iter().zip(&yv).zip(&zv) {
        let i = ux.partition_point(|v| v < a);
        let j = uy.partition_point(|v| v < b);
        if i % sx != 0 || j % sy != 0 {
            continue;
        }
        let (ci, cj) = ((i / sx) as f64, (j / sy) as f64);
        let level = ((za.frac(*c).clamp(0.0, 1.0) * 63.0).round()) as usize;
        let _ = write!(
            levels[level],
            "M{:.1} {:.1}h{:.2}v{:.2}h-{:.2}z",
            L + ci * dx,
            T + ph - (cj + 1.0) * dy,
            dx + 0.3,
            dy + 0.3,
            dx + 0.3
        );
    }
    for (k, d) in levels.iter().enumerate() {
        if !d.is_empty() {
            let _ = write!(s, r#"<path fill="{}" d="{d}"/>"#, colour(k as f64 / 63.0));
        }
    }
    let _ = write!(
        s,
        r#"<rect x="{L}" y="{T}" width="{pw}" height="{ph}" fill="none" stroke="black"/>"#
    );
    // colour bar
    let bx = W - R + 30.0;
    for k in 0..100 {
        let u = k as f64 / 99.0;
        let _ = write!(
            s,
            r#"<rect x="{bx}" y="{:.1}" width="18" height="{:.2}" fill="{}"/>"#,
            T + ph - (u * ph) - ph / 100.0,
            ph / 100.0 + 0.5,
            colour(u)
        );
    }
    let mut zt: Vec<f64> = za.ticks().into_iter().filter(|t| *t >= za.lo && *t <= za.hi).collect();
    if zs == Scale::Log {
        // decade ticks may be too few on a tight range: add 2 and 5 within each decade
        let extra: Vec<f64> = zt
            .iter()
            .flat_map(|d| [0.2 * d, 0.5 * d, 2.0 * d, 5.0 * d])
            .filter(|t| *t >= za.lo && *t <= za.hi)
            .collect();
        zt.extend(extra);
        if zt.is_empty() {
            zt = vec![za.lo, za.hi];
        }
    }
    for tk in zt {
        let yy = T + ph - za.frac(tk) * ph;
        let _ = write!(s, r#"<text x="{}" y="{:.1}">{}</text>"#, bx + 24.0, yy + 4.0, label(tk));
    }
    let _ = write!(
        s,
        r#"<text x="{0}" y="{1}" text-anchor="middle" transform="rotate(-90 {0} {1})">{2}</text>"#,
        W - 30.0,
        T + ph / 2.0,
        esc(z_label)
    );
    s.push_str("</svg>\n");
    s
}
