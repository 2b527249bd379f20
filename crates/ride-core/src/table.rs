//! Tables of numbers and the plot that goes with each: what `ride` hands to writers and
//! renderers, and [`Table::read_csv`] to read back the columns of an earlier run's CSV.
//! Rendering and file output live in `ride-cli`.

use crate::{Error, Result};
use serde::Serialize;
use std::path::Path;

/// A rectangular table of numbers with named columns: finite in a result, with NaN for a gap
/// only in a table read back ([`Table::read_csv`]) or overlaid (`ride plot`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table {
    /// An optional first column of text labels: its name and one label per row.
    pub labels: Option<(String, Vec<String>)>,
    /// Column names.
    pub columns: Vec<String>,
    /// Rows; every row has one value per column.
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// An empty table with these columns.
    pub fn new(columns: &[&str]) -> Self {
        Self {
            labels: None,
            columns: columns.iter().map(|c| c.to_string()).collect(),
            rows: vec![],
        }
    }

    /// Appends a row.
    ///
    /// # Panics
    /// If the row has the wrong length (a programming error).
    #[track_caller]
    pub fn push(&mut self, row: Vec<f64>) {
        assert_eq!(row.len(), self.columns.len(), "row length");
        self.rows.push(row);
    }

    /// Index of a column.
    pub fn col(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }

    /// The values of a column.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.col(name)?;
        Some(self.rows.iter().map(|r| r[i]).collect())
    }

    /// The columns `names` of the CSV file at `path` (a header line, then rows), such as an
    /// earlier run's result, in that order. An empty cell reads as NaN (a gap).
    ///
    /// # Errors
    /// [`Error::File`] naming the file for a file that cannot be read or is not CSV, a column it
    /// lacks (with the columns it has), a cell that is not a number (with its line and column),
    /// no rows, or more than [`crate::grid::MAX_POINTS`] rows.
    pub fn read_csv(path: &Path, names: &[&str]) -> Result<Self> {
        let text = crate::read_text(path)?;
        let bad = |message: String| Error::File { path: path.into(), message };
        let mut reader =
            csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(text.as_bytes());
        let header = reader.headers().map_err(|e| bad(format!("not CSV: {e}")))?.clone();
        let at: Vec<usize> = names
            .iter()
            .map(|n| {
                header.iter().position(|h| h == *n).ok_or_else(|| {
                    let has: Vec<&str> = header.iter().collect();
                    bad(format!("no column `{n}`: it has {}", has.join(", ")))
                })
            })
            .collect::<Result<_>>()?;
        let mut table = Table::new(names);
        for record in reader.records() {
            let record = record.map_err(|e| bad(format!("not CSV: {e}")))?;
            let line = record.position().map_or(0, csv::Position::line);
            if table.rows.len() == crate::grid::MAX_POINTS {
                return Err(bad(format!("more than {} rows", crate::grid::MAX_POINTS)));
            }
            let row = at
                .iter()
                .zip(names)
                .map(|(i, n)| match record.get(*i).unwrap_or("") {
                    "" => Ok(f64::NAN),
                    cell => cell.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| {
                        bad(format!("line {line}, column `{n}`: `{cell}` is not a finite number"))
                    }),
                })
                .collect::<Result<Vec<f64>>>()?;
            table.rows.push(row);
        }
        if table.rows.is_empty() {
            return Err(bad("no rows below the header".into()));
        }
        Ok(table)
    }

    /// The first non-finite entry, as (row, column name), if any.
    pub fn first_non_finite(&self) -> Option<(usize, &str)> {
        for (r, row) in self.rows.iter().enumerate() {
            if let Some(c) = row.iter().position(|v| !v.is_finite()) {
                return Some((r, &self.columns[c]));
            }
        }
        None
    }
}

/// Formats a number for CSV and JSON-like text at full precision: the shortest decimal that
/// reads back to the same f64, in plain notation between 1e-5 and 1e15 and in scientific
/// notation outside.
pub fn format_number(v: f64) -> String {
    ride_solver::display_number(v)
}

/// Axis scale.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Scale {
    /// Linear axis.
    Linear,
    /// Logarithmic axis.
    Log,
}

/// One line of a line plot.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Series {
    /// Column holding y.
    pub column: String,
    /// Legend label.
    pub label: String,
    /// Column holding the half-width of an error bar at each point, if any.
    pub error: Option<String>,
    /// Draw markers instead of a line.
    pub markers: bool,
    /// Colour index to share with another series (for example a fit drawn over its data);
    /// `None` takes the series' own position.
    pub colour: Option<usize>,
    /// Drawn against the right y axis (a second unit, see [`Plot::with_right_axis`]).
    pub right_axis: bool,
    /// Column that is non-zero where a point is flagged (for example a prediction outside the
    /// fitted range): such points get a hollow marker.
    pub flag: Option<String>,
}

impl Series {
    /// A line from a column, labelled.
    pub fn line(column: &str, label: &str) -> Self {
        Self {
            column: column.into(),
            label: label.into(),
            error: None,
            markers: false,
            colour: None,
            right_axis: false,
            flag: None,
        }
    }
}

/// A point marked on a line plot, such as the vehicle file's own design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mark {
    /// x, in the x column's unit.
    pub x: f64,
    /// y, in the left axis's unit.
    pub y: f64,
    /// Legend label.
    pub label: String,
}

/// One panel of [`Plot::Panels`]: its lines and y axis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Panel {
    /// The lines.
    pub series: Vec<Series>,
    /// y-axis label with unit.
    pub y_label: String,
    /// y scale.
    pub y_scale: Scale,
}

/// How to draw a table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum Plot {
    /// Lines (or markers) of y columns against an x column.
    Lines {
        /// Column holding x.
        x: String,
        /// The lines.
        series: Vec<Series>,
        /// x-axis label with unit.
        x_label: String,
        /// y-axis label with unit.
        y_label: String,
        /// x scale.
        x_scale: Scale,
        /// y scale.
        y_scale: Scale,
        /// Label with unit of the right y axis, for the series with `right_axis`.
        y2_label: Option<String>,
        /// Named x ticks (value, name) instead of numbers, for a categorical x such as the wheel.
        x_ticks: Option<Vec<(f64, String)>>,
        /// Points marked on the plot (against the left y axis), each in the legend.
        marks: Vec<Mark>,
    },
    /// Line plots stacked over one shared x column, each with its own y axis: quantities of
    /// different units over the same time (acceleration, travel, tyre force).
    Panels {
        /// Column holding x.
        x: String,
        /// x-axis label with unit.
        x_label: String,
        /// The panels, top first.
        panels: Vec<Panel>,
    },
    /// A heat map of z over a regular (x, y) grid given in long form.
    Heatmap {
        /// Column holding x.
        x: String,
        /// Column holding y.
        y: String,
        /// Column holding the value.
        z: String,
        /// x-axis label with unit.
        x_label: String,
        /// y-axis label with unit.
        y_label: String,
        /// Colour-bar label with unit.
        z_label: String,
        /// Colour scale of z.
        z_scale: Scale,
    },
}

impl Plot {
    /// A line plot of `series` against column `x`.
    pub fn lines(
        x: impl Into<String>,
        series: Vec<Series>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
        x_scale: Scale,
        y_scale: Scale,
    ) -> Self {
        Plot::Lines {
            x: x.into(),
            series,
            x_label: x_label.into(),
            y_label: y_label.into(),
            x_scale,
            y_scale,
            y2_label: None,
            x_ticks: None,
            marks: vec![],
        }
    }

    /// The same plot with named x ticks (value, name), for a categorical x axis.
    pub fn with_x_ticks(mut self, ticks: Vec<(f64, String)>) -> Self {
        if let Plot::Lines { x_ticks, .. } = &mut self {
            *x_ticks = Some(ticks);
        }
        self
    }

    /// The same plot with a right y axis labelled `label`, for the series drawn with
    /// `right_axis` (a second unit, such as rad/m beside m/m).
    pub fn with_right_axis(mut self, label: impl Into<String>) -> Self {
        if let Plot::Lines { y2_label, .. } = &mut self {
            *y2_label = Some(label.into());
        }
        self
    }
}

/// A figure: its data and how to draw it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Figure {
    /// File stem, for example `fig06b`.
    pub id: String,
    /// Title.
    pub title: String,
    /// The data, written as `<id>.csv`.
    pub table: Table,
    /// The plot, written as `<id>.svg`.
    pub plot: Plot,
}

impl Figure {
    /// The same figure with the point (`x`, `y`) marked and listed in the legend as `label`,
    /// such as the vehicle file's own design in a sweep or beside a front. A non-finite point,
    /// or a heat map, leaves the figure as it is.
    pub fn with_mark(mut self, label: &str, x: f64, y: f64) -> Self {
        if let Plot::Lines { marks, .. } = &mut self.plot
            && x.is_finite()
            && y.is_finite()
        {
            marks.push(Mark { x, y, label: label.into() });
        }
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_mark_is_kept_beside_the_table_and_a_non_finite_one_is_not() {
        let fig = Figure {
            id: "s".into(),
            title: "t".into(),
            table: Table::new(&["k", "y"]),
            plot: Plot::lines("k", vec![], "k", "y", Scale::Linear, Scale::Linear),
        };
        let fig = fig.with_mark("the file's design", 2.0, 20.0).with_mark("none", f64::NAN, 1.0);
        let Plot::Lines { marks, .. } = &fig.plot else { panic!("lines") };
        assert_eq!(marks, &[Mark { x: 2.0, y: 20.0, label: "the file's design".into() }]);
        assert!(fig.table.rows.is_empty());
    }

    #[test]
    fn a_csv_is_read_back_by_column_and_bad_cells_are_named() {
        let dir = std::env::temp_dir().join(format!("ride-table-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("a.csv");
        std::fs::write(&p, "x,name,y\n1,a,0.5\n2,b,\n3,c,1e-3\n").unwrap();
        let t = Table::read_csv(&p, &["y", "x"]).unwrap();
        assert_eq!(t.columns, ["y", "x"]);
        assert_eq!(t.rows[0], [0.5, 1.0]);
        assert!(t.rows[1][0].is_nan() && t.rows[1][1].to_bits() == 2f64.to_bits());
        let e = Table::read_csv(&p, &["z"]).unwrap_err().to_string();
        assert!(e.contains("no column `z`: it has x, name, y") && e.contains("a.csv"), "{e}");
        let e = Table::read_csv(&p, &["name"]).unwrap_err().to_string();
        assert!(e.contains("line 2, column `name`: `a` is not a finite number"), "{e}");
        std::fs::write(&p, "x,y\n").unwrap();
        assert!(Table::read_csv(&p, &["x"]).unwrap_err().to_string().contains("no rows"));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn numbers_are_written_at_full_precision_and_read_back_exactly() {
        assert_eq!(format_number(0.1), "0.1");
        assert_eq!(format_number(2.0), "2");
        assert_eq!(format_number(1.0 / 3.0), "0.3333333333333333");
        assert_eq!(format_number(1.234567890123e-7), "1.234567890123e-7");
        assert_eq!(format_number(-2.5e20), "-2.5e20");
        for v in [1.0 / 3.0, 2800.000000001, 1e-300, -7.25e-6, 123456.789] {
            assert_eq!(format_number(v).parse::<f64>().unwrap().to_bits(), v.to_bits(), "{v}");
        }
    }
}
