//! Roots as eigenvalues of the balanced companion matrix
//! (Parlett–Reinsch balancing, then faer's dense eigenvalues).

use super::C64;
use crate::error::PolyError;

/// Parlett–Reinsch balancing (radix 2, no permutation) of a dense matrix
/// stored row-major, in place: `D^-1 A D` with `D` diagonal powers of two,
/// which leaves the eigenvalues exactly unchanged.
pub(super) fn balance<T: Copy + std::ops::MulAssign<f64>>(
    m: &mut [T],
    n: usize,
    abs: impl Fn(T) -> f64,
) {
    let radix = 2.0;
    let mut done = false;
    let mut sweeps = 0;
    while !done && sweeps < 100 {
        done = true;
        sweeps += 1;
        for i in 0..n {
            let (mut c, mut r) = (0.0, 0.0);
            for j in 0..n {
                if j != i {
                    c += abs(m[j * n + i]);
                    r += abs(m[i * n + j]);
                }
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            let mut g = r / radix;
            while c < g {
                f *= radix;
                c *= radix * radix;
            }
            g = r * radix;
            while c > g {
                f /= radix;
                c /= radix * radix;
            }
            if (c + r) / f < 0.95 * s {
                done = false;
                let gi = 1.0 / f;
                for j in 0..n {
                    m[i * n + j] *= gi;
                    m[j * n + i] *= f;
                }
            }
        }
    }
}

/// Eigenvalues of the balanced companion matrix of `Σ a_k x^k`.
pub(super) fn companion_roots(a: &[C64], real: bool) -> Result<Vec<C64>, PolyError> {
    let n = a.len() - 1;
    let lead = a[n];
    let fail = |_| PolyError::NoConvergence { what: "companion eigenvalues" };
    if real {
        let mut m = vec![0.0f64; n * n];
        for j in 0..n {
            m[j] = -(a[n - 1 - j] / lead).re;
        }
        for i in 1..n {
            m[i * n + i - 1] = 1.0;
        }
        balance(&mut m, n, f64::abs);
        let mat = faer::Mat::<f64>::from_fn(n, n, |i, j| m[i * n + j]);
        let ev = mat.eigenvalues().map_err(fail)?;
        Ok(ev.into_iter().map(|c| C64::new(c.re, c.im)).collect())
    } else {
        let mut m = vec![C64::new(0.0, 0.0); n * n];
        for j in 0..n {
            m[j] = -(a[n - 1 - j] / lead);
        }
        for i in 1..n {
            m[i * n + i - 1] = C64::new(1.0, 0.0);
        }
        balance(&mut m, n, |c: C64| c.norm());
        let mat = faer::Mat::<faer::c64>::from_fn(n, n, |i, j| {
            let c = m[i * n + j];
            faer::c64::new(c.re, c.im)
        });
        let ev = mat.eigenvalues().map_err(fail)?;
        Ok(ev.into_iter().map(|c| C64::new(c.re, c.im)).collect())
    }
}
