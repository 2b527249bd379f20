//! `ride plot`: overlays columns of earlier runs' CSV results in one SVG, for comparing runs,
//! speeds or variants without another plotting tool.

use crate::errors::usage;
use anyhow::Result;
use ride::table::{Figure, Plot, Scale, Series, Table};
use std::path::PathBuf;

/// The flags of `ride plot`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// CSV files written by earlier runs (`--out x.csv`), each with a header line.
    #[arg(required = true, value_name = "FILE.csv")]
    files: Vec<PathBuf>,
    /// The x column, present in every file (for example freq_hz).
    #[arg(long)]
    x: String,
    /// The y columns, comma separated, each present in every file: one line per file and column.
    #[arg(long, value_delimiter = ',', required = true)]
    y: Vec<String>,
    /// The legend name of each file, comma separated, in order (default: the file names).
    #[arg(long, value_delimiter = ',')]
    labels: Vec<String>,
    /// The x-axis label (default: the x column's name, whose suffix gives its unit: `freq_hz`).
    #[arg(long)]
    x_label: Option<String>,
    /// The y-axis label (default: the y columns' names).
    #[arg(long)]
    y_label: Option<String>,
    /// The title (default: the y columns against the x column).
    #[arg(long)]
    title: Option<String>,
    /// A logarithmic x axis.
    #[arg(long)]
    log_x: bool,
    /// A logarithmic y axis.
    #[arg(long)]
    log_y: bool,
    /// Markers at the points instead of lines (for results that are not a curve, such as a
    /// front's designs).
    #[arg(long)]
    markers: bool,
    /// The SVG to write (`-`: stdout).
    #[arg(short = 'o', long = "out", value_name = "FILE.svg", default_value = "-")]
    out: PathBuf,
}

/// Runs `ride plot`.
pub fn run(a: Args) -> Result<()> {
    let svg = a.out.extension().is_some_and(|e| e.eq_ignore_ascii_case("svg"));
    if !svg && a.out.as_os_str() != "-" {
        return Err(usage(&format!("--out {}", a.out.display()), "the plot is SVG: name it *.svg"));
    }
    if !a.labels.is_empty() && a.labels.len() != a.files.len() {
        return Err(usage(
            "--labels",
            format!("{} label(s) for {} file(s): give one per file", a.labels.len(), a.files.len()),
        ));
    }
    let names: Vec<String> = match a.labels.is_empty() {
        true => a.files.iter().map(|f| crate::paths::stem(f)).collect(),
        false => a.labels.clone(),
    };
    let fig = figure(&a, &names)?;
    let mut o = crate::outputs::Outputs::new();
    o.add(&a.out, crate::plot::render(&fig).as_bytes())?;
    o.commit()
}

/// A column's axis label with its unit where the name tells it: a metric (`seat_accel_rms
/// (m/s²)`), a vehicle key (`front.damping (N·s/m)`), or a unit suffix (`freq_hz (Hz)`).
fn column_label(column: &str) -> String {
    const SUFFIXES: [(&str, &str); 5] =
        [("_hz", "Hz"), ("_deg", "deg"), ("_mps", "m/s"), ("_s", "s"), ("_m", "m")];
    let unit = ride::metrics::unit_of(column)
        .or_else(|| ride::vehicle::key_unit(column))
        // random-road's PSD columns before the plain suffixes (`…_per_hz` ends in `_hz` too)
        .or_else(|| {
            super::random_road::PSD_UNITS
                .iter()
                .find(|(_, s, _)| column.strip_suffix(s).is_some_and(|c| c.ends_with('_')))
                .map(|(_, _, label)| *label)
        })
        .or_else(|| SUFFIXES.iter().find(|(s, _)| column.ends_with(s)).map(|(_, u)| *u));
    match unit {
        Some(u) => format!("{column} ({u})"),
        None => column.to_string(),
    }
}

/// One table of every file's rows, one after another: the x column, then a column per file and
/// y column that holds that file's values and is a gap (NaN) on the other files' rows, so that
/// each line is drawn over its own file's x values only.
fn figure(a: &Args, names: &[String]) -> Result<Figure> {
    let mut wanted: Vec<&str> = vec![a.x.as_str()];
    wanted.extend(a.y.iter().map(String::as_str));
    let mut columns = vec![a.x.clone()];
    let mut series = vec![];
    for name in names {
        for y in &a.y {
            let column = format!("{name}: {y}");
            let label = if a.y.len() == 1 { name.clone() } else { column.clone() };
            series.push(Series { markers: a.markers, ..Series::line(&column, &label) });
            columns.push(column);
        }
    }
    let mut table = Table::new(&columns.iter().map(String::as_str).collect::<Vec<_>>());
    for (k, file) in a.files.iter().enumerate() {
        let part = Table::read_csv(file, &wanted)?;
        for row in part.rows {
            let mut line = vec![f64::NAN; columns.len()];
            line[0] = row[0];
            line[1 + k * a.y.len()..1 + (k + 1) * a.y.len()].copy_from_slice(&row[1..]);
            table.rows.push(line);
        }
    }
    let scale = |log: bool| if log { Scale::Log } else { Scale::Linear };
    Ok(Figure {
        id: "plot".into(),
        title: a.title.clone().unwrap_or_else(|| format!("{} against {}", a.y.join(", "), a.x)),
        table,
        plot: Plot::lines(
            a.x.clone(),
            series,
            a.x_label.clone().unwrap_or_else(|| column_label(&a.x)),
            a.y_label.clone().unwrap_or_else(|| {
                a.y.iter().map(|y| column_label(y)).collect::<Vec<_>>().join(", ")
            }),
            scale(a.log_x),
            scale(a.log_y),
        ),
    })
}
