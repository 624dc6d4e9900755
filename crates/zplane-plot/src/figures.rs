//! The figures: Bode, root locus, pole-zero map, stems and overlays.

use num_complex::Complex64;
use plotters::coord::Shift;
use plotters::prelude::*;
use zplane_tf::analysis::{Bode, Trace};

use crate::error::PlotError;

/// Size and title of a figure.
#[derive(Debug, Clone, PartialEq)]
pub struct PlotOptions {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// A title above the plot.
    pub title: Option<String>,
}

impl Default for PlotOptions {
    fn default() -> Self {
        PlotOptions { width: 900, height: 600, title: None }
    }
}

/// A named sequence for [`stem_svg`] and [`overlay_svg`].
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// The legend label.
    pub label: String,
    /// The samples `y(0), y(1), …`.
    pub y: Vec<f64>,
}

impl Series {
    /// A series with its legend label.
    #[must_use]
    pub fn new(label: impl Into<String>, y: Vec<f64>) -> Self {
        Series { label: label.into(), y }
    }
}

const FONT: (&str, u32) = ("sans-serif", 16);
const TITLE: (&str, u32) = ("sans-serif", 20);

fn finite(v: &[f64], what: &'static str) -> Result<(), PlotError> {
    if v.iter().all(|x| x.is_finite()) { Ok(()) } else { Err(PlotError::BadValue { what }) }
}

fn range(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for x in v {
        lo = lo.min(x);
        hi = hi.max(x);
    }
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    // A flat series (hi - lo = 0) still gets a visible band around it.
    let flat = hi - lo <= 0.0;
    let pad = ((hi - lo) * 0.05).max(1e-9 * hi.abs().max(1.0)).max(if flat { 0.5 } else { 0.0 });
    (lo - pad, hi + pad)
}

/// Draws one figure into an SVG string: white background, the title of
/// `opts` if any, then `draw` on the area below it.
pub(crate) fn with_svg(
    opts: &PlotOptions,
    draw: impl FnOnce(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<(), PlotError>,
) -> Result<String, PlotError> {
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, (opts.width, opts.height)).into_drawing_area();
        root.fill(&WHITE).map_err(PlotError::draw)?;
        let area = match &opts.title {
            Some(t) => root.titled(t, TITLE).map_err(PlotError::draw)?,
            None => root.clone(),
        };
        draw(&area)?;
        root.present().map_err(PlotError::draw)?;
    }
    Ok(s)
}

/// A Bode diagram: magnitude (dB) above phase (degrees) on a logarithmic
/// frequency axis (rad/s), with a vertical marker at the Nyquist frequency
/// `π/T` when `nyquist` is given.
///
/// # Errors
/// [`PlotError::Empty`] for an empty grid, [`PlotError::BadValue`] for a
/// non-positive frequency or a non-finite value.
///
/// # Examples
/// ```
/// use zplane_plot::{bode_svg, PlotOptions};
/// use zplane_tf::{analysis::{bode, log_grid}, Tf, Z};
/// let g = Tf::<Z, f64>::parse("0.1903/(z - 0.9048)", Z::new(0.1)).unwrap();
/// let b = bode(&g, &log_grid(0.01, 31.4, 200)).unwrap();
/// let svg = bode_svg(&b, Some(31.4159), &PlotOptions::default())?;
/// assert!(svg.contains("magnitude (dB)") && svg.contains("phase (deg)"));
/// # Ok::<(), zplane_plot::PlotError>(())
/// ```
pub fn bode_svg(b: &Bode, nyquist: Option<f64>, opts: &PlotOptions) -> Result<String, PlotError> {
    if b.freq.is_empty() {
        return Err(PlotError::Empty { what: "frequency grid" });
    }
    if b.freq.iter().any(|w| *w <= 0.0 || !w.is_finite()) {
        return Err(PlotError::BadValue { what: "frequency grid" });
    }
    finite(&b.mag_db, "magnitude")?;
    finite(&b.phase_deg, "phase")?;
    let (f0, f1) = (b.freq[0], b.freq[b.freq.len() - 1].max(nyquist.unwrap_or(0.0)));
    let f1 = if f1 > f0 { f1 } else { f0 * 10.0 };
    with_svg(opts, |area| {
        let (top, bottom) = area.split_vertically(area.dim_in_pixel().1 / 2);
        let panels = [(&top, &b.mag_db, "magnitude (dB)"), (&bottom, &b.phase_deg, "phase (deg)")];
        for (panel, data, label) in panels {
            let (lo, hi) = range(data.iter().copied());
            let mut c = ChartBuilder::on(panel)
                .margin(10)
                .x_label_area_size(40)
                .y_label_area_size(60)
                .build_cartesian_2d((f0..f1).log_scale(), lo..hi)
                .map_err(PlotError::draw)?;
            c.configure_mesh()
                .x_desc("frequency (rad/s)")
                .y_desc(label)
                .label_style(FONT)
                .axis_desc_style(FONT)
                .draw()
                .map_err(PlotError::draw)?;
            c.draw_series(LineSeries::new(
                b.freq.iter().copied().zip(data.iter().copied()),
                BLUE.stroke_width(2),
            ))
            .map_err(PlotError::draw)?;
            if let Some(wn) = nyquist {
                c.draw_series(LineSeries::new([(wn, lo), (wn, hi)], RED.stroke_width(1)))
                    .map_err(PlotError::draw)?
                    .label("Nyquist frequency π/T")
                    .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
                c.configure_series_labels()
                    .label_font(FONT)
                    .background_style(WHITE.mix(0.8))
                    .border_style(BLACK)
                    .draw()
                    .map_err(PlotError::draw)?;
            }
        }
        Ok(())
    })
}

fn unit_circle() -> Vec<(f64, f64)> {
    (0..=360).map(|i| (i as f64).to_radians()).map(|t| (t.cos(), t.sin())).collect()
}

fn square_range(points: impl Iterator<Item = Complex64>) -> ((f64, f64), (f64, f64)) {
    let mut pts: Vec<Complex64> = points.filter(|z| z.re.is_finite() && z.im.is_finite()).collect();
    pts.extend([Complex64::new(-1.0, -1.0), Complex64::new(1.0, 1.0)]);
    let (x0, x1) = range(pts.iter().map(|z| z.re));
    let (y0, y1) = range(pts.iter().map(|z| z.im));
    let half = 0.5 * (x1 - x0).max(y1 - y0);
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    ((cx - half * 1.5, cx + half * 1.5), (cy - half, cy + half))
}

fn z_plane<'a, 'b>(
    area: &'a DrawingArea<SVGBackend<'b>, Shift>,
    xr: (f64, f64),
    yr: (f64, f64),
) -> Result<
    ChartContext<
        'a,
        SVGBackend<'b>,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    PlotError,
> {
    let mut c = ChartBuilder::on(area)
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
        .map_err(PlotError::draw)?;
    c.configure_mesh()
        .x_desc("Re z")
        .y_desc("Im z")
        .label_style(FONT)
        .axis_desc_style(FONT)
        .draw()
        .map_err(PlotError::draw)?;
    c.draw_series(LineSeries::new(unit_circle(), BLACK.stroke_width(1)))
        .map_err(PlotError::draw)?
        .label("unit circle")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
    Ok(c)
}

fn marks<DB: DrawingBackend>(
    c: &mut ChartContext<
        '_,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    poles: &[Complex64],
    zeros: &[Complex64],
) -> Result<(), PlotError> {
    c.draw_series(poles.iter().map(|p| Cross::new((p.re, p.im), 6, RED.stroke_width(2))))
        .map_err(|e| PlotError::draw(format!("{e:?}")))?
        .label("poles")
        .legend(|(x, y)| Cross::new((x + 10, y), 5, RED.stroke_width(2)));
    c.draw_series(zeros.iter().map(|z| Circle::new((z.re, z.im), 6, BLUE.stroke_width(2))))
        .map_err(|e| PlotError::draw(format!("{e:?}")))?
        .label("zeros")
        .legend(|(x, y)| Circle::new((x + 10, y), 5, BLUE.stroke_width(2)));
    Ok(())
}

/// A root locus: the traced branches, the open-loop poles (crosses) and zeros
/// (circles), and the unit circle.
///
/// # Errors
/// [`PlotError::Empty`] for a trace without branches.
///
/// # Examples
/// ```
/// use zplane_plot::{root_locus_svg, PlotOptions};
/// use zplane_tf::{analysis::rlocus::{trace, TraceOptions}, Tf, Z};
/// let l = Tf::<Z, f64>::parse("z/((z - 1)(z - 0.368))", Z::new(0.5)).unwrap();
/// let t = trace(&l, TraceOptions::default()).unwrap();
/// let z: Vec<_> = l.zeros().unwrap().iter().map(|r| r.value).collect();
/// let p: Vec<_> = l.poles().unwrap().iter().map(|r| r.value).collect();
/// let svg = root_locus_svg(&t, &p, &z, &PlotOptions::default())?;
/// assert!(svg.contains("Re z") && svg.contains("unit circle"));
/// # Ok::<(), zplane_plot::PlotError>(())
/// ```
pub fn root_locus_svg(
    t: &Trace,
    poles: &[Complex64],
    zeros: &[Complex64],
    opts: &PlotOptions,
) -> Result<String, PlotError> {
    if t.branches.is_empty() {
        return Err(PlotError::Empty { what: "root locus trace" });
    }
    let all = t
        .branches
        .iter()
        .flatten()
        .copied()
        .chain(poles.iter().copied())
        .chain(zeros.iter().copied());
    let (xr, yr) = square_range(all);
    with_svg(opts, |area| {
        let mut c = z_plane(area, xr, yr)?;
        for (i, b) in t.branches.iter().enumerate() {
            let col = Palette99::pick(i).to_rgba();
            let pts: Vec<(f64, f64)> = b
                .iter()
                .filter(|z| z.re.is_finite() && z.im.is_finite())
                .map(|z| (z.re, z.im))
                .collect();
            let s = c
                .draw_series(LineSeries::new(pts, col.stroke_width(2)))
                .map_err(PlotError::draw)?;
            if i == 0 {
                s.label("branches")
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], col));
            }
        }
        marks(&mut c, poles, zeros)?;
        c.configure_series_labels()
            .label_font(FONT)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(PlotError::draw)
    })
}

/// A pole-zero map with the unit circle.
///
/// # Errors
/// [`PlotError::Empty`] when there are neither poles nor zeros.
///
/// # Examples
/// ```
/// use num_complex::Complex64;
/// use zplane_plot::{pole_zero_svg, PlotOptions};
/// let p = [Complex64::new(0.2, 0.4), Complex64::new(0.2, -0.4), Complex64::new(2.0, 0.0)];
/// let svg = pole_zero_svg(&p, &[Complex64::new(0.5, 0.0)], &PlotOptions::default())?;
/// assert!(svg.contains("Im z"));
/// # Ok::<(), zplane_plot::PlotError>(())
/// ```
pub fn pole_zero_svg(
    poles: &[Complex64],
    zeros: &[Complex64],
    opts: &PlotOptions,
) -> Result<String, PlotError> {
    if poles.is_empty() && zeros.is_empty() {
        return Err(PlotError::Empty { what: "pole and zero lists" });
    }
    let (xr, yr) = square_range(poles.iter().chain(zeros).copied());
    with_svg(opts, |area| {
        let mut c = z_plane(area, xr, yr)?;
        marks(&mut c, poles, zeros)?;
        c.configure_series_labels()
            .label_font(FONT)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(PlotError::draw)
    })
}

fn time_axis(period: Option<f64>) -> (&'static str, f64) {
    match period {
        Some(t) => ("t (s)", t),
        None => ("k (samples)", 1.0),
    }
}

fn time_chart(
    series: &[Series],
    period: Option<f64>,
    opts: &PlotOptions,
    stems: bool,
) -> Result<String, PlotError> {
    if series.is_empty() || series.iter().all(|s| s.y.is_empty()) {
        return Err(PlotError::Empty { what: "series" });
    }
    for s in series {
        finite(&s.y, "series")?;
    }
    let (xlabel, t) = time_axis(period);
    let n = series.iter().map(|s| s.y.len()).max().unwrap_or(1);
    let x1 = (n.max(2) - 1) as f64 * t;
    let (lo, hi) = range(series.iter().flat_map(|s| s.y.iter().copied()).chain([0.0]));
    with_svg(opts, |area| {
        let mut c = ChartBuilder::on(area)
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(-0.02 * x1..x1 * 1.02, lo..hi)
            .map_err(PlotError::draw)?;
        c.configure_mesh()
            .x_desc(xlabel)
            .y_desc("y")
            .label_style(FONT)
            .axis_desc_style(FONT)
            .draw()
            .map_err(PlotError::draw)?;
        for (i, s) in series.iter().enumerate() {
            let col = Palette99::pick(i).to_rgba();
            let pts: Vec<(f64, f64)> =
                s.y.iter().enumerate().map(|(k, y)| (k as f64 * t, *y)).collect();
            if stems {
                c.draw_series(
                    pts.iter().map(|&(x, y)| {
                        PathElement::new(vec![(x, 0.0), (x, y)], col.stroke_width(1))
                    }),
                )
                .map_err(PlotError::draw)?;
                c.draw_series(pts.iter().map(|&(x, y)| Circle::new((x, y), 3, col.filled())))
                    .map_err(PlotError::draw)?
                    .label(s.label.clone())
                    .legend(move |(x, y)| Circle::new((x + 10, y), 4, col.filled()));
            } else {
                c.draw_series(LineSeries::new(pts, col.stroke_width(2)))
                    .map_err(PlotError::draw)?
                    .label(s.label.clone())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(2))
                    });
            }
        }
        c.configure_series_labels()
            .label_font(FONT)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(PlotError::draw)
    })
}

/// Discrete time responses as stems (a line from 0 to each sample, a dot on
/// top), several series in one figure with a legend. The time axis is in
/// seconds with `period = Some(T)`, in samples otherwise.
///
/// # Errors
/// [`PlotError::Empty`] for no samples, [`PlotError::BadValue`] for a
/// non-finite sample.
pub fn stem_svg(
    series: &[Series],
    period: Option<f64>,
    opts: &PlotOptions,
) -> Result<String, PlotError> {
    time_chart(series, period, opts, true)
}

/// Several signals overlaid as lines, with a legend.
///
/// # Errors
/// As [`stem_svg`].
///
/// # Examples
/// ```
/// use zplane_plot::{overlay_svg, PlotOptions, Series};
/// let a = Series::new("a", vec![0.0, 1.0, 0.5]);
/// let b = Series::new("b", vec![0.0, 0.5, 1.0]);
/// let svg = overlay_svg(&[a, b], None, &PlotOptions::default())?;
/// assert!(svg.contains("k (samples)"));
/// # Ok::<(), zplane_plot::PlotError>(())
/// ```
pub fn overlay_svg(
    series: &[Series],
    period: Option<f64>,
    opts: &PlotOptions,
) -> Result<String, PlotError> {
    time_chart(series, period, opts, false)
}
