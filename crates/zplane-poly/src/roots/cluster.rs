//! The crate's one root-clustering rule: which computed roots are one
//! multiple root (see [`RootOptions::cluster`](super::RootOptions::cluster)).

use num_complex::Complex64;

use super::compensated::backward_error;
use super::horner::abs_fast;
use super::polish::newton_polish;
use super::{C64, Root};
use crate::coeff::Tol;

/// The default candidate distance of the clustering rule (see
/// [`RootOptions::cluster`](super::RootOptions::cluster)).
pub const CLUSTER_TOL: Tol = Tol { abs: 0.0, rel: 2e-2 };

/// Whether two of the computed roots `z` are candidates for one multiple
/// root under the clustering rule's distance `tol` (see
/// [`RootOptions::cluster`](super::RootOptions::cluster)): the test a caller
/// runs before deciding multiplicities another way (for example exactly).
///
/// # Examples
/// ```
/// use num_complex::Complex64;
/// use zplane_poly::roots::{CLUSTER_TOL, has_cluster_candidates};
/// let c = |x: f64| Complex64::new(x, 0.0);
/// assert!(has_cluster_candidates(&[c(1.0), c(1.003), c(-2.0)], CLUSTER_TOL));
/// assert!(!has_cluster_candidates(&[c(1.0), c(1.5)], CLUSTER_TOL));
/// ```
#[must_use]
pub fn has_cluster_candidates(z: &[Complex64], tol: Tol) -> bool {
    let size: Vec<f64> = z.iter().map(|&x| abs_fast(x)).collect();
    for i in 0..z.len() {
        for j in i + 1..z.len() {
            let r = tol.abs + tol.rel * size[i].max(size[j]);
            if (z[i] - z[j]).norm_sqr() <= r * r {
                return true;
            }
        }
    }
    false
}

/// Groups computed roots into multiple roots (see [`RootOptions::cluster`](super::RootOptions::cluster)).
pub(super) fn cluster(a: &[C64], z: &[C64], tol: Tol) -> Vec<Root> {
    let n = z.len();
    if tol.abs == 0.0 && tol.rel == 0.0 {
        return z.iter().map(|&value| Root { value, multiplicity: 1 }).collect();
    }
    // Single-linkage components under the distance threshold.
    let mut comp: Vec<usize> = (0..n).collect();
    fn find(c: &mut [usize], i: usize) -> usize {
        let mut r = i;
        while c[r] != r {
            r = c[r];
        }
        c[i] = r;
        r
    }
    let moduli: Vec<f64> = z.iter().map(|&x| abs_fast(x)).collect();
    let mut joined = false;
    for i in 0..n {
        for j in i + 1..n {
            let d2 = (z[i] - z[j]).norm_sqr();
            let r = tol.abs + tol.rel * moduli[i].max(moduli[j]);
            if d2 <= r * r {
                let (ri, rj) = (find(&mut comp, i), find(&mut comp, j));
                if ri != rj {
                    comp[ri] = rj;
                    joined = true;
                }
            }
        }
    }
    if !joined {
        return z.iter().map(|&value| Root { value, multiplicity: 1 }).collect();
    }
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut root_of: Vec<Option<usize>> = vec![None; n];
    for i in 0..n {
        let r = find(&mut comp, i);
        match root_of[r] {
            Some(g) => groups[g].push(i),
            None => {
                root_of[r] = Some(groups.len());
                groups.push(vec![i]);
            }
        }
    }
    let deg = a.len() - 1;
    let accept = 64.0 * deg as f64 * f64::EPSILON;
    let mut out = Vec::new();
    for g in groups {
        if g.len() == 1 {
            out.push(Root { value: z[g[0]], multiplicity: 1 });
            continue;
        }
        let c = refine_multiple(a, g.iter().map(|&i| z[i]).sum::<C64>() / g.len() as f64, g.len());
        if backward_error(a, c) <= accept {
            out.push(Root { value: c, multiplicity: g.len() });
        } else {
            out.extend(g.iter().map(|&i| Root { value: z[i], multiplicity: 1 }));
        }
    }
    out
}

/// Refines the centroid `c` of a cluster of `m` roots as a simple root of
/// `p^(m-1)` (Newton, compensated evaluation): the pseudozero cluster of an
/// `m`-fold root can sit anywhere in a disk of radius about `ε^(1/m)`, but its
/// `(m-1)`-th derivative has a simple, well-conditioned root there.
pub(super) fn refine_multiple(a: &[C64], c: C64, m: usize) -> C64 {
    let n = a.len() - 1;
    if m < 2 || m > n {
        return c;
    }
    // b = p^(m-1): b_k = a_{k+m-1} (k+1)(k+2)…(k+m-1).
    let b: Vec<C64> = (0..=n - (m - 1))
        .map(|k| a[k + m - 1] * (1..m).map(|i| (k + i) as f64).product::<f64>())
        .collect();
    let mut c = c;
    for _ in 0..8 {
        let next = newton_polish(&b, c);
        if next == c {
            break;
        }
        c = next;
    }
    c
}
