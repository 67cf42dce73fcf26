//! Banded Cholesky factorisation A = L Lᵀ of a symmetric positive definite matrix, stored
//! as its lower band column by column (allocation-free after construction).
//!
//! Storage: column k occupies `data[k (b+1) .. (k+1)(b+1)]`, entry `d` of it is A[k+d, k]
//! (and, after [`BandCholesky::factor`], L[k+d, k]). The right-looking update of column
//! k+d by column k is then a contiguous axpy, which the compiler vectorises.
//! Cost: n b² / 2 multiply–adds per factorisation, 2 n b per solve.

use super::error::FilmError;

/// A symmetric positive definite band matrix of order `n` and half-bandwidth `b`,
/// and (after `factor`) its Cholesky factor in place.
#[derive(Debug, Clone)]
pub(crate) struct BandCholesky {
    n: usize,
    b: usize,
    data: Vec<f64>,
}

impl BandCholesky {
    /// A zero matrix of order `n` with half-bandwidth `b`.
    pub(crate) fn new(n: usize, b: usize) -> Self {
        Self {
            n,
            b,
            data: vec![0.0; n * (b + 1)],
        }
    }

    /// Order of the matrix.
    pub(crate) fn order(&self) -> usize {
        self.n
    }

    /// Sets every entry to zero (before a new assembly).
    pub(crate) fn clear(&mut self) {
        self.data.fill(0.0);
    }

    /// Adds `value` to A[i, i].
    #[inline]
    pub(crate) fn add_diagonal(&mut self, i: usize, value: f64) {
        self.data[i * (self.b + 1)] += value;
    }

    /// Adds `value` to the symmetric pair A[i, j] = A[j, i] (i ≠ j, |i − j| ≤ b).
    #[inline]
    pub(crate) fn add_off_diagonal(&mut self, i: usize, j: usize, value: f64) {
        let (row, col) = if i > j { (i, j) } else { (j, i) };
        debug_assert!(row - col <= self.b);
        self.data[col * (self.b + 1) + (row - col)] += value;
    }

    /// In-place Cholesky factorisation. A non-positive or non-finite pivot is an error.
    pub(crate) fn factor(&mut self) -> Result<(), FilmError> {
        let (n, b) = (self.n, self.b);
        let s = b + 1;
        let data = &mut self.data[..];
        for k in 0..n {
            let base = k * s;
            let pivot = data[base];
            if !(pivot > 0.0 && pivot.is_finite()) {
                return Err(FilmError::NotPositiveDefinite { index: k, pivot });
            }
            let lkk = pivot.sqrt();
            data[base] = lkk;
            let bk = b.min(n - 1 - k);
            let inv = 1.0 / lkk;
            for v in &mut data[base + 1..=base + bk] {
                *v *= inv;
            }
            for d in 1..=bk {
                let (head, tail) = data.split_at_mut((k + d) * s);
                let v = head[base + d];
                if v == 0.0 {
                    continue;
                }
                let src = &head[base + d..=base + bk];
                let dst = &mut tail[..=bk - d];
                for (x, y) in dst.iter_mut().zip(src) {
                    *x -= v * y;
                }
            }
        }
        Ok(())
    }

    /// Solves A x = r in place (`x` holds r on entry), using the factor.
    pub(crate) fn solve_in_place(&self, x: &mut [f64]) {
        let (n, b) = (self.n, self.b);
        let s = b + 1;
        let data = &self.data[..];
        // L y = r (column oriented).
        for k in 0..n {
            let base = k * s;
            let yk = x[k] / data[base];
            x[k] = yk;
            let bk = b.min(n - 1 - k);
            if yk != 0.0 {
                for (xi, l) in x[k + 1..=k + bk]
                    .iter_mut()
                    .zip(&data[base + 1..=base + bk])
                {
                    *xi -= l * yk;
                }
            }
        }
        // Lᵀ x = y (row oriented: dot products along columns of L).
        for k in (0..n).rev() {
            let base = k * s;
            let bk = b.min(n - 1 - k);
            let dot: f64 = x[k + 1..=k + bk]
                .iter()
                .zip(&data[base + 1..=base + bk])
                .map(|(xi, l)| xi * l)
                .sum();
            x[k] = (x[k] - dot) / data[base];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_periodic_band_system_exactly() {
        // A 1-D periodic Laplacian plus a shift, ordered (0, n−1, 1, n−2, …) so that the
        // periodic closure stays within half-bandwidth 2; compared with nalgebra's LU.
        let n = 11;
        let pos: Vec<usize> = (0..n)
            .map(|i| if i < n - i { 2 * i } else { 2 * (n - i) - 1 })
            .collect();
        let mut band = BandCholesky::new(n, 2);
        let mut dense = nalgebra::DMatrix::<f64>::zeros(n, n);
        for i in 0..n {
            let j = (i + 1) % n;
            let w = 1.0 + 0.3 * i as f64;
            band.add_diagonal(pos[i], w + 0.1);
            band.add_diagonal(pos[j], w);
            band.add_off_diagonal(pos[i], pos[j], -w);
            dense[(pos[i], pos[i])] += w + 0.1;
            dense[(pos[j], pos[j])] += w;
            dense[(pos[i], pos[j])] -= w;
            dense[(pos[j], pos[i])] -= w;
        }
        let r: Vec<f64> = (0..n).map(|i| (i as f64).sin() + 0.5).collect();
        let expected = dense
            .lu()
            .solve(&nalgebra::DVector::from_vec(r.clone()))
            .unwrap();
        band.factor().unwrap();
        let mut x = r;
        band.solve_in_place(&mut x);
        for i in 0..n {
            assert!(
                (x[i] - expected[i]).abs() < 1e-12,
                "{i}: {} {}",
                x[i],
                expected[i]
            );
        }
        assert_eq!(band.order(), n);
    }

    #[test]
    fn indefinite_matrix_is_an_error() {
        let mut band = BandCholesky::new(2, 1);
        band.add_diagonal(0, 1.0);
        band.add_diagonal(1, 1.0);
        band.add_off_diagonal(0, 1, 2.0);
        assert!(matches!(
            band.factor(),
            Err(FilmError::NotPositiveDefinite { index: 1, .. })
        ));
    }
}
