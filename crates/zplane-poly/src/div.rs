//! Division with remainder, exact division, gcd, lcm and square-free
//! decomposition.
//!
//! Over an exact field gcd is Euclid's algorithm with monic remainders (the
//! remainders are normalised at every step, which keeps rational coefficient
//! growth in check for the degrees of this domain). Over floats the gcd takes
//! an explicit [`Tol`]: a remainder whose coefficients are all within the
//! tolerance of zero, relative to the dividend's largest coefficient, ends the
//! sequence.

use crate::coeff::{Approx, FieldCoeff, Tol};
use crate::error::PolyError;
use crate::poly::Poly;

impl<C: FieldCoeff> Poly<C> {
    /// Division with remainder: `self = q · d + r` with `deg r < deg d`.
    ///
    /// # Errors
    /// [`PolyError::DivisionByZero`] when `d` is the zero polynomial.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let a: Poly<f64> = Poly::from_descending([1.0, 0.0, -1.0]);
    /// let (q, r) = a.div_rem(&Poly::from_descending([1.0, -1.0])).unwrap();
    /// assert_eq!(q, Poly::from_descending([1.0, 1.0]));
    /// assert!(r.is_zero());
    /// ```
    pub fn div_rem(&self, d: &Self) -> Result<(Self, Self), PolyError> {
        let Some(dn) = d.degree() else {
            return Err(PolyError::DivisionByZero);
        };
        let mut r = self.c.clone();
        if r.len() <= dn {
            return Ok((Poly::zero().with_var(self.var), self.clone()));
        }
        let lead_inv = d.leading_coeff().inv();
        let qn = r.len() - dn;
        let mut q = vec![C::zero(); qn];
        for k in (0..qn).rev() {
            let t = r[k + dn].clone() * lead_inv.clone();
            if !t.is_zero() {
                for (j, dj) in d.c.iter().enumerate().take(dn) {
                    let slot = &mut r[k + j];
                    *slot = std::mem::replace(slot, C::zero()) - t.clone() * dj.clone();
                }
            }
            // The top coefficient is cancelled by construction; store an exact zero.
            r[k + dn] = C::zero();
            q[k] = t;
        }
        r.truncate(dn);
        Ok((Poly::from_ascending(q).with_var(self.var), Poly::from_ascending(r).with_var(self.var)))
    }

    /// The quotient of an exact division.
    ///
    /// # Errors
    /// [`PolyError::DivisionByZero`] for a zero divisor and
    /// [`PolyError::NotDivisible`] when the remainder is not zero (for floats:
    /// not exactly zero; use [`div_rem`](Self::div_rem) and judge the remainder
    /// yourself).
    ///
    /// ```
    /// use zplane_poly::{Poly, PolyError, Q};
    /// let p: Poly<Q> = "z^2 - 1".parse().unwrap();
    /// assert_eq!(p.div_exact(&"z + 1".parse().unwrap()).unwrap().to_string(), "z - 1");
    /// // z^2 - 1 = (z - 2)(z + 2) + 3: not divisible.
    /// assert_eq!(p.div_exact(&"z - 2".parse().unwrap()), Err(PolyError::NotDivisible));
    /// ```
    pub fn div_exact(&self, d: &Self) -> Result<Self, PolyError> {
        let (q, r) = self.div_rem(d)?;
        if r.is_zero() { Ok(q) } else { Err(PolyError::NotDivisible) }
    }

    /// The monic greatest common divisor by Euclid's algorithm (exact fields).
    /// `gcd(0, 0) = 0`.
    ///
    /// For floats this stops only on exactly zero remainders; use
    /// [`gcd_within`](Self::gcd_within) instead.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let a: Poly<Q> = "(z-1)(z-2)".parse().unwrap();
    /// let b: Poly<Q> = "(z-1)(z+3)".parse().unwrap();
    /// assert_eq!(a.gcd(&b).to_string(), "z - 1");
    /// ```
    #[must_use]
    pub fn gcd(&self, other: &Self) -> Self {
        // Over Q: integer polynomials and a modular coprimality test, with
        // no fraction reduced per coefficient operation (see `intgcd`).
        if let (Some(a), Some(b)) = (self.as_rational(), other.as_rational()) {
            if let Some(g) = Poly::from_rational(crate::intgcd::gcd_q(&a, &b)) {
                return g;
            }
        }
        let (mut a, mut b) = (self.clone(), other.clone());
        while !b.is_zero() {
            let r = a.div_rem(&b).map(|(_, r)| r).unwrap_or_default();
            a = b;
            b = r.monic();
        }
        a.monic()
    }

    /// The monic least common multiple; zero if either is zero.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let a: Poly<Q> = "2(z-1)(z-2)".parse().unwrap();
    /// let b: Poly<Q> = "(z-1)(z+3)".parse().unwrap();
    /// let expected: Poly<Q> = "(z-1)(z-2)(z+3)".parse().unwrap();
    /// assert_eq!(a.lcm(&b), expected);
    /// assert!(a.lcm(&Poly::zero()).is_zero());
    /// ```
    #[must_use]
    pub fn lcm(&self, other: &Self) -> Self {
        if self.is_zero() || other.is_zero() {
            return Poly::zero();
        }
        let g = self.gcd(other);
        let (q, _) = self.div_rem(&g).unwrap_or_default();
        (q * other.clone()).monic()
    }

    /// The square-free decomposition of an exact polynomial (Yun's algorithm):
    /// monic `[(f_1, 1), (f_2, 2), …]` with `self = lc · ∏ f_i^i`, the `f_i`
    /// square-free and pairwise coprime; factors equal to 1 are omitted.
    /// Requires characteristic zero (true of every coefficient kind here).
    ///
    /// Exact rational coefficients take Yun's recurrence over `Z` on the
    /// primitive integer multiple, whose gcds are the modular ones (a
    /// square-free input is recognised by one gcd modulo one prime); over `Q`
    /// every division would reduce fractions of thousands of digits (degree
    /// 1000 with 14-fold roots: 25 s over `Q`, under a second over `Z`).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "(z-1)^3 (z+2)".parse().unwrap();
    /// let sf = p.square_free();
    /// assert_eq!(sf.len(), 2);
    /// assert_eq!((sf[0].0.to_string(), sf[0].1), ("z + 2".to_string(), 1));
    /// assert_eq!((sf[1].0.to_string(), sf[1].1), ("z - 1".to_string(), 3));
    /// ```
    #[must_use]
    pub fn square_free(&self) -> Vec<(Self, usize)> {
        let mut out = Vec::new();
        if self.degree().unwrap_or(0) == 0 {
            return out;
        }
        if let Some(q) = self.as_rational() {
            let ints = crate::factor::square_free_z(&crate::realroots::primitive_int(&q));
            let back: Option<Vec<(Self, usize)>> = ints
                .into_iter()
                .map(|(f, i)| {
                    let f = Poly::from_ascending(
                        f.into_iter().map(crate::coeff::Q::from_integer).collect::<Vec<_>>(),
                    );
                    Poly::from_rational(f.monic().with_var(self.var)).map(|f| (f, i))
                })
                .collect();
            if let Some(v) = back {
                return v;
            }
        }
        // Yun: a_i = gcd(b_i, d_i), b_{i+1} = b_i / a_i, d_{i+1} = d_i / a_i - b_{i+1}'.
        let f = self.monic();
        let df = f.derivative();
        let a0 = f.gcd(&df);
        let mut b = f.div_exact(&a0).unwrap_or_default();
        let c = df.div_exact(&a0).unwrap_or_default();
        let mut d = &c - &b.derivative();
        let mut i = 1;
        while b.degree().unwrap_or(0) > 0 {
            let a = b.gcd(&d);
            b = b.div_exact(&a).unwrap_or_default();
            let c = d.div_exact(&a).unwrap_or_default();
            d = &c - &b.derivative();
            if a.degree().unwrap_or(0) > 0 {
                out.push((a, i));
            }
            i += 1;
        }
        out
    }

    /// The square-free part: the product of the distinct monic irreducible
    /// factors (`p / gcd(p, p')`, made monic).
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "3(z-1)^3 (z+2)^2 z".parse().unwrap();
    /// let expected: Poly<Q> = "(z-1)(z+2)z".parse().unwrap();
    /// assert_eq!(p.square_free_part(), expected);
    /// ```
    #[must_use]
    pub fn square_free_part(&self) -> Self {
        if self.degree().unwrap_or(0) == 0 {
            return Poly::one().with_var(self.var);
        }
        let g = self.gcd(&self.derivative());
        self.div_exact(&g).unwrap_or_default().monic()
    }
}

impl<C: FieldCoeff + Approx> Poly<C> {
    /// An approximate monic gcd for float coefficients: Euclid's algorithm in
    /// which a remainder counts as zero when every coefficient is within `tol`
    /// of zero relative to the largest coefficient of the two inputs.
    ///
    /// # Accuracy
    /// Euclid's algorithm is not backward stable; this is meant for detecting
    /// common factors of modest degree (pole-zero cancellation), with a
    /// tolerance the caller states. Exact kinds ignore `tol`.
    ///
    /// ```
    /// use zplane_poly::{Poly, Tol};
    /// // (z - 1)(z - 2) and (z - 1)(z + 3) share the root 1.
    /// let a = Poly::from_descending([1.0, -3.0, 2.0]);
    /// let b = Poly::from_descending([1.0, 2.0, -3.0]);
    /// let g = a.gcd_within(&b, Tol::eps_times(1e4));
    /// assert_eq!(g.degree(), Some(1));
    /// assert!((g.coeff(0) + 1.0).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn gcd_within(&self, other: &Self, tol: Tol) -> Self {
        let scale = self.max_magnitude().max(other.max_magnitude()).max(f64::MIN_POSITIVE);
        let (mut a, mut b) = (self.monic(), other.monic());
        if a.degree() < b.degree() {
            std::mem::swap(&mut a, &mut b);
        }
        while !b.is_zero() {
            let r = a.div_rem(&b).map(|(_, r)| r).unwrap_or_default();
            let rs = r.max_magnitude();
            let negligible =
                r.c.iter().all(|x| x.is_zero_within(tol, scale.max(a.max_magnitude())));
            a = b;
            b = if negligible || rs == 0.0 { Poly::zero() } else { r.monic() };
        }
        a.monic()
    }
}
