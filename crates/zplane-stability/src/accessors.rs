//! The accessors every test's table shares ([`JuryTable`](crate::JuryTable),
//! [`RaibleTable`](crate::RaibleTable), [`RouthTable`](crate::RouthTable)):
//! written once and stamped onto each table type by `table_accessors!`, so
//! that their behaviour and documentation cannot drift apart.

/// Implements `poly`, `scaled`, `criteria`, `verdict` and the crate's
/// `test_json` helper on a table type `$t<C>` with fields `poly`, `scaled`,
/// `verdict` and methods `table()` and `criteria_slice()` (the criteria,
/// which Jury's and Raible's tables build on the first request); with
/// `negated` also the accessor of the field `negated` (Jury, Raible).
macro_rules! table_accessors {
    ($t:ident $(, $negated:ident)?) => {
        impl<C: $crate::coeff::StabCoeff> $t<C> {
            /// The polynomial tabled: the input in positive powers of z (a
            /// polynomial in `z^-1` is converted) for [`jury`](crate::jury)
            /// and [`raible`](crate::raible), the input for
            /// [`routh`](crate::routh), and the w-polynomial for
            /// [`routh_z`](crate::routh_z) (whose input is
            /// [`RouthTable::z_poly`](crate::RouthTable::z_poly)).
            ///
            /// # Examples
            /// Example 4.5.4 of the textbook at `K = 1`: `z^2 + 4.952z + 0.368`.
            /// Through `z = (1 + w)/(1 - w)`, times `(1 - w)^2` (by hand):
            /// `(1 + w)^2 + 4.952(1 - w^2) + 0.368(1 - w)^2 = -3.584w^2 + 1.264w + 6.32`.
            /// ```
            /// use zplane_poly::{Poly, Q};
            /// use zplane_stability::{jury, raible, routh_z};
            /// let p: Poly<Q> = "z^2 + 4.952z + 0.368".parse().unwrap();
            /// assert_eq!(jury(&p).unwrap().poly(), &p);
            /// assert_eq!(raible(&p).unwrap().poly(), &p);
            /// let w: Poly<Q> = "-3.584w^2 + 1.264w + 6.32".parse().unwrap();
            /// assert_eq!(routh_z(&p).unwrap().poly(), &w);
            /// // z^-1 forms are tabled in positive powers: 1 - 0.5z^-1 is z - 0.5.
            /// let inv: Poly<Q> = "1 - 0.5z^-1".parse().unwrap();
            /// assert_eq!(jury(&inv).unwrap().poly().to_string(), "z - 0.5");
            /// ```
            #[must_use]
            pub fn poly(&self) -> &zplane_poly::Poly<C> {
                &self.poly
            }

            /// Whether the rows were scaled by positive factors, which change
            /// no sign or comparison the criteria read. Exact tables are
            /// scaled above degree
            /// [`TEXTBOOK_MAX_DEGREE`](crate::TEXTBOOK_MAX_DEGREE) or when a
            /// textbook entry would exceed
            /// [`LARGE_ENTRY_BITS`](crate::LARGE_ENTRY_BITS); Jury's float
            /// tables above that degree; Jury's and Raible's symbolic tables
            /// when an entry would exceed
            /// [`LARGE_ENTRY_DEGREE`](crate::LARGE_ENTRY_DEGREE) (Jury's
            /// fraction-free rows). The table's notes say so.
            ///
            /// # Examples
            /// Example 4.5.7 (degree 3) is shown as the textbook prints it;
            /// `(z - 0.5)^13` has degree 13, above the textbook degrees.
            /// ```
            /// use zplane_poly::{Poly, Q};
            /// use zplane_stability::{jury, raible, routh_z, TEXTBOOK_MAX_DEGREE};
            /// let p: Poly<Q> = "z^3 + 0.7z^2 + 0.5z - 0.3".parse().unwrap();
            /// assert!(!jury(&p).unwrap().scaled() && !raible(&p).unwrap().scaled());
            /// assert!(!routh_z(&p).unwrap().scaled());
            /// let big: Poly<Q> = "(z - 0.5)^13".parse().unwrap();
            /// assert!(big.degree() > Some(TEXTBOOK_MAX_DEGREE));
            /// assert!(jury(&big).unwrap().scaled() && raible(&big).unwrap().scaled());
            /// assert!(routh_z(&big).unwrap().scaled());
            /// ```
            #[must_use]
            pub fn scaled(&self) -> bool {
                self.scaled
            }

            /// The criteria in the order the textbook states them, each
            /// `expr > 0` with whether it holds
            /// ([`Criterion::holds`](crate::Criterion::holds)): all hold iff
            /// the polynomial is stable.
            ///
            /// # Examples
            /// Example 4.5.3: `z^3 - 2.4z^2 + z - 0.4` has `P(1) = 1 - 2.4 + 1 -
            /// 0.4 = -0.8` (by hand), so Jury's first criterion fails; each
            /// test has a failing criterion.
            /// ```
            /// use zplane_poly::{Poly, Q};
            /// use zplane_stability::{jury, raible, routh_z};
            /// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
            /// let j = jury(&p).unwrap();
            /// assert_eq!(j.criteria()[0].detail(), "P(1) = -0.8 > 0");
            /// assert_eq!(j.criteria()[0].holds(), Some(false));
            /// assert!(raible(&p).unwrap().criteria().iter().any(|c| c.holds() == Some(false)));
            /// assert!(routh_z(&p).unwrap().criteria().iter().any(|c| c.holds() == Some(false)));
            /// ```
            #[must_use]
            pub fn criteria(&self) -> &[$crate::verdict::Criterion<C::Work>] {
                self.criteria_slice()
            }

            /// The verdict: exact for exact input, [`TooCloseToCall`] where
            /// float rounding cannot settle a sign,
            /// [`Conditional`] for symbolic input whose criteria depend on
            /// the parameters.
            ///
            /// [`TooCloseToCall`]: crate::Verdict::TooCloseToCall
            /// [`Conditional`]: crate::Verdict::Conditional
            ///
            /// # Examples
            /// Example 4.5.3: `(z - 2)(z^2 - 0.4z + 0.2)` has one root outside
            /// the unit circle (`|0.2 ± 0.4j| = sqrt(0.2)`; golden
            /// `002.4.3.11.poles`); the three tests say so.
            /// ```
            /// use zplane_poly::{Poly, Q};
            /// use zplane_stability::{jury, raible, routh_z, Verdict};
            /// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
            /// let one_outside = Verdict::Unstable { outside: 1, on_boundary: 0 };
            /// assert_eq!(jury(&p).unwrap().verdict(), &one_outside);
            /// assert_eq!(raible(&p).unwrap().verdict(), &one_outside);
            /// assert_eq!(routh_z(&p).unwrap().verdict(), &one_outside);
            /// ```
            #[must_use]
            pub fn verdict(&self) -> &$crate::verdict::Verdict {
                &self.verdict
            }

            /// `{"table", "conditions", "verdict", …}` with the test's own
            /// fields `extra` ([`crate::json::test_json`]).
            fn test_json(&self, extra: serde_json::Value) -> serde_json::Value {
                $crate::json::test_json(&self.table(), self.criteria(), &self.verdict, extra)
            }
        }
        $($crate::accessors::table_accessors!(@$negated $t);)?
    };
    (@negated $t:ident) => {
        impl<C: $crate::coeff::StabCoeff> $t<C> {
            /// Whether the polynomial was negated first: a negative leading
            /// coefficient (`a_n < 0` in Jury's numbering, `a_0 < 0` in
            /// Raible's) is handled by testing `-P(z)`, as Remark 4.5.1 of
            /// the textbook does; [`poly`](Self::poly) is still `P`.
            ///
            /// # Examples
            /// Remark 4.5.1 with Example 4.5.7: `-z^3 - 0.7z^2 - 0.5z + 0.3`.
            /// ```
            /// use zplane_poly::{Poly, Q};
            /// use zplane_stability::{jury, raible, Verdict};
            /// let p: Poly<Q> = "-z^3 - 0.7z^2 - 0.5z + 0.3".parse().unwrap();
            /// let (j, r) = (jury(&p).unwrap(), raible(&p).unwrap());
            /// assert!(j.negated() && r.negated());
            /// assert_eq!(r.poly(), &p);
            /// assert_eq!(r.verdict(), &Verdict::Stable); // roots within 0.9294: golden `002.4.5.7.roots`
            /// let q: Poly<Q> = "z^2 - 0.25".parse().unwrap();
            /// assert!(!jury(&q).unwrap().negated());
            /// ```
            #[must_use]
            pub fn negated(&self) -> bool {
                self.negated
            }
        }
    };
}

pub(crate) use table_accessors;
