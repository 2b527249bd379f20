//! Stacked panels: line plots over one shared x column, each with its own y axis, drawn one
//! below the other in one SVG.

use ride::table::{Panel, Scale, Table};

/// Renders `panels` of `t` against column `x`, top first: each is a whole line plot (the title
/// on the first, the x label on the last), placed below the previous one.
pub(super) fn render(title: &str, t: &Table, x: &str, x_label: &str, panels: &[Panel]) -> String {
    let mut parts: Vec<(f64, f64, String)> = Vec::with_capacity(panels.len());
    for (k, p) in panels.iter().enumerate() {
        let svg = super::lines::render(
            if k == 0 { title } else { "" },
            t,
            (x, &p.series, &[]),
            (if k + 1 == panels.len() { x_label } else { "" }, &p.y_label, None),
            (Scale::Linear, p.y_scale),
            None,
        );
        let (w, h) = (size(&svg, "width"), size(&svg, "height"));
        // the plot's elements without its own <svg …> and </svg>
        let start = svg.find('>').map_or(0, |i| i + 1);
        let end = svg.rfind("</svg>").unwrap_or(svg.len());
        parts.push((w, h, svg[start..end].to_string()));
    }
    let w = parts.iter().map(|p| p.0).fold(0.0, f64::max);
    let h: f64 = parts.iter().map(|p| p.1).sum();
    let mut s = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="12"><rect width="{w}" height="{h}" fill="white"/>"#
    );
    let mut y = 0.0;
    for (_, ph, body) in parts {
        s.push_str(&format!(r#"<g transform="translate(0 {y})">{body}</g>"#));
        y += ph;
    }
    s.push_str("</svg>\n");
    s
}

/// The value of the attribute `name` of an SVG's opening tag, px.
fn size(svg: &str, name: &str) -> f64 {
    let key = format!(" {name}=\"");
    svg.find(&key)
        .and_then(|i| svg[i + key.len()..].split('"').next())
        .and_then(|v| v.parse().ok())
        .unwrap_or(0.0)
}
