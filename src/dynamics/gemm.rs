//! Dense matrix product C ← α A B + β C for the small matrices of the
//! reference scheme, without allocating (nalgebra's product hands large ones
//! to matrixmultiply, which allocates packing buffers on every call).
//!
//! Column-major storage; an 8×4 register block of C is accumulated over k so
//! the inner loop vectorises (AVX2 with the x86-64-v3 build, FMA when the
//! target has it).

use nalgebra::DMatrix;

const MR: usize = 8;
const NR: usize = 4;

#[inline(always)]
fn fma(a: f64, b: f64, c: f64) -> f64 {
    #[cfg(target_feature = "fma")]
    {
        a.mul_add(b, c)
    }
    #[cfg(not(target_feature = "fma"))]
    {
        a * b + c
    }
}

/// The R×C block Σ_p A[0..R, p] B[p, 0..C] (A with column stride `lda`, B's
/// columns of length k with stride `k`): C accumulators of R lanes.
#[inline(always)]
fn block<const R: usize, const C: usize>(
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
                acc[c][r] = fma(col[r], bv, acc[c][r]);
            }
        }
    }
    acc
}

/// Write α·acc + β·C into the block of C at (i, j) (column stride `ldc`).
#[inline(always)]
fn store<const R: usize, const C: usize>(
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
                fma(alpha, *v, beta * *o)
            };
        }
    }
}

/// One panel of C's columns j..j+C: row blocks of 8, then 4, 2 and 1.
#[inline(always)]
fn panel<const C: usize>(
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
        let acc = block::<MR, C>(&a[i..], m, bj, k);
        store(c, m, i, j, &acc, alpha, beta);
        i += MR;
    }
    if i + 4 <= m {
        let acc = block::<4, C>(&a[i..], m, bj, k);
        store(c, m, i, j, &acc, alpha, beta);
        i += 4;
    }
    if i + 2 <= m {
        let acc = block::<2, C>(&a[i..], m, bj, k);
        store(c, m, i, j, &acc, alpha, beta);
        i += 2;
    }
    while i < m {
        let acc = block::<1, C>(&a[i..], m, bj, k);
        store(c, m, i, j, &acc, alpha, beta);
        i += 1;
    }
}

/// C ← α A B + β C (β = 0 ignores C's old contents).
pub fn gemm(c: &mut DMatrix<f64>, alpha: f64, a: &DMatrix<f64>, b: &DMatrix<f64>, beta: f64) {
    let (m, k) = a.shape();
    let n = b.ncols();
    assert_eq!(b.nrows(), k, "gemm: inner dimensions differ");
    assert_eq!(c.shape(), (m, n), "gemm: output shape differs");
    let (a, b) = (a.as_slice(), b.as_slice());
    let c = c.as_mut_slice();
    let mut j = 0;
    while j + NR <= n {
        panel::<NR>(c, a, b, (m, k), j, alpha, beta);
        j += NR;
    }
    if j + 2 <= n {
        panel::<2>(c, a, b, (m, k), j, alpha, beta);
        j += 2;
    }
    while j < n {
        panel::<1>(c, a, b, (m, k), j, alpha, beta);
        j += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_the_textbook_triple_loop_for_odd_shapes() {
        for (m, k, n) in [
            (1, 1, 1),
            (7, 5, 3),
            (38, 38, 38),
            (9, 13, 17),
            (201, 12, 64),
        ] {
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
