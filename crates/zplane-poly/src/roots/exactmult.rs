//! Roots of a float polynomial with multiplicities decided exactly on the
//! binary values of its coefficients (Yun's square-free decomposition in
//! rational arithmetic), where the clustering rule flags candidates.

use super::cluster::has_cluster_candidates;
use super::companion::{checked_in_z, simple_roots};
use super::{C64, CLUSTER_TOL, Root, RootMethod};
use crate::coeff::{Q, f64_to_q, q_to_f64};
use crate::error::PolyError;
use crate::poly::Poly;

impl Poly<f64> {
    /// The roots with multiplicities that the coefficients, read as the
    /// exact binary numbers they are, decide exactly: roots at zero first
    /// (counted exactly), then the others in the order the solver gives them.
    ///
    /// The roots are first computed as simple roots by `method`
    /// ([`RootMethod::Companion`]: [`Poly::companion_roots`]; otherwise the
    /// Aberth iteration of [`Poly::roots_with`] with grouping off; in both,
    /// realness and conjugate pairs are decided by the crate's one
    /// clustering rule and made exact). If no two
    /// of them are candidates for one multiple root under the crate's
    /// clustering distance ([`CLUSTER_TOL`], see
    /// [`has_cluster_candidates`]), they are all simple. Otherwise Yun's
    /// square-free decomposition runs in exact rational arithmetic on the
    /// exact values of the coefficients; if it finds no repeated factor, the
    /// roots are all simple and close, and are solved again by the companion
    /// method (its residual-checked Newton steps separate close roots that
    /// one Aberth correction leaves at the edge of its bound); if it finds a
    /// repeated factor, each square-free factor (rounded to `f64`) is solved
    /// on its own by the companion method and its roots carry the factor's
    /// multiplicity. Roots that are merely close
    /// stay simple roots.
    ///
    /// This differs from the default grouping of [`Poly::roots`], which
    /// accepts a cluster when its centroid is a root to rounding level: here
    /// `(s + 1)^2` with exact coefficients is a double root and
    /// `s^2 + 2s + (1 - 2^-52)` is two simple roots, however close.
    ///
    /// # Accuracy
    /// A multiplicity is exact for the polynomial as stored. The roots of a
    /// square-free factor are as accurate as the method makes them on the
    /// factor's coefficients, which are the exact factor's rounded to
    /// `f64` (one rounding each); a simple root has the accuracy stated at
    /// [`Poly::companion_roots`] or [`Poly::roots`].
    ///
    /// # Errors
    /// As [`Poly::companion_roots`] (zero polynomial, a coefficient not
    /// finite, no convergence).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, RootMethod};
    /// // (s + 1)^2 (s + 2) s = s^4 + 4s^3 + 5s^2 + 2s, exact in binary.
    /// let p = Poly::from_descending([1.0, 4.0, 5.0, 2.0, 0.0]);
    /// let r = p.roots_exact_multiplicity(RootMethod::Companion).unwrap();
    /// let m: Vec<(f64, usize)> = r.iter().map(|r| (r.value.re, r.multiplicity)).collect();
    /// assert_eq!(m.len(), 3);
    /// assert_eq!(m[0], (0.0, 1));
    /// assert!(m.iter().any(|&(x, k)| k == 2 && (x + 1.0).abs() < 1e-15));
    /// assert!(m.iter().any(|&(x, k)| k == 1 && (x + 2.0).abs() < 1e-15));
    /// ```
    pub fn roots_exact_multiplicity(&self, method: RootMethod) -> Result<Vec<Root>, PolyError> {
        let p = checked_in_z(self)?;
        let c = p.coeffs();
        let v = c.iter().take_while(|&&a| a == 0.0).count();
        let rest = &c[v..];
        let mut out = Vec::with_capacity(rest.len());
        if v > 0 {
            out.push(Root { value: C64::new(0.0, 0.0), multiplicity: v });
        }
        if rest.len() <= 1 {
            return Ok(out);
        }
        let simple = simple_roots(rest, method)?;
        let all_simple = |out: &mut Vec<Root>, simple: Vec<C64>| {
            out.extend(simple.into_iter().map(|value| Root { value, multiplicity: 1 }));
        };
        if !has_cluster_candidates(&simple, CLUSTER_TOL) {
            all_simple(&mut out, simple);
            return Ok(out);
        }
        // Close roots: exact arithmetic decides whether they are repeated.
        let exact: Vec<Q> = rest
            .iter()
            .map(|&a| f64_to_q(a).ok_or(PolyError::NotFinite))
            .collect::<Result<_, _>>()?;
        let sf = Poly::from_ascending(exact).square_free();
        // Close simple roots are where the one Newton correction of the
        // Aberth path leaves errors near the stated 8 ε κ, enough to read a
        // pair next to the axis as two real roots or to miss its partner;
        // the companion method's residual-checked steps resolve them.
        if sf.len() == 1 && sf[0].1 == 1 {
            let simple = if method == RootMethod::Companion {
                simple
            } else {
                simple_roots(rest, RootMethod::Companion)?
            };
            all_simple(&mut out, simple);
            return Ok(out);
        }
        for (f, m) in sf {
            for value in simple_roots(f.map(q_to_f64).coeffs(), RootMethod::Companion)? {
                out.push(Root { value, multiplicity: m });
            }
        }
        Ok(out)
    }
}
