//! `+ - *` and negation on [`MPoly`] and [`RatFn`], by value and by
//! reference, and `/` on [`RatFn`].
//!
//! Each operator is implemented once on references; a forwarding macro makes
//! the owned combinations and the assigning forms.

#![allow(clippy::suspicious_arithmetic_impl)] // fraction addition multiplies

use std::cmp::Ordering;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use num_traits::Zero;
use zplane_poly::Q;

use crate::mpoly::{MPoly, Monomial};
use crate::ratfn::RatFn;

// (a ± b): merge the two sorted term lists, dropping cancelled terms.
fn add_sub(a: &MPoly, b: &MPoly, sub: bool) -> MPoly {
    let mut out: Vec<(Monomial, Q)> = Vec::with_capacity(a.terms.len() + b.terms.len());
    let (mut i, mut j) = (0, 0);
    while i < a.terms.len() && j < b.terms.len() {
        let (x, y) = (&a.terms[i], &b.terms[j]);
        match x.0.order(&y.0) {
            Ordering::Greater => {
                out.push(x.clone());
                i += 1;
            }
            Ordering::Less => {
                out.push((y.0.clone(), if sub { -&y.1 } else { y.1.clone() }));
                j += 1;
            }
            Ordering::Equal => {
                let c =
                    if sub { crate::int::q_sub(&x.1, &y.1) } else { crate::int::q_add(&x.1, &y.1) };
                if !c.is_zero() {
                    out.push((x.0.clone(), c));
                }
                i += 1;
                j += 1;
            }
        }
    }
    out.extend(a.terms[i..].iter().cloned());
    out.extend(b.terms[j..].iter().map(|(m, c)| (m.clone(), if sub { -c } else { c.clone() })));
    MPoly { terms: out }
}

// (a b) = Σ_i Σ_j a_i b_j; dense univariate products take a faster path.
fn mul(a: &MPoly, b: &MPoly) -> MPoly {
    if a.is_zero() || b.is_zero() {
        return MPoly::zero();
    }
    if b.terms.len() == 1 {
        return a.mul_term(&b.terms[0].0, &b.terms[0].1);
    }
    if a.terms.len() == 1 {
        return b.mul_term(&a.terms[0].0, &a.terms[0].1);
    }
    if let Some(p) = crate::dense::try_mul_univariate(a, b) {
        return p;
    }
    let mut v = Vec::with_capacity(a.terms.len() * b.terms.len());
    for (m, c) in &a.terms {
        for (n, d) in &b.terms {
            v.push((m.mul(n), crate::int::q_mul(c, d)));
        }
    }
    MPoly::from_terms(v)
}

impl Neg for &MPoly {
    type Output = MPoly;
    fn neg(self) -> MPoly {
        MPoly { terms: self.terms.iter().map(|(m, c)| (m.clone(), -c)).collect() }
    }
}
impl Neg for MPoly {
    type Output = MPoly;
    fn neg(mut self) -> MPoly {
        for t in &mut self.terms {
            t.1 = -std::mem::take(&mut t.1);
        }
        self
    }
}

impl Neg for &RatFn {
    type Output = RatFn;
    fn neg(self) -> RatFn {
        RatFn::from_normalised(-&self.num, self.den.clone())
    }
}
impl Neg for RatFn {
    type Output = RatFn;
    fn neg(self) -> RatFn {
        RatFn::from_normalised(-self.num, self.den)
    }
}

macro_rules! forward {
    ($T:ty, $Trait:ident, $method:ident, $Assign:ident, $assign:ident, $body:expr) => {
        impl $Trait<&$T> for &$T {
            type Output = $T;
            fn $method(self, rhs: &$T) -> $T {
                $body(self, rhs)
            }
        }
        impl $Trait<$T> for $T {
            type Output = $T;
            fn $method(self, rhs: $T) -> $T {
                $body(&self, &rhs)
            }
        }
        impl $Trait<&$T> for $T {
            type Output = $T;
            fn $method(self, rhs: &$T) -> $T {
                $body(&self, rhs)
            }
        }
        impl $Trait<$T> for &$T {
            type Output = $T;
            fn $method(self, rhs: $T) -> $T {
                $body(self, &rhs)
            }
        }
        impl $Assign<&$T> for $T {
            fn $assign(&mut self, rhs: &$T) {
                *self = $body(&*self, rhs);
            }
        }
        impl $Assign<$T> for $T {
            fn $assign(&mut self, rhs: $T) {
                *self = $body(&*self, &rhs);
            }
        }
    };
}

forward!(MPoly, Add, add, AddAssign, add_assign, |a, b| add_sub(a, b, false));
forward!(MPoly, Sub, sub, SubAssign, sub_assign, |a, b| add_sub(a, b, true));
forward!(MPoly, Mul, mul, MulAssign, mul_assign, mul);

// (a/b) + (c/d) = (a d' + c b') / (b' d' g) with g = gcd(b, d), then cancel gcd(·, g)
forward!(RatFn, Add, add, AddAssign, add_assign, |a: &RatFn, b: &RatFn| a.add_ref(b, false));
// (a/b) - (c/d), as for addition
forward!(RatFn, Sub, sub, SubAssign, sub_assign, |a: &RatFn, b: &RatFn| a.add_ref(b, true));
// (a/b)(c/d) = (a/g1)(c/g2) / ((b/g2)(d/g1)), g1 = gcd(a, d), g2 = gcd(c, b)
forward!(RatFn, Mul, mul, MulAssign, mul_assign, |a: &RatFn, b: &RatFn| a.mul_ref(b));
// (a/b) / (c/d) = (a/b)(d/c); panics on a zero divisor (see `RatFn::checked_div`)
forward!(RatFn, Div, div, DivAssign, div_assign, |a: &RatFn, b: &RatFn| {
    match a.checked_div(b) {
        Ok(q) => q,
        Err(_) => panic!("division of a rational function by zero; use RatFn::checked_div"),
    }
});
