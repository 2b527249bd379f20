//! The fitted-parameter CSV: writing and reading it back, checked.

use super::*;

/// Column names of the fitted-parameter file, in order.
pub const PARAMS_COLUMNS: [&str; 17] = [
    "motion",
    "freq_hz",
    "p",
    "chi",
    "r2",
    "n",
    "se_ln_p",
    "se_chi",
    "chi_ci95_lo",
    "chi_ci95_hi",
    "p_ci95_lo",
    "p_ci95_hi",
    "accel_min",
    "accel_max",
    "stimulus",
    "unit",
    "ci_method",
];

/// Writes fitted parameters as CSV (columns [`PARAMS_COLUMNS`]), numbers at full precision.
pub fn params_to_csv(fits: &[StevensFit]) -> String {
    let mut w = csv::Writer::from_writer(vec![]);
    // writing to memory cannot fail; a failure would only drop the rows after it
    let _ = w.write_record(PARAMS_COLUMNS);
    for f in fits {
        let mut rec = vec![f.motion.to_string()];
        rec.extend(f.values().iter().map(|x| fmt10(*x)));
        rec.extend(f.labels().map(str::to_string));
        let _ = w.write_record(&rec);
    }
    String::from_utf8(w.into_inner().unwrap_or_default()).unwrap_or_default()
}

impl StevensFit {
    /// The text columns of [`PARAMS_COLUMNS`] after the numbers: `stimulus`, `unit` and
    /// `ci_method`, in that order.
    pub fn labels(&self) -> [&'static str; 3] {
        [self.stimulus.name(), self.unit.name(), self.ci_method.name()]
    }

    /// The numeric columns of [`PARAMS_COLUMNS`] (all but `motion`, `stimulus`, `unit` and
    /// `ci_method`), in that order.
    pub fn values(&self) -> [f64; 13] {
        [
            self.freq_hz,
            self.p,
            self.chi,
            self.r2,
            self.n as f64,
            self.se_ln_p,
            self.se_chi,
            self.chi_ci95_lo,
            self.chi_ci95_hi,
            self.p_ci95_lo,
            self.p_ci95_hi,
            self.accel_min,
            self.accel_max,
        ]
    }
}

/// The shortest decimal that reads back to the same f64 (full precision); an empty cell for an
/// unknown value (the R² or acceleration range of hand-written parameters), which
/// [`parse_params`] reads back as unknown.
fn fmt10(v: f64) -> String {
    if v.is_finite() { format!("{v}") } else { String::new() }
}

/// Parses a fitted-parameter file. Required columns: `motion,freq_hz,p,chi`; `r2`, `n` and the
/// uncertainty and range columns are read when present (a hand-written file may give p and χ
/// only; its acceleration range is then unknown and never flagged).
///
/// # Errors
/// [`PsychoError::File`] for an empty file or a missing column, [`PsychoError::Row`] for a bad
/// value or a repeated (motion, frequency).
pub fn parse_params(text: &str) -> Result<Vec<StevensFit>> {
    let (mut rdr, headers) = open_csv(text)?;
    let col = |name: &str| headers.iter().position(|h| h == name);
    let need = |name: &str| {
        col(name).ok_or_else(|| {
            PsychoError::File(format!(
                "missing column `{name}` (expected at least motion,freq_hz,p,chi)"
            ))
        })
    };
    let (cm, cf, cp, cc) = (need("motion")?, need("freq_hz")?, need("p")?, need("chi")?);
    let (cst, cmeth, cu) = (stimulus_column(&headers), col("ci_method"), col("unit"));
    let mut out: Vec<StevensFit> = vec![];
    for (i, rec) in rdr.records().enumerate() {
        let row = i + 2;
        let rec = rec.map_err(|e| PsychoError::Row { row, message: e.to_string() })?;
        let num = |c: usize, name: &str| cell_number(&rec, c, name, row);
        // an absent column or an empty cell (an unknown value: a hand-written file's R² or
        // range, written back by `params_to_csv`) takes the default
        let opt = |name: &str, default: f64| -> Result<f64> {
            match col(name) {
                Some(c) if !rec.get(c).unwrap_or("").is_empty() => num(c, name),
                _ => Ok(default),
            }
        };
        let motion = cell_motion(&rec, cm, row)?;
        let (freq_hz, p, chi) = (num(cf, "freq_hz")?, num(cp, "p")?, num(cc, "chi")?);
        if freq_hz <= 0.0 || p <= 0.0 {
            return Err(PsychoError::Row {
                row,
                message: format!("freq_hz = {freq_hz}, p = {p}: expected both > 0"),
            });
        }
        let n = opt("n", 0.0)?;
        let (accel_min, accel_max) = (opt("accel_min", 0.0)?, opt("accel_max", f64::INFINITY)?);
        check_fit_values(row, chi, n, accel_min, accel_max)?;
        out.push(StevensFit {
            motion,
            freq_hz,
            p,
            chi,
            r2: opt("r2", f64::NAN)?,
            n: n as usize,
            se_ln_p: opt("se_ln_p", 0.0)?,
            se_chi: opt("se_chi", 0.0)?,
            chi_ci95_lo: opt("chi_ci95_lo", chi)?,
            chi_ci95_hi: opt("chi_ci95_hi", chi)?,
            p_ci95_lo: opt("p_ci95_lo", p)?,
            p_ci95_hi: opt("p_ci95_hi", p)?,
            accel_min,
            accel_max,
            stimulus: cell_stimulus(&rec, cst, row)?,
            unit: cell_unit(&rec, cu, row)?,
            ci_method: match cmeth.map(|c| rec.get(c).unwrap_or("")) {
                None => IntervalMethod::Ols,
                Some(v) => IntervalMethod::parse(v).ok_or_else(|| PsychoError::Row {
                    row,
                    message: format!("ci_method = `{v}`: expected ols or subject_random_intercept"),
                })?,
            },
        });
    }
    if out.is_empty() {
        return Err(PsychoError::File("the parameters file has no rows".into()));
    }
    one_per_file("stimulus", out.iter().enumerate().map(|(k, f)| (k + 2, f.stimulus)))?;
    one_per_file("unit", out.iter().enumerate().map(|(k, f)| (k + 2, f.unit)))?;
    check_repeats(&out)?;
    Ok(out)
}

/// Values no fit can give: χ outside (0, [`CHI_MAX`]], a fractional or negative n, or an
/// acceleration range that is negative or reversed.
fn check_fit_values(row: usize, chi: f64, n: f64, accel_min: f64, accel_max: f64) -> Result<()> {
    let bad = |message: String| Err(PsychoError::Row { row, message });
    if !(chi > 0.0 && chi <= CHI_MAX) {
        return bad(format!(
            "chi = {chi}: expected 0 < chi ≤ {CHI_MAX} (Stevens exponents of vibration \
             discomfort lie near 0.3–1.5)"
        ));
    }
    if n < 0.0 || n.fract() != 0.0 {
        return bad(format!("n = {n}: expected a whole number of ratings ≥ 0"));
    }
    if !(accel_min >= 0.0 && accel_min <= accel_max) {
        return bad(format!(
            "accel_min = {accel_min}, accel_max = {accel_max}: expected 0 ≤ accel_min ≤ accel_max"
        ));
    }
    Ok(())
}

/// A repeated (motion, frequency), found by sorting: O(n log n); row k of `out` is line k + 2.
fn check_repeats(out: &[StevensFit]) -> Result<()> {
    let mut order: Vec<usize> = (0..out.len()).collect();
    order.sort_by(|&a, &b| {
        out[a].motion.cmp(&out[b].motion).then(out[a].freq_hz.total_cmp(&out[b].freq_hz))
    });
    for w in order.windows(2) {
        let (a, b) = (&out[w[0]], &out[w[1]]);
        if a.motion == b.motion && same_frequency(a.freq_hz, b.freq_hz) {
            return Err(PsychoError::Row {
                row: w[0].max(w[1]) + 2,
                message: format!("{} at {} Hz appears twice", b.motion, b.freq_hz),
            });
        }
    }
    Ok(())
}
