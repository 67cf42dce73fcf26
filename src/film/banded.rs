//! Banded Cholesky factorisation A = L Lᵀ of a symmetric positive definite matrix, stored
//! as its lower band column by column (allocation-free after construction).
//!
//! Storage: column k occupies `data[k s .. (k+1) s]` with stride s = b + 5; entry `d ≤ b`
//! of it is A[k+d, k] (and, after [`BandCholesky::factor`], L[k+d, k]); entries b+1‥b+4
//! are zero padding. The right-looking update of column k+d by column k is then a
//! contiguous axpy, and the padding lets every axpy run over whole groups of four (no
//! scalar remainder loops: at these bandwidths the remainders cost more than the FMAs).
//! Cost: n b² / 2 multiply–adds per factorisation, 2 n b per solve.

use super::error::FilmError;

/// Column stride minus the half-bandwidth: one diagonal entry plus four zeros of padding
/// (what the padded two-column update reads past the band).
const PAD: usize = 5;

/// `v` rounded up to a multiple of four.
#[inline(always)]
fn up4(v: usize) -> usize {
    (v + 3) & !3
}

/// A symmetric positive definite band matrix of order `n` and half-bandwidth `b`,
/// and (after `factor`) its Cholesky factor in place.
#[derive(Debug, Clone)]
pub(crate) struct BandCholesky {
    n: usize,
    b: usize,
    data: Vec<f64>,
    /// 1 / L[k, k] after `factor`.
    inv_diag: Vec<f64>,
    /// Use the AVX2 + FMA kernels (x86-64, detected once at construction).
    #[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
    fma: bool,
}

impl BandCholesky {
    /// A zero matrix of order `n` with half-bandwidth `b`.
    pub(crate) fn new(n: usize, b: usize) -> Self {
        Self {
            n,
            b,
            data: vec![0.0; n * (b + PAD)],
            inv_diag: vec![0.0; n],
            fma: detect_fma(),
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
        self.data[i * (self.b + PAD)] += value;
    }

    /// Adds `value` to the symmetric pair A[i, j] = A[j, i] (i ≠ j, |i − j| ≤ b).
    #[inline]
    pub(crate) fn add_off_diagonal(&mut self, i: usize, j: usize, value: f64) {
        let (row, col) = if i > j { (i, j) } else { (j, i) };
        debug_assert!(row - col <= self.b);
        self.data[col * (self.b + PAD) + (row - col)] += value;
    }

    /// In-place Cholesky factorisation. A non-positive or non-finite pivot is an error.
    pub(crate) fn factor(&mut self) -> Result<(), FilmError> {
        #[cfg(target_arch = "x86_64")]
        if self.fma {
            // SAFETY: `fma` is set only when the CPU reports AVX2 and FMA.
            return unsafe { factor_avx2(self.n, self.b, &mut self.data, &mut self.inv_diag) };
        }
        factor_kernel::<false>(self.n, self.b, &mut self.data, &mut self.inv_diag)
    }

    /// Length of the work vector [`BandCholesky::solve_in_place`] needs: n + b + 5
    /// (the entries after n must be zero).
    pub(crate) fn padded_len(&self) -> usize {
        self.n + self.b + PAD
    }

    /// Solves A x = r in place: `x[..n]` holds r on entry and the solution on exit;
    /// `x` has [`BandCholesky::padded_len`] entries, those after n zero (kept zero).
    pub(crate) fn solve_in_place(&self, x: &mut [f64]) {
        assert!(x.len() >= self.padded_len());
        #[cfg(target_arch = "x86_64")]
        if self.fma {
            // SAFETY: `fma` is set only when the CPU reports AVX2 and FMA.
            return unsafe { solve_avx2(self.n, self.b, &self.data, &self.inv_diag, x) };
        }
        solve_kernel::<false>(self.n, self.b, &self.data, &self.inv_diag, x)
    }

    /// Solves A X = R for `R` right-hand sides at once, stored row by row: `x[k][r]` is
    /// unknown k of right-hand side r (better use of the vector units than R solves).
    pub(crate) fn solve_multi_in_place<const R: usize>(&self, x: &mut [[f64; R]]) {
        #[cfg(target_arch = "x86_64")]
        if self.fma {
            // SAFETY: `fma` is set only when the CPU reports AVX2 and FMA.
            return unsafe { solve_multi_avx2::<R>(self.n, self.b, &self.data, &self.inv_diag, x) };
        }
        solve_multi_kernel::<R, false>(self.n, self.b, &self.data, &self.inv_diag, x)
    }
}

/// Set by [`use_portable_kernels`]: new factorisations skip the AVX2 + FMA kernels.
static PORTABLE_ONLY: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// For benchmarks and tests: with `true`, film solvers created afterwards use the portable
/// band kernels (the code wasm32 runs, there with simd128) even where AVX2 + FMA are
/// available; `false` restores run-time detection. Results agree to round-off.
pub fn use_portable_kernels(portable: bool) {
    PORTABLE_ONLY.store(portable, std::sync::atomic::Ordering::Relaxed);
}

/// Whether the AVX2 + FMA kernels can run (x86-64 only, detected at run time).
fn detect_fma() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        !PORTABLE_ONLY.load(std::sync::atomic::Ordering::Relaxed)
            && std::is_x86_feature_detected!("avx2")
            && std::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn factor_avx2(
    n: usize,
    b: usize,
    data: &mut [f64],
    inv_diag: &mut [f64],
) -> Result<(), FilmError> {
    factor_kernel::<true>(n, b, data, inv_diag)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn solve_avx2(n: usize, b: usize, data: &[f64], inv_diag: &[f64], x: &mut [f64]) {
    solve_kernel::<true>(n, b, data, inv_diag, x)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn solve_multi_avx2<const R: usize>(
    n: usize,
    b: usize,
    data: &[f64],
    inv_diag: &[f64],
    x: &mut [[f64; R]],
) {
    solve_multi_kernel::<R, true>(n, b, data, inv_diag, x)
}

/// dst −= v · src over whole groups of four (both slices the same length, a multiple of
/// four); AVX2 + FMA intrinsics when `FMA`.
#[inline(always)]
fn axpy<const FMA: bool>(dst: &mut [f64], src: &[f64], v: f64) {
    #[cfg(target_arch = "x86_64")]
    if FMA {
        // SAFETY: the FMA kernels are entered only after AVX2 and FMA were detected.
        unsafe { axpy_avx2(dst, src, v) };
        return;
    }
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    {
        simd128::axpy(dst, src, v);
        return;
    }
    #[allow(unreachable_code)]
    for (x, y) in dst.chunks_exact_mut(4).zip(src.chunks_exact(4)) {
        for l in 0..4 {
            x[l] -= v * y[l];
        }
    }
}

/// dst −= v0 · s0 + v1 · s1 over whole groups of four (all slices the same length).
#[inline(always)]
fn axpy2<const FMA: bool>(dst: &mut [f64], s0: &[f64], v0: f64, s1: &[f64], v1: f64) {
    #[cfg(target_arch = "x86_64")]
    if FMA {
        // SAFETY: the FMA kernels are entered only after AVX2 and FMA were detected.
        unsafe { axpy2_avx2(dst, s0, v0, s1, v1) };
        return;
    }
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    {
        simd128::axpy2(dst, s0, v0, s1, v1);
        return;
    }
    #[allow(unreachable_code)]
    for ((x, y0), y1) in dst
        .chunks_exact_mut(4)
        .zip(s0.chunks_exact(4))
        .zip(s1.chunks_exact(4))
    {
        for l in 0..4 {
            x[l] -= v0 * y0[l] + v1 * y1[l];
        }
    }
}

/// Σ a_i b_i over whole groups of four, with four partial sums.
#[inline(always)]
fn dot<const FMA: bool>(a: &[f64], b: &[f64]) -> f64 {
    #[cfg(target_arch = "x86_64")]
    if FMA {
        // SAFETY: the FMA kernels are entered only after AVX2 and FMA were detected.
        return unsafe { dot_avx2(a, b) };
    }
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    {
        return simd128::dot(a, b);
    }
    #[allow(unreachable_code)]
    let mut acc = [0.0f64; 4];
    for (x, y) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
        for l in 0..4 {
            acc[l] += x[l] * y[l];
        }
    }
    (acc[0] + acc[2]) + (acc[1] + acc[3])
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn axpy_avx2(dst: &mut [f64], src: &[f64], v: f64) {
    use std::arch::x86_64::{_mm256_fnmadd_pd, _mm256_loadu_pd, _mm256_set1_pd, _mm256_storeu_pd};
    let n = dst.len().min(src.len()) & !3;
    let vv = _mm256_set1_pd(v);
    let (d, s) = (dst.as_mut_ptr(), src.as_ptr());
    let mut i = 0;
    while i < n {
        // SAFETY: i + 4 ≤ n ≤ both lengths.
        unsafe {
            let x = _mm256_loadu_pd(d.add(i));
            let y = _mm256_loadu_pd(s.add(i));
            _mm256_storeu_pd(d.add(i), _mm256_fnmadd_pd(vv, y, x));
        }
        i += 4;
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn axpy2_avx2(dst: &mut [f64], s0: &[f64], v0: f64, s1: &[f64], v1: f64) {
    use std::arch::x86_64::{_mm256_fnmadd_pd, _mm256_loadu_pd, _mm256_set1_pd, _mm256_storeu_pd};
    let n = dst.len().min(s0.len()).min(s1.len()) & !3;
    let (w0, w1) = (_mm256_set1_pd(v0), _mm256_set1_pd(v1));
    let (d, p0, p1) = (dst.as_mut_ptr(), s0.as_ptr(), s1.as_ptr());
    let mut i = 0;
    while i < n {
        // SAFETY: i + 4 ≤ n ≤ all three lengths.
        unsafe {
            let x = _mm256_loadu_pd(d.add(i));
            let x = _mm256_fnmadd_pd(w0, _mm256_loadu_pd(p0.add(i)), x);
            let x = _mm256_fnmadd_pd(w1, _mm256_loadu_pd(p1.add(i)), x);
            _mm256_storeu_pd(d.add(i), x);
        }
        i += 4;
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn dot_avx2(a: &[f64], b: &[f64]) -> f64 {
    use std::arch::x86_64::{
        _mm256_castpd256_pd128, _mm256_extractf128_pd, _mm256_fmadd_pd, _mm256_loadu_pd,
        _mm256_setzero_pd, _mm_add_pd, _mm_cvtsd_f64, _mm_unpackhi_pd,
    };
    let n = a.len().min(b.len()) & !3;
    let (pa, pb) = (a.as_ptr(), b.as_ptr());
    let mut acc = _mm256_setzero_pd();
    let mut i = 0;
    while i < n {
        // SAFETY: i + 4 ≤ n ≤ both lengths.
        unsafe {
            acc = _mm256_fmadd_pd(_mm256_loadu_pd(pa.add(i)), _mm256_loadu_pd(pb.add(i)), acc);
        }
        i += 4;
    }
    let pair = _mm_add_pd(_mm256_castpd256_pd128(acc), _mm256_extractf128_pd(acc, 1));
    _mm_cvtsd_f64(_mm_add_pd(pair, _mm_unpackhi_pd(pair, pair)))
}

/// The portable kernels in wasm32 simd128 (two f64 lanes, no FMA): the same operations in
/// the same order as the scalar loops, so results are bit-for-bit those of the portable
/// kernels natively. Compiled when the wasm build enables `simd128` (.cargo/config.toml).
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod simd128 {
    use core::arch::wasm32::{f64x2_add, f64x2_mul, f64x2_splat, f64x2_sub, v128, v128_load};
    use core::arch::wasm32::{f64x2_extract_lane, v128_store};

    /// dst −= v · src over whole groups of four.
    #[inline(always)]
    pub(super) fn axpy(dst: &mut [f64], src: &[f64], v: f64) {
        let n = dst.len().min(src.len()) & !3;
        let vv = f64x2_splat(v);
        let (d, s) = (dst.as_mut_ptr(), src.as_ptr());
        let mut i = 0;
        while i < n {
            // SAFETY: i + 4 ≤ n ≤ both lengths; v128 loads and stores need no alignment.
            unsafe {
                let (pd0, pd1) = (d.add(i) as *mut v128, d.add(i + 2) as *mut v128);
                let y0 = v128_load(s.add(i) as *const v128);
                let y1 = v128_load(s.add(i + 2) as *const v128);
                v128_store(pd0, f64x2_sub(v128_load(pd0), f64x2_mul(vv, y0)));
                v128_store(pd1, f64x2_sub(v128_load(pd1), f64x2_mul(vv, y1)));
            }
            i += 4;
        }
    }

    /// dst −= v0 · s0 + v1 · s1 over whole groups of four.
    #[inline(always)]
    pub(super) fn axpy2(dst: &mut [f64], s0: &[f64], v0: f64, s1: &[f64], v1: f64) {
        let n = dst.len().min(s0.len()).min(s1.len()) & !3;
        let (w0, w1) = (f64x2_splat(v0), f64x2_splat(v1));
        let (d, p0, p1) = (dst.as_mut_ptr(), s0.as_ptr(), s1.as_ptr());
        let mut i = 0;
        while i < n {
            // SAFETY: i + 4 ≤ n ≤ all three lengths.
            unsafe {
                for o in [i, i + 2] {
                    let pd = d.add(o) as *mut v128;
                    let a = f64x2_mul(w0, v128_load(p0.add(o) as *const v128));
                    let b = f64x2_mul(w1, v128_load(p1.add(o) as *const v128));
                    v128_store(pd, f64x2_sub(v128_load(pd), f64x2_add(a, b)));
                }
            }
            i += 4;
        }
    }

    /// Σ a_i b_i over whole groups of four, four partial sums combined as the scalar code.
    #[inline(always)]
    pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
        let n = a.len().min(b.len()) & !3;
        let (pa, pb) = (a.as_ptr(), b.as_ptr());
        // Lanes (0, 1) and (2, 3) of the scalar code's four partial sums.
        let (mut lo, mut hi) = (f64x2_splat(0.0), f64x2_splat(0.0));
        let mut i = 0;
        while i < n {
            // SAFETY: i + 4 ≤ n ≤ both lengths.
            unsafe {
                let x0 = v128_load(pa.add(i) as *const v128);
                let y0 = v128_load(pb.add(i) as *const v128);
                let x1 = v128_load(pa.add(i + 2) as *const v128);
                let y1 = v128_load(pb.add(i + 2) as *const v128);
                lo = f64x2_add(lo, f64x2_mul(x0, y0));
                hi = f64x2_add(hi, f64x2_mul(x1, y1));
            }
            i += 4;
        }
        // (acc0 + acc2) + (acc1 + acc3).
        let s = f64x2_add(lo, hi);
        f64x2_extract_lane::<0>(s) + f64x2_extract_lane::<1>(s)
    }
}

/// Takes the pivot of column `k` (stored in `col`, rows k‥k+b) and scales the column.
#[inline(always)]
fn pivot_column(
    k: usize,
    b: usize,
    col: &mut [f64],
    inv_diag: &mut [f64],
) -> Result<(), FilmError> {
    let pivot = col[0];
    if !(pivot > 0.0 && pivot.is_finite()) {
        return Err(FilmError::NotPositiveDefinite { index: k, pivot });
    }
    let lkk = pivot.sqrt();
    col[0] = lkk;
    let inv = 1.0 / lkk;
    inv_diag[k] = inv;
    // Entries beyond the last row are zero, so the whole band can be scaled.
    for v in &mut col[1..=b] {
        *v *= inv;
    }
    Ok(())
}

/// Right-looking band Cholesky, two pivot columns at a time: every later column is updated
/// by both pivots in one pass (dst −= v₀ src₀ + v₁ src₁), halving the loads and stores of
/// the trailing update. Column k+d takes rows k+d‥k+b of column k (b+1−d entries) and
/// rows k+d‥k+1+b of column k+1 (b+2−d entries), padded to a multiple of four: the zero
/// padding of the pivot columns leaves the extra entries unchanged.
#[inline(always)]
fn factor_kernel<const FMA: bool>(
    n: usize,
    b: usize,
    data: &mut [f64],
    inv_diag: &mut [f64],
) -> Result<(), FilmError> {
    let s = b + PAD;
    let mut k = 0;
    while k < n {
        if k + 1 == n {
            pivot_column(k, b, &mut data[k * s..(k + 1) * s], inv_diag)?;
            break;
        }
        let (pivots, tail) = data.split_at_mut((k + 2) * s);
        let (col0, col1) = pivots[k * s..].split_at_mut(s);
        pivot_column(k, b, col0, inv_diag)?;
        let v = col0[1];
        if v != 0.0 {
            let len = up4(b);
            axpy::<FMA>(&mut col1[..len], &col0[1..1 + len], v);
        }
        pivot_column(k + 1, b, col1, inv_diag)?;
        let last = (b + 1).min(n - 1 - k);
        for d in 2..=last {
            let (v0, v1) = (col0[d], col1[d - 1]);
            let len = up4(b + 2 - d);
            let start = (d - 2) * s;
            let dst = &mut tail[start..start + len];
            axpy2::<FMA>(dst, &col0[d..d + len], v0, &col1[d - 1..d - 1 + len], v1);
        }
        k += 2;
    }
    Ok(())
}

#[inline(always)]
fn solve_kernel<const FMA: bool>(n: usize, b: usize, data: &[f64], inv: &[f64], x: &mut [f64]) {
    let s = b + PAD;
    let (l1, l2) = (up4(b), up4(b.saturating_sub(1)));
    // L y = r (column oriented), over padded lengths: x has ≥ b + 3 zeros after entry n.
    for k in 0..n {
        let col = &data[k * s..(k + 1) * s];
        let yk = x[k] * inv[k];
        x[k] = yk;
        if yk != 0.0 {
            axpy::<FMA>(&mut x[k + 1..k + 1 + l1], &col[1..1 + l1], yk);
        }
    }
    // Lᵀ x = y (dot products along the columns of L). The term in x[k+1], which was
    // computed last, is added last so that the rest of the dot product overlaps.
    for k in (0..n).rev() {
        let col = &data[k * s..(k + 1) * s];
        let mut v = x[k] - dot::<FMA>(&x[k + 2..k + 2 + l2], &col[2..2 + l2]);
        v -= col[1] * x[k + 1];
        x[k] = v * inv[k];
    }
}

#[inline(always)]
fn solve_multi_kernel<const R: usize, const FMA: bool>(
    n: usize,
    b: usize,
    data: &[f64],
    inv: &[f64],
    x: &mut [[f64; R]],
) {
    let s = b + PAD;
    let fmadd = |acc: f64, l: f64, v: f64| {
        if FMA {
            (-l).mul_add(v, acc)
        } else {
            acc - l * v
        }
    };
    for k in 0..n {
        let col = &data[k * s..];
        let bk = b.min(n - 1 - k);
        let (head, tail) = x.split_at_mut(k + 1);
        let yk = &mut head[k];
        for v in yk.iter_mut() {
            *v *= inv[k];
        }
        let yk = *yk;
        for (row, &l) in tail[..bk].iter_mut().zip(&col[1..=bk]) {
            for r in 0..R {
                row[r] = fmadd(row[r], l, yk[r]);
            }
        }
    }
    for k in (0..n).rev() {
        let col = &data[k * s..];
        let bk = b.min(n - 1 - k);
        let (head, tail) = x.split_at_mut(k + 1);
        let mut acc = head[k];
        for (row, &l) in tail[..bk].iter().zip(&col[1..=bk]) {
            for r in 0..R {
                acc[r] = fmadd(acc[r], l, row[r]);
            }
        }
        for v in acc.iter_mut() {
            *v *= inv[k];
        }
        head[k] = acc;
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
            .clone()
            .lu()
            .solve(&nalgebra::DVector::from_vec(r.clone()))
            .unwrap();
        band.factor().unwrap();
        let mut x = r;
        x.resize(band.padded_len(), 0.0);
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
        let mut multi: Vec<[f64; 3]> = (0..n).map(|i| [(i as f64).sin() + 0.5, 1.0, 0.0]).collect();
        band.solve_multi_in_place(&mut multi);
        let ones = dense
            .lu()
            .solve(&nalgebra::DVector::from_element(n, 1.0))
            .unwrap();
        for i in 0..n {
            assert!((multi[i][0] - expected[i]).abs() < 1e-12);
            assert!((multi[i][1] - ones[i]).abs() < 1e-12);
            assert_eq!(multi[i][2], 0.0);
        }
    }

    #[test]
    fn portable_and_vector_kernels_agree() {
        // A wide-band SPD matrix (b = 26 as on the default grid), factorised and solved by
        // the run-time selected kernels and by the portable ones.
        let (n, b) = (120, 26);
        let build = |fma: bool| {
            let mut m = BandCholesky::new(n, b);
            m.fma = fma && m.fma;
            for i in 0..n {
                m.add_diagonal(i, 60.0 + (i as f64 * 0.37).sin());
                for d in 1..=b.min(n - 1 - i) {
                    m.add_off_diagonal(i + d, i, -1.0 / (1.0 + d as f64 + (i % 7) as f64));
                }
            }
            m.factor().unwrap();
            let mut x: Vec<f64> = (0..n).map(|i| (i as f64).cos()).collect();
            x.resize(m.padded_len(), 0.0);
            m.solve_in_place(&mut x);
            let mut multi: Vec<[f64; 4]> = (0..n).map(|i| [1.0, i as f64, 0.5, -2.0]).collect();
            m.solve_multi_in_place(&mut multi);
            (x, multi)
        };
        let (xa, ma) = build(true);
        let (xb, mb) = build(false);
        for i in 0..n {
            assert!((xa[i] - xb[i]).abs() <= 1e-13 * (1.0 + xb[i].abs()));
            for r in 0..4 {
                assert!((ma[i][r] - mb[i][r]).abs() <= 1e-12 * (1.0 + mb[i][r].abs()));
            }
        }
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
