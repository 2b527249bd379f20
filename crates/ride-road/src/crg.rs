//! ASAM OpenCRG road files: the regular grid of elevations over a reference line that ride
//! engineers exchange measured roads in (ASAM OpenCRG 1.2, the format the sample files'
//! comments specify).
//!
//! A file is text blocks, then data after a `$$$$` line:
//!
//! - `$ROAD_CRG`: `REFERENCE_LINE_START_U`, `REFERENCE_LINE_END_U`, `REFERENCE_LINE_INCREMENT`
//!   (the u grid along the reference line, m), `REFERENCE_LINE_START_PHI` (heading, rad),
//!   `LONG_SECTION_V_RIGHT`, `LONG_SECTION_V_LEFT`, `LONG_SECTION_V_INCREMENT` (the lateral v
//!   grid, m, left positive); keys in either case.
//! - `$KD_Definition`: the format `#:LRFI`, `#:LDFI` (text, 10 or 20 characters a number, 8 or
//!   4 a record, each row in its own records), `#:KRBI`, `#:KDBI` (IEEE big-endian f32 or f64,
//!   records filled in turn), an optional virtual `U:reference line u,m,START,INCREMENT`, and one
//!   `D:` line per data column: `reference line phi` (heading), `reference line slope`,
//!   `reference line banking` (m/m) and the `long section`s, optionally named
//!   `long section at v = V`.
//! - A number starting with `*` (`*missing*`) is missing (NaN in the binary forms).
//!
//! Elevation at (u, v) is the long sections' value interpolated linearly in v, plus the
//! reference line's elevation Σ slope·Δu (a slope, like a heading, holds over the interval that
//! ends at its row) and banking·v. Missing values take the nearest present
//! value of their cross-section (the count is reported). A track at lateral offset v runs the
//! length ∫ (1 − κ·v) du along a reference line of curvature κ = dφ/du.

use crate::RoadError;

/// A CRG file's grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Crg {
    /// The data format: LRFI, LDFI, KRBI or KDBI.
    pub format: String,
    /// The reference line's u at each row, m.
    pub u: Vec<f64>,
    /// The step of u, m.
    pub increment: f64,
    /// Each long section's lateral position v, m (left positive), increasing.
    pub v: Vec<f64>,
    /// Elevations, m: one row per u, one value per long section, missing values filled.
    pub z: Vec<Vec<f64>>,
    /// The heading at each u, rad (the start heading where the file has none).
    pub phi: Vec<f64>,
    /// The reference line's elevation from its slope at each u, m (0 without a slope).
    pub line_z: Vec<f64>,
    /// The banking at each u, m/m (0 without).
    pub banking: Vec<f64>,
    /// How many missing values were filled.
    pub filled: usize,
}

fn bad(what: impl Into<String>) -> RoadError {
    RoadError::Band(what.into())
}

/// The text of a line without its `!` comment.
fn strip(line: &str) -> &str {
    line.split('!').next().unwrap_or("").trim()
}

/// A header: `$ROAD_CRG` values (upper-cased keys), the format, the U channel, the D channels.
struct Header {
    road: std::collections::BTreeMap<String, f64>,
    format: String,
    u_channel: Option<(f64, f64)>,
    channels: Vec<String>,
}

fn header(text: &str) -> Result<Header, RoadError> {
    let mut h = Header {
        road: Default::default(),
        format: "KRBI".into(),
        u_channel: None,
        channels: vec![],
    };
    let mut block = String::new();
    for (i, raw) in text.lines().enumerate() {
        let at = |m: String| bad(format!("line {}: {m}", i + 1));
        if raw.starts_with('*') {
            continue;
        }
        if let Some(name) = raw.strip_prefix('$') {
            if name.starts_with('!') {
                continue;
            }
            block = strip(name).to_ascii_uppercase();
            if block.starts_with("ROAD_CRG_FILE") {
                return Err(
                    at("a $ROAD_CRG_FILE reference to another file: give that file".into()),
                );
            }
            continue;
        }
        let line = strip(raw);
        if line.is_empty() {
            continue;
        }
        match block.as_str() {
            "ROAD_CRG" => {
                let (k, v) = line
                    .split_once('=')
                    .ok_or_else(|| at(format!("`{line}`: expected KEY = VALUE")))?;
                let v: f64 =
                    v.trim().parse().map_err(|_| at(format!("`{}` is not a number", v.trim())))?;
                h.road.insert(k.trim().to_ascii_uppercase(), v);
            }
            "KD_DEFINITION" => {
                if let Some(f) = line.strip_prefix("#:") {
                    h.format = f.trim().to_ascii_uppercase();
                } else if let Some(u) = line.strip_prefix("U:") {
                    let parts: Vec<&str> = u.split(',').map(str::trim).collect();
                    if let (Some(s), Some(inc)) = (parts.get(2), parts.get(3)) {
                        let num = |x: &str| {
                            x.parse::<f64>().map_err(|_| at(format!("U: `{x}` is not a number")))
                        };
                        h.u_channel = Some((num(s)?, num(inc)?));
                    }
                } else if let Some(d) = line.strip_prefix("D:") {
                    h.channels.push(d.split(',').next().unwrap_or("").trim().to_ascii_lowercase());
                }
            }
            _ => {}
        }
    }
    if !["LRFI", "LDFI", "KRBI", "KDBI"].contains(&h.format.as_str()) {
        return Err(bad(format!("format #:{}: expected LRFI, LDFI, KRBI or KDBI", h.format)));
    }
    Ok(h)
}

/// The values of the data part: `count` numbers in rows of `width`.
fn values(format: &str, data: &[u8], width: usize) -> Result<Vec<f64>, RoadError> {
    match format {
        "LRFI" | "LDFI" => {
            let (chars, per) = if format == "LRFI" { (10, 8) } else { (20, 4) };
            let text = String::from_utf8_lossy(data);
            let lines: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
            let records = width.div_ceil(per);
            if !lines.len().is_multiple_of(records) {
                return Err(bad(format!(
                    "{} data lines for rows of {records} records each ({width} channels)",
                    lines.len()
                )));
            }
            let mut out = Vec::with_capacity(lines.len() / records * width);
            for (r, row) in lines.chunks(records).enumerate() {
                for (k, line) in row.iter().enumerate() {
                    let n = per.min(width - k * per);
                    for j in 0..n {
                        let cell = line.get(j * chars..(j + 1) * chars).unwrap_or("").trim();
                        if cell.starts_with('*') {
                            out.push(f64::NAN);
                            continue;
                        }
                        let v: f64 = cell.parse().map_err(|_| {
                            bad(format!(
                                "data row {}, value {}: `{cell}` is not a number",
                                r + 1,
                                k * per + j + 1
                            ))
                        })?;
                        out.push(v);
                    }
                }
            }
            Ok(out)
        }
        _ => {
            let size = if format == "KRBI" { 4 } else { 8 };
            let n = data.len() / size;
            Ok((0..n)
                .map(|i| {
                    let b = &data[i * size..(i + 1) * size];
                    if size == 4 {
                        f64::from(f32::from_be_bytes([b[0], b[1], b[2], b[3]]))
                    } else {
                        f64::from_be_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]])
                    }
                })
                .collect())
        }
    }
}

impl Crg {
    /// Parses a CRG file's bytes.
    ///
    /// # Errors
    /// [`RoadError::Band`] naming the line, the key or the data row for a file that is not CRG,
    /// an unknown format, a missing grid key, a number that cannot be read, a data part of the
    /// wrong size, or a cross-section with no value at all.
    pub fn parse(bytes: &[u8]) -> Result<Self, RoadError> {
        let sep = find_separator(bytes)
            .ok_or_else(|| bad("no `$$$$` line before the data: not an OpenCRG file"))?;
        let head = String::from_utf8_lossy(&bytes[..sep.0]);
        let h = header(&head)?;
        let width = h.channels.len();
        let sections: Vec<usize> =
            (0..width).filter(|i| h.channels[*i].starts_with("long section")).collect();
        if sections.is_empty() {
            return Err(bad("no `D:long section` channel: no elevations"));
        }
        let mut vals = values(&h.format, &bytes[sep.1..], width)?;
        let road = |k: &str| h.road.get(k).copied();
        let inc =
            h.u_channel.map(|u| u.1).or(road("REFERENCE_LINE_INCREMENT")).ok_or_else(|| {
                bad("$ROAD_CRG: REFERENCE_LINE_INCREMENT missing: expected the u step in m")
            })?;
        if !(inc.is_finite() && inc > 0.0) {
            return Err(bad(format!("REFERENCE_LINE_INCREMENT = {inc}: expected a step > 0 m")));
        }
        let u0 = h.u_channel.map(|u| u.0).or(road("REFERENCE_LINE_START_U")).unwrap_or(0.0);
        let rows = match road("REFERENCE_LINE_END_U") {
            Some(end) => ((end - u0) / inc).round() as usize + 1,
            None => {
                // without an end, the rows the data holds, less the NaN filling of the last
                // record of a kernel (binary) form
                let mut rows = vals.len() / width;
                while rows > 0 && vals[(rows - 1) * width..rows * width].iter().all(|v| v.is_nan())
                {
                    rows -= 1;
                }
                rows
            }
        };
        if rows < 2 || vals.len() < rows * width {
            return Err(bad(format!(
                "{} values in the data for {rows} rows of {width} channels",
                vals.len()
            )));
        }
        vals.truncate(rows * width);
        let v = lateral(&h, &sections)?;
        let col = |name: &str| (0..width).find(|i| h.channels[*i].starts_with(name));
        let column = |c: Option<usize>, default: f64| -> Vec<f64> {
            (0..rows)
                .map(|r| c.map_or(default, |c| vals[r * width + c]))
                .map(|x| if x.is_finite() { x } else { default })
                .collect()
        };
        let start_phi = road("REFERENCE_LINE_START_PHI").unwrap_or(0.0);
        let mut phi = column(col("reference line phi"), f64::NAN);
        // the first heading is the start heading (the files mark it unused); later missing
        // ones repeat the previous
        phi[0] = start_phi;
        for r in 1..rows {
            if !phi[r].is_finite() {
                phi[r] = phi[r - 1];
            }
        }
        // a slope, like a heading, holds over the interval that ends at its row (the files
        // mark the first unused)
        let slope = column(col("reference line slope"), 0.0);
        let mut line_z = vec![0.0; rows];
        for r in 1..rows {
            line_z[r] = line_z[r - 1] + slope[r] * inc;
        }
        let banking = column(col("reference line banking"), 0.0);
        let mut filled = 0;
        let mut z = Vec::with_capacity(rows);
        for r in 0..rows {
            let mut row: Vec<f64> = sections.iter().map(|c| vals[r * width + c]).collect();
            filled += fill_missing(&mut row)
                .ok_or_else(|| bad(format!("data row {}: no long section has a value", r + 1)))?;
            z.push(row);
        }
        let u = (0..rows).map(|r| u0 + r as f64 * inc).collect();
        Ok(Self { format: h.format, u, increment: inc, v, z, phi, line_z, banking, filled })
    }

    /// The elevation (m) and distance along the track (m, from the first row) of a track at
    /// lateral offset `v` (m, left positive), row by row.
    ///
    /// # Errors
    /// [`RoadError::Invalid`] for an offset outside the long sections.
    pub fn track(&self, v: f64) -> Result<(Vec<f64>, Vec<f64>), RoadError> {
        let (lo, hi) = (self.v[0], self.v[self.v.len() - 1]);
        if !(v >= lo && v <= hi) {
            return Err(RoadError::Invalid {
                name: "lateral offset".into(),
                value: v,
                expected: format!("a track inside the road's long sections, {lo} to {hi} m"),
            });
        }
        let k = self.v.partition_point(|x| *x <= v).clamp(1, self.v.len().max(2) - 1);
        let (k0, k1) = if self.v.len() == 1 { (0, 0) } else { (k - 1, k) };
        let w = if k1 == k0 { 0.0 } else { (v - self.v[k0]) / (self.v[k1] - self.v[k0]) };
        let z = self
            .z
            .iter()
            .zip(self.line_z.iter().zip(&self.banking))
            .map(|(row, (lz, b))| row[k0] + w * (row[k1] - row[k0]) + lz + b * v)
            .collect();
        // Σ (Δu − v·Δφ) telescopes: r·increment − v·(φ_r − φ_0)
        let s = (0..self.u.len())
            .map(|r| r as f64 * self.increment - v * (self.phi[r] - self.phi[0]))
            .collect();
        Ok((s, z))
    }
}

/// Where the `$$$$` separator line starts and where the data after it starts.
fn find_separator(bytes: &[u8]) -> Option<(usize, usize)> {
    let mut start = 0;
    while start < bytes.len() {
        let end =
            bytes[start..].iter().position(|b| *b == b'\n').map_or(bytes.len(), |p| start + p);
        if bytes[start..end].starts_with(b"$$$$") {
            return Some((start, (end + 1).min(bytes.len())));
        }
        start = end + 1;
    }
    None
}

/// The long sections' lateral positions: from `at v = V` names, else the `$ROAD_CRG` v grid.
fn lateral(h: &Header, sections: &[usize]) -> Result<Vec<f64>, RoadError> {
    let n = sections.len();
    let named: Option<Vec<f64>> = sections
        .iter()
        .map(|c| h.channels[*c].split("at v =").nth(1).and_then(|v| v.trim().parse().ok()))
        .collect();
    let v = match named {
        Some(v) => v,
        None => {
            let road = |k: &str| h.road.get(k).copied();
            match (
                road("LONG_SECTION_V_RIGHT"),
                road("LONG_SECTION_V_LEFT"),
                road("LONG_SECTION_V_INCREMENT"),
            ) {
                (Some(r), Some(l), _) if n > 1 => {
                    (0..n).map(|k| r + (l - r) * k as f64 / (n - 1) as f64).collect()
                }
                (Some(r), _, Some(i)) => (0..n).map(|k| r + k as f64 * i).collect(),
                (_, _, Some(i)) => (0..n).map(|k| (k as f64 - 0.5 * (n - 1) as f64) * i).collect(),
                _ if n == 1 => vec![0.0],
                _ => {
                    return Err(bad(
                        "$ROAD_CRG: LONG_SECTION_V_INCREMENT (or _RIGHT and _LEFT) missing: expected the sections' lateral positions",
                    ));
                }
            }
        }
    };
    if v.windows(2).any(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater)) {
        return Err(bad(format!("long sections at v = {v:?}: expected increasing positions")));
    }
    Ok(v)
}

/// Replaces each missing value of a cross-section with the nearest present one (the left one
/// on a tie); the count, or `None` when none is present.
fn fill_missing(row: &mut [f64]) -> Option<usize> {
    let present: Vec<usize> = (0..row.len()).filter(|i| row[*i].is_finite()).collect();
    if present.is_empty() {
        return None;
    }
    let mut filled = 0;
    for i in 0..row.len() {
        if !row[i].is_finite() {
            let nearest = present.iter().min_by_key(|p| p.abs_diff(i)).copied().unwrap_or(i);
            row[i] = row[nearest];
            filled += 1;
        }
    }
    Some(filled)
}
