//! Sharded runs: the K-th of N disjoint, contiguous slices of a study's variants or samples,
//! and the merge of every slice's output into the output of one unsharded run.
//!
//! A shard's output ([`StudyOutput`]) is self-contained: it carries the study's description and
//! a fingerprint of the files it was read from, so shards computed on other machines merge
//! without the study file, and shards of different studies (or of an edited vehicle) are
//! refused.

use super::monte_carlo::{MetricStats, MonteCarlo, stats};
use super::{SampleResult, VariantResult};
use ride_core::Error;
use ride_core::Result;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// The K-th (1-based) of N slices.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// Which slice, 1..=count.
    pub index: usize,
    /// How many slices.
    pub count: usize,
}

impl Shard {
    /// The whole study.
    pub const WHOLE: Self = Self { index: 1, count: 1 };

    /// The indices of this slice of `total` items: contiguous, in order, and every item in
    /// exactly one slice.
    pub fn range(&self, total: usize) -> Range<usize> {
        let at = |k: usize| ((total as u128 * k as u128) / self.count as u128) as usize;
        at(self.index - 1)..at(self.index)
    }
}

impl std::str::FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        let bad = || format!("`{s}`: expected K/N with 1 ≤ K ≤ N, for example 3/8");
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let (index, count) =
            (k.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
        if index == 0 || index > count {
            return Err(bad());
        }
        Ok(Self { index, count })
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// What describes a study's output, whichever shard computed it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyInfo {
    /// The study file, as given.
    pub study: PathBuf,
    /// The input pattern.
    pub input: String,
    /// The fitted-parameter file.
    pub stevens: PathBuf,
    /// The tolerance plan, for a Monte Carlo study.
    pub monte_carlo: Option<MonteCarlo>,
    /// The random-road metrics reported, by name.
    pub metrics: Vec<String>,
    /// How many variants (named and factorial) the whole study has.
    pub variants: usize,
    /// FNV-1a hash of the study, vehicle and Stevens files' texts, hexadecimal.
    pub fingerprint: String,
}

/// The output of a study run, or of one shard of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyOutput {
    /// The study.
    pub info: StudyInfo,
    /// The slice computed.
    pub shard: Shard,
    /// The variants of the slice (a Monte Carlo study's baseline is in the first shard).
    pub variants: Vec<VariantResult>,
    /// The samples of the slice, for a Monte Carlo study.
    pub samples: Vec<SampleResult>,
}

/// The statistics of a Monte Carlo study, per metric.
pub type MonteCarloStats = BTreeMap<String, MetricStats>;

impl StudyOutput {
    /// Each metric's statistics over the samples, for a complete Monte Carlo study (a whole run
    /// or a merge); `None` otherwise.
    pub fn statistics(&self) -> Option<MonteCarloStats> {
        let mc = self.info.monte_carlo.as_ref()?;
        if self.shard != Shard::WHOLE || self.samples.is_empty() {
            return None;
        }
        let keys: Vec<String> = mc.tolerances.iter().map(|t| t.key.clone()).collect();
        let x: Vec<Vec<f64>> = self.samples.iter().map(|s| s.values.clone()).collect();
        let names = self.samples[0].metrics.keys();
        Some(
            names
                .map(|m| {
                    let y: Vec<f64> = self.samples.iter().map(|s| s.metrics[m]).collect();
                    (m.clone(), stats(&keys, &x, &y))
                })
                .collect(),
        )
    }
}

fn merge_err(path: &Path, m: impl Into<String>) -> Error {
    Error::File { path: path.into(), message: m.into() }
}

/// Merges the outputs of every shard of one study (in any order) into the output of one
/// unsharded run.
///
/// # Errors
/// [`Error::File`] naming the shard file that belongs to another study or another split, that
/// repeats a shard, or the shards that are missing.
pub fn merge(parts: Vec<(PathBuf, StudyOutput)>) -> Result<StudyOutput> {
    let Some((first_path, first)) = parts.first() else {
        return Err(merge_err(Path::new("."), "no shard files to merge"));
    };
    let (info, count) = (first.info.clone(), first.shard.count);
    let mut slots: Vec<Option<(PathBuf, StudyOutput)>> = vec![None; count];
    for (path, part) in parts.iter().cloned() {
        if part.info != info {
            return Err(merge_err(
                &path,
                format!(
                    "a shard of another study (fingerprint {}) than {} ({})",
                    part.info.fingerprint,
                    first_path.display(),
                    info.fingerprint
                ),
            ));
        }
        if part.shard.count != count {
            return Err(merge_err(
                &path,
                format!(
                    "shard {} beside {}'s split into {count}",
                    part.shard,
                    first_path.display()
                ),
            ));
        }
        let slot = &mut slots[part.shard.index - 1];
        if let Some((other, _)) = slot {
            return Err(merge_err(
                &path,
                format!("shard {} is also {}", part.shard, other.display()),
            ));
        }
        *slot = Some((path, part));
    }
    let missing: Vec<String> =
        (1..=count).filter(|k| slots[k - 1].is_none()).map(|k| format!("{k}/{count}")).collect();
    if !missing.is_empty() {
        return Err(merge_err(first_path, format!("shards missing: {}", missing.join(", "))));
    }
    let mut out = StudyOutput { info, shard: Shard::WHOLE, variants: vec![], samples: vec![] };
    for (_, p) in slots.into_iter().flatten() {
        out.variants.extend(p.variants);
        out.samples.extend(p.samples);
    }
    Ok(out)
}

/// FNV-1a (64 bit) of some texts, as 16 hexadecimal digits: a fingerprint, not a security hash.
pub(super) fn fingerprint(texts: &[&str]) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for t in texts {
        for b in t.bytes().chain([0xff]) {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    }
    format!("{h:016x}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slices_cover_every_item_once_in_order() {
        for total in [0, 1, 7, 10, 1001] {
            for count in [1, 2, 3, 8, 13] {
                let mut next = 0;
                for index in 1..=count {
                    let r = Shard { index, count }.range(total);
                    assert_eq!(r.start, next);
                    assert!(r.len() <= total / count + 1);
                    next = r.end;
                }
                assert_eq!(next, total);
            }
        }
    }

    #[test]
    fn shard_text_round_trips_and_bad_text_is_refused() {
        let s: Shard = "3/8".parse().unwrap();
        assert_eq!(s, Shard { index: 3, count: 8 });
        assert_eq!(s.to_string().parse::<Shard>().unwrap(), s);
        for bad in ["0/4", "5/4", "3", "a/4", "1/0", "-1/4"] {
            assert!(bad.parse::<Shard>().unwrap_err().contains("K/N"), "{bad}");
        }
    }

    #[test]
    fn the_fingerprint_tells_files_apart() {
        assert_ne!(fingerprint(&["ab", "c"]), fingerprint(&["a", "bc"]));
        assert_eq!(fingerprint(&["x"]), fingerprint(&["x"]));
    }
}
