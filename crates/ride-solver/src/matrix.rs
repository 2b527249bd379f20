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
        let m = rhs.ncols;
        let mut out = Matrix::zeros(self.nrows, m);
        if m == 0 {
            return out;
        }
        // row i of the product is Σ_k a_ik·(row k of rhs), summed in k's order as a dot product
        // would be: contiguous rows, no bounds checks
        for (row, a_row) in
            out.data.chunks_exact_mut(m).zip(self.data.chunks_exact(self.ncols.max(1)))
        {
            for (a, b_row) in a_row.iter().zip(rhs.data.chunks_exact(m)) {
                for (o, b) in row.iter_mut().zip(b_row) {
                    *o += a * b;
                }
            }
        }
        out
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_product_is_the_sum_of_each_row_times_each_column() {
        // entries that round differently in other summation orders, checked bit for bit
        // against the textbook Σ_k a_ik·b_kj in k's order
        let a = Matrix::from_fn(3, 4, |i, j| 1.0 / (1.0 + i as f64 + 3.0 * j as f64) - 0.3);
        let b =
            Matrix::from_fn(4, 2, |i, j| (i as f64 + 0.1).sqrt() * if j == 0 { 1.0 } else { -7.0 });
        let c = a.matmul(&b);
        assert_eq!((c.nrows(), c.ncols()), (3, 2));
        for i in 0..3 {
            for j in 0..2 {
                let want: f64 = (0..4).map(|k| a[(i, k)] * b[(k, j)]).sum();
                assert_eq!(c[(i, j)].to_bits(), want.to_bits());
            }
        }
        assert_eq!(Matrix::zeros(2, 0).matmul(&Matrix::zeros(0, 3)).data(), &[0.0; 6]);
        assert!(
            Matrix::zeros(2, 2).matmul(&Matrix::from_rows(2, 1, vec![f64::NAN, 1.0]))[(0, 0)]
                .is_nan()
        );
    }
}
