//! Output files written in pieces (a streamed simulation) and put in place atomically.

use anyhow::{Context, Result};
use std::io::Write;
use std::path::Path;

/// A file written in pieces and put in place atomically by [`AtomicWriter::finish`]: until
/// then it is a temporary file beside the target, removed if the writer is dropped.
pub struct AtomicWriter {
    path: std::path::PathBuf,
    tmp: std::io::BufWriter<tempfile::NamedTempFile>,
}

impl AtomicWriter {
    /// Starts writing `path`.
    ///
    /// # Errors
    /// The folder cannot be created or written.
    pub fn create(path: &Path) -> Result<Self> {
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        std::fs::create_dir_all(dir)
            .with_context(|| format!("cannot create folder {}", dir.display()))?;
        let tmp = tempfile::NamedTempFile::new_in(dir)
            .with_context(|| format!("cannot write in {}", dir.display()))?;
        Ok(Self { path: path.into(), tmp: std::io::BufWriter::new(tmp) })
    }

    /// Flushes, and renames the file into place.
    ///
    /// # Errors
    /// A write or rename error.
    pub fn finish(self) -> Result<()> {
        let path = self.path.clone();
        let tmp = self
            .tmp
            .into_inner()
            .map_err(|e| e.into_error())
            .with_context(|| format!("cannot write {}", path.display()))?;
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            tmp.as_file()
                .set_permissions(std::fs::Permissions::from_mode(0o644))
                .with_context(|| format!("cannot write {}", path.display()))?;
        }
        tmp.persist(&path)
            .map_err(|e| e.error)
            .with_context(|| format!("cannot write {}", path.display()))?;
        Ok(())
    }
}

impl Write for AtomicWriter {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.tmp.write(buf)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.tmp.flush()
    }
}
