//! The drift check: recomputed figures against the committed copies in `docs/figures`.
//!
//! Each figure's committed `<id>.csv` is read with the `csv` crate and compared with the table
//! just computed: the header must be identical, every row must have the header's number of
//! fields, text labels must be equal, and each number must agree within `tolerance` relative to
//! the largest magnitude of its column. Anything else (a missing file, a ragged row, a cell that
//! is not a number) is a failure, never a pass.

use crate::{Error, Result};
use ride::table::{Figure, Table};
use std::path::Path;

/// Compares every figure with `<dir>/<id>.csv`.
///
/// # Errors
/// [`Error::Committed`] for a tolerance that is not finite and > 0; [`Error::Drift`] listing
/// every file that is missing, malformed or differs.
pub fn check(figs: &[Figure], dir: &Path, tolerance: f64) -> Result<()> {
    if !(tolerance.is_finite() && tolerance > 0.0) {
        return Err(Error::Committed {
            path: dir.into(),
            message: format!("tolerance {tolerance}: expected a finite value > 0"),
        });
    }
    let failures: Vec<String> = figs
        .iter()
        .filter_map(|f| {
            let path = dir.join(format!("{}.csv", f.id));
            compare(&f.table, &path, tolerance).err().map(|m| format!("{}: {m}", path.display()))
        })
        .collect();
    if failures.is_empty() { Ok(()) } else { Err(Error::Drift(failures)) }
}

/// The first difference between `table` and the committed CSV at `path`, if any.
fn compare(table: &Table, path: &Path, tol: f64) -> std::result::Result<(), String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read it: {e}"))?;
    let mut rdr = csv::ReaderBuilder::new().flexible(true).from_reader(text.as_bytes());
    let header = rdr.headers().map_err(|e| e.to_string())?.clone();
    let label = table.labels.as_ref().map(|(name, _)| name.as_str());
    let expected: Vec<&str> =
        label.into_iter().chain(table.columns.iter().map(String::as_str)).collect();
    if header.iter().ne(expected.iter().copied()) {
        return Err(format!(
            "header changed: committed `{}`, now `{}`",
            header.iter().collect::<Vec<_>>().join(","),
            expected.join(",")
        ));
    }
    let records: Vec<csv::StringRecord> =
        rdr.records().collect::<std::result::Result<_, _>>().map_err(|e| e.to_string())?;
    if records.len() != table.rows.len() {
        return Err(format!("{} rows committed, {} now", records.len(), table.rows.len()));
    }
    let scale: Vec<f64> = (0..table.columns.len())
        .map(|c| table.rows.iter().fold(0.0_f64, |m, r| m.max(r[c].abs())).max(f64::MIN_POSITIVE))
        .collect();
    for (r, (rec, row)) in records.iter().zip(&table.rows).enumerate() {
        compare_row(table, r, rec, row, &scale, tol)?;
    }
    Ok(())
}

/// Compares one committed record with a recomputed row.
fn compare_row(
    table: &Table,
    r: usize,
    rec: &csv::StringRecord,
    row: &[f64],
    scale: &[f64],
    tol: f64,
) -> std::result::Result<(), String> {
    let skip = usize::from(table.labels.is_some());
    if rec.len() != skip + row.len() {
        return Err(format!(
            "row {}: {} fields, the header has {}",
            r + 1,
            rec.len(),
            skip + row.len()
        ));
    }
    if let Some((_, labels)) = &table.labels
        && rec.get(0) != Some(labels[r].as_str())
    {
        return Err(format!(
            "row {}: label `{}`, now `{}`",
            r + 1,
            rec.get(0).unwrap_or(""),
            labels[r]
        ));
    }
    for (c, v) in row.iter().enumerate() {
        let cell = rec.get(skip + c).unwrap_or("");
        let committed: f64 = cell.parse().map_err(|_| {
            format!("row {}, column {}: `{cell}` is not a number", r + 1, table.columns[c])
        })?;
        let drift = (committed - v).abs();
        if drift.is_nan() || drift > tol * scale[c] {
            return Err(format!(
                "row {}, column {}: committed {committed}, recomputed {v} (tolerance {tol} × {:.3e})",
                r + 1,
                table.columns[c],
                scale[c]
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use ride::table::{Plot, Scale};

    fn figure(rows: Vec<Vec<f64>>) -> Figure {
        let mut table = Table::new(&["freq_hz", "y"]);
        for r in rows {
            table.push(r);
        }
        Figure {
            id: "t".into(),
            title: "t".into(),
            table,
            plot: Plot::lines("freq_hz", vec![], "", "", Scale::Linear, Scale::Linear),
        }
    }

    fn committed(text: &str) -> tempdir::Dir {
        let d = tempdir::Dir::new();
        std::fs::write(d.0.join("t.csv"), text).unwrap();
        d
    }

    mod tempdir {
        /// A scratch folder under the target directory, removed on drop.
        pub struct Dir(pub std::path::PathBuf);
        impl Dir {
            pub fn new() -> Self {
                use std::sync::atomic::{AtomicUsize, Ordering};
                static N: AtomicUsize = AtomicUsize::new(0);
                let p = std::env::temp_dir().join(format!(
                    "ride-paper-check-{}-{}",
                    std::process::id(),
                    N.fetch_add(1, Ordering::Relaxed)
                ));
                std::fs::create_dir_all(&p).unwrap();
                Self(p)
            }
        }
        impl Drop for Dir {
            fn drop(&mut self) {
                let _ = std::fs::remove_dir_all(&self.0);
            }
        }
    }

    #[test]
    fn agreeing_data_passes_and_drift_fails() {
        let f = figure(vec![vec![1.0, 2.0], vec![2.0, 4.0]]);
        let d = committed("freq_hz,y\n1,2\n2,4.000000001\n");
        check(std::slice::from_ref(&f), &d.0, 1e-6).unwrap();
        let d = committed("freq_hz,y\n1,2\n2,4.1\n");
        let e = check(std::slice::from_ref(&f), &d.0, 1e-6).unwrap_err().to_string();
        assert!(e.contains("row 2, column y"), "{e}");
    }

    #[test]
    fn a_check_that_cannot_fail_is_refused() {
        // regression (issue: `figures --check` that cannot fail): NaN, infinite or negative
        // tolerances, ragged rows and cells that are not numbers
        let f = figure(vec![vec![1.0, 2.0]]);
        let d = committed("freq_hz,y\n1,2\n");
        for tol in [f64::NAN, f64::INFINITY, -1.0, 0.0] {
            assert!(check(std::slice::from_ref(&f), &d.0, tol).is_err(), "tolerance {tol}");
        }
        for text in ["freq_hz,y\n1,2,3\n", "freq_hz,y\n1\n", "freq_hz,y\n1,abc\n", "freq_hz\n1\n"] {
            let d = committed(text);
            assert!(check(std::slice::from_ref(&f), &d.0, 1e-6).is_err(), "{text:?}");
        }
        let none = tempdir::Dir::new();
        assert!(check(std::slice::from_ref(&f), &none.0, 1e-6).is_err(), "missing file");
    }
}
