//! CSV results written as they are computed ([`CsvStream`]).

use crate::output::{Rows, csv_bytes, non_finite};
use anyhow::Result;
use std::io::Write;

/// A CSV result written block by block, as it is computed: the same text [`crate::output::render_into`] gives
/// for the whole result, with the same refusal of non-finite numbers, without ever holding it.
/// The rows of a block are formatted in parallel (rayon), in chunks that are then written in
/// order: the text does not depend on the thread count.
pub struct CsvStream<W: Write> {
    w: W,
    rows: usize,
    header: bool,
}

/// Rows formatted per parallel task.
const CSV_CHUNK: usize = 2048;

impl<W: Write> CsvStream<W> {
    /// A stream into `w`; the header comes with the first block.
    pub fn new(w: W) -> Self {
        Self { w, rows: 0, header: false }
    }

    /// Writes the next block of rows (the header too, the first time).
    ///
    /// # Errors
    /// A non-finite number (its row counted from the start of the stream), or a write error.
    pub fn block(&mut self, rows: &Rows) -> Result<()> {
        use rayon::prelude::*;
        if let Some((row, col)) = rows.first_non_finite() {
            return Err(non_finite(self.rows + row, col));
        }
        if !self.header {
            self.w.write_all(&csv_bytes(Some(&rows.header), &[])?)?;
            self.header = true;
        }
        let parts: Vec<Result<Vec<u8>>> =
            rows.rows.par_chunks(CSV_CHUNK).map(|c| csv_bytes(None, c)).collect();
        for part in parts {
            self.w.write_all(&part?)?;
        }
        self.rows += rows.rows.len();
        Ok(())
    }

    /// Flushes and returns the underlying writer.
    ///
    /// # Errors
    /// A write error.
    pub fn finish(mut self) -> Result<W> {
        self.w.flush()?;
        Ok(self.w)
    }
}
