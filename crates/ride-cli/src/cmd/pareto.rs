//! `ride pareto`: the trade-off front between two metrics on a random road
//! (`ride::optimize::pareto`).

use super::optimize::{Common, problem};
use crate::args::OutArgs;
use crate::errors::usage;
use crate::output::{ALL_FORMATS, Format, formats};
use crate::output::{Report, Rows};
use anyhow::Result;
use ride::metrics::Metric;
use ride::optimize::{FrontPoint, pareto_with_progress};
use ride::table::{Figure, Plot, Scale, Series, Table};
use serde::Serialize;

/// The flags of `ride pareto`.
#[derive(Debug, clap::Args)]
pub struct ParetoArgs {
    #[command(flatten)]
    common: Common,
    /// The two metrics, A,B (each as for `optimize --objective`); over several --condition, A is
    /// combined as --aggregate says and B is its worst condition.
    #[arg(long, value_delimiter = ',', required = true)]
    objectives: Vec<String>,
    /// Designs on the front, spread at equal arc length along it.
    #[arg(long, default_value_t = 15)]
    designs: usize,
    /// Number of log-spaced frequencies of the road integration, where it is one (as for
    /// `optimize`).
    #[arg(long, default_value_t = ride::spec::ProblemSpec::DEFAULT_POINTS)]
    points: usize,
    /// Output format.
    #[arg(long, value_parser = formats(ALL_FORMATS), default_value = "csv")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

/// The result of `ride pareto`.
#[derive(Debug, Serialize)]
struct ParetoReport {
    keys: Vec<String>,
    objectives: [Metric; 2],
    front: Vec<FrontPoint>,
    evaluations: usize,
    units: crate::output::Units,
    /// The vehicle file's own design's two metrics (A, B), marked on the plot.
    #[serde(skip)]
    file_design: Option<[f64; 2]>,
    /// The file's values of the free keys.
    #[serde(skip)]
    file_values: Vec<(String, f64)>,
    /// The vehicle's name, for the plot's title.
    #[serde(skip)]
    name: String,
}

impl ParetoReport {
    /// The legend label of the file's own design: its values of the free keys.
    fn file_label(&self) -> String {
        let values: Vec<String> = self
            .file_values
            .iter()
            .map(|(k, v)| {
                let unit = ride::vehicle::key_unit(k).map_or(String::new(), |u| format!(" {u}"));
                format!("{k} = {}{unit}", ride::table::format_number(*v))
            })
            .collect();
        format!("this file's design ({})", values.join(", "))
    }

    fn table(&self) -> Table {
        let names: Vec<String> = self.objectives.iter().map(Metric::to_string).collect();
        let mut cols: Vec<&str> = self.keys.iter().map(String::as_str).collect();
        cols.extend(names.iter().map(String::as_str));
        let mut t = Table::new(&cols);
        for p in &self.front {
            let mut row: Vec<f64> = p.values.iter().map(|v| v.1).collect();
            row.extend(p.metrics);
            t.push(row);
        }
        t
    }
}

/// A metric's axis label with its unit.
fn labelled(metric: Metric) -> String {
    match metric.quantity {
        ride::metrics::Quantity::MeanDci => format!("{metric} (Table 5 scale)"),
        _ => format!("{metric} ({})", metric.unit()),
    }
}

impl Report for ParetoReport {
    fn rows(&self) -> Rows {
        Rows::from(&self.table())
    }
    fn figure(&self) -> Option<Figure> {
        let [a, b] = self.objectives;
        let fig = Figure {
            id: "pareto".into(),
            title: format!(
                "{}: trade-off front, {a} against {b} over {}",
                self.name,
                self.keys.join(", ")
            ),
            table: self.table(),
            plot: Plot::lines(
                b.to_string(),
                vec![Series {
                    markers: true,
                    ..Series::line(&a.to_string(), "non-dominated designs")
                }],
                labelled(b),
                labelled(a),
                Scale::Linear,
                Scale::Linear,
            ),
        };
        Some(match self.file_design {
            Some([va, vb]) => fig.with_mark(&self.file_label(), vb, va),
            None => fig,
        })
    }
}

/// Runs `ride pareto`.
pub fn run_pareto(a: ParetoArgs) -> Result<()> {
    let [oa, ob] = <[String; 2]>::try_from(a.objectives.clone()).map_err(|v| {
        usage("--objectives", format!("{} metric(s) given: expected exactly two, A,B", v.len()))
    })?;
    let (oa, ob): (Metric, Metric) = (oa.parse()?, ob.parse()?);
    a.out.check_plot_name()?;
    let p = problem(&a.common, oa, a.points)?;
    ride::optimize::check_free(&p.free)?;
    let designs = ride::optimize::max_evaluations(p.free.len()).saturating_mul(a.designs);
    crate::args::check_work("pareto (designs at most)", designs, a.points)?;
    let steps = 2 + 2 * a.designs.saturating_sub(2);
    let bar = crate::progress::Progress::new("pareto", steps, "designs");
    let (front, evaluations) = pareto_with_progress(&p, oa, ob, a.designs, &|| bar.tick())?;
    bar.finish();
    let mut units: crate::output::Units =
        p.free.iter().map(|f| (f.key.clone(), crate::output::KEY_UNIT.into())).collect();
    for o in [oa, ob] {
        units.insert(o.to_string(), o.unit().into());
    }
    // the file's own design, for the plot to mark beside the front (on its axes: over several
    // conditions, A combined and B at its worst)
    let file_design = match &a.out.plot {
        Some(_) => Some(p.metrics_of(&p.doc.build()?, &[oa, ob])?)
            .and_then(|m| <[f64; 2]>::try_from(m).ok()),
        None => None,
    };
    let file_values =
        p.free.iter().filter_map(|f| Some((f.key.clone(), p.doc.number(&f.key)?))).collect();
    let report = ParetoReport {
        name: p.doc.display_name(),
        file_design,
        file_values,
        units,
        keys: p.free.iter().map(|f| f.key.clone()).collect(),
        objectives: [oa, ob],
        front,
        evaluations,
    };
    a.out.write(a.format, &report)
}
