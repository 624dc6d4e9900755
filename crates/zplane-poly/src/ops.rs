//! `+ - *` and negation on polynomials, by value and by reference, and by scalars.
//!
//! Owned-by-reference is implemented once per operator; a forwarding macro
//! generates the other three combinations and the assigning forms. There is no
//! `/`: it would hide the remainder; use [`Poly::div_rem`].

use std::ops::{Add, AddAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use crate::coeff::Coeff;
use crate::poly::Poly;

// (a + b)_k = a_k + b_k
fn add_ref<C: Coeff>(a: &Poly<C>, b: &Poly<C>) -> Poly<C> {
    let n = a.c.len().max(b.c.len());
    let c: Vec<C> = (0..n)
        .map(|k| match (a.c.get(k), b.c.get(k)) {
            (Some(x), Some(y)) => x.clone() + y.clone(),
            (Some(x), None) => x.clone(),
            (None, Some(y)) => y.clone(),
            (None, None) => C::zero(),
        })
        .collect();
    Poly::from_ascending(c).with_var(a.var)
}

// (a - b)_k = a_k - b_k
fn sub_ref<C: Coeff>(a: &Poly<C>, b: &Poly<C>) -> Poly<C> {
    let n = a.c.len().max(b.c.len());
    let c: Vec<C> = (0..n)
        .map(|k| match (a.c.get(k), b.c.get(k)) {
            (Some(x), Some(y)) => x.clone() - y.clone(),
            (Some(x), None) => x.clone(),
            (None, Some(y)) => -y.clone(),
            (None, None) => C::zero(),
        })
        .collect();
    Poly::from_ascending(c).with_var(a.var)
}

// (a b)_k = Σ_{i+j=k} a_i b_j (schoolbook; degrees in this domain are small)
fn mul_ref<C: Coeff>(a: &Poly<C>, b: &Poly<C>) -> Poly<C> {
    if a.c.is_empty() || b.c.is_empty() {
        return Poly::zero().with_var(a.var);
    }
    let mut c = vec![C::zero(); a.c.len() + b.c.len() - 1];
    for (i, x) in a.c.iter().enumerate() {
        if x.is_zero() {
            continue;
        }
        for (j, y) in b.c.iter().enumerate() {
            let t = x.clone() * y.clone();
            let slot = &mut c[i + j];
            *slot = std::mem::replace(slot, C::zero()) + t;
        }
    }
    Poly::from_ascending(c).with_var(a.var)
}

macro_rules! forward_binop {
    ($Trait:ident, $method:ident, $imp:ident, $Assign:ident, $assign:ident) => {
        impl<C: Coeff> $Trait<&Poly<C>> for &Poly<C> {
            type Output = Poly<C>;
            fn $method(self, rhs: &Poly<C>) -> Poly<C> {
                $imp(self, rhs)
            }
        }
        impl<C: Coeff> $Trait<Poly<C>> for Poly<C> {
            type Output = Poly<C>;
            fn $method(self, rhs: Poly<C>) -> Poly<C> {
                $imp(&self, &rhs)
            }
        }
        impl<C: Coeff> $Trait<&Poly<C>> for Poly<C> {
            type Output = Poly<C>;
            fn $method(self, rhs: &Poly<C>) -> Poly<C> {
                $imp(&self, rhs)
            }
        }
        impl<C: Coeff> $Trait<Poly<C>> for &Poly<C> {
            type Output = Poly<C>;
            fn $method(self, rhs: Poly<C>) -> Poly<C> {
                $imp(self, &rhs)
            }
        }
        impl<C: Coeff> $Assign<Poly<C>> for Poly<C> {
            fn $assign(&mut self, rhs: Poly<C>) {
                *self = $imp(self, &rhs);
            }
        }
        impl<C: Coeff> $Assign<&Poly<C>> for Poly<C> {
            fn $assign(&mut self, rhs: &Poly<C>) {
                *self = $imp(self, rhs);
            }
        }
    };
}

forward_binop!(Add, add, add_ref, AddAssign, add_assign);
forward_binop!(Sub, sub, sub_ref, SubAssign, sub_assign);
forward_binop!(Mul, mul, mul_ref, MulAssign, mul_assign);

impl<C: Coeff> Neg for Poly<C> {
    type Output = Poly<C>;
    fn neg(self) -> Poly<C> {
        Poly { c: self.c.into_iter().map(|a| -a).collect(), var: self.var }
    }
}

impl<C: Coeff> Neg for &Poly<C> {
    type Output = Poly<C>;
    fn neg(self) -> Poly<C> {
        -(self.clone())
    }
}

// p * a: every coefficient times the scalar a (on the right).
impl<C: Coeff> Mul<C> for Poly<C> {
    type Output = Poly<C>;
    fn mul(self, a: C) -> Poly<C> {
        self.scale(&a)
    }
}

impl<C: Coeff> Mul<C> for &Poly<C> {
    type Output = Poly<C>;
    fn mul(self, a: C) -> Poly<C> {
        self.scale(&a)
    }
}

macro_rules! scalar_left {
    ($($t:ty),*) => {$(
        // a * p = p * a (coefficient rings here are commutative)
        impl Mul<Poly<$t>> for $t {
            type Output = Poly<$t>;
            fn mul(self, p: Poly<$t>) -> Poly<$t> {
                p.scale(&self)
            }
        }
        impl Mul<&Poly<$t>> for $t {
            type Output = Poly<$t>;
            fn mul(self, p: &Poly<$t>) -> Poly<$t> {
                p.scale(&self)
            }
        }
    )*};
}

scalar_left!(f64, num_complex::Complex64, crate::coeff::Q);
