//! Sparse linear equations `x_k = Σ_w a_kw x_w + Σ_c b_kc col_c` over exact
//! symbolic rational functions, solved by Gauss–Jordan node elimination.
//!
//! This is the signal-flow-graph reduction of the textbook's block-diagram
//! algebra: eliminating a node substitutes its equation into every equation
//! that reads it, and a self-loop `x_k = a x_k + …` becomes
//! `x_k = (…)/(1 - a)`. Processing the nodes in signal-flow order keeps the
//! fill small: a node on a chain is substituted once, and only the nodes on
//! a loop see its gain. Coefficients are [`RatFn`]s, so every step is exact
//! and cancelled to lowest terms.

use std::collections::BTreeMap;

use zplane_sym::RatFn;

/// One equation `x_k = Σ vars[w] x_w + Σ rhs[c] col_c`.
#[derive(Debug, Clone, Default)]
pub(crate) struct LinEq {
    pub(crate) vars: BTreeMap<usize, RatFn>,
    pub(crate) rhs: BTreeMap<usize, RatFn>,
}

fn add_into(map: &mut BTreeMap<usize, RatFn>, key: usize, value: RatFn) {
    if value.is_zero_value() {
        return;
    }
    match map.get_mut(&key) {
        Some(v) => {
            let s = &*v + &value;
            if s.is_zero_value() {
                map.remove(&key);
            } else {
                *v = s;
            }
        }
        None => {
            map.insert(key, value);
        }
    }
}

impl LinEq {
    pub(crate) fn add_var(&mut self, w: usize, a: RatFn) {
        add_into(&mut self.vars, w, a);
    }

    pub(crate) fn add_rhs(&mut self, c: usize, b: RatFn) {
        add_into(&mut self.rhs, c, b);
    }
}

/// Solves the system in place: afterwards every equation has no `vars`, so
/// `eqs[k].rhs` expresses `x_k` in the columns. `order` lists each variable
/// once (the elimination order).
///
/// # Errors
/// The variable whose self-loop gain is exactly 1 (`x = x + …`), which
/// makes the system singular.
pub(crate) fn solve(eqs: &mut [LinEq], order: &[usize]) -> Result<(), usize> {
    let one = RatFn::one_value();
    for &k in order {
        if let Some(a) = eqs[k].vars.remove(&k) {
            let d = &one - &a;
            let inv = d.checked_inv().map_err(|_| k)?;
            for v in eqs[k].vars.values_mut() {
                *v = &*v * &inv;
            }
            for v in eqs[k].rhs.values_mut() {
                *v = &*v * &inv;
            }
        }
        let pivot = eqs[k].clone();
        for (j, eq) in eqs.iter_mut().enumerate() {
            if j == k {
                continue;
            }
            let Some(c) = eq.vars.remove(&k) else { continue };
            for (w, a) in &pivot.vars {
                eq.add_var(*w, &c * a);
            }
            for (col, b) in &pivot.rhs {
                eq.add_rhs(*col, &c * b);
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_loop_closes_to_the_textbook_fraction() {
        // x0 = col0 - H x1, x1 = G x0  =>  x1 = G/(1 + G H) col0.
        let g = RatFn::symbol("G");
        let h = RatFn::symbol("H");
        let mut eqs = vec![LinEq::default(), LinEq::default()];
        eqs[0].add_rhs(0, RatFn::one_value());
        eqs[0].add_var(1, -&h);
        eqs[1].add_var(0, g.clone());
        solve(&mut eqs, &[0, 1]).unwrap();
        let expect = &g / &(&RatFn::one_value() + &(&g * &h));
        assert_eq!(eqs[1].rhs[&0], expect);
        assert!(eqs[0].vars.is_empty() && eqs[1].vars.is_empty());
    }

    #[test]
    fn a_unit_self_loop_is_singular() {
        let mut eqs = vec![LinEq::default()];
        eqs[0].add_var(0, RatFn::one_value());
        assert_eq!(solve(&mut eqs, &[0]), Err(0));
    }
}
