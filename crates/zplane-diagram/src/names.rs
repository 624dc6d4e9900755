//! Polynomials and ratios in named symbols as presentation trees, the
//! textbook's way.
//!
//! One builder serves three levels: inside an atom's name, where block
//! names are concatenated ([`Expr::Concat`]: `GH`, `1 + G1H`), and in s- and
//! z-domain results, where each factor carries its argument
//! (`G(z)R(z)/(1 + GH(z))`). Every name is a symbol of the tree, so LaTeX
//! and MathML come from the one renderer (`G_{1}`,
//! `<msub><mi>G</mi><mn>1</mn></msub>`). Term order is
//! deterministic: the constant term first, then by degree, then by the
//! factors' natural order (`G2` before `G10`); within a term, powers of `z`
//! come first, then atoms and digital blocks by name, then atoms holding an
//! input (`G2(z)RG1(z)`).

use std::cmp::Ordering;

use num_traits::{One, Signed, Zero};
use zplane_poly::Q;
use zplane_poly::expr::Expr;
use zplane_sym::{MPoly, Symbol};

/// How a symbol prints.
#[derive(Debug, Clone)]
pub(crate) struct Factor {
    /// 0: a power of z; 1: an ordinary factor; 2: a factor holding an input.
    pub(crate) class: u8,
    pub(crate) key: Vec<Chunk>,
    /// The name as text, for ordering (`G1`, `GH`, `[G/(1 + GH)]`).
    pub(crate) text: String,
    /// The name as a presentation tree, without `(z)`.
    pub(crate) expr: Expr,
    pub(crate) is_z: bool,
}

impl Factor {
    /// An ordinary factor (class 1) printed as the block or signal name
    /// `name`: ordered by [`natural_key`], a symbol of the tree (`G1` is
    /// `G_{1}` in LaTeX).
    pub(crate) fn named(name: String) -> Factor {
        Factor {
            class: 1,
            key: natural_key(&name),
            expr: Expr::symbol(&name),
            text: name,
            is_z: false,
        }
    }
}

/// A piece of a name for natural ordering (`G2 < G10`).
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Chunk {
    Num(u64),
    Text(String),
}

pub(crate) fn natural_key(name: &str) -> Vec<Chunk> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut digits = false;
    let flush = |cur: &mut String, digits: bool, out: &mut Vec<Chunk>| {
        if cur.is_empty() {
            return;
        }
        if digits {
            out.push(Chunk::Num(cur.parse().unwrap_or(u64::MAX)));
        } else {
            out.push(Chunk::Text(std::mem::take(cur)));
        }
        cur.clear();
    };
    for c in name.chars() {
        let d = c.is_ascii_digit();
        if d != digits {
            flush(&mut cur, digits, &mut out);
            digits = d;
        }
        cur.push(c);
    }
    flush(&mut cur, digits, &mut out);
    out
}

pub(crate) fn natural_cmp(a: &str, b: &str) -> Ordering {
    natural_key(a).cmp(&natural_key(b)).then_with(|| a.cmp(b))
}

/// A term with signed exponents (after shifting powers of z).
#[derive(Debug, Clone)]
pub(crate) struct Term {
    pub(crate) coeff: Q,
    /// (factor index into the table, exponent), sorted for printing.
    pub(crate) factors: Vec<(usize, i32)>,
}

/// Style of one printing level.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Level {
    /// Inside an atom name: factors concatenated, no `(z)`.
    Atom,
    /// A continuous expression: factors carry `(s)`.
    S,
    /// A z-domain expression.
    Z,
}

/// A table of the symbols of a polynomial, with their print forms.
pub(crate) struct Table<'a> {
    pub(crate) lookup: &'a dyn Fn(Symbol) -> Factor,
}

impl Table<'_> {
    /// Converts a polynomial into printable terms, collecting factor infos.
    pub(crate) fn terms(&self, p: &MPoly, infos: &mut Vec<(Symbol, Factor)>) -> Vec<Term> {
        p.terms()
            .iter()
            .map(|(m, c)| {
                let factors = m
                    .factors()
                    .iter()
                    .map(|&(s, e)| {
                        let i = match infos.iter().position(|(t, _)| *t == s) {
                            Some(i) => i,
                            None => {
                                infos.push((s, (self.lookup)(s)));
                                infos.len() - 1
                            }
                        };
                        (i, i32::try_from(e).unwrap_or(i32::MAX))
                    })
                    .collect();
                Term { coeff: c.clone(), factors }
            })
            .collect()
    }
}

fn factor_order(infos: &[(Symbol, Factor)], a: usize, b: usize) -> Ordering {
    let (fa, fb) = (&infos[a].1, &infos[b].1);
    fa.class.cmp(&fb.class).then_with(|| fa.key.cmp(&fb.key)).then_with(|| fa.text.cmp(&fb.text))
}

fn sort_term(t: &mut Term, infos: &[(Symbol, Factor)]) {
    t.factors.retain(|&(_, e)| e != 0);
    t.factors.sort_by(|a, b| factor_order(infos, a.0, b.0));
}

fn degree(t: &Term, infos: &[(Symbol, Factor)]) -> i64 {
    t.factors.iter().filter(|(i, _)| !infos[*i].1.is_z).map(|&(_, e)| i64::from(e.abs())).sum()
}

fn term_order(a: &Term, b: &Term, infos: &[(Symbol, Factor)]) -> Ordering {
    let da = degree(a, infos);
    let db = degree(b, infos);
    let za: i32 = a.factors.iter().filter(|(i, _)| infos[*i].1.is_z).map(|&(_, e)| -e).sum();
    let zb: i32 = b.factors.iter().filter(|(i, _)| infos[*i].1.is_z).map(|&(_, e)| -e).sum();
    da.cmp(&db).then(za.cmp(&zb)).then_with(|| {
        let ka: Vec<_> = a.factors.iter().map(|&(i, e)| (&infos[i].1.key, e)).collect();
        let kb: Vec<_> = b.factors.iter().map(|&(i, e)| (&infos[i].1.key, e)).collect();
        ka.cmp(&kb)
    })
}

pub(crate) fn sort_terms(terms: &mut [Term], infos: &[(Symbol, Factor)]) {
    for t in terms.iter_mut() {
        sort_term(t, infos);
    }
    terms.sort_by(|a, b| term_order(a, b, infos));
}

/// Shifts powers of z (symbols flagged `is_z`) by `-shift` in every term.
fn shift_z(terms: &mut [Term], infos: &[(Symbol, Factor)], shift: i32) {
    for t in terms.iter_mut() {
        let mut found = false;
        for f in t.factors.iter_mut() {
            if infos[f.0].1.is_z {
                f.1 -= shift;
                found = true;
            }
        }
        if !found && shift != 0 {
            if let Some(zi) = infos.iter().position(|(_, f)| f.is_z) {
                t.factors.push((zi, -shift));
            }
        }
    }
}

fn scale(terms: &mut [Term], c: &Q) {
    for t in terms.iter_mut() {
        t.coeff = &t.coeff * c;
    }
}

/// A normalised, printable ratio `num/den`.
pub(crate) struct Ratio {
    pub(crate) num: Vec<Term>,
    pub(crate) den: Vec<Term>,
    pub(crate) infos: Vec<(Symbol, Factor)>,
}

impl Ratio {
    /// Builds the printable form of `num/den`: powers of z shifted so that
    /// the highest is `z^0` (the textbook's z^-1 form), the denominator's
    /// constant term made 1 when it has one (else its first term made
    /// positive), terms in canonical order.
    pub(crate) fn new(num: &MPoly, den: &MPoly, table: &Table<'_>) -> Ratio {
        let mut infos = Vec::new();
        let mut n = table.terms(num, &mut infos);
        let mut d = table.terms(den, &mut infos);
        if infos.iter().any(|(_, f)| f.is_z) {
            let zexp = |t: &Term| -> i32 {
                t.factors.iter().filter(|(i, _)| infos[*i].1.is_z).map(|&(_, e)| e).sum()
            };
            let shift = n.iter().chain(d.iter()).map(zexp).max().unwrap_or(0);
            shift_z(&mut n, &infos, shift);
            shift_z(&mut d, &infos, shift);
        }
        sort_terms(&mut n, &infos);
        sort_terms(&mut d, &infos);
        let norm = d
            .iter()
            .find(|t| t.factors.is_empty())
            .map(|t| t.coeff.clone())
            .or_else(|| d.first().map(|t| t.coeff.abs()));
        if let Some(c) = norm {
            if !c.is_zero() && !c.is_one() {
                let inv = Q::one() / c;
                scale(&mut n, &inv);
                scale(&mut d, &inv);
            }
        }
        Ratio { num: n, den: d, infos }
    }

    fn den_is_one(&self) -> bool {
        self.den.len() == 1 && self.den[0].factors.is_empty() && self.den[0].coeff.is_one()
    }

    /// The ratio as a presentation tree at `level` (`G(z)R(z)/(1 + GH(z))`,
    /// `\frac{..}{..}` in LaTeX): sums of terms, each its exact coefficient
    /// times its factors, over the denominator unless that is 1.
    pub(crate) fn to_expr(&self, level: Level) -> Expr {
        let n = sum_expr(&self.num, &self.infos, level);
        if self.den_is_one() {
            return n;
        }
        Expr::frac(n, sum_expr(&self.den, &self.infos, level))
    }
}

/// A factor to a power: `z^-1`, `G(z)`, `GH(z)^2`, `G^2` inside an atom's name.
fn factor_expr(f: &Factor, e: i32, level: Level) -> Expr {
    if f.is_z {
        return Expr::pow(Expr::symbol("z"), i64::from(e));
    }
    let name = f.expr.clone();
    let base = match level {
        Level::Atom => name,
        Level::S => Expr::apply_expr(name, vec![Expr::symbol("s")]),
        Level::Z => Expr::apply_expr(name, vec![Expr::symbol("z")]),
    };
    Expr::pow(base, i64::from(e))
}

/// One term: its exact coefficient times its factors; inside an atom's name
/// the factors and the coefficient's magnitude are concatenated (`2GH`),
/// the sign put before.
fn term_expr(t: &Term, infos: &[(Symbol, Factor)], level: Level) -> Expr {
    let factors = t.factors.iter().map(|&(i, e)| factor_expr(&infos[i].1, e, level));
    if level != Level::Atom {
        let mut f = vec![Expr::exact(t.coeff.clone())];
        f.extend(factors);
        return Expr::product(f);
    }
    let c = t.coeff.abs();
    let mut parts = Vec::new();
    if !c.is_one() || t.factors.is_empty() {
        parts.push(Expr::exact(c));
    }
    parts.extend(factors);
    let m = Expr::concat(parts, false);
    if t.coeff.is_negative() { m.negate() } else { m }
}

/// A sum of terms, `1 + GH(z)` (`1 + GH` inside an atom's name); `0` when
/// empty.
pub(crate) fn sum_expr(terms: &[Term], infos: &[(Symbol, Factor)], level: Level) -> Expr {
    Expr::sum(terms.iter().map(|t| term_expr(t, infos, level)).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn natural_order_puts_g2_before_g10() {
        assert_eq!(natural_cmp("G2", "G10"), Ordering::Less);
        assert_eq!(natural_cmp("G", "H"), Ordering::Less);
        assert_eq!(natural_cmp("G1", "G"), Ordering::Greater);
    }
}
