//! Ratings: one discomfort index at one acceleration and frequency, and the ratings CSV.

use super::*;

/// One rating: a discomfort index given at one acceleration and frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct Rating {
    /// Line of the file it came from (for error messages).
    pub row: usize,
    /// Input pattern.
    pub motion: Motion,
    /// Frequency, Hz.
    pub freq_hz: f64,
    /// Acceleration stimulus, in the measure `stimulus` and the unit `unit` (m/s² or rad/s²).
    pub accel: f64,
    /// Discomfort index (Table 5 scale).
    pub dci: f64,
    /// Who rated it, if the data set says.
    pub subject: Option<String>,
    /// Whether `accel` is an r.m.s. value or an amplitude.
    pub stimulus: StimulusMeasure,
    /// Whether `accel` is translational (m/s²) or rotational (rad/s²).
    pub unit: StimulusUnit,
}

impl Rating {
    /// A rating of an anonymous subject, with an r.m.s. stimulus.
    pub fn new(row: usize, motion: Motion, freq_hz: f64, accel: f64, dci: f64) -> Self {
        Self {
            row,
            motion,
            freq_hz,
            accel,
            dci,
            subject: None,
            stimulus: StimulusMeasure::Rms,
            unit: StimulusUnit::Translational,
        }
    }
}

/// A CSV reader over `text` (fields trimmed) and its header row.
pub(super) fn open_csv(text: &str) -> Result<(csv::Reader<&[u8]>, csv::StringRecord)> {
    let mut rdr = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(text.as_bytes());
    let headers = rdr
        .headers()
        .map_err(|e| PsychoError::File(format!("cannot read the header: {e}")))?
        .clone();
    Ok((rdr, headers))
}

/// The finite number in column `c` of a CSV record, or an error naming the row and column.
pub(super) fn cell_number(
    rec: &csv::StringRecord,
    c: usize,
    name: &str,
    row: usize,
) -> Result<f64> {
    let s = rec.get(c).unwrap_or("");
    let v: f64 = s.parse().map_err(|_| PsychoError::Row {
        row,
        message: format!("{name} = `{s}` is not a number"),
    })?;
    if !v.is_finite() {
        return Err(PsychoError::Row {
            row,
            message: format!("{name} = {v}: expected a finite value"),
        });
    }
    Ok(v)
}

/// The motion in column `c` of a CSV record, or an error naming the row.
pub(super) fn cell_motion(rec: &csv::StringRecord, c: usize, row: usize) -> Result<Motion> {
    let m = rec.get(c).unwrap_or("");
    m.parse::<Motion>().map_err(|_| PsychoError::Row {
        row,
        message: format!("motion = `{m}`: expected heave, pitch or roll"),
    })
}

/// The optional `stimulus` column.
pub(super) fn stimulus_column(headers: &csv::StringRecord) -> Option<usize> {
    headers.iter().position(|h| h == "stimulus")
}

/// The stimulus measure of a record (`rms` where the column is absent).
pub(super) fn cell_stimulus(
    rec: &csv::StringRecord,
    c: Option<usize>,
    row: usize,
) -> Result<StimulusMeasure> {
    let Some(c) = c else { return Ok(StimulusMeasure::Rms) };
    let v = rec.get(c).unwrap_or("");
    StimulusMeasure::parse(v).ok_or_else(|| PsychoError::Row {
        row,
        message: format!("stimulus = `{v}`: expected rms or amplitude"),
    })
}

/// The stimulus unit of a record (`m/s2` where the column is absent).
pub(super) fn cell_unit(
    rec: &csv::StringRecord,
    c: Option<usize>,
    row: usize,
) -> Result<StimulusUnit> {
    let Some(c) = c else { return Ok(StimulusUnit::Translational) };
    let v = rec.get(c).unwrap_or("");
    StimulusUnit::parse(v).ok_or_else(|| PsychoError::Row {
        row,
        message: format!("unit = `{v}`: expected m/s2 (translational) or rad/s2 (rotational)"),
    })
}

/// One value of column `key` for a whole file: mixing r.m.s. and amplitudes, or translational
/// and rotational accelerations, is an error.
pub(super) fn one_per_file<T: Copy + PartialEq + Default + fmt::Display>(
    key: &str,
    rows: impl Iterator<Item = (usize, T)>,
) -> Result<T> {
    let mut first: Option<T> = None;
    for (row, m) in rows {
        match first {
            None => first = Some(m),
            Some(f) if f != m => {
                return Err(PsychoError::Row {
                    row,
                    message: format!("{key} = {m}, but earlier rows say {f}: one file, one {key}"),
                });
            }
            _ => {}
        }
    }
    Ok(first.unwrap_or_default())
}

/// Parses a ratings CSV: header required, columns `motion,freq_hz,accel,dci` in any order; an
/// optional `subject` column (every rating's subject, for the random-intercept intervals) and an
/// optional `stimulus` column (`rms` or `amplitude`, one value for the whole file; `rms` where
/// absent) and an optional `unit` column (`m/s2` or `rad/s2`, one value for the whole file;
/// `m/s2` where absent); other columns are ignored.
///
/// # Errors
/// [`PsychoError::File`] for an empty file or a missing column, [`PsychoError::Row`] for
/// non-numeric text, an unknown motion, or a value that is not finite and positive.
pub fn parse_ratings(text: &str) -> Result<Vec<Rating>> {
    let (mut rdr, headers) = open_csv(text)?;
    if headers.is_empty() || (headers.len() == 1 && headers[0].is_empty()) {
        return Err(PsychoError::File(
            "the file is empty: expected a header motion,freq_hz,accel,dci".into(),
        ));
    }
    let col = |name: &str| {
        headers.iter().position(|h| h == name).ok_or_else(|| {
            PsychoError::File(format!(
                "missing column `{name}` (the header has: {})",
                headers.iter().collect::<Vec<_>>().join(", ")
            ))
        })
    };
    let (cm, cf, ca, cd) = (col("motion")?, col("freq_hz")?, col("accel")?, col("dci")?);
    let (cs, cst) = (headers.iter().position(|h| h == "subject"), stimulus_column(&headers));
    let cu = headers.iter().position(|h| h == "unit");
    let mut out = vec![];
    for (i, rec) in rdr.records().enumerate() {
        let row = i + 2;
        let rec = rec.map_err(|e| PsychoError::Row { row, message: e.to_string() })?;
        let get = |c: usize, name: &str| -> Result<f64> {
            let v = cell_number(&rec, c, name, row)?;
            if v <= 0.0 {
                return Err(PsychoError::Row {
                    row,
                    message: format!("{name} = {v}: expected a finite value > 0"),
                });
            }
            Ok(v)
        };
        let motion = cell_motion(&rec, cm, row)?;
        let subject = match cs.map(|c| rec.get(c).unwrap_or("")) {
            Some("") => {
                return Err(PsychoError::Row {
                    row,
                    message: "subject is empty: name the subject of every rating".into(),
                });
            }
            other => other.map(str::to_string),
        };
        out.push(Rating {
            row,
            motion,
            freq_hz: get(cf, "freq_hz")?,
            accel: get(ca, "accel")?,
            dci: get(cd, "dci")?,
            subject,
            stimulus: cell_stimulus(&rec, cst, row)?,
            unit: cell_unit(&rec, cu, row)?,
        });
    }
    if out.is_empty() {
        return Err(PsychoError::File("the file has a header but no ratings".into()));
    }
    one_per_file("stimulus", out.iter().map(|r| (r.row, r.stimulus)))?;
    one_per_file("unit", out.iter().map(|r| (r.row, r.unit)))?;
    Ok(out)
}
