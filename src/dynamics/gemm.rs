//! Dense matrix product C ← α A B + β C for the small matrices of the
//! reference scheme, without allocating (nalgebra's product hands large ones
//! to matrixmultiply, which allocates packing buffers on every call).
//!
//! Column-major storage; an 8×4 register block of C (4×4 on SSE2) is
//! accumulated over k so the inner loop vectorises. The instruction set is
//! chosen at run time (`simd.rs`): AVX2 with FMA where the CPU has them, else
//! the baseline build (SSE2 on x86-64).

use nalgebra::DMatrix;

use super::simd::{Kernel, dispatch, fma};
#[cfg(test)]
use super::simd::{KernelPath, dispatch_on};

/// Columns of the register block (its rows: see [`Gemm::run`]).
const NR: usize = 4;

/// The R×C block Σ_p A[0..R, p] B[p, 0..C] (A with column stride `lda`, B's
/// columns of length k with stride `k`): C accumulators of R lanes.
#[inline(always)]
fn block<const FUSED: bool, const R: usize, const C: usize>(
    a: &[f64],
    lda: usize,
    b: &[f64],
    k: usize,
) -> [[f64; R]; C] {
    let mut acc = [[0.0f64; R]; C];
    let columns: [&[f64]; C] = std::array::from_fn(|c| &b[c * k..(c + 1) * k]);
    for (p, a_col) in a.chunks(lda).take(k).enumerate() {
        let col: &[f64; R] = a_col[..R].try_into().expect("R rows");
        for c in 0..C {
            let bv = columns[c][p];
            for r in 0..R {
                acc[c][r] = fma::<FUSED>(col[r], bv, acc[c][r]);
            }
        }
    }
    acc
}

/// Write α·acc + β·C into the block of C at (i, j) (column stride `ldc`).
#[inline(always)]
fn store<const FUSED: bool, const R: usize, const C: usize>(
    c: &mut [f64],
    ldc: usize,
    i: usize,
    j: usize,
    acc: &[[f64; R]; C],
    alpha: f64,
    beta: f64,
) {
    for (cc, column) in acc.iter().enumerate() {
        let out = &mut c[(j + cc) * ldc + i..(j + cc) * ldc + i + R];
        for (o, v) in out.iter_mut().zip(column) {
            *o = if beta == 0.0 {
                alpha * v
            } else {
                fma::<FUSED>(alpha, *v, beta * *o)
            };
        }
    }
}

/// One panel of C's columns j..j+C: row blocks of MR, then 4, 2 and 1.
#[inline(always)]
fn panel<const FUSED: bool, const MR: usize, const C: usize>(
    c: &mut [f64],
    a: &[f64],
    b: &[f64],
    (m, k): (usize, usize),
    j: usize,
    alpha: f64,
    beta: f64,
) {
    let bj = &b[j * k..];
    let mut i = 0;
    while i + MR <= m {
        let acc = block::<FUSED, MR, C>(&a[i..], m, bj, k);
        store::<FUSED, MR, C>(c, m, i, j, &acc, alpha, beta);
        i += MR;
    }
    if MR > 4 && i + 4 <= m {
        let acc = block::<FUSED, 4, C>(&a[i..], m, bj, k);
        store::<FUSED, 4, C>(c, m, i, j, &acc, alpha, beta);
        i += 4;
    }
    if i + 2 <= m {
        let acc = block::<FUSED, 2, C>(&a[i..], m, bj, k);
        store::<FUSED, 2, C>(c, m, i, j, &acc, alpha, beta);
        i += 2;
    }
    while i < m {
        let acc = block::<FUSED, 1, C>(&a[i..], m, bj, k);
        store::<FUSED, 1, C>(c, m, i, j, &acc, alpha, beta);
        i += 1;
    }
}

/// C ← α A B + β C (β = 0 ignores C's old contents), on the widest
/// instruction set this CPU has.
pub fn gemm(c: &mut DMatrix<f64>, alpha: f64, a: &DMatrix<f64>, b: &DMatrix<f64>, beta: f64) {
    dispatch(Gemm::new(c, alpha, a, b, beta));
}

/// [`gemm`] on a given kernel path.
#[cfg(test)]
pub fn gemm_on(
    path: KernelPath,
    c: &mut DMatrix<f64>,
    alpha: f64,
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    beta: f64,
) {
    dispatch_on(path, Gemm::new(c, alpha, a, b, beta));
}

/// One product's operands, column-major slices.
struct Gemm<'a> {
    c: &'a mut [f64],
    a: &'a [f64],
    b: &'a [f64],
    /// (m, k, n): A is m×k, B k×n.
    dims: (usize, usize, usize),
    alpha: f64,
    beta: f64,
}

impl<'a> Gemm<'a> {
    fn new(
        c: &'a mut DMatrix<f64>,
        alpha: f64,
        a: &'a DMatrix<f64>,
        b: &'a DMatrix<f64>,
        beta: f64,
    ) -> Gemm<'a> {
        let (m, k) = a.shape();
        let n = b.ncols();
        assert_eq!(b.nrows(), k, "gemm: inner dimensions differ");
        assert_eq!(c.shape(), (m, n), "gemm: output shape differs");
        Gemm {
            c: c.as_mut_slice(),
            a: a.as_slice(),
            b: b.as_slice(),
            dims: (m, k, n),
            alpha,
            beta,
        }
    }
}

impl Kernel for Gemm<'_> {
    type Output = ();

    /// Register blocks of 8×4: 8 of AVX2's 16 vector registers (16 of
    /// NEON's 32). SSE2's 16 two-lane registers hold 4×4 without spilling.
    /// The block shape does not change the arithmetic: every entry of C is
    /// summed over k in order.
    #[inline(always)]
    fn run<const FUSED: bool>(self) {
        if FUSED || !cfg!(any(target_arch = "x86", target_arch = "x86_64")) {
            product::<FUSED, 8>(self);
        } else {
            product::<FUSED, 4>(self);
        }
    }
}

/// C ← α A B + β C by panels of NR columns (then 2 and 1), row blocks of MR.
#[inline(always)]
fn product<const FUSED: bool, const MR: usize>(g: Gemm<'_>) {
    let Gemm {
        c,
        a,
        b,
        dims: (m, k, n),
        alpha,
        beta,
    } = g;
    let mut j = 0;
    while j + NR <= n {
        panel::<FUSED, MR, NR>(c, a, b, (m, k), j, alpha, beta);
        j += NR;
    }
    if j + 2 <= n {
        panel::<FUSED, MR, 2>(c, a, b, (m, k), j, alpha, beta);
        j += 2;
    }
    while j < n {
        panel::<FUSED, MR, 1>(c, a, b, (m, k), j, alpha, beta);
        j += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Deterministic values in (−1, 1) with full mantissas, so that fused and
    /// unfused arithmetic round differently.
    fn filled(rows: usize, cols: usize, seed: u64) -> DMatrix<f64> {
        let mut state = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
        DMatrix::from_fn(rows, cols, |_, _| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        })
    }

    /// The product by the textbook triple loop, and the bound Σ|α a b| + |β c|
    /// that scales its round-off.
    fn textbook(
        alpha: f64,
        a: &DMatrix<f64>,
        b: &DMatrix<f64>,
        beta: f64,
        c0: &DMatrix<f64>,
    ) -> (DMatrix<f64>, DMatrix<f64>) {
        let (m, k, n) = (a.nrows(), a.ncols(), b.ncols());
        let mut want = DMatrix::zeros(m, n);
        let mut scale = DMatrix::zeros(m, n);
        for i in 0..m {
            for j in 0..n {
                let dot: f64 = (0..k).map(|p| a[(i, p)] * b[(p, j)]).sum();
                let abs: f64 = (0..k).map(|p| (a[(i, p)] * b[(p, j)]).abs()).sum();
                let old = if beta == 0.0 { 0.0 } else { beta * c0[(i, j)] };
                want[(i, j)] = alpha * dot + old;
                scale[(i, j)] = (alpha * abs).abs() + old.abs() + f64::MIN_POSITIVE;
            }
        }
        (want, scale)
    }

    /// On whatever CPU runs the suite: the dispatched kernel (AVX2+FMA where
    /// the CPU has them), the baseline kernel and the textbook triple loop
    /// agree to round-off, for odd and even shapes and α/β variants.
    #[test]
    fn dispatched_baseline_and_textbook_products_agree() {
        let shapes = [
            (1, 1, 1),
            (2, 3, 1),
            (7, 5, 3),
            (9, 13, 17),
            (13, 1, 6),
            (31, 38, 33),
            (38, 38, 38),
            (201, 12, 64),
            (5, 64, 2),
        ];
        let coefficients = [(1.0, 0.0), (1.5, -0.5), (-0.75, 1.0), (0.0, 2.0)];
        let detected = KernelPath::detect();
        for (s, &(m, k, n)) in shapes.iter().enumerate() {
            let a = filled(m, k, 3 * s as u64 + 1);
            let b = filled(k, n, 3 * s as u64 + 2);
            let c0 = filled(m, n, 3 * s as u64 + 3);
            for &(alpha, beta) in &coefficients {
                let (want, scale) = textbook(alpha, &a, &b, beta, &c0);
                // β = 0 ignores C's old contents, even a NaN.
                let start = if beta == 0.0 {
                    DMatrix::from_element(m, n, f64::NAN)
                } else {
                    c0.clone()
                };
                let mut dispatched = start.clone();
                gemm(&mut dispatched, alpha, &a, &b, beta);
                let mut on_detected = start.clone();
                gemm_on(detected, &mut on_detected, alpha, &a, &b, beta);
                let mut baseline = start;
                gemm_on(KernelPath::Baseline, &mut baseline, alpha, &a, &b, beta);
                assert_eq!(dispatched, on_detected, "gemm takes the detected path");
                let tolerance = 4.0 * (k as f64 + 2.0) * f64::EPSILON;
                for (name, got) in [("dispatched", &dispatched), ("baseline", &baseline)] {
                    for i in 0..m {
                        for j in 0..n {
                            let err = (got[(i, j)] - want[(i, j)]).abs() / scale[(i, j)];
                            assert!(
                                err <= tolerance,
                                "{name} ({m},{k},{n}) α={alpha} β={beta} at ({i},{j}): \
                                 relative error {err:e} > {tolerance:e} ({:?})",
                                detected
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn matches_the_textbook_triple_loop_for_odd_shapes() {
        // Every combination of sizes below, at and past the kernel's block
        // edges (1, odd, a multiple of 4, the 201 span points).
        let sizes = [1, 3, 4, 9, 13, 38, 64, 201];
        let shapes = sizes
            .iter()
            .flat_map(|&m| sizes.iter().map(move |&k| (m, k)))
            .flat_map(|(m, k)| sizes.iter().map(move |&n| (m, k, n)));
        for (m, k, n) in shapes {
            let a = DMatrix::from_fn(m, k, |i, j| ((i * 7 + j * 3) % 11) as f64 - 5.0);
            let b = DMatrix::from_fn(k, n, |i, j| ((i * 5 + j * 2) % 13) as f64 * 0.5 - 3.0);
            let c0 = DMatrix::from_fn(m, n, |i, j| (i + j) as f64);
            let mut c = c0.clone();
            gemm(&mut c, 1.5, &a, &b, -0.5);
            for i in 0..m {
                for j in 0..n {
                    let dot: f64 = (0..k).map(|p| a[(i, p)] * b[(p, j)]).sum();
                    let want = 1.5 * dot - 0.5 * c0[(i, j)];
                    assert!(
                        (c[(i, j)] - want).abs() < 1e-12,
                        "({m},{k},{n}) at ({i},{j})"
                    );
                }
            }
        }
    }
}
