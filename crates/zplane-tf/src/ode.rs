//! Linear ordinary differential equations with constant coefficients, and
//! the transfer function G(s) = Y(s)/U(s) they stand for.
//!
//! `a_n y^(n) + … + a_1 y' + a_0 y = b_m u^(m) + … + b_0 u` has, with **zero
//! initial conditions** (the transfer function's assumption: every
//! `y^(k)(0⁻)` and `u^(k)(0⁻)` is zero), the Laplace transform
//! `(a_n s^n + … + a_0) Y(s) = (b_m s^m + … + b_0) U(s)`, so
//! `G(s) = (b_m s^m + … + b_0)/(a_n s^n + … + a_0)`.
//!
//! The equation is read by the expression language of
//! [`zplane_poly::parse`] extended by signals, as the difference equations
//! are ([`DiffEq::parse`](crate::DiffEq::parse)): the same numbers,
//! parameters, functions, operators, brackets and implicit products, with
//! the signals written `y`, `y'`,
//! `y''` (or `′ ″ ‴`), `y^(3)`, `dy/dt`, `d2y/dt2` or `d^2y/dt^2`, each
//! optionally followed by `(t)`. The output is `y` and the input `u` when
//! those two signals occur; otherwise the output is the first signal on the
//! left-hand side. Terms may stand on either side of `=`.
//!
//! # References
//! The textbook chapter, section 4.9, problem 3 (`y'' + y' = u`,
//! `y'' + 4y' + 4y = 4u`).

use zplane_poly::{FieldCoeff, ParseError, Poly, Q};
use zplane_sym::RatFn;

use crate::diffeq::{Mode, Relation, parse_relation, q_size, ratfn_size, symbols};
use crate::domain::S;
use crate::error::TfError;
use crate::tf::Tf;

/// A linear constant-coefficient differential equation
/// `a_n y^(n) + … + a_0 y = b_m u^(m) + … + b_0 u` with `m ≤ n`, and its
/// transfer function.
///
/// With **zero initial conditions** (every `y^(k)(0⁻)` and `u^(k)(0⁻)`
/// zero: the transfer function's assumption) the Laplace transform is
/// `(a_n s^n + … + a_0) Y(s) = (b_m s^m + … + b_0) U(s)`, so
/// `G(s) = (b_m s^m + … + b_0)/(a_n s^n + … + a_0)`.
///
/// The equation is read by the expression language of
/// [`zplane_poly::parse`] extended by signals, as the difference equations
/// are ([`DiffEq::parse`](crate::DiffEq::parse)): the same numbers,
/// parameters, functions, operators, brackets and implicit products, with
/// the signals written `y`, `y'`,
/// `y''` (or `′ ″ ‴`), `y^(3)`, `dy/dt`, `d2y/dt2` or `d^2y/dt^2`, each
/// optionally followed by `(t)`. The output is `y` and the input `u` when
/// those two signals occur; otherwise the output is the first signal on the
/// left-hand side. Terms may stand on either side of `=`. Orders are at
/// most [`MAX_ODE_ORDER`](crate::MAX_ODE_ORDER), coefficients at most
/// [`MAX_COEFF_SIZE`](crate::MAX_COEFF_SIZE) while read.
///
/// Source: the textbook chapter, section 4.9, problem 3 (`y'' + y' = u`,
/// `y'' + 4y' + 4y = 4u`, …).
///
/// # Examples
/// ```
/// use zplane_tf::Ode;
/// let e = Ode::parse("y'' + 4y' + 4y = 4u").unwrap();
/// assert_eq!(e.order(), 2);
/// assert_eq!(e.transfer_function().unwrap().to_string(), "4/(s^2 + 4s + 4)");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Ode<C> {
    /// `[a_0, a_1, …, a_n]`, `a_n ≠ 0`.
    a: Vec<C>,
    /// `[b_0, b_1, …, b_m]`.
    b: Vec<C>,
    output: String,
    input: String,
}

impl<C: FieldCoeff> Ode<C> {
    crate::diffeq::equation_accessors!(
        /// The output coefficients `[a_0, a_1, …, a_n]` (of `y, y', …, y^(n)`).
        ///
        /// # Examples
        /// ```
        /// use zplane_poly::q;
        /// let e = zplane_tf::Ode::parse("y'' + 4y' + 4y = 4u").unwrap();
        /// assert_eq!(e.output_coeffs(), &[q("4").unwrap(), q("4").unwrap(), q("1").unwrap()]);
        /// ```
        output;
        /// The input coefficients `[b_0, b_1, …, b_m]` (of `u, u', …, u^(m)`).
        ///
        /// # Examples
        /// ```
        /// use zplane_poly::q;
        /// let e = zplane_tf::Ode::parse("y'' + y' = u' + 2u").unwrap();
        /// assert_eq!(e.input_coeffs(), &[q("2").unwrap(), q("1").unwrap()]);
        /// ```
        input;
        /// The signal names `(output, input)`.
        ///
        /// # Examples
        /// ```
        /// let e = zplane_tf::Ode::parse("θ'' + 2θ' = 5v").unwrap();
        /// assert_eq!(e.names(), ("θ", "v"));
        /// ```
        names
    );

    /// The order `n`: the highest derivative of the output.
    ///
    /// # Examples
    /// ```
    /// assert_eq!(zplane_tf::Ode::parse("y^(3) + y = u").unwrap().order(), 3);
    /// ```
    #[must_use]
    pub fn order(&self) -> usize {
        self.a.len() - 1
    }

    /// `G(s) = Y(s)/U(s)` under zero initial conditions, reduced (common
    /// factors cancelled exactly over exact coefficients) with a monic
    /// denominator.
    ///
    /// # Errors
    /// None in practice (the denominator is not zero by construction); the
    /// constructor's [`TfError`] is passed on.
    ///
    /// # Examples
    /// Problem 3 of section 4.9: `y'' + y' = u` is `1/(s(s + 1))`.
    /// ```
    /// let e = zplane_tf::Ode::parse("y'' + y' = u").unwrap();
    /// assert_eq!(e.transfer_function().unwrap().to_string(), "1/(s^2 + s)");
    /// ```
    pub fn transfer_function(&self) -> Result<Tf<S, C>, TfError> {
        let num = Poly::from_ascending(self.b.clone()).with_var(zplane_poly::Var::S);
        let den = Poly::from_ascending(self.a.clone()).with_var(zplane_poly::Var::S);
        Tf::try_new(num, den, S)
    }

    /// Orders a relation read in [`Mode::Continuous`] and checks causality.
    fn from_relation(r: Relation<C>, len: usize) -> Result<Self, TfError> {
        let order = |t: &[(i64, C)]| t.iter().map(|(j, _)| *j as usize).max().unwrap_or(0);
        let (n, m) = (order(&r.out_terms), order(&r.in_terms));
        if m > n {
            let (s, e) = r.span_of(&r.input, m as i64, len);
            let (y, u) = (&r.output, &r.input);
            return Err(ParseError::new(
                s,
                e,
                format!(
                    "the input {u} is differentiated {m} times, more than the output {y} ({n}): \
                     G(s) would be improper (not causal); expected the output's highest \
                     derivative to be at least the input's (are {y} and {u} swapped?)"
                ),
            )
            .into());
        }
        let mut a = vec![C::zero(); n + 1];
        let mut b = vec![C::zero(); m + 1];
        for (j, v) in r.out_terms {
            a[j as usize] = a[j as usize].clone() + v;
        }
        for (j, v) in r.in_terms {
            b[j as usize] = b[j as usize].clone() + v;
        }
        Ok(Ode { a, b, output: r.output, input: r.input })
    }
}

impl Ode<Q> {
    /// Parses a differential equation with exact coefficients (decimals are
    /// exact: `0.368` is `46/125`). See [`Ode`] for the syntax.
    ///
    /// # Errors
    /// [`TfError::Parse`] with the span and what was expected: a syntax error
    /// (`y'' + = u`), a product of two signals, a constant term, a third
    /// signal or no input, a derivative of order above [`MAX_ODE_ORDER`](crate::MAX_ODE_ORDER),
    /// `y(k)` in a differential equation, and an input differentiated more
    /// often than the output (an improper G(s): `u'' = y`, y and u swapped);
    /// a coefficient above [`MAX_COEFF_SIZE`](crate::MAX_COEFF_SIZE).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::Ode;
    /// let e = Ode::parse("d2y/dt2 + dy/dt = u' + 2u").unwrap();
    /// assert_eq!(e.transfer_function().unwrap().to_string(), "(s + 2)/(s^2 + s)");
    /// let err = Ode::parse("y'' + = u").unwrap_err().to_string();
    /// assert!(err.contains("at byte 6") && err.contains("expected a number"), "{err}");
    /// ```
    pub fn parse(input: &str) -> Result<Self, TfError> {
        let zero = |_: &str| Q::from_integer(0.into());
        let r = parse_relation(input, Mode::Continuous, &[], &zero, &q_size, Some(("y", "u")))?;
        Ode::from_relation(r, input.len())
    }
}

impl Ode<RatFn> {
    /// Parses a differential equation whose coefficients may use the
    /// declared parameters (`J y'' + b y' = K u` with `J`, `b`, `K`); a
    /// declared name written against a signal is a product (`Ku` is `K u`).
    ///
    /// # Errors
    /// As [`Ode::parse`]; [`TfError::Parse`] for a declared name that is
    /// not an identifier.
    ///
    /// # Examples
    /// The DC motor's mechanical equation `J_m ω' + B_m ω = K_T i` of the seeds:
    /// ```
    /// use zplane_tf::Ode;
    /// let e = Ode::parse_with_params("J_m w' + B_m w = K_T i", &["J_m", "B_m", "K_T"]).unwrap();
    /// assert_eq!(e.names(), ("w", "i"));
    /// let g = e.transfer_function().unwrap();
    /// assert_eq!(g.to_string(), "(K_T / J_m)/(s + B_m / J_m)");
    /// ```
    pub fn parse_with_params(input: &str, params: &[&str]) -> Result<Self, TfError> {
        let param = symbols(params)?;
        let r =
            parse_relation(input, Mode::Continuous, params, &param, &ratfn_size, Some(("y", "u")))?;
        Ode::from_relation(r, input.len())
    }
}

impl Tf<S, Q> {
    /// `G(s)` of a differential equation under zero initial conditions
    /// ([`Ode::parse`], then [`Ode::transfer_function`]).
    ///
    /// # Errors
    /// As [`Ode::parse`].
    ///
    /// # Examples
    /// Problem 3 of section 4.9: `y'' + y' = u` is `1/(s(s + 1))`.
    /// ```
    /// use zplane_tf::{Tf, S};
    /// let g = Tf::<S, zplane_poly::Q>::from_ode("y'' + y' = u").unwrap();
    /// assert_eq!(g.to_string(), "1/(s^2 + s)");
    /// ```
    pub fn from_ode(input: &str) -> Result<Self, TfError> {
        Ode::parse(input)?.transfer_function()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tf(s: &str) -> String {
        Tf::<S, Q>::from_ode(s).unwrap().to_string()
    }

    #[test]
    fn notations_agree() {
        // y'' + 4y' + 4y = 4u: G(s) = 4/(s^2 + 4s + 4) (Laplace, zero initial conditions).
        let want = "4/(s^2 + 4s + 4)";
        for s in [
            "y'' + 4y' + 4y = 4u",
            "d2y/dt2 + 4 dy/dt + 4y = 4u",
            "d^2y/dt^2 + 4dy/dt + 4y(t) = 4u(t)",
            "y″ + 4y′ + 4y = 4u",
            "y^(2) + 4y' + 4y = 4u",
            "4u = y'' + 4y' + 4y",
            "y'' = 4u - 4y' - 4y",
            "0.25y'' + y' + y = u",
            "(y'' + 4y')/4 + y = u",
        ] {
            assert_eq!(tf(s), want, "{s}");
        }
        // y''' + 3y'' = u' + 2u: (s + 2)/(s^3 + 3s^2).
        assert_eq!(tf("y''' + 3y'' = u' + 2u"), "(s + 2)/(s^3 + 3s^2)");
        assert_eq!(tf("y‴ + 3y'' = u' + 2u"), "(s + 2)/(s^3 + 3s^2)");
        // Other names: the first signal on the left is the output.
        let e = Ode::parse("θ'' + 2θ' = 5v").unwrap();
        assert_eq!(e.names(), ("θ", "v"));
        // A common factor cancels: y' + y = u' + u is 1.
        assert_eq!(tf("y' + y = u' + u"), "1");
    }

    #[test]
    fn bad_equations_say_where() {
        for (s, at, want) in [
            ("y'' + = u", 6, "expected a number"),
            ("y'' + 4y' = 4", 0, "constant term"),
            ("y'' + y' = 0", 0, "expected an input signal"),
            ("y'' + y u = u", 8, "product of two signals"),
            ("y'' + y' = u + v", 0, "one input signal"),
            ("u'' + 4u' + 4u = 4y", 0, "swapped"),
            ("y' = u''", 5, "differentiated 2 times"),
            ("y(k) = u", 0, "y(t)"),
            ("d2y/dt3 = u", 0, "orders of d2y/dt3 differ"),
            ("y'' + y' + y", 0, "'='"),
            ("y' = u = y", 7, "second '='"),
            ("' + y = u", 0, "prime with no signal"),
        ] {
            let e = Ode::parse(s).unwrap_err();
            let TfError::Parse(p) = &e else { panic!("{s}: {e:?}") };
            assert!(p.message.contains(want), "{s}: {e}");
            assert_eq!(p.start, at, "{s}: {e}");
        }
    }

    #[test]
    fn orders_are_bounded() {
        // Order 1000 is read (G(s) = 1/(s^1000 + 1)), 1001 is refused, by
        // primes and by d^n y/dt^n alike.
        let ok = format!("y{} + y = u", "'".repeat(1000));
        assert_eq!(Ode::parse(&ok).unwrap().order(), 1000);
        let bad = format!("y{} + y = u", "'".repeat(1001));
        let e = Ode::parse(&bad).unwrap_err().to_string();
        assert!(e.contains("order 1001, above the limit of 1000"), "{e}");
        let e = Ode::parse("d1001y/dt1001 = u").unwrap_err().to_string();
        assert!(e.contains("order 1001"), "{e}");
        let e = Ode::parse("d99999999999999999999999y/dt99999999999999999999999 = u")
            .unwrap_err()
            .to_string();
        assert!(e.contains("huge order, above the limit of 1000"), "{e}");
    }

    #[test]
    fn coefficient_sizes_are_bounded() {
        // 2^400 (401 bits) is read; (2^400)^400 (160001 bits) is refused
        // before it is computed, and so is a long product of such factors.
        assert!(Ode::parse("2^400 y' + y = u").is_ok());
        let e = Ode::parse("(2^400)^400 y' + y = u").unwrap_err().to_string();
        assert!(e.contains("size limit"), "{e}");
        let long = format!("{} y' + y = u", vec!["2^400"; 100].join(" "));
        assert!(Ode::parse(&long).unwrap_err().to_string().contains("size limit"));
        let e = Ode::parse_with_params("((K + 1)^400)^400 y' + y = u", &["K"]).unwrap_err();
        assert!(e.to_string().contains("size limit"), "{e}");
    }

    #[test]
    fn symbolic_coefficients() {
        // J y'' + b y' = K u: G(s) = (K/J)/(s^2 + (b/J) s).
        let e = Ode::parse_with_params("J y'' + b y' = Ku", &["J", "b", "K"]).unwrap();
        let g = e.transfer_function().unwrap();
        let (j, b, k) = (RatFn::symbol("J"), RatFn::symbol("b"), RatFn::symbol("K"));
        assert_eq!(g.num(), &Poly::constant(&k / &j).with_var(zplane_poly::Var::S));
        let den = Poly::from_descending([RatFn::one_value(), &b / &j, RatFn::zero_value()]);
        assert_eq!(g.den(), &den.with_var(zplane_poly::Var::S));
    }
}
