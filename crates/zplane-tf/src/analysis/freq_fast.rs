//! The vectorised frequency-response kernels behind [`FreqEval`]: Horner's
//! rule on blocks of [`LANES`] points at once (independent lanes the compiler
//! keeps in SIMD registers), a rotation recurrence for `e^{jωT}` on a uniform
//! grid, and the split of long grids over two threads.
//!
//! The rotation: on `ω_k = ω_0 + k Δω`, blocks of [`ANCHOR`] points start
//! from a directly computed `e^{jω_bT}` and take the others as
//! `e^{jω_bT} · e^{jjΔωT}` from a table of the [`ANCHOR`] rotations (computed
//! directly once): one complex multiply per point instead of a sine and a
//! cosine, and, unlike the running recurrence `z_{k+1} = z_k e^{jΔωT}`, no
//! drift (each point is within a few units in the last place of `e^{jω_kT}`).

use num_complex::Complex64;

use super::freq::FreqEval;

/// Points evaluated together by the Horner kernel.
pub(crate) const LANES: usize = 8;
/// Points between two direct evaluations of `e^{jωT}` on a uniform grid (the
/// rotation table's length).
pub(crate) const ANCHOR: usize = 64;
/// Grids at least this long are split over two threads.
pub(crate) const PARALLEL_MIN: usize = 1 << 14;

/// `num(x)/den(x)` at `LANES` points `x = (xr, xi)`, written to `out`.
///
/// On the unit circle (`unit`) a real polynomial is summed by Clenshaw's
/// recurrence `b_k = a_k + 2 cos θ b_{k+1} - b_{k+2}` in Reinsch's modified
/// form (plain Clenshaw loses digits near `θ = 0` and `π`): three real
/// operations per coefficient instead of a complex multiply-add's eight.
/// Elsewhere (the imaginary axis) Horner's rule in complex arithmetic is used.
#[inline]
fn ratio_lanes(
    num: &[f64],
    den: &[f64],
    unit: bool,
    xr: &[f64; LANES],
    xi: &[f64; LANES],
    out: &mut [Complex64],
) {
    // Reinsch's form of Clenshaw's recurrence, stable near θ = 0 and π:
    // with σ = sign(cos θ) and λ = 2 cos θ - 2σ (computed without
    // cancellation as -2σ sin²θ/(1 + σ cos θ)),
    // d_k = a_k + λ b_{k+1} + σ d_{k+1}, b_k = d_k + σ b_{k+1}, and
    // p(e^{jθ}) = d_0 - (λ/2) b_1 + j sin θ b_1.
    let mut sigma = [0.0f64; LANES];
    let mut lambda = [0.0f64; LANES];
    if unit {
        for l in 0..LANES {
            sigma[l] = if xr[l] >= 0.0 { 1.0 } else { -1.0 };
            lambda[l] = -2.0 * sigma[l] * xi[l] * xi[l] / (1.0 + sigma[l] * xr[l]);
        }
    }
    let clenshaw = |c: &[f64]| {
        let mut b = [0.0f64; LANES];
        let mut d = [0.0f64; LANES];
        let Some((first, rest)) = c.split_first() else {
            return ([0.0; LANES], [0.0; LANES]); // the zero polynomial
        };
        for &a in rest.iter().rev() {
            for l in 0..LANES {
                d[l] = a + lambda[l] * b[l] + sigma[l] * d[l];
                b[l] = d[l] + sigma[l] * b[l];
            }
        }
        let mut re = [0.0f64; LANES];
        let mut im = [0.0f64; LANES];
        for l in 0..LANES {
            let d0 = first + lambda[l] * b[l] + sigma[l] * d[l];
            re[l] = d0 - 0.5 * lambda[l] * b[l];
            im[l] = xi[l] * b[l];
        }
        (re, im)
    };
    let horner = |c: &[f64]| {
        let mut re = [0.0f64; LANES];
        let mut im = [0.0f64; LANES];
        for &a in c.iter().rev() {
            for l in 0..LANES {
                let r = re[l] * xr[l] - im[l] * xi[l] + a;
                im[l] = re[l] * xi[l] + im[l] * xr[l];
                re[l] = r;
            }
        }
        (re, im)
    };
    let ((nr, ni), (dr, di)) =
        if unit { (clenshaw(num), clenshaw(den)) } else { (horner(num), horner(den)) };
    for (l, o) in out.iter_mut().enumerate() {
        // (nr + j ni)/(dr + j di), by the plain formula: the denominator is
        // away from zero wherever the response is finite.
        let d = dr[l] * dr[l] + di[l] * di[l];
        *o = Complex64::new(
            (nr[l] * dr[l] + ni[l] * di[l]) / d,
            (ni[l] * dr[l] - nr[l] * di[l]) / d,
        );
    }
}

/// The evaluation points of `f` for `ω` (rad/s) into the lane arrays.
fn fill_points(f: &FreqEval, omega: &[f64], xr: &mut [f64; LANES], xi: &mut [f64; LANES]) {
    for l in 0..LANES {
        let w = omega.get(l).copied().unwrap_or(0.0);
        let x = f.point(w);
        xr[l] = x.re;
        xi[l] = x.im;
    }
}

/// `G` at arbitrary frequencies, one thread.
fn eval_serial(f: &FreqEval, omega: &[f64], out: &mut [Complex64]) {
    let (num, den) = f.coeffs();
    let (mut xr, mut xi) = ([0.0; LANES], [0.0; LANES]);
    let mut tmp = [Complex64::new(0.0, 0.0); LANES];
    for (w, o) in omega.chunks(LANES).zip(out.chunks_mut(LANES)) {
        fill_points(f, w, &mut xr, &mut xi);
        ratio_lanes(num, den, f.period().is_some(), &xr, &xi, &mut tmp);
        o.copy_from_slice(&tmp[..o.len()]);
    }
}

/// `G` at `ω_k = ω_0 + (k0 + k) Δω`, `k = 0..out.len()`, one thread.
fn eval_uniform_serial(f: &FreqEval, w0: f64, dw: f64, k0: usize, out: &mut [Complex64]) {
    let (num, den) = f.coeffs();
    let (mut xr, mut xi) = ([0.0; LANES], [0.0; LANES]);
    let mut tmp = [Complex64::new(0.0, 0.0); LANES];
    // rot[j] = e^{j j Δω T}, each computed directly.
    let rot: Option<Vec<Complex64>> = f
        .period()
        .map(|t| (0..ANCHOR).map(|j| Complex64::from_polar(1.0, j as f64 * dw * t)).collect());
    for (b, block) in out.chunks_mut(ANCHOR).enumerate() {
        let kb = k0 + b * ANCHOR;
        // The block's first point directly, the others as that point times
        // a table rotation (z-plane), or exactly (the imaginary axis is
        // linear in ω).
        let z0 = f.point(w0 + kb as f64 * dw);
        for (c, o) in block.chunks_mut(LANES).enumerate() {
            for l in 0..LANES {
                let j = c * LANES + l;
                match &rot {
                    Some(r) => {
                        let z = z0 * r[j];
                        xr[l] = z.re;
                        xi[l] = z.im;
                    }
                    None => {
                        xr[l] = 0.0;
                        xi[l] = w0 + (kb + j) as f64 * dw;
                    }
                }
            }
            ratio_lanes(num, den, f.period().is_some(), &xr, &xi, &mut tmp);
            o.copy_from_slice(&tmp[..o.len()]);
        }
    }
}

/// Splits `out` in two near the middle (on an [`ANCHOR`] boundary) and runs
/// `work(offset, part)` on both halves on two threads when `out` is long.
fn split2(out: &mut [Complex64], work: impl Fn(usize, &mut [Complex64]) + Sync) {
    if out.len() < PARALLEL_MIN {
        work(0, out);
        return;
    }
    let mid = (out.len() / 2).div_ceil(ANCHOR) * ANCHOR;
    let (a, b) = out.split_at_mut(mid);
    std::thread::scope(|s| {
        s.spawn(|| work(mid, b));
        work(0, a);
    });
}

/// `G` at arbitrary frequencies (two threads for long grids).
pub(crate) fn eval(f: &FreqEval, omega: &[f64], out: &mut [Complex64]) {
    let n = omega.len().min(out.len());
    split2(&mut out[..n], |k0, part| eval_serial(f, &omega[k0..k0 + part.len()], part));
}

/// `G` on the uniform grid `ω_0 + k Δω` (two threads for long grids).
pub(crate) fn eval_uniform(f: &FreqEval, w0: f64, dw: f64, out: &mut [Complex64]) {
    split2(out, |k0, part| eval_uniform_serial(f, w0, dw, k0, part));
}
