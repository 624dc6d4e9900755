//! Evaluation at complex points and over many points.

use num_complex::Complex64;

use crate::coeff::ToComplex;
use crate::poly::Poly;

impl<C: ToComplex> Poly<C> {
    /// Evaluates at a complex point by Horner's rule (coefficients converted to
    /// `Complex64` first; lossy for exact kinds).
    ///
    /// # Examples
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_poly::Poly;
    /// let p = Poly::from_descending([1.0, -0.4, 0.2]);
    /// let v = p.eval_complex(Complex64::new(0.2, 0.4));
    /// assert!(v.norm() < 1e-15);
    /// ```
    #[must_use]
    pub fn eval_complex(&self, x: Complex64) -> Complex64 {
        let mut acc = Complex64::new(0.0, 0.0);
        for a in self.c.iter().rev() {
            acc = acc * x + a.to_complex();
        }
        acc
    }

    /// The coefficients as `Complex64`, lowest power first.
    ///
    /// ```
    /// use zplane_poly::{Complex64, Poly, Q};
    /// let p: Poly<Q> = "z^2 - 0.25".parse().unwrap();
    /// let c = p.to_complex_coeffs();
    /// assert_eq!(c, [Complex64::new(-0.25, 0.0), Complex64::new(0.0, 0.0), Complex64::new(1.0, 0.0)]);
    /// ```
    #[must_use]
    pub fn to_complex_coeffs(&self) -> Vec<Complex64> {
        self.c.iter().map(ToComplex::to_complex).collect()
    }

    /// The polynomial with coefficients converted to `Complex64`.
    ///
    /// ```
    /// use zplane_poly::{Complex64, Poly, Q, Var};
    /// let p: Poly<Q> = "s + 2".parse().unwrap();
    /// let c = p.to_complex_poly();
    /// assert_eq!(c.var(), Var::S);
    /// assert_eq!(c.coeff(0), Complex64::new(2.0, 0.0));
    /// ```
    #[must_use]
    pub fn to_complex_poly(&self) -> Poly<Complex64> {
        Poly::from_ascending(self.to_complex_coeffs()).with_var(self.var)
    }

    /// The polynomial with coefficients converted to `f64` (real parts).
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// // 1/3 rounds to the nearest double.
    /// let p: Poly<Q> = "z - 1/3".parse().unwrap();
    /// assert_eq!(p.to_f64().coeffs(), [-1.0 / 3.0, 1.0]);
    /// ```
    #[must_use]
    pub fn to_f64(&self) -> Poly<f64> {
        Poly::from_ascending(self.c.iter().map(|a| a.to_complex().re).collect::<Vec<_>>())
            .with_var(self.var)
    }
}

impl Poly<f64> {
    /// `p(x)` at a complex point by Horner's rule, with a running bound on
    /// its rounding error: `|computed - p(x)| <= bound` to first order in
    /// `u = ε/2` (Higham, *Accuracy and Stability of Numerical Algorithms*,
    /// 2nd ed., Algorithm 5.1, carried to complex `x`: each step a complex
    /// product, error at most `√2 γ₂ |y x|`, and a sum, at most `u |y|`;
    /// the bound is `4 u Σ_k (|x| |y_{k+1}| + |y_k|) |x|^k` over the
    /// computed `y_k`, with `|·|` taken as `|re| + |im|`: less than twice
    /// `3 u Σ_k (|x| |y_{k+1}| + |y_k|) |x|^k` with moduli, which already
    /// covers both roundings of a step). The crate's one error-bounded
    /// Horner: the root finder's iteration and its stopping test run the
    /// same recurrence.
    ///
    /// # Examples
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_poly::Poly;
    /// // (z - 0.5)^2 at its root: the computed value is within the bound of 0.
    /// let p = Poly::from_descending([1.0, -1.0, 0.25]);
    /// let (v, e) = p.eval_with_bound(Complex64::new(0.5, 0.0));
    /// assert!(v.norm() <= e && e < 1e-15);
    /// ```
    #[must_use]
    pub fn eval_with_bound(&self, x: Complex64) -> (Complex64, f64) {
        if self.c.is_empty() {
            return (Complex64::new(0.0, 0.0), 0.0);
        }
        let [(v, _, bound)] = crate::roots::horner_n([self.c.as_slice()], [x]);
        (v, bound)
    }
}

#[cfg(test)]
mod tests {
    use num_complex::Complex64;
    use num_rational::BigRational;
    use num_traits::ToPrimitive;

    use crate::Poly;

    #[test]
    fn horner_bound_covers_the_error() {
        // (z - 0.9)^5 near its root, where the computed value is mostly
        // rounding: the bound covers the distance to the exact value of the
        // polynomial (binary coefficients, at the binary 0.9), computed in
        // rational arithmetic.
        let c = [-0.59049, 3.2805, -7.29, 8.1, -4.5, 1.0];
        let p = Poly::from_ascending(c);
        for x in [0.9, 0.9 + 1e-9, 0.85] {
            let (v, e) = p.eval_with_bound(Complex64::new(x, 0.0));
            let xq = BigRational::from_float(x).unwrap();
            let exact = c.iter().rev().fold(BigRational::from_float(0.0).unwrap(), |acc, &a| {
                acc * &xq + BigRational::from_float(a).unwrap()
            });
            let err = (v.re - exact.to_f64().unwrap()).abs();
            assert!(err <= e && e < 1e-13, "x = {x}: error {err}, bound {e}");
        }
    }
}
