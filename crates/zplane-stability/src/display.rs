//! `Display` for the tables and the analysis: the aligned text of
//! [`Table::to_text`](crate::Table::to_text), then the criteria (Jury) and the
//! verdict, as the textbook lays them out. Entries print as the tables hold
//! them (exact values exactly, floats as the table's cells spell them).

use std::fmt;

use crate::coeff::StabCoeff;
use crate::{Analysis, JuryTable, RaibleTable, RouthTable, Table};

impl fmt::Display for Table {
    /// The rows, label column first, right-aligned entries, then the notes.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let t = zplane_stability::jury(&p).unwrap().table();
    /// assert_eq!(t.to_string(), t.to_text());
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_text())
    }
}

/// `holds`, `fails` or `depends` (a symbolic condition).
fn holds(h: Option<bool>) -> &'static str {
    match h {
        Some(true) => "holds",
        Some(false) => "fails",
        None => "depends",
    }
}

impl<C: StabCoeff> fmt::Display for JuryTable<C> {
    /// Jury's array, each criterion with its value and whether it holds, and
    /// the verdict.
    ///
    /// Example 4.5.5 at `K = 2` (by hand: `P(1) = 2`, `P(-1) = 0.8`,
    /// `|0.4| < 1`):
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let text = zplane_stability::jury(&p).unwrap().to_string();
    /// assert!(text.starts_with("row 1  0.4  0.6  1    a_0 … a_2\n"), "{text}");
    /// assert!(text.contains("  P(1) > 0: P(1) = 2 > 0  [holds]\n"), "{text}");
    /// assert!(text.ends_with("  verdict: stable\n"), "{text}");
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.table().to_text())?;
        for c in self.criteria() {
            writeln!(f, "  {}: {}  [{}]", c.text(), c.detail(), holds(c.holds()))?;
        }
        writeln!(f, "  verdict: {}", self.verdict())
    }
}

impl<C: StabCoeff> fmt::Display for RaibleTable<C> {
    /// Raible's array and the verdict.
    ///
    /// Example 4.5.7 (golden `002.4.5.7.raible_rows`: first elements 1, 0.91,
    /// 162/455, 209/810, all positive):
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^3 + 0.7z^2 + 0.5z - 0.3".parse().unwrap();
    /// let text = zplane_stability::raible(&p).unwrap().to_string();
    /// assert!(text.contains("209/810"), "{text}");
    /// assert!(text.ends_with("  verdict: stable\n"), "{text}");
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.table().to_text())?;
        writeln!(f, "  verdict: {}", self.verdict())
    }
}

impl<C: StabCoeff> fmt::Display for RouthTable<C> {
    /// The Routh-Hurwitz array and the verdict.
    ///
    /// `s^2 + 3s + 2 = (s + 1)(s + 2)`: the first column 1, 3, 2 has no sign
    /// change (by hand).
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "s^2 + 3s + 2".parse().unwrap();
    /// let text = zplane_stability::routh(&p).unwrap().to_string();
    /// assert!(text.starts_with("s^2  1  2\ns^1  3  0\ns^0  2"), "{text}");
    /// assert!(text.ends_with("  verdict: stable\n"), "{text}");
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.table().to_text())?;
        writeln!(f, "  verdict: {}", self.verdict())
    }
}

impl<C: StabCoeff> fmt::Display for Analysis<C> {
    /// Every table under its test's name, then the overall verdict; the same
    /// text as [`Analysis::to_text`].
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::{analyze, StabilityOptions};
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let a = analyze(&p, &StabilityOptions::default()).unwrap();
    /// assert_eq!(a.to_string(), a.to_text());
    /// assert!(a.to_string().ends_with("verdict: stable\n"));
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_text())
    }
}
