//! The zoh numerator of a factored G(s) with every coefficient to relative
//! accuracy, from a chain realization and accurate divided differences of
//! the exponential.
//!
//! # Why
//! The partial-fraction sum of the residues cancels to about
//! `ε / ∏|p_i T|` when the sample period is short against the time
//! constants, and a numerator read from the matrix exponential on a circle
//! is accurate only to `ε` times its largest coefficient. The sampling zeros
//! of a system of high relative degree span many orders of magnitude (at
//! order 30 and `T = 0.01` they run from `-1e9` to `-1e-9`), and their
//! coefficients span tens of orders (`1e-69` to `1e-37`): both routes lose
//! the small coefficients and with them the extreme zeros.
//!
//! # How
//! In time units of `T` (`a_i = p_i T`) the chain `ξ_1' = a_1 ξ_1 + u`,
//! `ξ_i' = a_i ξ_i + ξ_{i-1}` realizes `1/∏(s' - a_i)`, and the state
//! `ξ_{n-k}` is `∏_{j > n-k}(s' - a_j)` times `ξ_n`, so the output
//! `y = Σ c_k ξ_{n-k} + D u` realizes any numerator through its Newton
//! coefficients `c_k` at the nodes `a_n, a_{n-1}, …` (Opitz: the exponential
//! of the bidiagonal matrix holds the divided differences
//! `exp[a_j, …, a_i]`). With the hold's pole at 0 as node `a_0`, one
//! bidiagonal exponential gives both `Φ` and `Γ`.
//!
//! The divided differences are summed from the series of complete symmetric
//! functions at nodes scaled to modulus at most 1, then squared back: every
//! term is of the size of the result, so each entry has relative accuracy.
//! For real nodes every entry is positive and so are all the sums below.
//!
//! With the monic denominator `d(z) = ∏(z - e^{a_i})` the numerator is
//! `a_m = Σ_{i > m} d_i h_{i-m}` from the Markov parameters
//! `h_k = C Φ^{k-1} Γ` (the expansion at `z = ∞`), and equally
//! `a_m = Σ_{i ≤ m} d_i g_{m-i}` from the expansion at `z = 0`,
//! `g_k = -C Φ^{-k-1} Γ`, which is the chain sampled with period `-T`. The
//! first sum cancels for the low coefficients, the second for the high ones;
//! each coefficient is taken from the side whose terms are smaller against
//! their sum, walking in from both ends (one matrix-vector product per
//! coefficient).
//!
//! # Where
//! Zoh without a fractional delay, in `c2d_zpk`, `c2d_zpk_parts` and
//! `c2d_parts`; the numerator is not rescaled to the low-frequency gain
//! afterwards (its value at `z = 1` is a sum that cancels when zeros lie near
//! 1, while the coefficients themselves are accurate). Foh, impulse and the
//! modified transform keep the residue and matrix-exponential routes; so do
//! systems whose divided differences overflow or underflow (`|p T|` in the
//! hundreds, orders near 170), for which this returns `None`.

use num_complex::Complex64;
use zplane_poly::Poly;

use super::C2dMethod;
use super::methods::{self, FactoredS};

/// Nodes are scaled by powers of two to modulus at most this before the
/// series is summed.
const SERIES_RADIUS: f64 = 1.0;

/// Lower-triangular complex matrix of order `n`, columns packed (column `j`
/// holds rows `j..n`), real and imaginary parts apart so that the column
/// updates vectorize.
struct Lower {
    n: usize,
    re: Vec<f64>,
    im: Vec<f64>,
}

impl Lower {
    fn zeros(n: usize) -> Self {
        let len = n * (n + 1) / 2;
        Lower { n, re: vec![0.0; len], im: vec![0.0; len] }
    }

    fn start(&self, j: usize) -> usize {
        j * self.n - j * (j.saturating_sub(1)) / 2
    }

    fn at(&self, i: usize, j: usize) -> Complex64 {
        let k = self.start(j) + i - j;
        Complex64::new(self.re[k], self.im[k])
    }

    fn set(&mut self, i: usize, j: usize, x: Complex64) {
        let k = self.start(j) + i - j;
        self.re[k] = x.re;
        self.im[k] = x.im;
    }

    /// `out[j..] += E[j.., j] x`.
    fn axpy_column(&self, j: usize, x: Complex64, out_re: &mut [f64], out_im: &mut [f64]) {
        let (a, b) = (self.start(j), self.start(j) + self.n - j);
        let (cr, ci) = (&self.re[a..b], &self.im[a..b]);
        let (or, oi) = (&mut out_re[j..], &mut out_im[j..]);
        for (((o_r, o_i), &r), &im) in or.iter_mut().zip(oi.iter_mut()).zip(cr).zip(ci) {
            *o_r += r * x.re - im * x.im;
            *o_i += r * x.im + im * x.re;
        }
    }

    /// `out[j+1..] += E[j+1.., j] x + E[j+1.., j+1] y` (rows below `j + 1`;
    /// the caller adds row `j`'s single term): two columns per pass over
    /// `out`, half the loads and stores of two [`Lower::axpy_column`]s.
    fn axpy_column2(
        &self,
        j: usize,
        x: Complex64,
        y: Complex64,
        out_re: &mut [f64],
        out_im: &mut [f64],
    ) {
        let len = self.n - j - 1;
        let a = self.start(j) + 1;
        let b = self.start(j + 1);
        axpy2(
            (&self.re[a..a + len], &self.im[a..a + len]),
            (&self.re[b..b + len], &self.im[b..b + len]),
            x,
            y,
            (&mut out_re[j + 1..], &mut out_im[j + 1..]),
        );
    }

    fn square(&self) -> Lower {
        let mut out = Lower::zeros(self.n);
        // Column j of E^2 is E times column j of E.
        let (mut cr, mut ci) = (vec![0.0; self.n], vec![0.0; self.n]);
        for j in 0..self.n {
            cr.fill(0.0);
            ci.fill(0.0);
            for k in j..self.n {
                self.axpy_column(k, self.at(k, j), &mut cr, &mut ci);
            }
            let a = out.start(j);
            out.re[a..a + self.n - j].copy_from_slice(&cr[j..]);
            out.im[a..a + self.n - j].copy_from_slice(&ci[j..]);
        }
        out
    }
}

/// The exponentials of the lower bidiagonal matrices with unit subdiagonal
/// and diagonal `x`, and with diagonal `-x`: entry `(i, j)` is the divided
/// difference `exp[x_j, …, x_i]` (respectively at `-x`). Both come from one
/// table of complete symmetric functions, `h_r(-x) = (-1)^r h_r(x)`.
/// `None` when an entry overflows or underflows to zero.
fn exp_bidiagonal_pair(x: &[Complex64]) -> Option<(Lower, Lower)> {
    let n = x.len();
    let rho = x.iter().map(|c| c.norm()).fold(0.0, f64::max);
    if !rho.is_finite() {
        return None;
    }
    // exp(B) = exp(B / 2^s)^(2^s); B / 2^s has nodes x / 2^s and subdiagonal
    // 2^-s, so its exponential is 2^{-s(i-j)} exp[x_j/2^s, …, x_i/2^s].
    let (mut s, mut scale) = (0u32, 1.0f64);
    while rho * scale > SERIES_RADIUS {
        s += 1;
        scale *= 0.5;
    }
    // Scratch in one allocation: the scaled nodes (real, imaginary), the
    // subdiagonal powers and the even and odd sums (see below).
    let mut work = vec![0.0f64; 7 * n];
    let (y, rest) = work.split_at_mut(2 * n);
    let (yr, yi) = y.split_at_mut(n);
    for ((r, i), c) in yr.iter_mut().zip(yi.iter_mut()).zip(x) {
        (*r, *i) = (c.re * scale, c.im * scale);
    }
    let (sub, rest) = rest.split_at_mut(n);
    let (acc_r, rest) = rest.split_at_mut(n);
    let (acc_i, rest) = rest.split_at_mut(n);
    let (alt_r, alt_i) = rest.split_at_mut(n);
    let r = rho * scale;
    // The term h_r / (k + r)! is at most ρ^r / r! times the leading 1 / k!
    // (ρ the largest scaled modulus): stop where that is below ε / 4.
    let mut terms = 1usize;
    let mut bound = 1.0;
    while bound > f64::EPSILON / 4.0 && terms < 40 {
        bound *= r / terms as f64;
        terms += 1;
    }
    // 1 / m! for m up to n + terms, in reverse: rev_fact[len - 1 - m] = 1/m!.
    let mut rev_fact = vec![1.0f64; n + terms + 1];
    let top = rev_fact.len() - 1;
    for m in 1..=top {
        rev_fact[top - m] = rev_fact[top - m + 1] / m as f64;
    }
    // hr[r * n + j], hi[r * n + j]: h_r(y_j, …, y_i) for the current row i
    // (h_r(y_j, …, y_i) = h_r(y_j, …, y_{i-1}) + y_i h_{r-1}(y_j, …, y_i)).
    let mut h = vec![0.0f64; 2 * terms * n];
    let (hr, hi) = h.split_at_mut(terms * n);
    let (mut fwd, mut bwd) = (Lower::zeros(n), Lower::zeros(n));
    sub[0] = 1.0;
    for k in 1..n {
        sub[k] = sub[k - 1] * scale;
    }
    for i in 0..n {
        let (ur, ui) = (yr[i], yi[i]);
        hr[i] = 1.0;
        hi[i] = 0.0;
        for q in 1..terms {
            let (re_lo, re_hi) = hr.split_at_mut(q * n);
            let (im_lo, im_hi) = hi.split_at_mut(q * n);
            let (pr, cr) = (&re_lo[(q - 1) * n..], &mut re_hi[..n]);
            let (pi, ci) = (&im_lo[(q - 1) * n..], &mut im_hi[..n]);
            fma_row(&mut cr[..i], &mut ci[..i], &pr[..i], &pi[..i], ur, ui);
            // The new column j = i: h_q(y_i) = y_i^q.
            cr[i] = ur * pr[i] - ui * pi[i];
            ci[i] = ur * pi[i] + ui * pr[i];
        }
        // E(i, j) = 2^{-s(i-j)} Σ_q h_q / (i - j + q)!, and with (-1)^q for -x.
        acc_r[..=i].fill(0.0);
        acc_i[..=i].fill(0.0);
        alt_r[..=i].fill(0.0);
        alt_i[..=i].fill(0.0);
        for q in 0..terms {
            // Even and odd q apart: the sums at x and at -x are their sum
            // and difference.
            let (acc_r, acc_i) = if q % 2 == 0 {
                (&mut acc_r[..], &mut acc_i[..])
            } else {
                (&mut alt_r[..], &mut alt_i[..])
            };
            let (row_r, row_i) = (&hr[q * n..q * n + i + 1], &hi[q * n..q * n + i + 1]);
            // inv_fact[i - j + q] for j = 0..=i, forwards in the reversed table.
            let start = rev_fact.len() - 1 - i - q;
            add_scaled(
                &mut acc_r[..=i],
                &mut acc_i[..=i],
                row_r,
                row_i,
                &rev_fact[start..=start + i],
            );
        }
        for j in 0..=i {
            let w = sub[i - j];
            let (even, odd) =
                (Complex64::new(acc_r[j], acc_i[j]), Complex64::new(alt_r[j], alt_i[j]));
            fwd.set(i, j, (even + odd) * w);
            // exp(-B) with subdiagonal -1 is diag((-1)^i) exp[-x] diag((-1)^i):
            // store the divided differences at -x themselves.
            bwd.set(i, j, (even - odd) * w);
        }
    }
    for _ in 0..s {
        fwd = fwd.square();
        bwd = bwd.square();
    }
    if s > 0 {
        // Each squaring doubles the relative error; the diagonal is known.
        for (i, xi) in x.iter().enumerate() {
            fwd.set(i, i, xi.exp());
            bwd.set(i, i, (-xi).exp());
        }
    }
    let ok = |e: &Lower| {
        e.re.iter()
            .zip(&e.im)
            .all(|(r, i)| r.is_finite() && i.is_finite() && (*r != 0.0 || *i != 0.0))
    };
    (ok(&fwd) && ok(&bwd)).then_some((fwd, bwd))
}

/// `c += u p` over complex rows kept as real and imaginary parts (a function
/// of its own so that the slices are known not to overlap and the loop
/// vectorizes).
#[inline(never)]
fn fma_row(cr: &mut [f64], ci: &mut [f64], pr: &[f64], pi: &[f64], ur: f64, ui: f64) {
    for (((c_r, c_i), &p_r), &p_i) in cr.iter_mut().zip(ci.iter_mut()).zip(pr).zip(pi) {
        *c_r += ur * p_r - ui * p_i;
        *c_i += ur * p_i + ui * p_r;
    }
}

/// `acc += row w` elementwise over complex rows kept as parts (see
/// [`fma_row`]).
#[inline(never)]
fn add_scaled(acc_r: &mut [f64], acc_i: &mut [f64], row_r: &[f64], row_i: &[f64], w: &[f64]) {
    for ((((a_r, a_i), &r), &im), &w) in
        acc_r.iter_mut().zip(acc_i.iter_mut()).zip(row_r).zip(row_i).zip(w)
    {
        *a_r += r * w;
        *a_i += im * w;
    }
}

/// `o += c x + d y` over complex columns kept as parts (see [`fma_row`]).
#[inline(never)]
fn axpy2(
    c: (&[f64], &[f64]),
    d: (&[f64], &[f64]),
    x: Complex64,
    y: Complex64,
    o: (&mut [f64], &mut [f64]),
) {
    let cols = c.0.iter().zip(c.1).zip(d.0.iter().zip(d.1));
    for ((o_r, o_i), ((&cr, &ci), (&dr, &di))) in o.0.iter_mut().zip(o.1.iter_mut()).zip(cols) {
        *o_r += (cr * x.re - ci * x.im) + (dr * y.re - di * y.im);
        *o_i += (cr * x.im + ci * x.re) + (dr * y.im + di * y.re);
    }
}

/// `out = E[1.., 1..] v` for the state block of an augmented exponential:
/// vectors of length `n + 1` whose entry 0 (the input) stays 0.
fn state_mul(e: &Lower, v: &(Vec<f64>, Vec<f64>), out: &mut (Vec<f64>, Vec<f64>)) {
    out.0.fill(0.0);
    out.1.fill(0.0);
    let n = v.0.len();
    let x = |j: usize| Complex64::new(v.0[j], v.1[j]);
    let mut j = 1;
    while j + 1 < n {
        // Row j gets column j's diagonal term; rows below get both columns.
        let (xj, xk) = (x(j), x(j + 1));
        let djj = e.at(j, j) * xj;
        out.0[j] += djj.re;
        out.1[j] += djj.im;
        e.axpy_column2(j, xj, xk, &mut out.0, &mut out.1);
        j += 2;
    }
    if j < n {
        e.axpy_column(j, x(j), &mut out.0, &mut out.1);
    }
}

/// Newton coefficients of `N(s')` (ascending coefficients `r`) at the nodes
/// `a_n, a_{n-1}, …, a_1`: `N = Σ_k c_k ∏_{j > n-k} (s' - a_j) + D ∏ (s' - a_j)`.
/// Returns the output row `C[i] = c_{n-i}` (states `1..=n` at `0..n`) and `D`.
fn newton_output(mut r: Vec<Complex64>, a: &[Complex64]) -> (Vec<Complex64>, Complex64) {
    let n = a.len();
    let mut c = vec![Complex64::new(0.0, 0.0); n];
    for step in 0..n {
        if r.is_empty() {
            break;
        }
        // Synthetic division by (s' - node): r = q (s' - node) + rem.
        // In place: r[i] becomes the quotient's coefficient i - 1, r[0] the
        // remainder.
        let node = a[n - 1 - step];
        let mut acc = Complex64::new(0.0, 0.0);
        for x in r.iter_mut().rev() {
            acc = acc * node + *x;
            *x = acc;
        }
        c[n - 1 - step] = r.remove(0);
    }
    let d = r.first().copied().unwrap_or(Complex64::new(0.0, 0.0));
    (c, d)
}

/// Discrete poles with multiplicities.
pub(crate) type MappedPoles = Vec<(Complex64, usize)>;

/// The chain route where it applies — zoh without a fractional delay — as
/// the numerator with the poles it is over (mapped by
/// [`methods::mapped_poles`]); `None` where it does not apply or
/// [`zoh_numerator`] declines, so that the caller takes its other route.
pub(crate) fn zoh_route(
    f: &FactoredS,
    num_s: Option<&Poly<f64>>,
    t: f64,
    method: C2dMethod,
    mu: Option<f64>,
) -> Option<(Poly<f64>, MappedPoles)> {
    if method != C2dMethod::Zoh || mu.is_some() || f.k == 0.0 {
        return None;
    }
    let poles = methods::mapped_poles(f, t);
    zoh_numerator(f, num_s, t, &poles).map(|num| (num, poles))
}

/// The zoh numerator of `G = k ∏(s - z)/∏(s - p)` (or of `num_s / ∏(s - p)`
/// where the numerator is given as coefficients) over the monic
/// `∏ (z - q)^m`, `q` the images of the poles in the order of `f.poles`, each
/// coefficient to relative accuracy (see the module docs); `None` where the
/// divided differences overflow or underflow (extreme `|p T|` or orders), so
/// that the caller takes another route.
pub(crate) fn zoh_numerator(
    f: &FactoredS,
    num_s: Option<&Poly<f64>>,
    t: f64,
    poles: &[(Complex64, usize)],
) -> Option<Poly<f64>> {
    let a: Vec<Complex64> =
        f.poles.iter().flat_map(|&(p, m)| std::iter::repeat_n(p * t, m)).collect();
    let n = a.len();
    if n == 0 {
        return None;
    }
    // The numerator in s' = sT over ∏(s' - a): k T^{n-m} ∏(s' - z') from the
    // factors, or Σ b_i T^{n-i} s'^i from the coefficients of the monic
    // denominator's numerator (a repeated zero stays exact in them, while its
    // computed roots split by ε^{1/m}).
    let r: Vec<Complex64> = match num_s {
        Some(b) => b
            .coeffs()
            .iter()
            .enumerate()
            .map(|(i, &bi)| Complex64::new(bi * t.powi(n as i32 - i as i32), 0.0))
            .collect(),
        None => {
            let zeros: Vec<Complex64> =
                f.zeros.iter().flat_map(|&(z, m)| std::iter::repeat_n(z * t, m)).collect();
            let k = f.k * t.powi(n as i32 - zeros.len() as i32);
            Poly::from_roots(&zeros).scale(&Complex64::new(k, 0.0)).coeffs().to_vec()
        }
    };
    if r.iter().any(|x| !x.re.is_finite()) || r.iter().all(|x| x.re == 0.0) {
        return None;
    }
    let (c, dfeed) = newton_output(r, &a);
    let mut nodes = Vec::with_capacity(n + 1);
    nodes.push(Complex64::new(0.0, 0.0));
    nodes.extend(a.iter().copied());
    let (fwd, bwd) = exp_bidiagonal_pair(&nodes)?;
    // The period -T chain is the +T one under the similarity diag((-1)^i).
    let c_bwd: Vec<Complex64> =
        c.iter().enumerate().map(|(i, x)| if i % 2 == 0 { -x } else { *x }).collect();
    let dot = |row: &[Complex64], v: &(Vec<f64>, Vec<f64>)| -> Complex64 {
        let states = v.0[1..].iter().zip(&v.1[1..]);
        row.iter().zip(states).map(|(a, (&r, &i))| a * Complex64::new(r, i)).sum()
    };
    // Monic denominator, ascending, from the same images as the poles.
    let den = methods::poly_from_roots(poles);
    let den = den.coeffs();
    if den.len() != n + 1 {
        return None;
    }
    // Markov parameters on demand: h[k-1] = C Φ^{k-1} Γ, g[k] = C' Ψ^k Γ'.
    // State vectors with the input's slot 0 kept at 0.
    let column = |e: &Lower| -> (Vec<f64>, Vec<f64>) {
        let (mut r, mut i) = (e.re[..=n].to_vec(), e.im[..=n].to_vec());
        r[0] = 0.0;
        i[0] = 0.0;
        (r, i)
    };
    let (mut vf, mut vb) = (column(&fwd), column(&bwd));
    let mut scratch = (vec![0.0; n + 1], vec![0.0; n + 1]);
    let mut h: Vec<Complex64> = Vec::with_capacity(n);
    let mut g: Vec<Complex64> = Vec::with_capacity(n);
    let mut coef = vec![0.0f64; n + 1];
    let (mut lo, mut hi) = (0usize, n as isize - 1);
    while lo as isize <= hi {
        let m_hi = hi as usize;
        // Top side for a_hi needs h_1 … h_{n - hi}.
        while h.len() < n - m_hi {
            h.push(dot(&c, &vf));
            state_mul(&fwd, &vf, &mut scratch);
            std::mem::swap(&mut vf, &mut scratch);
        }
        while g.len() < lo + 1 {
            g.push(dot(&c_bwd, &vb));
            state_mul(&bwd, &vb, &mut scratch);
            std::mem::swap(&mut vb, &mut scratch);
        }
        let (top, top_abs) =
            sum_terms((m_hi + 1..=n).map(|i| den[i] * h[i - m_hi - 1]), dfeed * den[m_hi]);
        let (bot, bot_abs) = sum_terms((0..=lo).map(|i| den[i] * g[lo - i]), dfeed * den[lo]);
        let cond_top = top_abs / l1(top);
        let cond_bot = bot_abs / l1(bot);
        if cond_top <= cond_bot || !cond_bot.is_finite() {
            coef[m_hi] = top.re;
            hi -= 1;
        } else {
            coef[lo] = bot.re;
            lo += 1;
        }
    }
    coef[n] = dfeed.re;
    if coef.iter().any(|c| !c.is_finite()) {
        return None;
    }
    Some(Poly::from_ascending(coef))
}

/// `a(z) / (z - 1)^m` for a numerator with an exact factor `(z - 1)^m`
/// (a zero of G(s) at 0), remainders dropped. Each quotient coefficient is
/// the partial sum of the coefficients above it (division from the top) or,
/// equally, minus the partial sum of those below (from the bottom); the
/// side whose terms are smaller is taken, as in [`zoh_numerator`].
pub(crate) fn deflate_at_one(a: &Poly<f64>, m: usize) -> Poly<f64> {
    let mut c = a.coeffs().to_vec();
    for _ in 0..m {
        let n = c.len();
        if n < 2 {
            return Poly::zero();
        }
        // q_{k-1} = Σ_{j ≥ k} a_j = -Σ_{j < k} a_j.
        let (mut top, mut top_abs) = (vec![0.0; n - 1], vec![0.0; n - 1]);
        let (mut s, mut s_abs) = (0.0, 0.0);
        for k in (1..n).rev() {
            s += c[k];
            s_abs += c[k].abs();
            top[k - 1] = s;
            top_abs[k - 1] = s_abs;
        }
        let (mut s, mut s_abs) = (0.0, 0.0);
        let mut q = vec![0.0; n - 1];
        for k in 1..n {
            s -= c[k - 1];
            s_abs += c[k - 1].abs();
            q[k - 1] = if s_abs < top_abs[k - 1] { s } else { top[k - 1] };
        }
        c = q;
    }
    Poly::from_ascending(c)
}

/// `|re| + |im|`: within a factor `√2` of the modulus, which is all the
/// side test needs, without a `hypot` per term.
fn l1(x: Complex64) -> f64 {
    x.re.abs() + x.im.abs()
}

/// `(Σ terms + extra, Σ l1(terms) + l1(extra))`.
fn sum_terms(terms: impl Iterator<Item = Complex64>, extra: Complex64) -> (Complex64, f64) {
    let (mut s, mut a) = (extra, l1(extra));
    for x in terms {
        s += x;
        a += l1(x);
    }
    (s, a)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(x: f64) -> Complex64 {
        Complex64::new(x, 0.0)
    }

    #[test]
    fn divided_differences_of_exp() {
        // exp[x0, x1] = (e^{x1} - e^{x0})/(x1 - x0); exp[x, x] = e^x;
        // exp[0, 0, 0] = 1/2; nodes of modulus up to 8 need squaring.
        for (x0, x1, confluent) in [(0.3, -0.7, false), (-5.0, 3.0, false), (2.0, 2.0, true)] {
            let (e, m) = exp_bidiagonal_pair(&[c(x0), c(x1)]).unwrap();
            let back =
                if confluent { f64::exp(-x0) } else { ((-x1).exp() - (-x0).exp()) / (x0 - x1) };
            // Squaring (modulus above 1) costs a factor 2 per step.
            let tol = if x0.abs().max(x1.abs()) > 1.0 { 1e-14 } else { 1e-15 };
            assert!((m.at(1, 0).re - back).abs() <= tol * back.abs(), "{x0} {x1}");
            let want = if confluent { f64::exp(x0) } else { (x1.exp() - x0.exp()) / (x1 - x0) };
            assert!((e.at(1, 0).re - want).abs() <= tol * want.abs(), "{x0} {x1}");
            assert!((e.at(1, 1).re - x1.exp()).abs() <= 1e-15 * x1.exp());
        }
        let (e, _) = exp_bidiagonal_pair(&[c(0.0), c(0.0), c(0.0)]).unwrap();
        assert!((e.at(2, 0).re - 0.5).abs() <= 1e-16);
        // Complex: exp[i, -i] = sin(1).
        let (e, _) =
            exp_bidiagonal_pair(&[Complex64::new(0.0, 1.0), Complex64::new(0.0, -1.0)]).unwrap();
        assert!((e.at(1, 0) - c(1f64.sin())).norm() <= 1e-15);
    }

    #[test]
    fn newton_form_reproduces_the_numerator() {
        let a = [c(-1.0), Complex64::new(-0.5, 2.0), Complex64::new(-0.5, -2.0)];
        let zeros = [c(0.25), c(-3.0)];
        let r = Poly::from_roots(&zeros).scale(&c(2.0)).coeffs().to_vec();
        let (cc, d) = newton_output(r, &a);
        assert_eq!(d, c(0.0));
        // N(s) = Σ_k c_k ∏_{j > n-k}(s - a_j) at a test point.
        let s = Complex64::new(0.7, 0.3);
        let n = a.len();
        let mut sum = Complex64::new(0.0, 0.0);
        for (i, ci) in cc.iter().enumerate() {
            let prod: Complex64 = a[i + 1..].iter().map(|aj| s - aj).product();
            sum += ci * prod;
        }
        let want = zeros.iter().fold(c(2.0), |acc, z| acc * (s - z));
        assert!((sum - want).norm() <= 1e-14 * want.norm(), "{sum} {want} {n}");
    }
}
