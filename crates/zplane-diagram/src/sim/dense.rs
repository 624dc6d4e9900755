//! Small dense real matrices for the simulation: row-major storage, products,
//! and an LU factorization with partial pivoting that reports a singular
//! matrix instead of dividing by a zero pivot.
//!
//! The simulation's matrices are small (the states of a few blocks, one row
//! per sampled signal) and are factored once per run, so a plain
//! implementation is enough; faer is used only for the matrix exponential.

use faer::Mat;

/// A row-major dense `rows × cols` matrix.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Dense {
    rows: usize,
    cols: usize,
    data: Vec<f64>,
}

impl Dense {
    /// The zero matrix.
    pub(crate) fn zeros(rows: usize, cols: usize) -> Self {
        Dense { rows, cols, data: vec![0.0; rows * cols] }
    }

    /// A matrix from a function of the position.
    pub(crate) fn from_fn(rows: usize, cols: usize, f: impl Fn(usize, usize) -> f64) -> Self {
        let mut m = Dense::zeros(rows, cols);
        for i in 0..rows {
            for j in 0..cols {
                m[(i, j)] = f(i, j);
            }
        }
        m
    }

    /// Copies a faer matrix.
    pub(crate) fn from_faer(a: &Mat<f64>) -> Self {
        Dense::from_fn(a.nrows(), a.ncols(), |i, j| a[(i, j)])
    }

    /// Row `i` as a slice.
    pub(crate) fn row(&self, i: usize) -> &[f64] {
        &self.data[i * self.cols..(i + 1) * self.cols]
    }

    /// The product `self · other`.
    ///
    /// # Panics
    /// When the inner dimensions differ (an internal invariant).
    pub(crate) fn mul(&self, other: &Dense) -> Dense {
        assert_eq!(self.cols, other.rows, "inner dimensions of a product");
        let mut out = Dense::zeros(self.rows, other.cols);
        for i in 0..self.rows {
            for k in 0..self.cols {
                let a = self[(i, k)];
                if a == 0.0 {
                    continue;
                }
                for j in 0..other.cols {
                    out.data[i * other.cols + j] += a * other.data[k * other.cols + j];
                }
            }
        }
        out
    }

    /// `self + other`.
    ///
    /// # Panics
    /// When the shapes differ (an internal invariant).
    pub(crate) fn add(&self, other: &Dense) -> Dense {
        assert_eq!((self.rows, self.cols), (other.rows, other.cols), "shapes of a sum");
        let data = self.data.iter().zip(&other.data).map(|(a, b)| a + b).collect();
        Dense { rows: self.rows, cols: self.cols, data }
    }

    /// `y += self · x` for a vector `x` of length `cols`.
    pub(crate) fn mul_vec_add(&self, x: &[f64], y: &mut [f64]) {
        for (i, yi) in y.iter_mut().enumerate().take(self.rows) {
            let r = self.row(i);
            *yi += r.iter().zip(x).map(|(a, b)| a * b).sum::<f64>();
        }
    }

    /// `self · x` for a vector `x` of length `cols`.
    pub(crate) fn mul_vec(&self, x: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; self.rows];
        self.mul_vec_add(x, &mut y);
        y
    }

    /// The columns `range` as a new matrix.
    pub(crate) fn columns(&self, range: std::ops::Range<usize>) -> Dense {
        Dense::from_fn(self.rows, range.len(), |i, j| self[(i, range.start + j)])
    }

    /// The largest absolute entry (0 for an empty matrix).
    pub(crate) fn max_abs(&self) -> f64 {
        self.data.iter().fold(0.0, |m, x| m.max(x.abs()))
    }
}

impl std::ops::Index<(usize, usize)> for Dense {
    type Output = f64;
    fn index(&self, (i, j): (usize, usize)) -> &f64 {
        &self.data[i * self.cols + j]
    }
}

impl std::ops::IndexMut<(usize, usize)> for Dense {
    fn index_mut(&mut self, (i, j): (usize, usize)) -> &mut f64 {
        &mut self.data[i * self.cols + j]
    }
}

/// An LU factorization `P A = L U` of a square matrix.
#[derive(Debug, Clone)]
pub(crate) struct Lu {
    lu: Dense,
    perm: Vec<usize>,
}

/// The matrix was singular: the elimination found no usable pivot in this
/// column (0-based).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Singular {
    pub(crate) column: usize,
}

impl Lu {
    /// Factors `a` with partial pivoting. A pivot whose magnitude is at most
    /// `n · 64 ε` times the largest entry of `a` counts as zero: the
    /// matrices factored here are `I - M` for interconnection gains `M`, and
    /// an exactly cancelling loop gain (`1 - 1`) leaves a rounding-level pivot.
    pub(crate) fn new(a: &Dense) -> Result<Lu, Singular> {
        let n = a.rows;
        assert_eq!(n, a.cols, "LU of a non-square matrix");
        let tol = (n.max(1) as f64) * 64.0 * f64::EPSILON * a.max_abs().max(1.0);
        let mut lu = a.clone();
        let mut perm: Vec<usize> = (0..n).collect();
        for k in 0..n {
            let (p, big) = (k..n)
                .map(|i| (i, lu[(i, k)].abs()))
                .fold((k, -1.0), |best, c| if c.1 > best.1 { c } else { best });
            if big <= tol {
                return Err(Singular { column: k });
            }
            if p != k {
                for j in 0..n {
                    lu.data.swap(k * n + j, p * n + j);
                }
                perm.swap(k, p);
            }
            let pivot = lu[(k, k)];
            for i in k + 1..n {
                let f = lu[(i, k)] / pivot;
                lu[(i, k)] = f;
                if f != 0.0 {
                    for j in k + 1..n {
                        let v = lu[(k, j)];
                        lu[(i, j)] -= f * v;
                    }
                }
            }
        }
        Ok(Lu { lu, perm })
    }

    /// Solves `A x = b`.
    pub(crate) fn solve(&self, b: &[f64]) -> Vec<f64> {
        let n = self.lu.rows;
        let mut x: Vec<f64> = self.perm.iter().map(|&p| b[p]).collect();
        for i in 0..n {
            let r = self.lu.row(i);
            let s: f64 = (0..i).map(|j| r[j] * x[j]).sum();
            x[i] -= s;
        }
        for i in (0..n).rev() {
            let r = self.lu.row(i);
            let s: f64 = (i + 1..n).map(|j| r[j] * x[j]).sum();
            x[i] = (x[i] - s) / r[i];
        }
        x
    }

    /// The inverse `A^{-1}`.
    pub(crate) fn inverse(&self) -> Dense {
        let n = self.lu.rows;
        let mut inv = Dense::zeros(n, n);
        let mut e = vec![0.0; n];
        for j in 0..n {
            e.iter_mut().for_each(|x| *x = 0.0);
            e[j] = 1.0;
            let col = self.solve(&e);
            for (i, v) in col.into_iter().enumerate() {
                inv[(i, j)] = v;
            }
        }
        inv
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solve_matches_a_hand_computed_system() {
        // [[0, 2], [1, 1]] x = [4, 3] has x = [1, 2] (needs a row swap).
        let a = Dense::from_fn(2, 2, |i, j| [[0.0, 2.0], [1.0, 1.0]][i][j]);
        let lu = Lu::new(&a).unwrap();
        let x = lu.solve(&[4.0, 3.0]);
        assert!((x[0] - 1.0).abs() < 1e-15 && (x[1] - 2.0).abs() < 1e-15);
        let inv = lu.inverse();
        let id = a.mul(&inv);
        assert!(
            id.add(&Dense::from_fn(2, 2, |i, j| if i == j { -1.0 } else { 0.0 })).max_abs() < 1e-15
        );
    }

    #[test]
    fn singular_matrix_is_reported() {
        // 1 - 1 = 0: a unity loop gain around a sum, the algebraic-loop case.
        let a = Dense::from_fn(2, 2, |i, j| [[1.0, -1.0], [-1.0, 1.0]][i][j]);
        assert_eq!(Lu::new(&a).unwrap_err(), Singular { column: 1 });
    }
}
