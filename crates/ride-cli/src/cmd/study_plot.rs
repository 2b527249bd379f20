//! The summary plot of a study with many variants: peak and mean DCI against the first factor,
//! one pair of curves per combination of the others, instead of hundreds of DCI curves.

use ride::study::VariantResult;
use ride::table::{Figure, Plot, Scale, Series, Table};
use std::collections::BTreeMap;

/// Above this many variants `study --plot` draws the summary instead of every curve.
pub(super) const MANY: usize = 8;
/// At most this many combinations of the other factors get their own curves.
const GROUPS: usize = 12;

/// The summary figure: against the first varying key when the variants form a grid over it,
/// else against the variant number (as in the summary's order).
pub(super) fn summary_figure(title: String, results: &[VariantResult]) -> Figure {
    grid_figure(&title, results).unwrap_or_else(|| numbered_figure(title, results))
}

/// A variant's overrides as numbers, with its peak and mean DCI.
type Row = (BTreeMap<String, f64>, f64, f64);

/// Each variant's overrides as numbers; the baseline (no overrides) is left out.
fn parsed(results: &[VariantResult]) -> Option<Vec<Row>> {
    results
        .iter()
        .filter(|r| !r.overrides.is_empty())
        .map(|r| {
            let m = r
                .overrides
                .iter()
                .map(|o| {
                    let (k, v) = o.split_once('=')?;
                    Some((k.to_string(), v.parse::<f64>().ok()?))
                })
                .collect::<Option<BTreeMap<_, _>>>()?;
            Some((m, r.peak_dci, r.mean_dci))
        })
        .collect()
}

fn grid_figure(title: &str, results: &[VariantResult]) -> Option<Figure> {
    let rows = parsed(results)?;
    let keys: Vec<String> = rows.first()?.0.keys().cloned().collect();
    if rows.iter().any(|r| r.0.keys().ne(keys.iter())) {
        return None;
    }
    // values parsed from the same text: bitwise comparison is exact
    let varies = |k: &String| rows.iter().any(|r| r.0[k].to_bits() != rows[0].0[k].to_bits());
    let varying: Vec<&String> = keys.iter().filter(|k| varies(k)).collect();
    let (x_key, others) = varying.split_first()?;
    let mut xs: Vec<f64> = rows.iter().map(|r| r.0[*x_key]).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    // group label → (x → (peak, mean))
    let mut groups: BTreeMap<String, BTreeMap<u64, (f64, f64)>> = BTreeMap::new();
    for (m, peak, mean) in &rows {
        let g: Vec<String> = others.iter().map(|k| format!("{k}={}", m[*k])).collect();
        groups.entry(g.join(", ")).or_default().insert(m[*x_key].to_bits(), (*peak, *mean));
    }
    if groups.len() > GROUPS || groups.values().any(|g| g.len() != xs.len()) {
        return None;
    }
    let mut cols = vec![x_key.to_string()];
    for k in 0..groups.len() {
        cols.extend([format!("peak_{k}"), format!("mean_{k}")]);
    }
    let mut t = Table::new(&cols.iter().map(String::as_str).collect::<Vec<_>>());
    for x in &xs {
        let mut row = vec![*x];
        for g in groups.values() {
            let (p, m) = g[&x.to_bits()];
            row.extend([p, m]);
        }
        t.push(row);
    }
    let mut series = vec![];
    for (k, name) in groups.keys().enumerate() {
        let of =
            |what: &str| if name.is_empty() { what.to_string() } else { format!("{what}, {name}") };
        series.push(Series {
            colour: Some(k),
            ..Series::line(&format!("peak_{k}"), &of("peak DCI"))
        });
        series.push(Series {
            colour: Some(k),
            markers: true,
            ..Series::line(&format!("mean_{k}"), &of("mean DCI"))
        });
    }
    Some(Figure {
        id: "study-summary".into(),
        title: format!("{title}: peak and mean DCI against {x_key}"),
        table: t,
        plot: Plot::lines(
            x_key.as_str(),
            series,
            format!(
                "{x_key} ({})",
                ride::vehicle::key_unit(x_key).unwrap_or("SI, as in the vehicle file")
            ),
            "DCI (raw)",
            Scale::Linear,
            Scale::Linear,
        ),
    })
}

fn numbered_figure(title: String, results: &[VariantResult]) -> Figure {
    let mut t = Table::new(&["variant", "peak", "mean"]);
    for (i, r) in results.iter().enumerate() {
        t.push(vec![(i + 1) as f64, r.peak_dci, r.mean_dci]);
    }
    let series = vec![
        Series { markers: true, ..Series::line("peak", "peak DCI") },
        Series { markers: true, ..Series::line("mean", "mean DCI") },
    ];
    Figure {
        id: "study-summary".into(),
        title: format!("{title}: peak and mean DCI per variant"),
        table: t,
        plot: Plot::lines(
            "variant",
            series,
            "Variant (numbered in the order of the summary)",
            "DCI (raw)",
            Scale::Linear,
            Scale::Linear,
        ),
    }
}
