//! Continuous signals and their samples in one figure: lines for the
//! signals on a fine time grid, stems for sequences at the sampling
//! instants, so that a reader sees a discrete model agree with the
//! continuous system at `t = kT` and what happens in between.

use plotters::prelude::*;

use crate::error::PlotError;
use crate::figures::with_svg;
use crate::layout::{Entry, FONT, Swatch, end_group, group, legend, tick, with_legend_column};
use crate::{PlotOptions, Series};

/// A signal on its own time grid, for [`sampled_svg`].
///
/// # Examples
/// ```
/// use zplane_plot::Trace;
/// let t = Trace { label: "y(t)".into(), t: vec![0.0, 0.5, 1.0], y: vec![0.0, 0.25, 1.0] };
/// assert_eq!(t, Trace::new("y(t)", vec![0.0, 0.5, 1.0], vec![0.0, 0.25, 1.0]));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    /// The legend label.
    pub label: String,
    /// The times (s), increasing.
    pub t: Vec<f64>,
    /// The values at those times.
    pub y: Vec<f64>,
}

impl Trace {
    /// A trace with its legend label.
    ///
    /// # Examples
    /// ```
    /// use zplane_plot::Trace;
    /// let t: Vec<f64> = (0..=10).map(|i| 0.1 * i as f64).collect();
    /// let y: Vec<f64> = t.iter().map(|t| t * t).collect();
    /// let tr = Trace::new("t^2", t, y);
    /// assert_eq!((tr.label.as_str(), tr.t.len(), tr.y.len()), ("t^2", 11, 11));
    /// ```
    #[must_use]
    pub fn new(label: impl Into<String>, t: Vec<f64>, y: Vec<f64>) -> Self {
        Trace { label: label.into(), t, y }
    }
}

/// Continuous traces drawn as lines and sampled sequences as stems (sample
/// `k` at `t = k · period`), on one time axis in seconds, with a legend.
///
/// # Errors
/// [`PlotError::Empty`] when there is nothing to draw, [`PlotError::BadValue`]
/// for a non-finite time or value, a trace whose times and values differ in
/// length, or a period that is not positive.
///
/// # Examples
/// ```
/// use zplane_plot::{sampled_svg, PlotOptions, Series, Trace};
/// let t: Vec<f64> = (0..=100).map(|i| i as f64 * 0.01).collect();
/// let y: Vec<f64> = t.iter().map(|t| 1.0 - (-3.0 * t).exp()).collect();
/// let k: Vec<f64> = (0..=10).map(|k| 1.0 - (-0.3 * k as f64).exp()).collect();
/// let svg = sampled_svg(
///     &[Trace::new("y(t)", t, y)],
///     &[Series::new("y(kT)", k)],
///     0.1,
///     &PlotOptions::default(),
/// )?;
/// assert!(svg.contains("y(t)") && svg.contains("y(kT)") && svg.contains("t (s)"));
/// # Ok::<(), zplane_plot::PlotError>(())
/// ```
pub fn sampled_svg(
    continuous: &[Trace],
    samples: &[Series],
    period: f64,
    opts: &PlotOptions,
) -> Result<String, PlotError> {
    let no_trace = continuous.iter().all(|c| c.y.is_empty());
    let no_samples = samples.iter().all(|s| s.y.is_empty());
    if no_trace && no_samples {
        return Err(PlotError::Empty { what: "series" });
    }
    if !(period.is_finite() && period > 0.0) {
        return Err(PlotError::BadValue { what: "sample period" });
    }
    for c in continuous {
        if c.t.len() != c.y.len() || c.t.iter().chain(&c.y).any(|v| !v.is_finite()) {
            return Err(PlotError::BadValue { what: "trace" });
        }
    }
    if samples.iter().flat_map(|s| &s.y).any(|v| !v.is_finite()) {
        return Err(PlotError::BadValue { what: "series" });
    }
    let t_end = continuous
        .iter()
        .flat_map(|c| c.t.iter().copied())
        .chain(samples.iter().map(|s| s.y.len().saturating_sub(1) as f64 * period))
        .fold(period, f64::max);
    let (mut lo, mut hi) = (0.0f64, 0.0f64);
    for v in continuous.iter().flat_map(|c| &c.y).chain(samples.iter().flat_map(|s| &s.y)) {
        lo = lo.min(*v);
        hi = hi.max(*v);
    }
    let pad = if hi - lo <= 0.0 { 0.5 } else { (hi - lo) * 0.05 };
    let (lo, hi) = (lo - pad, hi + pad);
    with_svg(opts, |area| {
        let (area, side) = with_legend_column(area);
        let mut entries = Vec::new();
        let mut c = ChartBuilder::on(&area)
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(-0.02 * t_end..t_end * 1.02, lo..hi)
            .map_err(PlotError::draw)?;
        c.configure_mesh()
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .x_desc("t (s)")
            .label_style(FONT)
            .axis_desc_style(FONT)
            .draw()
            .map_err(PlotError::draw)?;
        let (xa, xb) = (-0.02 * t_end, t_end * 1.02);
        group(&area, "plot-area")?;
        c.draw_series(std::iter::once(Rectangle::new([(xa, lo), (xb, hi)], BLACK.stroke_width(1))))
            .map_err(PlotError::draw)?;
        end_group(&area)?;
        for (i, tr) in continuous.iter().enumerate() {
            let col = Palette99::pick(i).to_rgba();
            group(&area, "curve data")?;
            c.draw_series(LineSeries::new(
                tr.t.iter().copied().zip(tr.y.iter().copied()),
                col.stroke_width(2),
            ))
            .map_err(PlotError::draw)?;
            end_group(&area)?;
            entries.push(Entry::new(Swatch::Line(col, 2), tr.label.clone()));
        }
        for (j, sr) in samples.iter().enumerate() {
            let col = Palette99::pick(continuous.len() + j).to_rgba();
            let pts: Vec<(f64, f64)> =
                sr.y.iter().enumerate().map(|(k, y)| (k as f64 * period, *y)).collect();
            group(&area, "samples data")?;
            c.draw_series(
                pts.iter()
                    .map(|&(x, y)| PathElement::new(vec![(x, 0.0), (x, y)], col.stroke_width(1))),
            )
            .map_err(PlotError::draw)?;
            c.draw_series(pts.iter().map(|&(x, y)| Circle::new((x, y), 3, col.filled())))
                .map_err(PlotError::draw)?;
            end_group(&area)?;
            entries.push(Entry::new(Swatch::Dot(col), sr.label.clone()));
        }
        legend(&side, &entries, 10)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_input_is_an_error() {
        let o = PlotOptions::default();
        assert_eq!(sampled_svg(&[], &[], 0.1, &o), Err(PlotError::Empty { what: "series" }));
        let s = [Series::new("s", vec![1.0])];
        assert_eq!(
            sampled_svg(&[], &s, 0.0, &o),
            Err(PlotError::BadValue { what: "sample period" })
        );
        let tr = [Trace::new("x", vec![0.0, 1.0], vec![1.0])];
        assert_eq!(sampled_svg(&tr, &s, 0.1, &o), Err(PlotError::BadValue { what: "trace" }));
    }

    #[test]
    fn one_stem_per_sample() {
        let s = [Series::new("s", vec![1.0, 2.0, 3.0])];
        let svg = sampled_svg(&[], &s, 0.1, &PlotOptions::default()).unwrap_or_default();
        // Three sample dots and one legend dot.
        assert_eq!(svg.matches("<circle").count(), 4);
    }
}
