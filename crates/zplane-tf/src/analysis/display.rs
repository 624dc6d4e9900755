//! `Display` for the analysis results: margins, step figures of merit and the
//! root locus, in short textbook-like lines.
//!
//! Numbers print in the analysis' style of the one number formatter,
//! [`zplane_poly::expr::format_real`] (the style [`Num`] uses):
//! exact values exactly (decimals where finite, `p/q` otherwise), floats with
//! six significant digits, or as many as the formatter's precision asks
//! (`format!("{m:.4}")`). Frequencies are in rad/s, angles in degrees, times
//! in samples with seconds beside them.

use std::fmt;

use num_complex::Complex64;
use zplane_poly::FieldCoeff;
use zplane_poly::expr::{ComplexStyle, Expr};

use super::freq::Margins;
use super::num::{Num, fmt_sig, sig_format};
use super::response::StepInfo;
use super::rlocus::{BreakKind, LocusPoint, RootLocus};

impl fmt::Display for Margins {
    /// Two lines: the gain margin and its phase crossover, the phase margin
    /// and its gain crossover; a missing margin says why.
    ///
    /// `2/(s - 1)`: `G(0) = -2`, so the gain margin is `1/2` (-6.0206 dB) at
    /// `ω = 0`; `|G| = 1` at `ω = √3` where `∠G = -120°` (by hand).
    /// ```
    /// use zplane_tf::{analysis::{margins, MarginOptions}, Tf, S};
    /// let m = margins(&Tf::<S, f64>::parse("2/(s - 1)", S)?, MarginOptions::default())?;
    /// assert_eq!(
    ///     m.to_string(),
    ///     "gain margin -6.0206 dB at ω = 0 rad/s\nphase margin 60° at ω = 1.73205 rad/s"
    /// );
    /// assert_eq!(format!("{m:.3}").lines().last(), Some("phase margin 60° at ω = 1.73 rad/s"));
    /// // A constant gain of 1/2 never reaches |G| = 1 and is real everywhere.
    /// let m = margins(&Tf::<S, f64>::parse("0.5", S)?, MarginOptions::default())?;
    /// assert_eq!(
    ///     m.to_string(),
    ///     "gain margin: none (G is real at every frequency)\n\
    ///      phase margin: none (|G| = 1 at no frequency)"
    /// );
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let d = f.precision().unwrap_or(6);
        match (self.gain_margin_db, self.phase_crossover) {
            (Some(gm), Some(w)) => {
                write!(f, "gain margin {} dB at ω = {} rad/s", fmt_sig(gm, d), fmt_sig(w, d))?;
            }
            _ if self.real_on_axis => {
                f.write_str("gain margin: none (G is real at every frequency)")?
            }
            (None, Some(w)) => {
                write!(
                    f,
                    "gain margin: none (G = 0 at the phase crossover ω = {} rad/s)",
                    fmt_sig(w, d)
                )?;
            }
            _ => f.write_str("gain margin: none (the phase reaches -180° at no frequency)")?,
        }
        f.write_str("\n")?;
        match (self.phase_margin_deg, self.gain_crossover) {
            (Some(pm), Some(w)) => {
                write!(f, "phase margin {}° at ω = {} rad/s", fmt_sig(pm, d), fmt_sig(w, d))
            }
            _ if self.unit_gain => f.write_str("phase margin: none (|G| = 1 at every frequency)"),
            _ => f.write_str("phase margin: none (|G| = 1 at no frequency)"),
        }
    }
}

impl fmt::Display for StepInfo {
    /// Four lines: the steady state, the overshoot and peak, the rise time and
    /// the settling time, in samples and seconds.
    ///
    /// Example 4.3.5 (golden `002.4.3.5`): `y(k) = 1 - 0.9^k`, `T = 0.1`, rises
    /// from 10 % (`k = 1`) to 90 % (`k = 22`) in 21 samples and stays within 2 %
    /// from `k = 38`, since `0.9^37 > 0.02 > 0.9^38` (by hand).
    /// ```
    /// use zplane_tf::{analysis::{step_info, StepInfoOptions}, Tf, Z};
    /// let g = Tf::<Z, f64>::parse("0.1/(z - 0.9)", Z::new(0.1))?;
    /// let s = step_info(&g, StepInfoOptions::default())?;
    /// let text = s.to_string();
    /// let lines: Vec<&str> = text.lines().collect();
    /// assert_eq!(lines[0], "steady state 1");
    /// assert_eq!(lines[2], "rise time 21 samples (2.1 s)");
    /// assert_eq!(lines[3], "settling time 38 samples (3.8 s)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let d = f.precision().unwrap_or(6);
        let secs = |k: usize| fmt_sig(k as f64 * self.period, d);
        writeln!(f, "steady state {}", fmt_sig(self.steady_state, d))?;
        writeln!(
            f,
            "overshoot {} %, peak {} at k = {} ({} s)",
            fmt_sig(self.overshoot, d),
            fmt_sig(self.peak, d),
            self.peak_sample,
            secs(self.peak_sample)
        )?;
        match self.rise_samples {
            Some(k) => writeln!(f, "rise time {k} samples ({} s)", secs(k))?,
            None => writeln!(
                f,
                "rise time: the upper rise limit is not reached in the samples simulated"
            )?,
        }
        match self.settling_sample {
            Some(k) => write!(f, "settling time {k} samples ({} s)", secs(k)),
            None => write!(f, "settling time: not settled within the samples simulated"),
        }
    }
}

/// `a`, `a + bj` or `a ± bj` (`pair`), with `d` significant digits: the
/// complex node of the presentation tree in its spaced or conjugate-pair
/// style.
fn complex(z: Complex64, pair: bool, d: usize) -> String {
    let style = if pair { ComplexStyle::Conjugates } else { ComplexStyle::Spaced };
    Expr::complex_with(z.re, z.im, style).text(&sig_format(d))
}

/// A number with `d` significant digits, exact values exactly.
fn num(x: &Num, d: usize) -> String {
    format!("{x:.d$}")
}

/// The points, each conjugate pair once as `a ± bj`, with their gains and a
/// label per point.
fn points<'a>(pts: impl Iterator<Item = (&'a LocusPoint, &'static str)>, d: usize) -> String {
    let pts: Vec<_> = pts.collect();
    let mut out = Vec::new();
    for (i, (p, label)) in pts.iter().enumerate() {
        let z = p.point;
        let has = |w: Complex64| pts.iter().enumerate().any(|(j, (q, _))| j != i && q.point == w);
        if z.im < 0.0 && has(z.conj()) {
            continue;
        }
        let at = match &p.exact {
            Some(q) => num(&Num::Exact(q.clone()), d),
            None => complex(z, z.im > 0.0 && has(z.conj()), d),
        };
        let sep = if label.is_empty() { "" } else { ", " };
        out.push(format!("{at} ({label}{sep}K = {})", num(&p.gain, d)));
    }
    out.join(", ")
}

impl<C: FieldCoeff> fmt::Display for RootLocus<C> {
    /// The rules' results, one line each: branches and asymptotes, break
    /// points, unit-circle crossings, and the gains `K > 0` for which the
    /// closed loop is stable.
    ///
    /// Example 4.6.2 with the seed's rounded `0.368` (golden
    /// `002.4.6.2.crossing`: `K = 2 × 1.368 = 2.736`; break points
    /// `±sqrt(0.368) = ±0.606630`, `002.4.6.2.breakpoints` `z_with_0.368`):
    /// ```
    /// use zplane_tf::{analysis::root_locus, Tf, Z};
    /// use zplane_poly::Q;
    /// let rl = root_locus(&Tf::<Z, Q>::parse("z/((z - 1)(z - 0.368))", Z::new(0.5))?)?;
    /// let text = rl.to_string();
    /// let lines: Vec<&str> = text.lines().collect();
    /// assert_eq!(lines[0], "2 branches; asymptote 180° through 1.368");
    /// // K = (1 ± sqrt(0.368))^2 = 2.58126, 0.154740 there (by hand).
    /// assert_eq!(
    ///     lines[1],
    ///     "break points: -0.60663 (break-in, K = 2.58126), 0.60663 (break-away, K = 0.15474)"
    /// );
    /// assert_eq!(lines[2], "unit-circle crossings: -1 (K = 2.736)");
    /// assert_eq!(lines[3], "stable for 0 < K < 2.736");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let d = f.precision().unwrap_or(6);
        write!(f, "{} branch{}; ", self.branches, if self.branches == 1 { "" } else { "es" })?;
        match &self.centroid {
            Some(c) if !self.asymptote_angles.is_empty() => {
                let angles: Vec<String> =
                    self.asymptote_angles.iter().map(|a| format!("{}°", fmt_sig(*a, d))).collect();
                let s = if angles.len() == 1 { "" } else { "s" };
                writeln!(f, "asymptote{s} {} through {}", angles.join(", "), num(c, d))?;
            }
            _ => writeln!(f, "no asymptotes")?,
        }
        let kind = |k: BreakKind| match k {
            BreakKind::BreakAway => "break-away",
            BreakKind::BreakIn => "break-in",
            _ => "",
        };
        if self.breakpoints.is_empty() {
            writeln!(f, "break points: none")?;
        } else {
            let b = points(self.breakpoints.iter().map(|b| (&b.at, kind(b.kind))), d);
            writeln!(f, "break points: {b}")?;
        }
        if self.crossings.is_empty() {
            writeln!(f, "unit-circle crossings: none")?;
        } else {
            writeln!(
                f,
                "unit-circle crossings: {}",
                points(self.crossings.iter().map(|c| (c, "")), d)
            )?;
        }
        if self.stable_gains.is_empty() {
            return write!(f, "stable for no K > 0");
        }
        let ranges: Vec<String> = self
            .stable_gains
            .iter()
            .map(|(lo, hi)| match hi {
                Some(hi) => format!("{} < K < {}", num(lo, d), num(hi, d)),
                None => format!("K > {}", num(lo, d)),
            })
            .collect();
        write!(f, "stable for {}", ranges.join(" or "))
    }
}
