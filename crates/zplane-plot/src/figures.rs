//! The figures: Bode, root locus, pole-zero map, stems and overlays.

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use zplane_tf::analysis::{Bode, Margins, StepInfo};

use crate::error::PlotError;
use crate::layout::{
    Entry, FONT, Swatch, Ticked, end_group, finish, group, legend, phase_axis, round_ticks, tick,
    with_legend_column,
};

/// Size and title of a figure.
///
/// # Examples
/// ```
/// use zplane_plot::{stem_svg, PlotOptions, Series};
/// let opts = PlotOptions { width: 640, height: 400, title: Some("Step".into()) };
/// let y = [Series::new("y", vec![0.0, 0.5, 0.75])];
/// let svg = stem_svg(&y, None, &opts)?;
/// assert!(svg.contains("width=\"640\"") && svg.contains("height=\"400\"") && svg.contains("Step"));
/// // The default: 900 × 600 px, no title.
/// let svg = stem_svg(&y, None, &PlotOptions::default())?;
/// assert!(svg.contains("width=\"900\"") && !svg.contains("Step"));
/// # Ok::<(), zplane_plot::PlotError>(())
/// ```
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
///
/// # Examples
/// ```
/// use zplane_plot::Series;
/// let s = Series { label: "u(k)".into(), y: vec![1.0; 5] };
/// assert_eq!(s, Series::new("u(k)", vec![1.0; 5]));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// The legend label.
    pub label: String,
    /// The samples `y(0), y(1), …`.
    pub y: Vec<f64>,
}

impl Series {
    /// A series with its legend label.
    ///
    /// # Examples
    /// ```
    /// use zplane_plot::Series;
    /// let s = Series::new("y(k) = 0.5^k", (0..4).map(|k| 0.5f64.powi(k)).collect());
    /// assert_eq!((s.label.as_str(), s.y.as_slice()), ("y(k) = 0.5^k", &[1.0, 0.5, 0.25, 0.125][..]));
    /// ```
    #[must_use]
    pub fn new(label: impl Into<String>, y: Vec<f64>) -> Self {
        Series { label: label.into(), y }
    }
}

const TITLE: (&str, u32) = ("sans-serif", 20);

fn finite(v: &[f64], what: &'static str) -> Result<(), PlotError> {
    if v.iter().all(|x| x.is_finite()) { Ok(()) } else { Err(PlotError::BadValue { what }) }
}

/// The range of the values, padded by 5 % of its width (at least
/// `1e-9 · max(|hi|, 1)`, and ±0.5 for a flat series); `(-1, 1)` when there
/// is no value.
pub(crate) fn range(v: impl Iterator<Item = f64>) -> (f64, f64) {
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
    Ok(finish(&s))
}

/// A Bode diagram: magnitude (dB) above phase (degrees) on a logarithmic
/// frequency axis (rad/s), with a vertical marker at the Nyquist frequency
/// `π/T` when `nyquist` is given, and the legend in a column beside the
/// plots. [`bode_margins_svg`] marks the gain and phase margins as well.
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
    bode_margins_svg(b, &Margins::default(), nyquist, opts)
}

/// The chart of one Bode panel on `panel`: a logarithmic frequency axis
/// `f0..f1` (rad/s) and a value axis over `lo..hi` widened to round ticks
/// (multiples of 45° or 90° for the phase, [`phase_axis`]; round decibels
/// for the magnitude, [`round_ticks`]), the labelled mesh and the frame as
/// the group `plot-area`. Returns the chart and the value axis' ends.
pub(crate) fn bode_panel<'a, 'b>(
    panel: &'a DrawingArea<SVGBackend<'b>, Shift>,
    (f0, f1): (f64, f64),
    (lo, hi): (f64, f64),
    phase: bool,
) -> Result<(BodeChart<'a, 'b>, f64, f64), PlotError> {
    let (lo, hi, ticks) = if phase { phase_axis(lo, hi) } else { (lo, hi, round_ticks(lo, hi)) };
    let mut c = ChartBuilder::on(panel)
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d((f0..f1).log_scale(), Ticked::new(lo, hi, ticks))
        .map_err(PlotError::draw)?;
    c.configure_mesh()
        .y_label_formatter(&tick)
        .x_desc("frequency (rad/s)")
        .y_desc(if phase { "phase (deg)" } else { "magnitude (dB)" })
        .label_style(FONT)
        .axis_desc_style(FONT)
        .draw()
        .map_err(PlotError::draw)?;
    group(panel, "plot-area")?;
    c.draw_series(std::iter::once(Rectangle::new([(f0, lo), (f1, hi)], BLACK.stroke_width(1))))
        .map_err(PlotError::draw)?;
    end_group(panel)?;
    Ok((c, lo, hi))
}

/// The chart [`bode_panel`] makes: log frequency against a ticked value axis.
pub(crate) type BodeChart<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<LogCoord<f64>, Ticked>>;

/// The value of a curve at `w` by linear interpolation in `log w` (`None`
/// outside the grid).
fn at_freq(freq: &[f64], v: &[f64], w: f64) -> Option<f64> {
    let i = freq.windows(2).position(|p| p[0] <= w && w <= p[1])?;
    let (a, b) = (freq[i].ln(), freq[i + 1].ln());
    let t = if b > a { (w.ln() - a) / (b - a) } else { 0.0 };
    Some(v[i] + t * (v[i + 1] - v[i]))
}

const MARGIN_COLOUR: RGBColor = RGBColor(200, 90, 0);

/// A Bode diagram as [`bode_svg`], with the margins of `m` marked: the
/// 0 dB and -180° lines dashed, the gain margin as a bar from the magnitude
/// up (or down) to 0 dB at the phase crossover, the phase margin as a bar
/// from -180° to the phase at the gain crossover, each with its value in
/// the legend. A margin whose frequency lies outside the grid is named in
/// the legend but not drawn.
///
/// # Errors
/// As [`bode_svg`].
///
/// # Examples
/// ```
/// use zplane_plot::{bode_margins_svg, PlotOptions};
/// use zplane_tf::{analysis::{bode, log_grid, margins, MarginOptions}, Tf, Z};
/// let g = Tf::<Z, f64>::parse("0.5/((z - 1)(z - 0.5))", Z::new(0.1)).unwrap();
/// let b = bode(&g, &log_grid(0.03, 31.4159, 300)).unwrap();
/// let m = margins(&g, MarginOptions::default()).unwrap();
/// let svg = bode_margins_svg(&b, &m, Some(31.4159), &PlotOptions::default())?;
/// assert!(svg.contains("gain margin") && svg.contains("phase margin"));
/// # Ok::<(), zplane_plot::PlotError>(())
/// ```
pub fn bode_margins_svg(
    b: &Bode,
    m: &Margins,
    nyquist: Option<f64>,
    opts: &PlotOptions,
) -> Result<String, PlotError> {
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
    // The gain margin: a bar at the phase crossover from |G| to 0 dB.
    let gm = match (m.gain_margin_db, m.phase_crossover) {
        (Some(g), Some(w)) => Some((g, w, at_freq(&b.freq, &b.mag_db, w).map(|_| w))),
        _ => None,
    };
    // The phase margin: a bar at the gain crossover from the odd multiple of
    // 180° below the (unwrapped) phase to the phase.
    let pm = match (m.phase_margin_deg, m.gain_crossover) {
        (Some(p), Some(w)) => Some((
            p,
            w,
            at_freq(&b.freq, &b.phase_deg, w).map(|phi| {
                let r = phi - p;
                (w, 180.0 * (2.0 * ((r / 180.0 - 1.0) / 2.0).round() + 1.0))
            }),
        )),
        _ => None,
    };
    let phase_ref = pm.and_then(|(_, _, d)| d.map(|(_, r)| r)).unwrap_or(-180.0);
    let show_refs = gm.is_some() || pm.is_some();
    with_svg(opts, |area| {
        let (plots, side) = with_legend_column(area);
        let (top, bottom) = plots.split_vertically(plots.dim_in_pixel().1 / 2);
        let mut entries =
            vec![Entry::new(Swatch::Line(BLUE.to_rgba(), 2), "|G| (dB) and phase (deg)")];
        for (panel, phase) in [(&top, false), (&bottom, true)] {
            let data = if phase { &b.phase_deg } else { &b.mag_db };
            let reference = if phase { phase_ref } else { 0.0 };
            let extra = if show_refs { vec![reference] } else { Vec::new() };
            let (mut c, lo, hi) =
                bode_panel(panel, (f0, f1), range(data.iter().copied().chain(extra)), phase)?;
            if show_refs {
                group(panel, "reference")?;
                c.draw_series(std::iter::once(DashedPathElement::new(
                    vec![(f0, reference), (f1, reference)],
                    6,
                    4,
                    BLACK.mix(0.6).stroke_width(1),
                )))
                .map_err(PlotError::draw)?;
                end_group(panel)?;
            }
            group(panel, "curve data")?;
            c.draw_series(LineSeries::new(
                b.freq.iter().copied().zip(data.iter().copied()),
                BLUE.stroke_width(2),
            ))
            .map_err(PlotError::draw)?;
            end_group(panel)?;
            if let Some(wn) = nyquist {
                group(panel, "nyquist")?;
                c.draw_series(LineSeries::new([(wn, lo), (wn, hi)], RED.stroke_width(1)))
                    .map_err(PlotError::draw)?;
                end_group(panel)?;
            }
            let bar = |c: &mut ChartContext<'_, _, _>, w: f64, a: f64, z: f64, class: &str| {
                group(panel, class)?;
                // The name of the margin left of the bar, half-way up.
                let name = if class.starts_with("gain") { "GM" } else { "PM" };
                let style = TextStyle::from(FONT)
                    .color(&MARGIN_COLOUR)
                    .pos(Pos::new(HPos::Right, VPos::Center));
                c.draw_series(std::iter::once(
                    EmptyElement::at((w, 0.5 * (a + z))) + Text::new(name, (-6, 0), style),
                ))
                .map_err(PlotError::draw)?;
                c.draw_series(std::iter::once(PathElement::new(
                    vec![(w, a), (w, z)],
                    MARGIN_COLOUR.stroke_width(3),
                )))
                .map_err(PlotError::draw)?;
                c.draw_series([(w, a), (w, z)].map(|p| Circle::new(p, 3, MARGIN_COLOUR.filled())))
                    .map_err(PlotError::draw)?;
                end_group(panel)
            };
            match (phase, gm, pm) {
                (false, Some((g, _, Some(w))), _) => bar(&mut c, w, -g, 0.0, "gain-margin data")?,
                (true, _, Some((p, _, Some((w, r))))) => {
                    bar(&mut c, w, r, r + p, "phase-margin data")?
                }
                _ => {}
            }
        }
        if nyquist.is_some() {
            entries.push(Entry::new(Swatch::Line(RED.to_rgba(), 1), "Nyquist frequency π/T"));
        }
        if show_refs {
            entries.push(Entry::new(
                Swatch::Dashed(BLACK.mix(0.6)),
                format!("0 dB and {}°", fmt_short(phase_ref)),
            ));
        }
        let off = |w: Option<f64>| if w.is_some() { "" } else { " (outside the plotted range)" };
        if let Some((g, w, drawn)) = gm {
            entries.push(Entry::new(
                Swatch::Line(MARGIN_COLOUR.to_rgba(), 3),
                format!("gain margin {} dB at {} rad/s{}", fmt_short(g), fmt_short(w), off(drawn)),
            ));
        }
        if let Some((p, w, drawn)) = pm {
            entries.push(Entry::new(
                Swatch::Line(MARGIN_COLOUR.to_rgba(), 3),
                format!(
                    "phase margin {}° at {} rad/s{}",
                    fmt_short(p),
                    fmt_short(w),
                    off(drawn.map(|d| d.0))
                ),
            ));
        }
        if m.gain_margin_db.is_none() && m.phase_margin_deg.is_none() && show_refs {
            entries.push(Entry::new(Swatch::Note, "no crossing: no margin"));
        }
        legend(&side, &entries, 10)
    })
}

/// Four significant digits, through the library's number formatter.
pub(crate) fn fmt_short(x: f64) -> String {
    format!("{:.4}", zplane_tf::analysis::Num::Float(x))
}

fn time_axis(period: Option<f64>) -> (&'static str, f64) {
    match period {
        Some(t) => ("t (s)", t),
        None => ("k (samples)", 1.0),
    }
}

/// What a step-response figure marks besides the samples.
struct StepMarks {
    steady: f64,
    band: f64,
    settling: Option<usize>,
}

fn time_chart(
    series: &[Series],
    period: Option<f64>,
    opts: &PlotOptions,
    stems: bool,
    step: Option<StepMarks>,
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
    let band_ends = step.as_ref().map_or(Vec::new(), |m| {
        let d = m.band * m.steady.abs();
        vec![m.steady - d, m.steady + d]
    });
    let (lo, hi) =
        range(series.iter().flat_map(|s| s.y.iter().copied()).chain([0.0]).chain(band_ends));
    let (xa, xb) = (-0.02 * x1, x1 * 1.02);
    with_svg(opts, |area| {
        let (plot, side) = with_legend_column(area);
        let mut c = ChartBuilder::on(&plot)
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(xa..xb, lo..hi)
            .map_err(PlotError::draw)?;
        c.configure_mesh()
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .x_desc(xlabel)
            .y_desc("y")
            .label_style(FONT)
            .axis_desc_style(FONT)
            .draw()
            .map_err(PlotError::draw)?;
        group(&plot, "plot-area")?;
        c.draw_series(std::iter::once(Rectangle::new([(xa, lo), (xb, hi)], BLACK.stroke_width(1))))
            .map_err(PlotError::draw)?;
        end_group(&plot)?;
        let mut entries = Vec::new();
        if let Some(m) = &step {
            let d = m.band * m.steady.abs();
            group(&plot, "settling-band")?;
            c.draw_series(std::iter::once(Rectangle::new(
                [(xa, m.steady - d), (xb, m.steady + d)],
                BAND.mix(0.35).filled(),
            )))
            .map_err(PlotError::draw)?;
            c.draw_series(std::iter::once(DashedPathElement::new(
                vec![(xa, m.steady), (xb, m.steady)],
                6,
                4,
                BLACK.mix(0.7).stroke_width(1),
            )))
            .map_err(PlotError::draw)?;
            end_group(&plot)?;
            entries.push(Entry::new(
                Swatch::Dashed(BLACK.mix(0.7)),
                format!("steady state {}", fmt_short(m.steady)),
            ));
            entries.push(Entry::new(
                Swatch::Band(BAND.mix(0.35)),
                format!("settling band ±{} %", fmt_short(100.0 * m.band)),
            ));
        }
        for (i, s) in series.iter().enumerate() {
            let col = Palette99::pick(i).to_rgba();
            let pts: Vec<(f64, f64)> =
                s.y.iter().enumerate().map(|(k, y)| (k as f64 * t, *y)).collect();
            if stems {
                group(&plot, "samples data")?;
                c.draw_series(
                    pts.iter().map(|&(x, y)| {
                        PathElement::new(vec![(x, 0.0), (x, y)], col.stroke_width(1))
                    }),
                )
                .map_err(PlotError::draw)?;
                c.draw_series(pts.iter().map(|&(x, y)| Circle::new((x, y), 3, col.filled())))
                    .map_err(PlotError::draw)?;
                end_group(&plot)?;
                entries.push(Entry::new(Swatch::Dot(col), s.label.clone()));
            } else {
                group(&plot, "curve data")?;
                c.draw_series(LineSeries::new(pts, col.stroke_width(2)))
                    .map_err(PlotError::draw)?;
                end_group(&plot)?;
                entries.push(Entry::new(Swatch::Line(col, 2), s.label.clone()));
            }
        }
        if let Some(m) = &step {
            let unit = if period.is_some() { " s" } else { "" };
            match m.settling {
                Some(k) if k < n => {
                    let x = k as f64 * t;
                    group(&plot, "settling-time")?;
                    c.draw_series(std::iter::once(PathElement::new(
                        vec![(x, lo), (x, hi)],
                        SETTLE.stroke_width(2),
                    )))
                    .map_err(PlotError::draw)?;
                    end_group(&plot)?;
                    entries.push(Entry::new(
                        Swatch::Line(SETTLE.to_rgba(), 2),
                        format!(
                            "inside the band from {} = {}{unit} (k = {k}) on",
                            xlabel_short(period),
                            fmt_short(x)
                        ),
                    ));
                }
                Some(k) => entries.push(Entry::new(
                    Swatch::Note,
                    format!("inside the band from k = {k} on, after the samples drawn"),
                )),
                None => entries
                    .push(Entry::new(Swatch::Note, "not settled within the samples simulated")),
            }
        }
        legend(&side, &entries, 10)
    })
}

fn xlabel_short(period: Option<f64>) -> &'static str {
    if period.is_some() { "t" } else { "k" }
}

const BAND: RGBColor = RGBColor(60, 170, 90);
const SETTLE: RGBColor = RGBColor(0, 120, 60);

/// A step response as stems, with the steady state dashed, the settling
/// band shaded around it and the settling instant marked (from `info`, the
/// library's [`StepInfo`] with its band `band`, a fraction of the steady
/// state: 0.02 for 2 %). Without `info` (no steady state) the figure is that
/// of [`stem_svg`].
///
/// # Errors
/// As [`stem_svg`], and [`PlotError::BadValue`] for a band that is not a
/// positive fraction below 1.
///
/// # Examples
/// ```
/// use zplane_plot::{step_response_svg, PlotOptions, Series};
/// use zplane_tf::{analysis::{step, step_info, StepInfoOptions}, Tf, Z};
/// let g = Tf::<Z, f64>::parse("0.1/(z - 0.9)", Z::new(0.2)).unwrap();
/// let info = step_info(&g, StepInfoOptions::default()).unwrap();
/// let y = Series::new("y(k)", step(&g, 50).unwrap());
/// let svg = step_response_svg(&y, Some(0.2), Some(&info), 0.02, &PlotOptions::default())?;
/// assert!(svg.contains("settling band") && svg.contains("class=\"settling-time\""));
/// # Ok::<(), zplane_plot::PlotError>(())
/// ```
pub fn step_response_svg(
    y: &Series,
    period: Option<f64>,
    info: Option<&StepInfo>,
    band: f64,
    opts: &PlotOptions,
) -> Result<String, PlotError> {
    if !(band > 0.0 && band < 1.0) {
        return Err(PlotError::BadValue { what: "settling band" });
    }
    let marks = match info {
        Some(i) if i.steady_state.is_finite() && i.steady_state != 0.0 => {
            Some(StepMarks { steady: i.steady_state, band, settling: i.settling_sample })
        }
        _ => None,
    };
    time_chart(std::slice::from_ref(y), period, opts, true, marks)
}

/// Discrete time responses as stems (a line from 0 to each sample, a dot on
/// top), several series in one figure with a legend. The time axis is in
/// seconds with `period = Some(T)`, in samples otherwise.
///
/// # Errors
/// [`PlotError::Empty`] for no samples, [`PlotError::BadValue`] for a
/// non-finite sample.
///
/// # Examples
/// ```
/// use zplane_plot::{stem_svg, PlotOptions, Series};
/// let u = Series::new("u(k)", vec![1.0; 6]);
/// let y = Series::new("y(k)", (0..6).map(|k| 1.0 - 0.5f64.powi(k)).collect());
/// let svg = stem_svg(&[u, y], Some(0.5), &PlotOptions::default())?;
/// // Seconds on the time axis (T = 0.5 s), both series in the legend.
/// assert!(svg.contains("t (s)") && svg.contains("u(k)") && svg.contains("y(k)"));
/// assert!(svg.contains("class=\"samples data\""));
/// # Ok::<(), zplane_plot::PlotError>(())
/// ```
pub fn stem_svg(
    series: &[Series],
    period: Option<f64>,
    opts: &PlotOptions,
) -> Result<String, PlotError> {
    time_chart(series, period, opts, true, None)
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
    time_chart(series, period, opts, false, None)
}
