//! Several Bode diagrams overlaid: one magnitude panel and one phase panel,
//! a coloured line and a legend entry per transfer function, for comparing
//! designs (two controllers, nominal against mismatched parameters).

use plotters::prelude::*;
use zplane_tf::analysis::Bode;

use crate::PlotOptions;
use crate::error::PlotError;
use crate::figures::{bode_panel, range, with_svg};
use crate::layout::{Entry, Swatch, end_group, group, legend, with_legend_column};

/// Bode diagrams of several transfer functions in one figure: magnitude (dB)
/// above phase (degrees) on a shared logarithmic frequency axis (rad/s),
/// each curve labelled in the legend, with a vertical marker at `nyquist`
/// (`π/T` for z-domain data) when given. The curves may use different
/// frequency grids.
///
/// # Errors
/// [`PlotError::Empty`] when there is no curve or a curve has an empty
/// grid, [`PlotError::BadValue`] for a non-positive frequency or a
/// non-finite value.
///
/// # Examples
/// ```
/// use zplane_plot::{bode_overlay_svg, PlotOptions};
/// use zplane_tf::{analysis::{bode, log_grid}, Tf, Z};
/// let grid = log_grid(1.0, 31.4, 100);
/// let a = bode(&Tf::<Z, f64>::parse("0.1903/(z - 0.9048)", Z::new(0.1)).unwrap(), &grid).unwrap();
/// let b = bode(&Tf::<Z, f64>::parse("0.3297/(z - 0.6703)", Z::new(0.1)).unwrap(), &grid).unwrap();
/// let svg = bode_overlay_svg(&[("slow", &a), ("fast", &b)], Some(31.4159), &PlotOptions::default())?;
/// assert!(svg.contains("slow") && svg.contains("fast") && svg.contains("phase (deg)"));
/// # Ok::<(), zplane_plot::PlotError>(())
/// ```
pub fn bode_overlay_svg(
    curves: &[(&str, &Bode)],
    nyquist: Option<f64>,
    opts: &PlotOptions,
) -> Result<String, PlotError> {
    if curves.is_empty() || curves.iter().any(|(_, b)| b.freq.is_empty()) {
        return Err(PlotError::Empty { what: "frequency grid" });
    }
    for (_, b) in curves {
        if b.freq.iter().any(|w| *w <= 0.0 || !w.is_finite()) {
            return Err(PlotError::BadValue { what: "frequency grid" });
        }
        if b.mag_db.iter().chain(&b.phase_deg).any(|v| !v.is_finite()) {
            return Err(PlotError::BadValue { what: "frequency response" });
        }
    }
    let f0 = curves.iter().flat_map(|(_, b)| b.freq.iter().copied()).fold(f64::INFINITY, f64::min);
    let f1 = curves
        .iter()
        .flat_map(|(_, b)| b.freq.iter().copied())
        .fold(nyquist.unwrap_or(0.0), f64::max);
    let f1 = if f1 > f0 { f1 } else { f0 * 10.0 };
    with_svg(opts, |area| {
        let (area, side) = with_legend_column(area);
        let (top, bottom) = area.split_vertically(area.dim_in_pixel().1 / 2);
        let mut entries = Vec::new();
        for (panel, phase) in [(&top, false), (&bottom, true)] {
            let data = |b: &Bode| if phase { b.phase_deg.clone() } else { b.mag_db.clone() };
            let values = range(curves.iter().flat_map(|(_, b)| data(b)));
            let (mut c, lo, hi) = bode_panel(panel, (f0, f1), values, phase)?;
            for (i, (label, b)) in curves.iter().enumerate() {
                let col = Palette99::pick(i).to_rgba();
                group(panel, "curve data")?;
                c.draw_series(LineSeries::new(
                    b.freq.iter().copied().zip(data(b)),
                    col.stroke_width(2),
                ))
                .map_err(PlotError::draw)?;
                end_group(panel)?;
                if !phase {
                    entries.push(Entry::new(Swatch::Line(col, 2), *label));
                }
            }
            if let Some(wn) = nyquist {
                group(panel, "nyquist")?;
                c.draw_series(LineSeries::new([(wn, lo), (wn, hi)], BLACK.stroke_width(1)))
                    .map_err(PlotError::draw)?;
                end_group(panel)?;
            }
        }
        if nyquist.is_some() {
            entries.push(Entry::new(Swatch::Line(BLACK.to_rgba(), 1), "Nyquist frequency π/T"));
        }
        legend(&side, &entries, 10)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flat(db: f64) -> Bode {
        Bode { freq: vec![1.0, 10.0, 100.0], mag_db: vec![db; 3], phase_deg: vec![0.0; 3] }
    }

    #[test]
    fn two_curves_two_legend_entries() {
        let (a, b) = (flat(0.0), flat(-20.0));
        let svg = bode_overlay_svg(&[("first", &a), ("second", &b)], None, &PlotOptions::default());
        let svg = svg.unwrap_or_default();
        // Each label appears once, in the legend column (plotters writes text
        // on a line of its own), and each curve is drawn in both panels.
        assert_eq!(svg.lines().filter(|l| l.trim() == "first").count(), 1);
        assert_eq!(svg.lines().filter(|l| l.trim() == "second").count(), 1);
        assert_eq!(svg.matches("<g class=\"curve data\">").count(), 4);
    }

    #[test]
    fn bad_input_is_an_error() {
        let opts = PlotOptions::default();
        assert_eq!(
            bode_overlay_svg(&[], None, &opts),
            Err(PlotError::Empty { what: "frequency grid" })
        );
        let mut b = flat(0.0);
        b.freq[0] = 0.0;
        assert_eq!(
            bode_overlay_svg(&[("x", &b)], None, &opts),
            Err(PlotError::BadValue { what: "frequency grid" })
        );
        let mut b = flat(0.0);
        b.mag_db[1] = f64::NAN;
        assert_eq!(
            bode_overlay_svg(&[("x", &b)], None, &opts),
            Err(PlotError::BadValue { what: "frequency response" })
        );
    }
}
