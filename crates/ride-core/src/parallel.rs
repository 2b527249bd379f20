//! Parallel maps over frequencies or designs, each worker with its own reusable state (a
//! `Harmonic`'s buffers, a decomposition): the one way the orchestration layer goes parallel.

use crate::Result;
use rayon::prelude::*;
use ride_model::{Harmonic, System};

/// Evaluates `f(harmonic, freq)` over the grid in parallel, one [`Harmonic`] (and so one set of
/// buffers) per chunk of frequencies: nothing is allocated per frequency inside the solve.
pub fn par_map_freqs<T: Send>(
    sys: &System,
    freqs: &[f64],
    f: impl Fn(&mut Harmonic<'_>, f64) -> Result<T> + Sync,
) -> Result<Vec<T>> {
    par_map_with(freqs, || Harmonic::new(sys), f)
}

/// Evaluates `f(state, freq)` over the grid in parallel, with one `state` (buffers, a solver) made
/// by `init` per chunk of frequencies. The chunks depend on the thread count, the values do not.
pub fn par_map_with<S, T: Send>(
    freqs: &[f64],
    init: impl Fn() -> S + Sync,
    f: impl Fn(&mut S, f64) -> Result<T> + Sync,
) -> Result<Vec<T>> {
    let chunk = freqs.len().div_ceil(rayon::current_num_threads().max(1) * 4).max(16);
    let parts: Vec<Result<Vec<T>>> = freqs
        .par_chunks(chunk)
        .map(|c| {
            let mut state = init();
            c.iter().map(|&fr| f(&mut state, fr)).collect()
        })
        .collect();
    let mut out = Vec::with_capacity(freqs.len());
    for p in parts {
        out.extend(p?);
    }
    Ok(out)
}
