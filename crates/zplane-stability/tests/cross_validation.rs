//! Jury, Raible and Routh-on-w agree with each other and with the exact root
//! moduli, on polynomials built from chosen exact roots (so the truth is
//! known exactly): real rational roots and conjugate pairs with rational
//! real and imaginary parts, inside, on and outside the unit circle,
//! including moduli `1 ± 10^-12` and repeated roots: 2048 cases of degree
//! 1 to 12 per run, in two tests that run in parallel (about a minute of
//! CPU in the test profile; most of it in the singular arrays of roots on
//! the circle and the rational Routh table).
//!
//! The same polynomials rounded to `f64` go through the float tables, which
//! must either give the exact verdict of the rounded coefficients (every
//! finite `f64` is a binary rational) or say that rounding cannot settle it.

use num_bigint::BigInt;
use proptest::prelude::*;
use zplane_poly::coeff::q_to_f64;
use zplane_poly::{Coeff, Poly, Q};

use zplane_stability::{Count, Verdict, jury, raible, routh_z};

#[derive(Debug, Clone)]
enum Root {
    Real(Q),
    Pair(Q, Q),
}

fn q(n: i64, d: i64) -> Q {
    Q::new(BigInt::from(n), BigInt::from(d))
}

/// `1 + s·10^-12` for `s = ±1`.
fn near_one(s: i64) -> Q {
    Q::from_i64(1) + Q::new(BigInt::from(s), BigInt::from(10).pow(12))
}

fn rational() -> impl Strategy<Value = Q> {
    prop_oneof![
        (-12i64..=12, 1i64..=6).prop_map(|(n, d)| q(n, d)),
        Just(q(1, 1)),
        Just(q(-1, 1)),
        (prop::bool::ANY, prop::bool::ANY).prop_map(|(neg, up)| {
            let x = near_one(if up { 1 } else { -1 });
            if neg { -x } else { x }
        }),
    ]
}

fn root() -> impl Strategy<Value = Root> {
    // Points exactly on the unit circle with rational coordinates, scaled by
    // 1 ± 10^-12 or left alone, and arbitrary rational pairs.
    let circle = prop_oneof![
        Just((q(3, 5), q(4, 5))),
        Just((q(-5, 13), q(12, 13))),
        Just((q(0, 1), q(1, 1))),
        Just((q(-8, 17), q(15, 17))),
        Just((q(1, 2), q(1, 2))),
    ];
    prop_oneof![
        rational().prop_map(Root::Real),
        (circle, 0u8..3).prop_map(|((a, b), k)| {
            let s = match k {
                0 => Q::from_i64(1),
                1 => near_one(1),
                _ => near_one(-1),
            };
            Root::Pair(a * &s, b * &s)
        }),
        ((-6i64..=6, 1i64..=4), (1i64..=6, 1i64..=4))
            .prop_map(|((a, b), (c, d))| Root::Pair(q(a, b), q(c, d))),
    ]
}

/// Roots with repeats (a root may be taken twice), total degree 1..=12.
fn roots() -> impl Strategy<Value = Vec<Root>> {
    prop::collection::vec((root(), 1usize..=2), 1..=10).prop_map(|v| {
        let mut out = Vec::new();
        let mut deg = 0;
        for (r, m) in v {
            let d = match r {
                Root::Real(_) => 1,
                Root::Pair(..) => 2,
            };
            for _ in 0..m {
                if deg + d <= 12 {
                    out.push(r.clone());
                    deg += d;
                }
            }
        }
        out
    })
}

fn build(roots: &[Root], lead: &Q) -> Poly<Q> {
    let mut p = Poly::constant(lead.clone());
    for r in roots {
        let f = match r {
            Root::Real(a) => Poly::from_descending(vec![Q::from_i64(1), -a.clone()]),
            // (z - (a + bj))(z - (a - bj)) = z^2 - 2a z + a^2 + b^2
            Root::Pair(a, b) => Poly::from_descending(vec![
                Q::from_i64(1),
                -(a.clone() * Q::from_i64(2)),
                a.clone() * a.clone() + b.clone() * b.clone(),
            ]),
        };
        p *= f;
    }
    p
}

/// The exact truth: counts from |r|^2 against 1, and whether a boundary root is repeated.
fn truth(roots: &[Root]) -> Verdict {
    let one = Q::from_i64(1);
    let mut c = Count::default();
    let mut boundary: Vec<String> = Vec::new();
    for r in roots {
        let (m2, d, key) = match r {
            Root::Real(a) => (a.clone() * a.clone(), 1, format!("{a}")),
            Root::Pair(a, b) => {
                (a.clone() * a.clone() + b.clone() * b.clone(), 2, format!("{a},{}", b.abs()))
            }
        };
        if m2 > one {
            c.outside += d;
        } else if m2 == one {
            c.on_boundary += d;
            boundary.push(key);
        }
    }
    let n = boundary.len();
    boundary.sort();
    boundary.dedup();
    Verdict::from_count(c, boundary.len() < n)
}

trait Abs {
    fn abs(&self) -> Self;
}
impl Abs for Q {
    fn abs(&self) -> Q {
        num_traits::Signed::abs(self)
    }
}

/// One case: the three exact tests against the truth, and the float tables
/// against the rounded polynomial's exact verdict.
fn check(rs: &[Root], lead: i64) -> Result<(), TestCaseError> {
    let p = build(rs, &Q::from_i64(lead));
    let want = truth(rs);
    let j = jury(&p).unwrap();
    let r = raible(&p).unwrap();
    let h = routh_z(&p).unwrap();
    prop_assert_eq!(j.verdict(), &want, "jury on {}", p);
    prop_assert_eq!(r.verdict(), &want, "raible on {}", p);
    prop_assert_eq!(h.verdict(), &want, "routh on {}", p);

    // In f64: agree with the rounded polynomial's exact verdict, or say
    // it is too close to call.
    let pf = p.map(q_to_f64);
    let committed: Vec<Verdict> = [
        jury(&pf).unwrap().verdict().clone(),
        raible(&pf).unwrap().verdict().clone(),
        routh_z(&pf).unwrap().verdict().clone(),
    ]
    .into_iter()
    .filter(|v| !matches!(v, Verdict::TooCloseToCall { .. }))
    .collect();
    if !committed.is_empty() {
        let lifted = pf.map(|x| Q::from_float(*x).unwrap());
        let exact = raible(&lifted).unwrap().verdict().clone();
        for v in &committed {
            prop_assert_eq!(v, &exact, "f64 on {}", pf);
        }
    }
    Ok(())
}

// 2048 cases per run, as two tests of 1024 that the test harness runs side by
// side (each draws its own random cases).
proptest! {
    #![proptest_config(ProptestConfig { cases: 1024, ..ProptestConfig::default() })]

    #[test]
    fn three_tests_agree_with_the_roots(rs in roots(), lead in prop_oneof![Just(1i64), Just(-2), Just(3)]) {
        check(&rs, lead)?;
    }

    #[test]
    fn three_tests_agree_with_the_roots_again(rs in roots(), lead in prop_oneof![Just(1i64), Just(-2), Just(3)]) {
        check(&rs, lead)?;
    }
}
