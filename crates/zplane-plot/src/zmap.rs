//! Figures in the complex plane: root loci and pole-zero maps.
//!
//! The view is framed on what a reader needs to see — the unit circle (in
//! the z-plane), the poles, the zeros and the marked points — with equal
//! scales on both axes, so that the unit circle is round. Branches of a
//! locus that leave the view are clipped at its edge, where an arrow shows
//! the direction they leave in; the legend column says at which gains they
//! are outside and where the traced branch ends. The gain at the edge is
//! interpolated (geometrically, as the trace steps in `log K`) between the
//! two traced gains around it, so it is as accurate as the trace's step
//! (printed with `≈`); the gains of the marked points are the library's
//! (exact where [`GainMark::from_locus`] says `=`). Coincident poles or
//! zeros are drawn once with their multiplicity beside the mark.

use num_complex::Complex64;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::RGBAColor;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use zplane_poly::FieldCoeff;
use zplane_poly::expr::{ComplexStyle, Expr, NumFormat, Rel};
use zplane_tf::analysis::rlocus::{RootLocus, Trace};
use zplane_tf::analysis::{Num, sig_format};

use crate::PlotOptions;
use crate::error::PlotError;
use crate::figures::with_svg;
use crate::layout::{Entry, FONT, Swatch, end_group, group, legend, tick, with_legend_column};

/// The complex plane a figure is drawn in.
///
/// # Examples
/// ```
/// use num_complex::Complex64;
/// use zplane_plot::{pole_zero_map_svg, Plane, PlotOptions};
/// let p = [Complex64::new(-0.5, 1.0), Complex64::new(-0.5, -1.0)];
/// let opts = PlotOptions::default();
/// let w = pole_zero_map_svg(&p, &[], Plane::W, &opts)?;
/// assert!(w.contains("Re w") && w.contains("imaginary axis"));
/// let z = pole_zero_map_svg(&p, &[], Plane::Z, &opts)?;
/// assert!(z.contains("Im z") && z.contains("unit circle"));
/// # Ok::<(), zplane_plot::PlotError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Plane {
    /// The z-plane: axes `Re z`, `Im z`, the unit circle drawn.
    Z,
    /// The s-plane: axes `Re s`, `Im s`, the imaginary axis (the stability
    /// boundary) drawn.
    S,
    /// The w-plane: as the s-plane, axes `Re w`, `Im w`.
    W,
}

impl Plane {
    fn var(self) -> &'static str {
        match self {
            Plane::Z => "z",
            Plane::S => "s",
            Plane::W => "w",
        }
    }
}

/// A marked point of a root locus with its label, for
/// [`root_locus_marked_svg`]: a break point or a unit-circle crossing with
/// its gain.
///
/// # Examples
/// ```
/// use num_complex::Complex64;
/// use zplane_plot::GainMark;
/// let m = GainMark { point: Complex64::new(-1.0, 0.0), label: "K = 2.736".into() };
/// assert_eq!(m, GainMark::new(Complex64::new(-1.0, 0.0), "K = 2.736"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct GainMark {
    /// The point.
    pub point: Complex64,
    /// The label beside it (`K = 2.736`); an empty label draws the dot only.
    pub label: String,
}

impl GainMark {
    /// A mark with its label.
    ///
    /// # Examples
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_plot::{root_locus_marked_svg, GainMark, PlotOptions};
    /// use zplane_tf::{analysis::rlocus::{trace, TraceOptions}, Tf, Z};
    /// let l = Tf::<Z, f64>::parse("1/((z - 1)(z - 0.5))", Z::new(1.0)).unwrap();
    /// let t = trace(&l, TraceOptions::default()).unwrap();
    /// let p = [Complex64::new(1.0, 0.0), Complex64::new(0.5, 0.0)];
    /// // Break-away midway between the poles, at K = 0.25 · 0.25 = 0.0625.
    /// let mark = GainMark::new(Complex64::new(0.75, 0.0), "K = 0.0625");
    /// let svg = root_locus_marked_svg(&t, &p, &[], &[mark], &PlotOptions::default())?;
    /// assert!(svg.contains("K = 0.0625") && svg.contains("class=\"gain-mark data\""));
    /// # Ok::<(), zplane_plot::PlotError>(())
    /// ```
    #[must_use]
    pub fn new(point: Complex64, label: impl Into<String>) -> Self {
        GainMark { point, label: label.into() }
    }

    /// The break points and unit-circle crossings of a root locus, each
    /// labelled with its gain: exactly when the exact value is short
    /// (`K = 2.736`), to four significant digits otherwise (`K ≈ 0.1547`).
    /// The lower point of a conjugate pair of crossings has the same gain as
    /// the upper one and carries no label.
    ///
    /// # Examples
    /// ```
    /// use zplane_plot::GainMark;
    /// use zplane_tf::{analysis::root_locus, Tf, Z};
    /// let l = Tf::<Z, zplane_poly::Q>::parse("z/((z - 1)(z - 0.368))", Z::new(0.5)).unwrap();
    /// let marks = GainMark::from_locus(&root_locus(&l).unwrap());
    /// // Break-in at z = -sqrt(0.368), break-away at sqrt(0.368), the
    /// // crossing at z = -1; K = -(z - 1)(z - 0.368)/z = 1.368 - 0.736/z
    /// // there: 1.368 + 0.736/0.606630 = 2.5813, 1.368 - 1.21326 = 0.15474,
    /// // and 2 · 1.368 = 2.736 exactly.
    /// let labels: Vec<&str> = marks.iter().map(|m| m.label.as_str()).collect();
    /// assert_eq!(labels, ["K ≈ 2.581", "K ≈ 0.1547", "K = 2.736"]);
    /// ```
    #[must_use]
    pub fn from_locus<C: FieldCoeff>(rl: &RootLocus<C>) -> Vec<GainMark> {
        // `K = 2.736` for a short exact gain, `K ≈ 2.581` otherwise: the
        // relation node with the gain's number node.
        let label = |g: &Num| {
            let (k, exact) = (Expr::symbol("K"), NumFormat::default());
            match g.as_exact().map(|q| Expr::exact(q.clone())) {
                Some(q) if q.text(&exact).len() <= 8 => Expr::relation(k, Rel::Eq, q).text(&exact),
                _ => Expr::relation(k, Rel::Approx, Expr::real(g.to_f64())).text(&label_format()),
            }
        };
        let mut out: Vec<GainMark> =
            rl.breakpoints.iter().map(|b| GainMark::new(b.at.point, label(&b.at.gain))).collect();
        out.extend(rl.crossings.iter().map(|c| {
            let lower = c.point.im < 0.0
                && rl.crossings.iter().any(|d| (d.point - c.point.conj()).norm() < 1e-9);
            GainMark::new(c.point, if lower { String::new() } else { label(&c.gain) })
        }));
        out
    }
}

type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The view: `[x0, x1] × [y0, y1]`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct View {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
}

impl View {
    fn contains(&self, z: Complex64) -> bool {
        (self.x0..=self.x1).contains(&z.re) && (self.y0..=self.y1).contains(&z.im)
    }
}

/// The smallest box around the points (and the unit circle in the z-plane),
/// padded by 12 % of its size on every side.
fn focus(points: &[Complex64], plane: Plane) -> View {
    let mut v = match plane {
        Plane::Z => View { x0: -1.0, x1: 1.0, y0: -1.0, y1: 1.0 },
        Plane::S | Plane::W => View { x0: 0.0, x1: 0.0, y0: 0.0, y1: 0.0 },
    };
    for z in points.iter().filter(|z| z.re.is_finite() && z.im.is_finite()) {
        v.x0 = v.x0.min(z.re);
        v.x1 = v.x1.max(z.re);
        v.y0 = v.y0.min(z.im);
        v.y1 = v.y1.max(z.im);
    }
    let size = (v.x1 - v.x0).max(v.y1 - v.y0);
    let size = if size > 0.0 { size } else { 2.0 };
    let pad = 0.12 * size;
    View { x0: v.x0 - pad, x1: v.x1 + pad, y0: v.y0 - pad, y1: v.y1 + pad }
}

/// Widens the view so that one unit is as many pixels on both axes.
fn equal_scale(v: View, (pw, ph): (u32, u32)) -> View {
    let (pw, ph) = (f64::from(pw.max(1)), f64::from(ph.max(1)));
    let u = ((v.x1 - v.x0) / pw).max((v.y1 - v.y0) / ph);
    let (cx, cy) = (0.5 * (v.x0 + v.x1), 0.5 * (v.y0 + v.y1));
    View {
        x0: cx - 0.5 * u * pw,
        x1: cx + 0.5 * u * pw,
        y0: cy - 0.5 * u * ph,
        y1: cy + 0.5 * u * ph,
    }
}

/// The part of the segment `a → b` inside the view, as parameters
/// `0 ≤ t0 ≤ t1 ≤ 1` (Liang–Barsky), or `None`.
fn clip(v: &View, a: Complex64, b: Complex64) -> Option<(f64, f64)> {
    let d = b - a;
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in
        [(-d.re, a.re - v.x0), (d.re, v.x1 - a.re), (-d.im, a.im - v.y0), (d.im, v.y1 - a.im)]
    {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    (t0 <= t1).then_some((t0, t1))
}

/// Where a branch leaves the view.
#[derive(Debug, Clone, PartialEq)]
struct Exit {
    /// The point on the edge and the direction of travel.
    at: Complex64,
    dir: Complex64,
    /// The gain there, and the gain where the branch comes back (`None`: it
    /// does not come back within the trace).
    gain: f64,
    back: Option<f64>,
    /// Where the traced branch ends and at which gain.
    end: Complex64,
    end_gain: f64,
}

/// The gain a fraction `t` of the way from `ga` to `gb` (geometric between
/// positive gains, as the trace steps in log K).
fn gain_between(ga: f64, gb: f64, t: f64) -> f64 {
    if ga > 0.0 && gb > 0.0 { ga * (gb / ga).powf(t) } else { ga + t * (gb - ga) }
}

/// The pieces of one branch inside the view, and where it leaves it.
fn clip_branch(v: &View, pts: &[Complex64], gains: &[f64]) -> (Vec<Vec<Complex64>>, Vec<Exit>) {
    let ok: Vec<(Complex64, f64)> = pts
        .iter()
        .zip(gains.iter().copied().chain(std::iter::repeat(f64::NAN)))
        .filter(|(z, _)| z.re.is_finite() && z.im.is_finite())
        .map(|(z, g)| (*z, g))
        .collect();
    let (mut pieces, mut exits): (Vec<Vec<Complex64>>, Vec<Exit>) = (Vec::new(), Vec::new());
    let Some(&(end, end_gain)) = ok.last() else { return (pieces, exits) };
    let mut cur: Vec<Complex64> = Vec::new();
    if ok.len() == 1 && v.contains(end) {
        pieces.push(vec![end]);
    }
    for w in ok.windows(2) {
        let ((a, ga), (b, gb)) = (w[0], w[1]);
        let Some((t0, t1)) = clip(v, a, b) else { continue };
        let pa = a + (b - a) * t0;
        if cur.is_empty() || t0 > 0.0 {
            if !cur.is_empty() {
                pieces.push(std::mem::take(&mut cur));
            }
            if t0 > 0.0 {
                if let Some(e) = exits.last_mut().filter(|e| e.back.is_none()) {
                    e.back = Some(gain_between(ga, gb, t0));
                }
            }
            cur.push(pa);
        }
        cur.push(a + (b - a) * t1);
        if t1 < 1.0 {
            pieces.push(std::mem::take(&mut cur));
            exits.push(Exit {
                at: a + (b - a) * t1,
                dir: b - a,
                gain: gain_between(ga, gb, t1),
                back: None,
                end,
                end_gain,
            });
        }
    }
    if !cur.is_empty() {
        pieces.push(cur);
    }
    (pieces, exits)
}

/// Distinct points with their multiplicities (points closer than `1e-6`
/// relative are one).
fn distinct(points: &[Complex64]) -> Vec<(Complex64, usize)> {
    let mut out: Vec<(Complex64, usize)> = Vec::new();
    for p in points.iter().filter(|z| z.re.is_finite() && z.im.is_finite()) {
        match out.iter_mut().find(|(q, _)| (p - q).norm() <= 1e-6 * p.norm().max(1.0)) {
            Some((_, m)) => *m += 1,
            None => out.push((*p, 1)),
        }
    }
    out
}

/// The labels' number style: four significant digits in the analysis'
/// style ([`sig_format`]), as `{:.4}` prints a [`Num`].
fn label_format() -> NumFormat {
    sig_format(4)
}

/// A gain or a coordinate of a label, four significant digits.
fn num_text(x: f64) -> String {
    Expr::real(x).text(&label_format())
}

/// A point of a label, `0.5 - 0.25j`, `0.5j` (the spaced complex node, as
/// roots print), an imaginary part below `1e-12` of the modulus read as
/// zero (`0.5`).
fn point_text(z: Complex64) -> String {
    let im = if z.im.abs() < 1e-12 * z.norm().max(1.0) { 0.0 } else { z.im };
    Expr::complex_with(z.re, im, ComplexStyle::Spaced).text(&label_format())
}

const POLE: RGBColor = RGBColor(200, 0, 0);
const ZERO: RGBColor = RGBColor(0, 60, 200);
const MARK: RGBColor = RGBColor(0, 0, 0);

fn draw_err(e: impl std::fmt::Debug) -> PlotError {
    PlotError::draw(format!("{e:?}"))
}

/// The locus data of a figure.
struct Locus<'a> {
    trace: &'a Trace,
    marks: &'a [GainMark],
}

fn branch_color(i: usize) -> RGBAColor {
    // Colours that stay apart from the red poles and the blue zeros.
    const C: [RGBColor; 6] = [
        RGBColor(0, 140, 70),
        RGBColor(230, 130, 0),
        RGBColor(140, 60, 170),
        RGBColor(0, 150, 170),
        RGBColor(120, 90, 40),
        RGBColor(220, 60, 150),
    ];
    C[i % C.len()].to_rgba()
}

/// Draws a figure in the complex plane.
fn plane_svg(
    plane: Plane,
    poles: &[Complex64],
    zeros: &[Complex64],
    locus: Option<Locus<'_>>,
    opts: &PlotOptions,
) -> Result<String, PlotError> {
    let mut focus_pts: Vec<Complex64> = poles.iter().chain(zeros).copied().collect();
    if let Some(l) = &locus {
        focus_pts.extend(l.marks.iter().map(|m| m.point));
        if plane != Plane::Z {
            // Without the unit circle to frame the view, the start of every
            // branch (the poles) and the whole locus near them count.
            focus_pts.extend(l.trace.branches.iter().filter_map(|b| b.first().copied()));
        }
    }
    let view0 = focus(&focus_pts, plane);
    let var = plane.var();
    with_svg(opts, |area| {
        let (plot, side) = with_legend_column(area);
        let build = |v: View| {
            ChartBuilder::on(&plot)
                .margin(10)
                .x_label_area_size(40)
                .y_label_area_size(60)
                .build_cartesian_2d(v.x0..v.x1, v.y0..v.y1)
                .map_err(PlotError::draw)
        };
        let dims = build(view0)?.plotting_area().dim_in_pixel();
        let view = equal_scale(view0, dims);
        let unit = (view.x1 - view.x0) / f64::from(dims.0.max(1));
        let mut c: Chart<'_, '_> = build(view)?;
        c.configure_mesh()
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .x_desc(format!("Re {var}"))
            .y_desc(format!("Im {var}"))
            .label_style(FONT)
            .axis_desc_style(FONT)
            .light_line_style(WHITE.mix(0.0))
            .bold_line_style(BLACK.mix(0.12))
            .draw()
            .map_err(PlotError::draw)?;
        group(&plot, "plot-area")?;
        c.draw_series(std::iter::once(Rectangle::new(
            [(view.x0, view.y0), (view.x1, view.y1)],
            BLACK.stroke_width(1),
        )))
        .map_err(draw_err)?;
        end_group(&plot)?;
        // The real and imaginary axes.
        let axis = BLACK.mix(0.45).stroke_width(1);
        if view.y0 < 0.0 && view.y1 > 0.0 {
            c.draw_series(std::iter::once(PathElement::new(
                vec![(view.x0, 0.0), (view.x1, 0.0)],
                axis,
            )))
            .map_err(draw_err)?;
        }
        let mut entries = Vec::new();
        match plane {
            Plane::Z => {
                if view.x0 < 0.0 && view.x1 > 0.0 {
                    c.draw_series(std::iter::once(PathElement::new(
                        vec![(0.0, view.y0), (0.0, view.y1)],
                        axis,
                    )))
                    .map_err(draw_err)?;
                }
                group(&plot, "unit-circle")?;
                let circle: Vec<(f64, f64)> = (0..=720)
                    .map(|i| (f64::from(i) * 0.5).to_radians())
                    .map(|t| (t.cos(), t.sin()))
                    .collect();
                c.draw_series(LineSeries::new(circle, BLACK.stroke_width(1))).map_err(draw_err)?;
                end_group(&plot)?;
                entries.push(Entry::new(Swatch::Line(BLACK.to_rgba(), 1), "unit circle |z| = 1"));
            }
            Plane::S | Plane::W => {
                group(&plot, "boundary")?;
                c.draw_series(std::iter::once(PathElement::new(
                    vec![(0.0, view.y0), (0.0, view.y1)],
                    BLACK.stroke_width(1),
                )))
                .map_err(draw_err)?;
                end_group(&plot)?;
                entries.push(Entry::new(Swatch::Line(BLACK.to_rgba(), 1), "imaginary axis"));
            }
        }
        let mut notes: Vec<String> = Vec::new();
        if let Some(l) = &locus {
            for (i, b) in l.trace.branches.iter().enumerate() {
                let col = branch_color(i);
                let (pieces, exits) = clip_branch(&view, b, &l.trace.gains);
                group(&plot, "branch data")?;
                for piece in pieces {
                    c.draw_series(LineSeries::new(
                        piece.iter().map(|z| (z.re, z.im)),
                        col.stroke_width(2),
                    ))
                    .map_err(draw_err)?;
                }
                end_group(&plot)?;
                for e in exits {
                    group(&plot, "exit")?;
                    let d = e.dir / e.dir.norm().max(f64::MIN_POSITIVE);
                    let (tip, n) = (e.at, Complex64::new(-d.im, d.re));
                    let base = tip - d * (14.0 * unit);
                    let head = vec![
                        (tip.re, tip.im),
                        ((base + n * 6.0 * unit).re, (base + n * 6.0 * unit).im),
                        ((base - n * 6.0 * unit).re, (base - n * 6.0 * unit).im),
                    ];
                    c.draw_series(std::iter::once(Polygon::new(head, col.filled())))
                        .map_err(draw_err)?;
                    end_group(&plot)?;
                    // The gains at the edge are interpolated between two
                    // traced gains, hence "≈".
                    notes.push(match e.back {
                        Some(k) => format!(
                            "▸ at {var} ≈ {}: the branch is outside the view for K ≈ {} … {}",
                            point_text(e.at),
                            num_text(e.gain),
                            num_text(k)
                        ),
                        None => format!(
                            "▸ at {var} ≈ {} (K ≈ {}) the branch leaves the view; at K = {} it is at {var} ≈ {}",
                            point_text(e.at),
                            num_text(e.gain),
                            num_text(e.end_gain),
                            point_text(e.end)
                        ),
                    });
                }
            }
            entries.push(Entry::new(Swatch::Line(branch_color(0), 2), "branches, K from 0 up"));
        }
        if let Some(l) = &locus {
            // Label boxes (pixels) must not cover each other, nor a pole, a
            // zero or a marked point: each label takes the first free place
            // of its candidates.
            let marks_px: Vec<(i32, i32)> =
                l.marks.iter().map(|m| c.backend_coord(&(m.point.re, m.point.im))).collect();
            let mut taken: Vec<[i32; 4]> = poles
                .iter()
                .chain(zeros)
                .map(|z| c.backend_coord(&(z.re, z.im)))
                .chain(marks_px.iter().copied())
                .map(|(x, y)| [x - 8, y - 8, x + 8, y + 8])
                .collect();
            for (m, &(mx, my)) in l.marks.iter().zip(&marks_px) {
                group(&plot, "gain-mark data")?;
                c.draw_series(std::iter::once(Circle::new(
                    (m.point.re, m.point.im),
                    4,
                    MARK.filled(),
                )))
                .map_err(draw_err)?;
                if !m.label.is_empty() {
                    // Sans-serif at 15 px runs about 7.5 px a character.
                    let w = (7.5 * m.label.chars().count() as f64).round() as i32;
                    let rect = |(dx, dy, h): (i32, i32, HPos)| {
                        let (x0, x1) = match h {
                            HPos::Left => (dx - 2, dx + w + 2),
                            HPos::Right => (dx - w - 2, dx + 2),
                            HPos::Center => (dx - w / 2 - 2, dx + w / 2 + 2),
                        };
                        [x0, dy - 9, x1, dy + 9]
                    };
                    let free = |r: &[i32; 4]| {
                        !taken.iter().any(|t| {
                            r[0] + mx < t[2]
                                && t[0] < r[2] + mx
                                && r[1] + my < t[3]
                                && t[1] < r[3] + my
                        })
                    };
                    let cands = label_places(m.point);
                    let place = cands.iter().copied().find(|p| free(&rect(*p))).unwrap_or(cands[0]);
                    let r = rect(place);
                    taken.push([r[0] + mx, r[1] + my, r[2] + mx, r[3] + my]);
                    let (dx, dy, h) = place;
                    let style = TextStyle::from(("sans-serif", 15)).pos(Pos::new(h, VPos::Center));
                    // A light box behind the label keeps it readable where it
                    // crosses a line.
                    c.draw_series(std::iter::once(
                        EmptyElement::at((m.point.re, m.point.im))
                            + Rectangle::new(
                                [(r[0], r[1]), (r[2], r[3])],
                                WHITE.mix(0.85).filled(),
                            )
                            + Text::new(m.label.clone(), (dx, dy), style),
                    ))
                    .map_err(draw_err)?;
                }
                end_group(&plot)?;
            }
            if !l.marks.is_empty() {
                entries.push(Entry::new(
                    Swatch::Dot(MARK.to_rgba()),
                    "break points and unit-circle crossings, with their gain",
                ));
            }
        }
        for (p, m) in distinct(poles) {
            group(&plot, "pole data")?;
            c.draw_series(std::iter::once(Cross::new((p.re, p.im), 7, POLE.stroke_width(2))))
                .map_err(draw_err)?;
            multiplicity(&mut c, p, m, POLE)?;
            end_group(&plot)?;
        }
        for (z, m) in distinct(zeros) {
            group(&plot, "zero data")?;
            c.draw_series(std::iter::once(Circle::new((z.re, z.im), 6, ZERO.stroke_width(2))))
                .map_err(draw_err)?;
            multiplicity(&mut c, z, m, ZERO)?;
            end_group(&plot)?;
        }
        if !poles.is_empty() {
            entries.push(Entry::new(Swatch::Cross(POLE.to_rgba()), "poles"));
        }
        if !zeros.is_empty() {
            entries.push(Entry::new(Swatch::Ring(ZERO.to_rgba()), "zeros"));
        }
        if distinct(poles).iter().chain(&distinct(zeros)).any(|(_, m)| *m > 1) {
            entries.push(Entry::new(Swatch::Note, "a number beside a mark: its multiplicity"));
        }
        for n in notes {
            entries.push(Entry::new(Swatch::Note, n));
        }
        legend(&side, &entries, 10)
    })
}

/// Where the label of a marked point may go, in pixels from it, best first:
/// above or below a real point (then further up or down), outward (away
/// from the origin) beside a complex one, then above or below that, then on
/// the other side.
fn label_places(p: Complex64) -> Vec<(i32, i32, HPos)> {
    if p.im.abs() < 1e-9 {
        return vec![
            (0, -19, HPos::Center),
            (0, 19, HPos::Center),
            (0, -38, HPos::Center),
            (0, 38, HPos::Center),
        ];
    }
    let d = p / p.norm();
    let (dx, dy) = ((12.0 * d.re).round() as i32, (-12.0 * d.im).round() as i32 - 8);
    let (out, back) =
        if d.re >= 0.0 { (HPos::Left, HPos::Right) } else { (HPos::Right, HPos::Left) };
    vec![
        (dx, dy, out),
        (dx, dy - 20, out),
        (dx, dy + 20, out),
        (-dx, dy, back),
        (-dx, dy - 20, back),
    ]
}

/// The multiplicity beside a mark when more than one.
fn multiplicity(
    c: &mut Chart<'_, '_>,
    p: Complex64,
    m: usize,
    col: RGBColor,
) -> Result<(), PlotError> {
    if m < 2 {
        return Ok(());
    }
    // Below right of the mark: a gain label goes above it.
    let style =
        TextStyle::from(("sans-serif", 15)).color(&col).pos(Pos::new(HPos::Left, VPos::Top));
    c.draw_series(std::iter::once(
        EmptyElement::at((p.re, p.im)) + Text::new(m.to_string(), (7, 5), style),
    ))
    .map(|_| ())
    .map_err(draw_err)
}

/// A root locus: the traced branches, the open-loop poles (crosses) and zeros
/// (circles), and the unit circle, framed on the unit circle and the poles
/// and zeros with equal axis scales; branches that leave the view are
/// clipped at its edge with an arrow, and the legend says where they go.
///
/// `poles` and `zeros` list a repeated root once per multiplicity (it is
/// drawn once, with its multiplicity beside it).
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
    root_locus_marked_svg(t, poles, zeros, &[], opts)
}

/// A root locus as [`root_locus_svg`], with marked points — the break points
/// and unit-circle crossings with their gains, from
/// [`GainMark::from_locus`]. The view includes every marked point.
///
/// # Errors
/// [`PlotError::Empty`] for a trace without branches.
///
/// # Examples
/// ```
/// use zplane_plot::{root_locus_marked_svg, GainMark, PlotOptions};
/// use zplane_tf::{analysis::{root_locus, rlocus::{trace, TraceOptions}}, Tf, Z};
/// let l = Tf::<Z, f64>::parse("z/((z - 1)(z - 0.368))", Z::new(0.5)).unwrap();
/// let t = trace(&l, TraceOptions::default()).unwrap();
/// let marks = GainMark::from_locus(&root_locus(&l).unwrap());
/// let p: Vec<_> = l.poles().unwrap().iter().map(|r| r.value).collect();
/// let z: Vec<_> = l.zeros().unwrap().iter().map(|r| r.value).collect();
/// let svg = root_locus_marked_svg(&t, &p, &z, &marks, &Default::default())?;
/// // The marks, and the arrow where the branch to -∞ leaves the view.
/// assert!(svg.contains("class=\"gain-mark data\"") && svg.contains("class=\"exit\""));
/// # Ok::<(), zplane_plot::PlotError>(())
/// ```
pub fn root_locus_marked_svg(
    t: &Trace,
    poles: &[Complex64],
    zeros: &[Complex64],
    marks: &[GainMark],
    opts: &PlotOptions,
) -> Result<String, PlotError> {
    if t.branches.is_empty() {
        return Err(PlotError::Empty { what: "root locus trace" });
    }
    plane_svg(Plane::Z, poles, zeros, Some(Locus { trace: t, marks }), opts)
}

/// A pole-zero map in the z-plane with the unit circle; see
/// [`pole_zero_map_svg`] for the s- and w-planes. A repeated pole or zero
/// is listed once per multiplicity and drawn once with its multiplicity.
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
    pole_zero_map_svg(poles, zeros, Plane::Z, opts)
}

/// A pole-zero map in the given plane: the unit circle in the z-plane, the
/// imaginary axis in the s- and w-planes, framed on the poles and zeros
/// with equal axis scales.
///
/// # Errors
/// [`PlotError::Empty`] when there are neither poles nor zeros.
///
/// # Examples
/// ```
/// use num_complex::Complex64;
/// use zplane_plot::{pole_zero_map_svg, Plane, PlotOptions};
/// let p = [Complex64::new(-1.0, 2.0), Complex64::new(-1.0, -2.0)];
/// let svg = pole_zero_map_svg(&p, &[], Plane::S, &PlotOptions::default())?;
/// assert!(svg.contains("Re s") && svg.contains("imaginary axis"));
/// # Ok::<(), zplane_plot::PlotError>(())
/// ```
pub fn pole_zero_map_svg(
    poles: &[Complex64],
    zeros: &[Complex64],
    plane: Plane,
    opts: &PlotOptions,
) -> Result<String, PlotError> {
    if poles.is_empty() && zeros.is_empty() {
        return Err(PlotError::Empty { what: "pole and zero lists" });
    }
    plane_svg(plane, poles, zeros, None, opts)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> Complex64 {
        Complex64::new(re, im)
    }

    #[test]
    fn clipping_keeps_the_inside_and_records_the_exit() {
        let v = View { x0: -1.0, x1: 1.0, y0: -1.0, y1: 1.0 };
        // From 0 to -4 on the real axis, gains 1 then 4: leaves at -1, a
        // quarter of the way, at the gain 1·4^(1/4) = sqrt(2).
        let (pieces, exits) = clip_branch(&v, &[c(0.0, 0.0), c(-4.0, 0.0)], &[1.0, 4.0]);
        assert_eq!(pieces, vec![vec![c(0.0, 0.0), c(-1.0, 0.0)]]);
        assert_eq!(exits.len(), 1);
        assert!((exits[0].gain - 2f64.sqrt()).abs() < 1e-12 && exits[0].back.is_none());
        // Out and back: the exit records the gain of the return, 0.5 of the
        // way from 2 to 8 (gain 4).
        let pts = [c(0.0, 0.0), c(2.0, 0.0), c(-2.0, 0.0)];
        let (pieces, exits) = clip_branch(&v, &pts, &[1.0, 2.0, 8.0]);
        assert_eq!(pieces.len(), 2);
        assert_eq!(exits.len(), 2);
        assert!((exits[0].back.unwrap_or(0.0) - 2.0 * 4f64.powf(0.25)).abs() < 1e-12);
    }

    #[test]
    fn equal_scale_widens_the_short_side() {
        let v = equal_scale(View { x0: -1.0, x1: 1.0, y0: -1.0, y1: 1.0 }, (400, 200));
        assert_eq!(v, View { x0: -2.0, x1: 2.0, y0: -1.0, y1: 1.0 });
    }

    #[test]
    fn label_numbers_have_four_significant_digits() {
        // By hand: 1/3 = 0.33333…, 2/3 = 0.66666… round to 0.3333, 0.6667;
        // 1.5e-7 is past the fixed range (1e-5 up), four digits kept.
        assert_eq!(point_text(c(-1.0 / 3.0, 2.0 / 3.0)), "-0.3333 + 0.6667j");
        assert_eq!(point_text(c(0.5, -0.25)), "0.5 - 0.25j");
        // A rounding residue of 1e-15 in the imaginary part is a real point.
        assert_eq!(point_text(c(2.0, 1e-15)), "2");
        assert_eq!(point_text(c(0.0, -0.5)), "-0.5j");
        assert_eq!(num_text(1.5e-7), "1.500e-7");
    }

    #[test]
    fn coincident_points_count_once() {
        let d = distinct(&[c(0.5, 0.0), c(0.5, 0.0), c(0.2, 0.1)]);
        assert_eq!(d, vec![(c(0.5, 0.0), 2), (c(0.2, 0.1), 1)]);
    }
}
