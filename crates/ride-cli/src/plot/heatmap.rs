//! Heat maps of z over a regular (x, y) grid given in long form, with a colour bar. Each cell
//! covers its own value range on the axes (half-way to its neighbours), so unevenly spaced
//! values are drawn where they are.

use super::{Axis, Canvas, H, L, R, T, W, esc, frame, label};
use ride::table::{Scale, Table};
use std::fmt::Write;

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

/// The sorted distinct values of a column.
fn distinct(v: &[f64]) -> Vec<f64> {
    let mut u: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    u.sort_by(f64::total_cmp);
    u.dedup();
    u
}

/// The cell edges of the kept values `u[keep]`: half-way between neighbours, the outer ones half
/// a step beyond the ends (a single value gets a unit-wide cell).
fn edges(u: &[f64], keep: &[usize]) -> Vec<f64> {
    let v: Vec<f64> = keep.iter().map(|&i| u[i]).collect();
    match v.len() {
        0 => vec![0.0, 1.0],
        1 => vec![v[0] - 0.5, v[0] + 0.5],
        n => {
            let mut e = vec![v[0] - 0.5 * (v[1] - v[0])];
            e.extend(v.windows(2).map(|w| 0.5 * (w[0] + w[1])));
            e.push(v[n - 1] + 0.5 * (v[n - 1] - v[n - 2]));
            e
        }
    }
}

/// Every `step`-th index of `n`, so that at most 200 cells are drawn along an axis.
fn kept(n: usize) -> (usize, Vec<usize>) {
    let step = n.div_ceil(200).max(1);
    (step, (0..n).step_by(step).collect())
}

/// Renders a heat map.
pub(super) fn render(
    title: &str,
    t: &Table,
    [x, y, z]: [&str; 3],
    [x_label, y_label, z_label]: [&str; 3],
    zs: Scale,
) -> String {
    let col = |n: &str| t.column(n).unwrap_or_default();
    let (xv, yv, zv) = (col(x), col(y), col(z));
    let (ux, uy) = (distinct(&xv), distinct(&yv));
    let ((sx, kx), (sy, ky)) = (kept(ux.len()), kept(uy.len()));
    let (ex, ey) = (edges(&ux, &kx), edges(&uy, &ky));
    let xa = Axis { lo: ex[0], hi: ex[ex.len() - 1], scale: Scale::Linear };
    let ya = Axis { lo: ey[0], hi: ey[ey.len() - 1], scale: Scale::Linear };
    // a tight colour range: the data's own minimum and maximum
    let zpos = zv.iter().copied().filter(|v| v.is_finite() && (zs == Scale::Linear || *v > 0.0));
    let (zlo, zhi) =
        zpos.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    let za = if zlo < zhi {
        Axis { lo: zlo, hi: zhi, scale: zs }
    } else {
        Axis::new(zv.iter().copied(), zs)
    };
    let c = Canvas { w: W, h: H };
    let (pw, ph) = c.plot_size();
    let mut s = String::new();
    frame(&mut s, c, title, &xa, &ya, x_label, y_label, None);
    // one path per colour level out of 64, so that a 35 000-point map stays a few hundred kB
    let mut levels: Vec<String> = vec![String::new(); 64];
    for ((a, b), v) in xv.iter().zip(&yv).zip(&zv) {
        let (i, j) = (ux.partition_point(|u| u < a), uy.partition_point(|u| u < b));
        if i % sx != 0 || j % sy != 0 || !v.is_finite() {
            continue;
        }
        let (ci, cj) = (i / sx, j / sy);
        let (x0, x1) = (L + xa.frac(ex[ci]) * pw, L + xa.frac(ex[ci + 1]) * pw);
        let (y0, y1) = (T + ph - ya.frac(ey[cj + 1]) * ph, T + ph - ya.frac(ey[cj]) * ph);
        let level = (za.frac(*v).clamp(0.0, 1.0) * 63.0).round() as usize;
        // a 0.3 px overlap hides the seams between cells
        let (dx, dy) = (x1 - x0 + 0.3, y1 - y0 + 0.3);
        let _ = write!(levels[level], "M{x0:.1} {y0:.1}h{dx:.2}v{dy:.2}h-{dx:.2}z");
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
    colour_bar(&mut s, &za, zs, ph, z_label);
    s.push_str("</svg>\n");
    s
}

/// The colour bar, its ticks and, beside the tick labels, its label.
fn colour_bar(s: &mut String, za: &Axis, zs: Scale, ph: f64, z_label: &str) {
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
        // 0.5 × 10 and 5 × 1 are one tick, drawn once
        zt.sort_by(f64::total_cmp);
        zt.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * b.abs());
    }
    let widest = zt.iter().map(|t| label(*t).chars().count()).max().unwrap_or(1) as f64;
    for tk in zt {
        let yy = T + ph - za.frac(tk) * ph;
        let _ = write!(s, r#"<text x="{}" y="{:.1}">{}</text>"#, bx + 24.0, yy + 4.0, label(tk));
    }
    // the label just right of the widest tick label, not at the canvas edge
    let lx = bx + 24.0 + super::CHAR * widest + 14.0;
    let mid = T + ph / 2.0;
    let _ = write!(
        s,
        r#"<text x="{lx}" y="{mid}" text-anchor="middle" transform="rotate(-90 {lx} {mid})">{}</text>"#,
        esc(z_label)
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_span_their_own_value_range() {
        // regression: cells were placed by index on a value axis, so unevenly spaced values
        // (fig07b's dampings) were drawn as bands of equal width in the wrong places
        let u = [0.0, 1.0, 3.0];
        let e = edges(&u, &[0, 1, 2]);
        assert_eq!(e, [-0.5, 0.5, 2.0, 4.0]);
        assert_eq!(edges(&[5.0], &[0]), [4.5, 5.5]);
        let (step, k) = kept(401);
        assert_eq!((step, k.len()), (3, 134));
    }
}
