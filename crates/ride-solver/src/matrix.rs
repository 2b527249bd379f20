//! A plain row-major dense matrix, the currency between the crates of `ride`.

use std::ops::{Index, IndexMut};

/// A dense row-major matrix of `T`.
///
/// It is deliberately minimal: the toolkit assembles, copies and indexes matrices, and leaves all
/// factorisations to the functions of this crate.
#[derive(Debug, Clone, PartialEq)]
pub struct Matrix<T> {
    nrows: usize,
    ncols: usize,
    data: Vec<T>,
}

impl<T: Copy + Default> Matrix<T> {
    /// An `nrows × ncols` matrix of `T::default()` (zero for numbers).
    pub fn zeros(nrows: usize, ncols: usize) -> Self {
        Self { nrows, ncols, data: vec![T::default(); nrows * ncols] }
    }

    /// A matrix whose entry (i, j) is `f(i, j)`.
    pub fn from_fn(nrows: usize, ncols: usize, mut f: impl FnMut(usize, usize) -> T) -> Self {
        let mut data = Vec::with_capacity(nrows * ncols);
        for i in 0..nrows {
            for j in 0..ncols {
                data.push(f(i, j));
            }
        }
        Self { nrows, ncols, data }
    }

    /// A matrix from its entries in row-major order.
    ///
    /// # Panics
    /// If `data.len() != nrows * ncols` (a programming error, not a user one).
    #[track_caller]
    pub fn from_rows(nrows: usize, ncols: usize, data: Vec<T>) -> Self {
        assert_eq!(
            data.len(),
            nrows * ncols,
            "Matrix::from_rows: {nrows}×{ncols} needs {} entries",
            nrows * ncols
        );
        Self { nrows, ncols, data }
    }
}

impl<T> Matrix<T> {
    /// Number of rows.
    pub fn nrows(&self) -> usize {
        self.nrows
    }
    /// Number of columns.
    pub fn ncols(&self) -> usize {
        self.ncols
    }
    /// The entries in row-major order.
    pub fn data(&self) -> &[T] {
        &self.data
    }
    /// The entries in row-major order, mutably.
    pub fn data_mut(&mut self) -> &mut [T] {
        &mut self.data
    }
}

impl Matrix<f64> {
    /// Largest |a_ij|, or 0 for an empty matrix.
    pub fn max_abs(&self) -> f64 {
        self.data.iter().fold(0.0, |m, v| m.max(v.abs()))
    }
    /// The product `self · rhs`.
    ///
    /// # Panics
    /// If the inner dimensions differ.
    #[track_caller]
    pub fn matmul(&self, rhs: &Matrix<f64>) -> Matrix<f64> {
        assert_eq!(self.ncols, rhs.nrows, "matmul: inner dimensions differ");
        Matrix::from_fn(self.nrows, rhs.ncols, |i, j| {
            (0..self.ncols).map(|k| self[(i, k)] * rhs[(k, j)]).sum()
        })
    }
}

impl<T> Index<(usize, usize)> for Matrix<T> {
    type Output = T;
    #[track_caller]
    fn index(&self, (i, j): (usize, usize)) -> &T {
        assert!(
            i < self.nrows && j < self.ncols,
            "index ({i}, {j}) out of {}×{}",
            self.nrows,
            self.ncols
        );
        &self.data[i * self.ncols + j]
    }
}

impl<T> IndexMut<(usize, usize)> for Matrix<T> {
    #[track_caller]
    fn index_mut(&mut self, (i, j): (usize, usize)) -> &mut T {
        assert!(
            i < self.nrows && j < self.ncols,
            "index ({i}, {j}) out of {}×{}",
            self.nrows,
            self.ncols
        );
        &mut self.data[i * self.ncols + j]
    }
}
