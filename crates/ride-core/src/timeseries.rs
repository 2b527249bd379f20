//! Measured time histories: CSV files with a `time_s` column (uniformly sampled, s) and signal
//! columns (for example seat accelerations in m/s²), for the ISO 2631-1 time-domain evaluation.

use crate::{Error, Result};
use std::path::Path;

/// A uniformly sampled signal set.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeSeries {
    /// Sampling rate, Hz.
    pub fs_hz: f64,
    /// The requested columns, by name, in the order asked for.
    pub columns: Vec<(String, Vec<f64>)>,
}

/// Relative tolerance on the sampling interval of a "uniformly sampled" file: 0.1 % of the mean
/// step, which times printed to a few decimals meet and a dropped sample does not.
pub const UNIFORM_RTOL: f64 = 1e-3;

/// The highest sampling rate a record may have, Hz: vibration is measured at a few kHz at most,
/// and a rate far above is a `time_s` in another unit than seconds.
pub const MAX_RATE_HZ: f64 = 1e6;

/// Reads the columns `names` and `time_s` of the CSV file at `path`.
///
/// # Errors
/// [`Error::Io`] if it cannot be read; [`Error::File`] naming the file and the line or column
/// for a missing column, a cell that is not a finite number, fewer than two rows, or a
/// `time_s` that is not increasing and uniform to [`UNIFORM_RTOL`].
pub fn read(path: &Path, names: &[String]) -> Result<TimeSeries> {
    // whole, within the input cap, then parsed by the one row reader
    let text = crate::read_text(path)?;
    let (mut t, mut cols) = (vec![], vec![vec![]; names.len()]);
    rows_from(text.as_bytes(), path, names, &mut |_, ti, values| {
        t.push(ti);
        for (col, v) in cols.iter_mut().zip(values) {
            col.push(*v);
        }
        Ok(())
    })?;
    let dt = sampling_interval(&t).map_err(|e| sampling_error(path, e))?;
    Ok(TimeSeries { fs_hz: 1.0 / dt, columns: names.iter().cloned().zip(cols).collect() })
}

/// The error of a file whose `time_s` is not uniformly sampled, naming the file and the line.
fn sampling_error(path: &Path, e: Sampling) -> Error {
    let message = match e {
        Sampling::TooShort(n) => format!("{n} row(s): expected at least two samples"),
        Sampling::NotIncreasing => "time_s does not increase".into(),
        Sampling::TooFast(fs) => format!(
            "time_s steps by {} s, a rate of {fs:e} Hz: expected at most {MAX_RATE_HZ:e} Hz (is time_s in seconds?)",
            1.0 / fs
        ),
        Sampling::Uneven { index, step, dt } => format!(
            "line {}: time_s steps by {step} s where the mean step is {dt} s: expected uniform sampling",
            index + 2
        ),
    };
    Error::File { path: path.into(), message }
}

/// What receives a streamed row: its line number, `time_s` and the asked columns' values.
pub type RowSink<'a> = dyn FnMut(usize, f64, &[f64]) -> Result<()> + 'a;

/// Streams the rows of the CSV file at `path` without holding it: for each row, its line
/// number, `time_s` and the columns `names` (in that order) go to `sink`. Memory does not grow
/// with the file, so a record of any length can be read (no [`crate::MAX_INPUT_BYTES`] cap).
///
/// # Errors
/// As [`read`] for the file, a missing column or a cell; the first error of `sink`.
pub fn for_each_row(path: &Path, names: &[String], sink: &mut RowSink<'_>) -> Result<usize> {
    let file =
        std::fs::File::open(path).map_err(|reason| Error::Io { path: path.into(), reason })?;
    rows_from(std::io::BufReader::with_capacity(1 << 16, file), path, names, sink)
}

/// [`for_each_row`] on CSV text from `reader`, `path` naming it in errors (a fuzz target feeds
/// bytes through it).
///
/// # Errors
/// As [`for_each_row`].
pub fn rows_from(
    reader: impl std::io::Read,
    path: &Path,
    names: &[String],
    sink: &mut RowSink<'_>,
) -> Result<usize> {
    let err = |m: String| Error::File { path: path.into(), message: m };
    let mut rdr = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(reader);
    let header = rdr.headers().map_err(|e| err(e.to_string()))?.clone();
    let col = |n: &str| {
        header.iter().position(|h| h == n).ok_or_else(|| {
            err(format!(
                "no column `{n}` (the header has: {})",
                header.iter().collect::<Vec<_>>().join(", ")
            ))
        })
    };
    let ct = col("time_s")?;
    let idx: Vec<usize> = names.iter().map(|n| col(n)).collect::<Result<_>>()?;
    let (mut rec, mut values) = (csv::StringRecord::new(), vec![0.0; names.len()]);
    let mut rows = 0;
    loop {
        let line = rows + 2;
        match rdr.read_record(&mut rec) {
            Ok(true) => {}
            Ok(false) => break,
            Err(e) => return Err(err(format!("line {line}: {e}"))),
        }
        let num = |c: usize, name: &str| -> Result<f64> {
            let s = rec.get(c).unwrap_or("");
            s.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| {
                err(format!("line {line}: {name} = `{s}`: expected a finite number"))
            })
        };
        let t = num(ct, "time_s")?;
        for (k, &c) in idx.iter().enumerate() {
            values[k] = num(c, &names[k])?;
        }
        sink(line, t, &values)?;
        rows += 1;
    }
    Ok(rows)
}

/// The sampling interval (s) and the number of rows of the file at `path`, streamed: the same
/// check as [`read`] (every step within [`UNIFORM_RTOL`] of the mean), in memory that does not
/// grow with the file. An uneven file is read once more to name its first uneven line.
///
/// # Errors
/// As [`for_each_row`], and the [`Sampling`] fault as [`read`] reports it.
pub fn stream_sampling(path: &Path, names: &[String]) -> Result<(f64, usize)> {
    let (mut first, mut last) = (f64::NAN, f64::NAN);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let rows = for_each_row(path, names, &mut |_, t, _| {
        if first.is_nan() {
            first = t;
        } else {
            lo = lo.min(t - last);
            hi = hi.max(t - last);
        }
        last = t;
        Ok(())
    })?;
    let fault = |e| sampling_error(path, e);
    if rows < 2 {
        return Err(fault(Sampling::TooShort(rows)));
    }
    let dt = (last - first) / (rows - 1) as f64;
    if dt.is_nan() || dt <= 0.0 {
        return Err(fault(Sampling::NotIncreasing));
    }
    if 1.0 / dt > MAX_RATE_HZ {
        return Err(fault(Sampling::TooFast(1.0 / dt)));
    }
    if (lo - dt).abs() > UNIFORM_RTOL * dt || (hi - dt).abs() > UNIFORM_RTOL * dt {
        let (mut index, mut prev, mut found) = (0, f64::NAN, None);
        for_each_row(path, names, &mut |_, t, _| {
            if found.is_none() && index > 0 && ((t - prev) - dt).abs() > UNIFORM_RTOL * dt {
                found = Some(Sampling::Uneven { index, step: t - prev, dt });
            }
            (index, prev) = (index + 1, t);
            Ok(())
        })?;
        return Err(fault(found.unwrap_or(Sampling::NotIncreasing)));
    }
    Ok((dt, rows))
}

/// Why times are not uniformly sampled ([`sampling_interval`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Sampling {
    /// Fewer than two samples (how many there are).
    TooShort(usize),
    /// The last time is not after the first.
    NotIncreasing,
    /// A sampling rate (Hz) above [`MAX_RATE_HZ`]: times in another unit than seconds.
    TooFast(f64),
    /// The step into sample `index` differs from the mean step by more than [`UNIFORM_RTOL`].
    Uneven {
        /// The sample's index.
        index: usize,
        /// Its step, s.
        step: f64,
        /// The mean step, s.
        dt: f64,
    },
}

impl std::fmt::Display for Sampling {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Sampling::TooShort(n) => write!(f, "{n} sample(s): expected at least two"),
            Sampling::NotIncreasing => f.write_str("expected increasing times"),
            Sampling::TooFast(fs) => {
                write!(f, "a rate of {fs:e} Hz: expected at most {MAX_RATE_HZ:e} Hz (times in s)")
            }
            Sampling::Uneven { index, step, dt } => write!(
                f,
                "step {index} is {step} s where the mean step is {dt} s: expected uniformly sampled times"
            ),
        }
    }
}

/// The sampling interval (s) of increasing times `t` sampled uniformly to [`UNIFORM_RTOL`]: the
/// one check of uniform sampling, for files and for arrays from Python alike.
///
/// # Errors
/// The [`Sampling`] fault.
pub fn sampling_interval(t: &[f64]) -> std::result::Result<f64, Sampling> {
    if t.len() < 2 {
        return Err(Sampling::TooShort(t.len()));
    }
    let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    if dt.is_nan() || dt <= 0.0 {
        return Err(Sampling::NotIncreasing);
    }
    if 1.0 / dt > MAX_RATE_HZ {
        return Err(Sampling::TooFast(1.0 / dt));
    }
    match (1..t.len()).find(|&k| ((t[k] - t[k - 1]) - dt).abs() > UNIFORM_RTOL * dt) {
        Some(index) => Err(Sampling::Uneven { index, step: t[index] - t[index - 1], dt }),
        None => Ok(dt),
    }
}
