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
    #[must_use]
    pub fn to_complex_coeffs(&self) -> Vec<Complex64> {
        self.c.iter().map(ToComplex::to_complex).collect()
    }

    /// The polynomial with coefficients converted to `Complex64`.
    #[must_use]
    pub fn to_complex_poly(&self) -> Poly<Complex64> {
        Poly::from_ascending(self.to_complex_coeffs()).with_var(self.var)
    }

    /// The polynomial with coefficients converted to `f64` (real parts).
    #[must_use]
    pub fn to_f64(&self) -> Poly<f64> {
        Poly::from_ascending(self.c.iter().map(|a| a.to_complex().re).collect::<Vec<_>>())
            .with_var(self.var)
    }
}
