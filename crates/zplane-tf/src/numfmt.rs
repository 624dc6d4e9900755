//! Number printing for the forms: the styles the forms ask for, spelled by
//! the one number formatter of [`zplane_poly::expr`] (significant digits or
//! decimal places, the seeds' scientific notations `7.3168e-05`,
//! `1.867×10^-4`, LaTeX `1.867 \times 10^{-4}`, exact values exactly).
//! Coefficients and terms are not printed here: they render from the
//! presentation tree, whose one rule spaces a coefficient and what it
//! multiplies.

use zplane_poly::expr::NumFormat;
pub use zplane_poly::expr::{Digits, SciStyle};

/// A complete number style.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct NumStyle {
    pub(crate) digits: Option<Digits>,
    pub(crate) sci: SciStyle,
    pub(crate) latex: bool,
}

impl NumStyle {
    pub(crate) fn new(digits: Option<Digits>, sci: SciStyle, latex: bool) -> Self {
        NumStyle { digits, sci, latex }
    }

    /// The number format of the style: shortest digits are scientific
    /// outside `[1e-3, 1e6)`, as significant digits are.
    pub(crate) fn format(&self) -> NumFormat {
        match self.digits {
            None => NumFormat { fixed: (-3, 6), sci: self.sci, ..NumFormat::default() },
            d => NumFormat::with_digits(d).sci(self.sci),
        }
    }
}

/// An `f64` in the given style.
pub(crate) fn real(x: f64, st: &NumStyle) -> String {
    let t = zplane_poly::expr::format_real(x, &st.format());
    if st.latex {
        format!("{}{}", if t.negative { "-" } else { "" }, t.magnitude_latex())
    } else {
        t.text(st.sci)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn st(d: Option<Digits>) -> NumStyle {
        NumStyle::new(d, SciStyle::E, false)
    }

    #[test]
    fn seed_spellings() {
        // Golden 001.P5.db_dist_w: Kb = 7.316798779e-05, wA = 635.5120864.
        let s5 = st(Some(Digits::Significant(5)));
        assert_eq!(real(7.316798779e-05, &s5), "7.3168e-05");
        assert_eq!(real(635.5120864, &s5), "635.51");
        assert_eq!(real(10000.0, &s5), "10000");
        assert_eq!(real(0.05, &s5), "0.05");
        assert_eq!(real(-6.196023523e-4, &s5), "-6.1960e-04");
        // Golden 001.P1.CLP: 2.700981024 (z - 0.880492433)/(z - 1).
        let d4 = st(Some(Digits::Decimals(4)));
        assert_eq!(real(2.700981024, &d4), "2.7010");
        assert_eq!(real(0.880492433, &d4), "0.8805");
        assert_eq!(real(1.0 + 1e-15, &d4), "1");
        assert_eq!(real(-1e-9, &d4), "0");
        // Golden 000.A1.KT_T2_over_2Jm: 1.8666...e-4, printed 1.867×10^-4.
        let t4 = NumStyle::new(Some(Digits::Significant(4)), SciStyle::Times, false);
        assert_eq!(real(7.0 / 37500.0, &t4), "1.867×10^-4");
        let l4 = NumStyle::new(Some(Digits::Significant(4)), SciStyle::Times, true);
        assert_eq!(real(7.0 / 37500.0, &l4), "1.867 \\times 10^{-4}");
    }
}
