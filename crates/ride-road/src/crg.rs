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
//! [`CrgReader`] reads a file row by row (windows along the reference line, memory of one
//! row), [`read_tracks`] the few tracks a vehicle needs from it, and [`Crg::parse`] the whole
//! grid for inspection.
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

/// One row of a file, decoded: its u (m), heading (rad), the reference line's elevation from
/// its slope (m), its banking (m/m) and the long sections' elevations (m), missing ones filled.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Its index, from 0.
    pub index: usize,
    /// u, m.
    pub u: f64,
    /// Heading, rad.
    pub phi: f64,
    /// The reference line's elevation Σ slope·Δu, m.
    pub line_z: f64,
    /// Banking, m/m.
    pub banking: f64,
    /// Each long section's elevation, m.
    pub z: Vec<f64>,
}

/// A CRG file read row by row: the header first, then one [`Row`] at a time, so that a file
/// of any length is read in memory of one row (windows along the reference line).
pub struct CrgReader<R> {
    reader: R,
    format: String,
    width: usize,
    sections: Vec<usize>,
    cols: [Option<usize>; 3],
    /// The long sections' lateral positions, m.
    pub v: Vec<f64>,
    /// The step of u, m.
    pub increment: f64,
    u0: f64,
    rows: Option<usize>,
    start_phi: f64,
    next: usize,
    last: Option<(f64, f64)>,
    /// How many missing values were filled so far.
    pub filled: usize,
    done: bool,
}

/// The header's text, up to the `$$$$` line, from a reader.
fn read_header(r: &mut impl std::io::BufRead) -> Result<String, RoadError> {
    let mut head = String::new();
    let mut line = Vec::new();
    loop {
        line.clear();
        let n = r.read_until(b'\n', &mut line).map_err(|e| bad(e.to_string()))?;
        if n == 0 {
            return Err(bad("no `$$$$` line before the data: not an OpenCRG file"));
        }
        if line.starts_with(b"$$$$") {
            return Ok(head);
        }
        head.push_str(&String::from_utf8_lossy(&line));
    }
}

impl<R: std::io::BufRead> CrgReader<R> {
    /// Reads the header.
    ///
    /// # Errors
    /// [`RoadError::Band`] naming the line or key for a file that is not CRG, an unknown format,
    /// a missing grid key or a number that cannot be read.
    pub fn new(mut reader: R) -> Result<Self, RoadError> {
        let h = header(&read_header(&mut reader)?)?;
        let width = h.channels.len();
        let sections: Vec<usize> =
            (0..width).filter(|i| h.channels[*i].starts_with("long section")).collect();
        if sections.is_empty() {
            return Err(bad("no `D:long section` channel: no elevations"));
        }
        let road = |k: &str| h.road.get(k).copied();
        let inc =
            h.u_channel.map(|u| u.1).or(road("REFERENCE_LINE_INCREMENT")).ok_or_else(|| {
                bad("$ROAD_CRG: REFERENCE_LINE_INCREMENT missing: expected the u step in m")
            })?;
        if !(inc.is_finite() && inc > 0.0) {
            return Err(bad(format!("REFERENCE_LINE_INCREMENT = {inc}: expected a step > 0 m")));
        }
        let u0 = h.u_channel.map(|u| u.0).or(road("REFERENCE_LINE_START_U")).unwrap_or(0.0);
        let rows = road("REFERENCE_LINE_END_U").map(|end| ((end - u0) / inc).round() as usize + 1);
        let col = |name: &str| (0..width).find(|i| h.channels[*i].starts_with(name));
        let cols =
            [col("reference line phi"), col("reference line slope"), col("reference line banking")];
        Ok(Self {
            v: lateral(&h, &sections)?,
            reader,
            width,
            sections,
            cols,
            increment: inc,
            u0,
            rows,
            start_phi: road("REFERENCE_LINE_START_PHI").unwrap_or(0.0),
            next: 0,
            last: None,
            filled: 0,
            done: false,
            format: h.format,
        })
    }

    /// The data format: LRFI, LDFI, KRBI or KDBI.
    pub fn format(&self) -> &str {
        &self.format
    }

    /// The raw values of the next row; `None` at the end of the data.
    fn raw(&mut self) -> Result<Option<Vec<f64>>, RoadError> {
        let (w, text) = (self.width, self.format.starts_with('L'));
        let cut = |got: usize| {
            bad(format!("the data ends inside row {}: {got} of its {w} values", self.next + 1))
        };
        if text {
            let (chars, per) = if self.format == "LRFI" { (10, 8) } else { (20, 4) };
            let mut out = Vec::with_capacity(w);
            let mut line = String::new();
            while out.len() < w {
                line.clear();
                let n = self.reader.read_line(&mut line).map_err(|e| bad(e.to_string()))?;
                if n == 0 {
                    return if out.is_empty() { Ok(None) } else { Err(cut(out.len())) };
                }
                if line.trim().is_empty() {
                    continue;
                }
                let first = out.len();
                for j in 0..per.min(w - first) {
                    let cell = line.get(j * chars..(j + 1) * chars).unwrap_or("").trim();
                    if cell.starts_with('*') {
                        out.push(f64::NAN);
                        continue;
                    }
                    out.push(cell.parse().map_err(|_| {
                        bad(format!(
                            "data row {}, value {}: `{cell}` is not a number",
                            self.next + 1,
                            first + j + 1
                        ))
                    })?);
                }
            }
            return Ok(Some(out));
        }
        let size = if self.format == "KRBI" { 4 } else { 8 };
        let mut buf = vec![0u8; w * size];
        let mut got = 0;
        while got < buf.len() {
            let n = self.reader.read(&mut buf[got..]).map_err(|e| bad(e.to_string()))?;
            if n == 0 {
                break;
            }
            got += n;
        }
        let vals: Vec<f64> = buf[..got - got % size]
            .chunks(size)
            .map(|b| match b {
                [a, b, c, d] => f64::from(f32::from_be_bytes([*a, *b, *c, *d])),
                b => f64::from_be_bytes(b.try_into().unwrap_or([0xff; 8])),
            })
            .collect();
        // the last record's NaN filling: a part row, or a whole one, of NaN only
        if vals.iter().all(|v| v.is_nan()) && (got < buf.len() || self.rows.is_none()) {
            return Ok(None);
        }
        if got < buf.len() {
            return Err(cut(vals.len()));
        }
        Ok(Some(vals))
    }

    /// The next row, decoded; `None` after the last.
    ///
    /// # Errors
    /// [`RoadError::Band`] naming the data row for a number that cannot be read, data that ends
    /// early, or a cross-section with no value at all.
    pub fn next_row(&mut self) -> Result<Option<Row>, RoadError> {
        if self.done || self.rows.is_some_and(|n| self.next >= n) {
            return Ok(None);
        }
        let Some(vals) = self.raw()? else {
            self.done = true;
            if let Some(n) = self.rows.filter(|n| self.next < *n) {
                return Err(bad(format!(
                    "the data holds {} rows of {} channels, where REFERENCE_LINE_END_U asks for {n}",
                    self.next, self.width
                )));
            }
            return Ok(None);
        };
        let at = |c: Option<usize>| c.map(|c| vals[c]).filter(|x| x.is_finite());
        let (prev_phi, prev_z) = self.last.unwrap_or((self.start_phi, 0.0));
        // the first heading is the start heading (the files mark it unused), a missing one
        // repeats the previous; a slope, like a heading, holds over the interval that ends at
        // its row
        let phi =
            if self.next == 0 { self.start_phi } else { at(self.cols[0]).unwrap_or(prev_phi) };
        let line_z = if self.next == 0 {
            0.0
        } else {
            prev_z + at(self.cols[1]).unwrap_or(0.0) * self.increment
        };
        let mut z: Vec<f64> = self.sections.iter().map(|c| vals[*c]).collect();
        self.filled += fill_missing(&mut z).ok_or_else(|| {
            bad(format!("data row {}: no long section has a value", self.next + 1))
        })?;
        let row = Row {
            index: self.next,
            u: self.u0 + self.next as f64 * self.increment,
            phi,
            line_z,
            banking: at(self.cols[2]).unwrap_or(0.0),
            z,
        };
        self.last = Some((phi, line_z));
        self.next += 1;
        Ok(Some(row))
    }
}

/// The elevation (m) of a row at lateral offset `v` (m): its long sections interpolated
/// linearly in v, plus the reference line's elevation and banking·v.
fn elevation_at(grid: &[f64], row: &Row, v: f64) -> f64 {
    let n = grid.len();
    let (k0, k1) = if n == 1 {
        (0, 0)
    } else {
        let k = grid.partition_point(|x| *x <= v).clamp(1, n - 1);
        (k - 1, k)
    };
    let w = if k1 == k0 { 0.0 } else { (v - grid[k0]) / (grid[k1] - grid[k0]) };
    row.z[k0] + w * (row.z[k1] - row.z[k0]) + row.line_z + row.banking * v
}

/// Checks that lateral offset `v` lies on the road.
fn check_offset(grid: &[f64], v: f64) -> Result<(), RoadError> {
    let (lo, hi) = (grid[0], grid[grid.len() - 1]);
    if v >= lo && v <= hi {
        Ok(())
    } else {
        Err(RoadError::Invalid {
            name: "lateral offset".into(),
            value: v,
            expected: format!("a track inside the road's long sections, {lo} to {hi} m"),
        })
    }
}

/// Tracks of a CRG file: the distance along the centre's track (m), each track's elevations
/// (m), and how many missing values were filled.
pub type Tracks = (Vec<f64>, Vec<Vec<f64>>, usize);

/// The tracks at lateral offsets `vs` (m, left positive) of a CRG file read from `r` in
/// windows of one row: the distance along the track at `centre` (m, from the first row) and
/// each track's elevation (m), with the count of filled missing values. Memory grows with the
/// rows and the tracks, not with the file's long sections.
///
/// # Errors
/// As [`CrgReader`], and [`RoadError::Invalid`] for an offset outside the long sections.
pub fn read_tracks(r: impl std::io::BufRead, centre: f64, vs: &[f64]) -> Result<Tracks, RoadError> {
    let mut reader = CrgReader::new(r)?;
    let grid = reader.v.clone();
    for v in std::iter::once(&centre).chain(vs) {
        check_offset(&grid, *v)?;
    }
    let (mut s, mut z) = (vec![], vec![vec![]; vs.len()]);
    let mut phi0 = None;
    while let Some(row) = reader.next_row()? {
        let p0 = *phi0.get_or_insert(row.phi);
        // Σ (Δu − v·Δφ) telescopes: r·increment − v·(φ_r − φ_0)
        s.push(row.index as f64 * reader.increment - centre * (row.phi - p0));
        for (zk, v) in z.iter_mut().zip(vs) {
            zk.push(elevation_at(&grid, &row, *v));
        }
    }
    if s.len() < 2 {
        return Err(bad(format!("{} rows of data: at least 2", s.len())));
    }
    Ok((s, z, reader.filled))
}

impl Crg {
    /// Parses a CRG file's bytes.
    ///
    /// # Errors
    /// [`RoadError::Band`] naming the line, the key or the data row for a file that is not CRG,
    /// an unknown format, a missing grid key, a number that cannot be read, a data part of the
    /// wrong size, or a cross-section with no value at all.
    pub fn parse(bytes: &[u8]) -> Result<Self, RoadError> {
        let mut r = CrgReader::new(bytes)?;
        let mut c = Crg {
            format: r.format().to_string(),
            u: vec![],
            increment: r.increment,
            v: r.v.clone(),
            z: vec![],
            phi: vec![],
            line_z: vec![],
            banking: vec![],
            filled: 0,
        };
        while let Some(row) = r.next_row()? {
            c.u.push(row.u);
            c.phi.push(row.phi);
            c.line_z.push(row.line_z);
            c.banking.push(row.banking);
            c.z.push(row.z);
        }
        if c.u.len() < 2 {
            return Err(bad(format!("{} rows of data: at least 2", c.u.len())));
        }
        c.filled = r.filled;
        Ok(c)
    }

    /// The elevation (m) and distance along the track (m, from the first row) of a track at
    /// lateral offset `v` (m, left positive), row by row.
    ///
    /// # Errors
    /// [`RoadError::Invalid`] for an offset outside the long sections.
    pub fn track(&self, v: f64) -> Result<(Vec<f64>, Vec<f64>), RoadError> {
        check_offset(&self.v, v)?;
        let z = (0..self.u.len())
            .map(|r| {
                let row = Row {
                    index: r,
                    u: self.u[r],
                    phi: self.phi[r],
                    line_z: self.line_z[r],
                    banking: self.banking[r],
                    z: self.z[r].clone(),
                };
                elevation_at(&self.v, &row, v)
            })
            .collect();
        let s = (0..self.u.len())
            .map(|r| r as f64 * self.increment - v * (self.phi[r] - self.phi[0]))
            .collect();
        Ok((s, z))
    }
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
