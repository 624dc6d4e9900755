//! Arithmetic modulo a word-size prime, and dense univariate polynomials over
//! it: the image domain of the modular algorithms (gcds in `zplane-sym`,
//! factorization over `Q` in [`crate::factor`]).
//!
//! A prime below 2^31 keeps every product of two residues below 2^62, so a
//! product is reduced by Barrett's method (one 64 × 64 → 128-bit multiply by a
//! precomputed reciprocal and one conditional subtraction) instead of a
//! hardware division. Polynomials are `Vec<u64>` with ascending coefficients
//! in `0..p` and no trailing zeros (the zero polynomial is empty).
//!
//! This module is shared by the workspace's crates and is not part of the
//! documented API (hidden from the docs): callers outside the workspace use
//! [`Poly::factor`](crate::Poly::factor) and the gcds.
//!
//! ```
//! use zplane_poly::modp::Fp;
//! let f = Fp::new(7);
//! // (x + 1)(x + 2) = x^2 + 3x + 2 over Z/7.
//! assert_eq!(f.poly_mul(&[1, 1], &[2, 1]), vec![2, 3, 1]);
//! assert_eq!(f.mul(f.inv(3), 3), 1);
//! ```

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::ToPrimitive;

/// The prime field `Z/pZ` for a prime `p < 2^31`.
#[derive(Clone, Copy, Debug)]
pub struct Fp {
    /// The prime.
    pub p: u64,
    /// `floor(2^64 / p)`, Barrett's reciprocal.
    m: u64,
}

impl Fp {
    /// The field of the prime `p` (`2 < p < 2^31`; not checked for primality).
    pub fn new(p: u64) -> Fp {
        debug_assert!(p > 2 && p < (1 << 31));
        Fp { p, m: ((1u128 << 64) / u128::from(p)) as u64 }
    }

    /// `x mod p` for any `x < 2^64`.
    #[inline]
    pub fn reduce(self, x: u64) -> u64 {
        let q = ((u128::from(x) * u128::from(self.m)) >> 64) as u64;
        let r = x - q * self.p;
        if r >= self.p { r - self.p } else { r }
    }

    #[inline]
    pub fn mul(self, a: u64, b: u64) -> u64 {
        self.reduce(a * b)
    }

    #[inline]
    pub fn add(self, a: u64, b: u64) -> u64 {
        let s = a + b;
        if s >= self.p { s - self.p } else { s }
    }

    #[inline]
    pub fn sub(self, a: u64, b: u64) -> u64 {
        if a >= b { a - b } else { a + self.p - b }
    }

    #[inline]
    pub fn neg(self, a: u64) -> u64 {
        if a == 0 { 0 } else { self.p - a }
    }

    /// The inverse of a non-zero residue (extended Euclid).
    pub fn inv(self, a: u64) -> u64 {
        let (mut t, mut new_t) = (0i64, 1i64);
        let (mut r, mut new_r) = (self.p as i64, a as i64);
        while new_r != 0 {
            let q = r / new_r;
            (t, new_t) = (new_t, t - q * new_t);
            (r, new_r) = (new_r, r - q * new_r);
        }
        t.rem_euclid(self.p as i64) as u64
    }

    /// The residue of an integer.
    pub fn of_int(self, x: &BigInt) -> u64 {
        if let Some(v) = x.to_i64() {
            return v.rem_euclid(self.p as i64) as u64;
        }
        x.mod_floor(&BigInt::from(self.p)).to_u64().unwrap_or(0)
    }

    // ------------------------------------------------ dense univariate

    /// Drops trailing zero coefficients.
    pub fn trim(a: &mut Vec<u64>) {
        while a.last() == Some(&0) {
            a.pop();
        }
    }

    /// The value at `x` (Horner).
    pub fn eval(self, a: &[u64], x: u64) -> u64 {
        a.iter().rev().fold(0, |acc, &c| self.add(self.mul(acc, x), c))
    }

    /// `a` scaled by `c`.
    pub fn scale(self, a: &mut [u64], c: u64) {
        if c != 1 {
            for x in a {
                *x = self.mul(*x, c);
            }
        }
    }

    /// The monic form (`a` non-zero).
    pub fn make_monic(self, a: &mut [u64]) {
        if let Some(&l) = a.last() {
            if l != 1 {
                self.scale(a, self.inv(l));
            }
        }
    }

    /// The product.
    pub fn poly_mul(self, a: &[u64], b: &[u64]) -> Vec<u64> {
        if a.is_empty() || b.is_empty() {
            return Vec::new();
        }
        if a.len() == 1 {
            let mut c = b.to_vec();
            self.scale(&mut c, a[0]);
            return c;
        }
        if b.len() == 1 {
            let mut c = a.to_vec();
            self.scale(&mut c, b[0]);
            return c;
        }
        let mut c = vec![0u64; a.len() + b.len() - 1];
        for (i, &x) in a.iter().enumerate() {
            if x == 0 {
                continue;
            }
            for (j, &y) in b.iter().enumerate() {
                c[i + j] = self.reduce(c[i + j] + x * y);
            }
        }
        c
    }

    /// `a += c · b` (in place, growing `a` as needed, trimmed).
    pub fn add_scaled(self, a: &mut Vec<u64>, c: u64, b: &[u64]) {
        if c == 0 {
            return;
        }
        if a.len() < b.len() {
            a.resize(b.len(), 0);
        }
        for (x, &y) in a.iter_mut().zip(b) {
            *x = self.reduce(*x + c * y);
        }
        Fp::trim(a);
    }

    /// `a mod b` in place (`b` non-zero).
    pub fn rem_in_place(self, a: &mut Vec<u64>, b: &[u64]) {
        let db = b.len() - 1;
        let inv = self.inv(b[db]);
        while a.len() > db {
            let top = a.len() - 1;
            let t = self.mul(a[top], inv);
            if t != 0 {
                let nt = self.p - t;
                let k = top - db;
                for j in 0..db {
                    a[k + j] = self.reduce(a[k + j] + nt * b[j]);
                }
            }
            a.pop();
            Fp::trim(a);
        }
    }

    /// The quotient `a / b` when the division is exact, else `None`
    /// (`b` non-zero).
    pub fn div_exact(self, a: &[u64], b: &[u64]) -> Option<Vec<u64>> {
        if a.is_empty() {
            return Some(Vec::new());
        }
        if a.len() < b.len() {
            return None;
        }
        let (mut q, r) = self.divrem(a, b);
        // `divrem` trims; an exact quotient keeps its full length.
        q.resize(a.len() + 1 - b.len(), 0);
        r.is_empty().then_some(q)
    }

    /// The monic gcd (`gcd(0, 0) = 0`).
    pub fn gcd(self, a: &[u64], b: &[u64]) -> Vec<u64> {
        let (mut a, mut b) = (a.to_vec(), b.to_vec());
        if a.len() < b.len() {
            std::mem::swap(&mut a, &mut b);
        }
        while !b.is_empty() {
            if b.len() == 1 {
                return vec![1];
            }
            self.rem_in_place(&mut a, &b);
            std::mem::swap(&mut a, &mut b);
        }
        self.make_monic(&mut a);
        a
    }
}

impl Fp {
    /// `a - b`, trimmed.
    pub fn poly_sub(self, a: &[u64], b: &[u64]) -> Vec<u64> {
        let mut c = a.to_vec();
        if c.len() < b.len() {
            c.resize(b.len(), 0);
        }
        for (x, &y) in c.iter_mut().zip(b) {
            *x = self.sub(*x, y);
        }
        Fp::trim(&mut c);
        c
    }

    /// The derivative, trimmed (`p` larger than the degree keeps its degree).
    pub fn derivative(self, a: &[u64]) -> Vec<u64> {
        let mut d: Vec<u64> =
            a.iter().enumerate().skip(1).map(|(k, &c)| self.mul(c, (k as u64) % self.p)).collect();
        Fp::trim(&mut d);
        d
    }

    /// Quotient and remainder of `a / b` (`b` non-zero), both trimmed.
    pub fn divrem(self, a: &[u64], b: &[u64]) -> (Vec<u64>, Vec<u64>) {
        if a.len() < b.len() {
            return (Vec::new(), a.to_vec());
        }
        let db = b.len() - 1;
        let inv = self.inv(b[db]);
        let mut r = a.to_vec();
        let mut q = vec![0u64; a.len() - db];
        for k in (0..q.len()).rev() {
            let t = self.mul(r[k + db], inv);
            q[k] = t;
            if t != 0 {
                let nt = self.p - t;
                for j in 0..db {
                    r[k + j] = self.reduce(r[k + j] + nt * b[j]);
                }
            }
        }
        r.truncate(db);
        Fp::trim(&mut r);
        Fp::trim(&mut q);
        (q, r)
    }

    /// `a · b mod m` (`m` of positive degree).
    pub fn mul_mod(self, a: &[u64], b: &[u64], m: &[u64]) -> Vec<u64> {
        let mut c = self.poly_mul(a, b);
        self.rem_in_place(&mut c, m);
        c
    }

    /// `a^e mod m` by square and multiply (`m` of positive degree; `e` given
    /// by its bits, most significant first is not required: any `BigUint`).
    pub fn pow_mod(self, a: &[u64], e: &num_bigint::BigUint, m: &[u64]) -> Vec<u64> {
        let mut base = a.to_vec();
        self.rem_in_place(&mut base, m);
        let mut acc = vec![1u64];
        let bits = e.bits();
        for i in (0..bits).rev() {
            acc = self.mul_mod(&acc, &acc, m);
            if e.bit(i) {
                acc = self.mul_mod(&acc, &base, m);
            }
        }
        if m.len() == 1 {
            return Vec::new();
        }
        acc
    }

    /// The extended gcd: `(g, s, t)` with `s a + t b = g`, `g` monic
    /// (`a`, `b` not both zero).
    pub fn xgcd(self, a: &[u64], b: &[u64]) -> (Vec<u64>, Vec<u64>, Vec<u64>) {
        let (mut r0, mut r1) = (a.to_vec(), b.to_vec());
        let (mut s0, mut s1) = (vec![1u64], Vec::new());
        let (mut t0, mut t1) = (Vec::new(), vec![1u64]);
        while !r1.is_empty() {
            let (q, r) = self.divrem(&r0, &r1);
            let s2 = self.poly_sub(&s0, &self.poly_mul(&q, &s1));
            let t2 = self.poly_sub(&t0, &self.poly_mul(&q, &t1));
            (r0, r1) = (r1, r);
            (s0, s1) = (s1, s2);
            (t0, t1) = (t1, t2);
        }
        if let Some(&l) = r0.last() {
            let li = self.inv(l);
            self.scale(&mut r0, li);
            self.scale(&mut s0, li);
            self.scale(&mut t0, li);
        }
        (r0, s0, t0)
    }
}

/// Word-size primes below 2^31, largest first.
pub const PRIMES: [u64; 24] = [
    2147483647, 2147483629, 2147483587, 2147483579, 2147483563, 2147483549, 2147483543, 2147483497,
    2147483489, 2147483477, 2147483423, 2147483399, 2147483353, 2147483323, 2147483269, 2147483249,
    2147483237, 2147483179, 2147483171, 2147483137, 2147483123, 2147483077, 2147483069, 2147483059,
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn barrett_reduction_matches_remainder() {
        let f = Fp::new(PRIMES[3]);
        for x in [0u64, 1, f.p - 1, f.p, f.p + 1, u64::MAX, (f.p - 1) * (f.p - 1), 1 << 62] {
            assert_eq!(f.reduce(x), x % f.p, "{x}");
        }
        assert_eq!(f.mul(f.inv(12345), 12345), 1);
    }

    #[test]
    fn gcd_and_exact_division_mod_p() {
        let f = Fp::new(PRIMES[0]);
        // (x + 1)(x + 2) and (x + 1)(x + 3): gcd x + 1.
        let g = [1, 1];
        let a = f.poly_mul(&g, &[2, 1]);
        let b = f.poly_mul(&g, &[3, 1]);
        assert_eq!(f.gcd(&a, &b), vec![1, 1]);
        assert_eq!(f.div_exact(&a, &g), Some(vec![2, 1]));
        assert_eq!(f.div_exact(&a, &[3, 1]), None);
        assert_eq!(f.gcd(&a, &[5]), vec![1]);
    }
}
