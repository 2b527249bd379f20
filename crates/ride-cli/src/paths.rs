//! What an output's name refers to, so that two names of one file are found to be one
//! (`crate::outputs`).

use std::fs;
use std::path::{Path, PathBuf};

/// A file's name for a title or a legend: its stem (`seat-variants` for
/// `fixtures/studies/seat-variants.toml`), not the path it was read from.
pub fn stem(p: &Path) -> String {
    p.file_stem().map_or_else(|| p.display().to_string(), |s| s.to_string_lossy().into_owned())
}

/// The file a new output's name resolves to, so that two names of one file (`x.svg` and
/// `./x.svg`, `d/../x.svg`, a symlinked folder) are found to be one: component by component,
/// each prefix that exists resolved by the file system (symlinks, `..`), the rest lexically.
pub fn resolve_new(path: &Path) -> PathBuf {
    use std::path::Component;
    let Ok(abs) = std::path::absolute(path) else { return path.to_path_buf() };
    let mut cur = PathBuf::new();
    for c in abs.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                if cur.exists() {
                    cur = fs::canonicalize(cur.join("..")).unwrap_or_else(|_| {
                        let mut p = cur.clone();
                        p.pop();
                        p
                    });
                } else {
                    cur.pop();
                }
            }
            other => {
                cur.push(other.as_os_str());
                if let Ok(real) = fs::canonicalize(&cur) {
                    cur = real;
                }
            }
        }
    }
    cur
}

/// The folders a staged output had to create, removed again (deepest first, each only if
/// empty) unless [`NewDirs::keep`] is called at commit: a failed run leaves no folder behind.
#[derive(Debug, Default)]
pub struct NewDirs(Vec<PathBuf>);

impl NewDirs {
    /// Creates `dir` and every missing folder above it, remembering those it created.
    ///
    /// # Errors
    /// As [`fs::create_dir_all`].
    pub fn create(dir: &Path) -> std::io::Result<Self> {
        let mut missing = vec![];
        let mut d = Some(dir);
        while let Some(p) = d.filter(|p| !p.as_os_str().is_empty() && !p.exists()) {
            missing.push(p.to_path_buf());
            d = p.parent();
        }
        fs::create_dir_all(dir)?;
        Ok(Self(missing))
    }

    /// The output was committed: its folders stay.
    pub fn keep(&mut self) {
        self.0.clear();
    }
}

impl Drop for NewDirs {
    fn drop(&mut self) {
        // `missing` runs from the deepest folder up
        for d in &self.0 {
            let _ = fs::remove_dir(d);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{NewDirs, resolve_new};

    #[test]
    fn folders_made_for_a_failed_output_go_again() {
        let dir = tempfile::tempdir().unwrap();
        let deep = dir.path().join("new/sub");
        drop(NewDirs::create(&deep).unwrap());
        assert!(!dir.path().join("new").exists());
        let mut kept = NewDirs::create(&deep).unwrap();
        kept.keep();
        drop(kept);
        assert!(deep.is_dir());
    }

    #[test]
    fn names_of_one_new_file_resolve_alike() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        std::fs::create_dir(d.join("sub")).unwrap();
        let a = resolve_new(&d.join("x.svg"));
        for other in ["./x.svg", "sub/../x.svg", "new/../x.svg", "sub/./../x.svg"] {
            assert_eq!(resolve_new(&d.join(other)), a, "{other}");
        }
        assert_ne!(resolve_new(&d.join("sub/x.svg")), a);
    }
}
