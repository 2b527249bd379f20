//! The typed output layer: every command returns a [`Report`] (a `Serialize` result with a
//! tabular view and, where it has one, a plot), and one renderer writes it as `csv` (the `csv`
//! crate), `json` (serde) or `table` (aligned columns for a terminal). Files are staged and
//! committed together ([`crate::outputs`]), so that a failed run never leaves a half-written
//! output.

pub mod csv_stream;

use anyhow::Result;
use clap::builder::{PossibleValuesParser, TypedValueParser};
use ride::table::{Figure, Table, format_number};
use serde::Serialize;
use std::io::Write;

/// An output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Comma-separated values with a header.
    Csv,
    /// JSON.
    Json,
    /// Aligned columns for a terminal.
    Table,
}

impl Format {
    fn name(self) -> &'static str {
        match self {
            Format::Csv => "csv",
            Format::Json => "json",
            Format::Table => "table",
        }
    }
}

/// A `--format` parser that offers only `formats`.
pub fn formats(formats: &'static [Format]) -> impl TypedValueParser<Value = Format> {
    PossibleValuesParser::new(formats.iter().map(|f| f.name())).map(|s| {
        [Format::Csv, Format::Json, Format::Table]
            .into_iter()
            .find(|f| f.name() == s)
            .unwrap_or(Format::Csv)
    })
}

/// Every format.
pub const ALL_FORMATS: &[Format] = &[Format::Csv, Format::Json, Format::Table];

/// One cell of a tabular result.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// A number, printed at full precision (shortest round-trip form).
    Num(f64),
    /// Text (a name, a flag list).
    Text(String),
}

impl Cell {
    pub(crate) fn text(&self) -> String {
        match self {
            Cell::Num(v) => format_number(*v),
            Cell::Text(s) => s.clone(),
        }
    }

    /// For a terminal: numbers to 6 significant digits (csv and json keep 10 and full).
    fn short(&self) -> String {
        match self {
            Cell::Num(v) => {
                let r: f64 = format!("{v:.5e}").parse().unwrap_or(*v);
                if r == 0.0 || (1e-4..1e9).contains(&r.abs()) {
                    format!("{r}")
                } else {
                    format!("{r:e}")
                }
            }
            Cell::Text(s) => s.clone(),
        }
    }
}

/// A tabular result: a header and rows of cells.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Rows {
    /// Column names.
    pub header: Vec<String>,
    /// Rows, one cell per column.
    pub rows: Vec<Vec<Cell>>,
}

impl Rows {
    /// Empty rows with these columns.
    pub fn new<S: AsRef<str>>(header: &[S]) -> Self {
        Self { header: header.iter().map(|h| h.as_ref().to_string()).collect(), rows: vec![] }
    }

    /// The first non-finite number, as (row, column name).
    pub(crate) fn first_non_finite(&self) -> Option<(usize, &str)> {
        self.rows.iter().enumerate().find_map(|(r, row)| {
            row.iter()
                .position(|c| matches!(c, Cell::Num(v) if !v.is_finite()))
                .map(|c| (r, self.header[c].as_str()))
        })
    }
}

impl From<&Table> for Rows {
    fn from(t: &Table) -> Self {
        let mut header: Vec<String> = t.labels.iter().map(|l| l.0.clone()).collect();
        header.extend(t.columns.iter().cloned());
        let rows = t
            .rows
            .iter()
            .enumerate()
            .map(|(r, row)| {
                let label = t.labels.iter().map(|l| Cell::Text(l.1[r].clone()));
                label.chain(row.iter().map(|v| Cell::Num(*v))).collect()
            })
            .collect();
        Self { header, rows }
    }
}

/// The `units` object of a JSON result: field or column name to unit.
pub type Units = std::collections::BTreeMap<String, String>;

/// A [`Units`] from pairs.
pub fn units(pairs: &[(&str, &str)]) -> Units {
    pairs.iter().map(|(k, u)| (k.to_string(), u.to_string())).collect()
}

/// The unit of a vehicle-file key.
pub const KEY_UNIT: &str = ride::study::KEY_UNIT;

/// A command's result.
pub trait Report: Serialize {
    /// The tabular view, for `csv` and `table`.
    fn rows(&self) -> Rows;
    /// The plot, for `--plot`.
    fn figure(&self) -> Option<Figure> {
        None
    }
    /// Lines printed after the `table` view (what a table cannot hold).
    fn notes(&self) -> Vec<String> {
        vec![]
    }
}

/// Writes the report in `format` into `w`, streaming: the JSON and CSV texts are never held
/// whole in memory. A non-finite number is an error, never printed.
///
/// # Errors
/// A non-finite value in the result, or a write error.
pub fn render_into(format: Format, r: &impl Report, w: &mut impl Write) -> Result<()> {
    let rows = r.rows();
    if let Some((row, col)) = rows.first_non_finite() {
        return Err(non_finite(row, col));
    }
    match format {
        Format::Csv => {
            let mut c = crate::output::csv_stream::CsvStream::new(&mut *w);
            c.block(&rows)?;
            c.finish()?;
        }
        Format::Json => {
            serde_json::to_writer_pretty(&mut *w, r).map_err(json_error)?;
            w.write_all(b"\n")?;
        }
        Format::Table => {
            w.write_all(table_text(&rows).as_bytes())?;
            for n in r.notes() {
                w.write_all(n.as_bytes())?;
                w.write_all(b"\n")?;
            }
        }
    }
    Ok(())
}

/// The error for a non-finite number at `row` (0-based) of column `col`.
pub(crate) fn non_finite(row: usize, col: &str) -> anyhow::Error {
    anyhow::anyhow!(
        "the result has a non-finite value (row {}, column `{col}`): refusing to write it",
        row + 1
    )
}

/// A serialisation error, explained where a file name is not UTF-8.
fn json_error(e: serde_json::Error) -> anyhow::Error {
    // serialising our own reports fails on data only where a path is not UTF-8
    if e.is_data() {
        anyhow::anyhow!(
            "a file name in the result is not valid UTF-8, which JSON cannot hold: rename the \
             file, or use --format csv"
        )
    } else {
        e.into()
    }
}

/// CSV text, quoted where a cell needs it.
pub fn csv_text(rows: &Rows) -> Result<String> {
    Ok(String::from_utf8(csv_bytes(Some(&rows.header), &rows.rows)?)?)
}

/// The CSV text of `rows`, after `header` if given: the one place cells become CSV.
pub(crate) fn csv_bytes(header: Option<&[String]>, rows: &[Vec<Cell>]) -> Result<Vec<u8>> {
    let mut c = csv::Writer::from_writer(Vec::new());
    if let Some(h) = header {
        c.write_record(h)?;
    }
    for row in rows {
        c.write_record(row.iter().map(Cell::text))?;
    }
    c.into_inner().map_err(|e| anyhow::anyhow!("CSV output: {}", e.error()))
}

/// Pretty JSON with a final newline.
pub fn json_text(v: &impl Serialize) -> Result<String> {
    let mut s = serde_json::to_string_pretty(v).map_err(json_error)?;
    s.push('\n');
    Ok(s)
}

/// Aligned columns: numbers right-aligned, text left-aligned.
fn table_text(rows: &Rows) -> String {
    let cells: Vec<Vec<String>> =
        rows.rows.iter().map(|r| r.iter().map(Cell::short).collect()).collect();
    let width: Vec<usize> = (0..rows.header.len())
        .map(|c| {
            cells
                .iter()
                .map(|r| r[c].chars().count())
                .chain([rows.header[c].chars().count()])
                .max()
                .unwrap_or(0)
        })
        .collect();
    let numeric: Vec<bool> = (0..rows.header.len())
        .map(|c| rows.rows.iter().all(|r| matches!(r[c], Cell::Num(_))))
        .collect();
    let line = |v: &[String]| {
        let parts: Vec<String> = v
            .iter()
            .enumerate()
            .map(|(c, s)| {
                if numeric[c] {
                    format!("{s:>w$}", w = width[c])
                } else {
                    format!("{s:<w$}", w = width[c])
                }
            })
            .collect();
        parts.join("  ").trim_end().to_string() + "\n"
    };
    let mut s = line(&rows.header);
    for r in &cells {
        s.push_str(&line(r));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_quotes_names_with_commas() {
        // regression: a two-factor study's variant `a=1,b=2` broke every CSV reader
        let mut r = Rows::new(&["variant", "dci"]);
        r.rows.push(vec![Cell::Text("a=1,b=2".into()), Cell::Num(1.5)]);
        assert_eq!(csv_text(&r).unwrap(), "variant,dci\n\"a=1,b=2\",1.5\n");
    }

    #[test]
    fn table_aligns_columns() {
        let mut r = Rows::new(&["name", "value"]);
        r.rows.push(vec![Cell::Text("a".into()), Cell::Num(10.0)]);
        r.rows.push(vec![Cell::Text("long".into()), Cell::Num(1.0 / 3.0)]);
        assert_eq!(table_text(&r), "name     value\na           10\nlong  0.333333\n");
    }
}
