//! What every figure shares: named groups in the SVG (so that a browser test
//! or a style sheet can find the unit circle, the poles, the legend), the
//! legend in a column of its own beside the plot (so that it never covers
//! data), and the frame of the plot area.
//!
//! The groups are written through the drawing backend as marker texts and
//! turned into `<g class="…">` / `</g>` by [`finish`]: plotters writes its
//! SVG flat, one element after another in drawing order, so everything drawn
//! between the two markers ends up inside the group.

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::RGBAColor;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::PlotError;

const OPEN: &str = "zplane-group-open:";
const CLOSE: &str = "zplane-group-close";

/// The font of axis labels and legend entries.
pub(crate) const FONT: (&str, u32) = ("sans-serif", 16);

/// Width of the legend column, pixels (at the default 900-pixel width).
const LEGEND_WIDTH: u32 = 230;

/// A tick label as plotters prints it (one to five decimals), without the
/// minus sign of a value that prints as zero (`-0.0`).
pub(crate) fn tick(v: &f64) -> String {
    let s = plotters::data::float::FloatPrettyPrinter {
        allow_scientific: false,
        min_decimal: 1,
        max_decimal: 5,
    }
    .print(*v);
    match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => s,
    }
}

/// The phase axis of a Bode diagram: `lo..hi` widened to multiples of the
/// step, and the ticks at every multiple in between. The step is 45°, or
/// 90°, 180°, 360°, … when 45° would give more than eight intervals, so the
/// labels are the angles the eye reads a phase by (−90°, −180°): a phase
/// from −10° to −200° gets the ticks −225°, −180°, …, 0°.
pub(crate) fn phase_axis(lo: f64, hi: f64) -> (f64, f64, Vec<f64>) {
    let mut step = 45.0;
    while (hi - lo) / step > 8.0 && step < 1e12 {
        step *= 2.0;
    }
    let a = (lo / step).floor();
    let mut b = (hi / step).ceil();
    if b <= a {
        b = a + 1.0;
    }
    let ticks = (0..=((b - a) as i64)).map(|i| (a + i as f64) * step).collect();
    (a * step, b * step, ticks)
}

/// Ticks at multiples of a round step (1, 2 or 5 times a power of ten)
/// inside `lo..hi`, at most ten: the magnitude axis of a Bode diagram,
/// beside the phase axis of [`phase_axis`].
pub(crate) fn round_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = hi - lo;
    if !span.is_finite() || span <= 0.0 {
        return vec![lo];
    }
    // step = m 10^e; a tick i·m 10^e is computed as i·m / 10^-e for e < 0,
    // correctly rounded (0.3, not 3 × 0.1 = 0.30000000000000004).
    let e = (span / 10.0).log10().floor() as i32;
    let m = [1.0, 2.0, 5.0, 10.0].into_iter().find(|m| span / (m * 10f64.powi(e)) <= 10.0 + 1e-9);
    let m = m.unwrap_or(10.0);
    let value = |i: i64| {
        let n = i as f64 * m;
        if e >= 0 { n * 10f64.powi(e) } else { n / 10f64.powi(-e) }
    };
    let step = m * 10f64.powi(e);
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    (first..=last).map(value).collect()
}

/// A linear axis with the ticks given ([`phase_axis`], [`round_ticks`])
/// instead of plotters' own choice; the labels come from the chart's
/// formatter ([`tick`]).
pub(crate) struct Ticked {
    inner: plotters::coord::types::RangedCoordf64,
    ticks: Vec<f64>,
}

impl Ticked {
    /// The axis `lo..hi` with the bold ticks `ticks` (no light grid lines).
    pub(crate) fn new(lo: f64, hi: f64, ticks: Vec<f64>) -> Ticked {
        Ticked { inner: (lo..hi).into(), ticks }
    }
}

impl Ranged for Ticked {
    type ValueType = f64;
    type FormatOption = plotters::coord::ranged1d::DefaultFormatting;

    fn range(&self) -> std::ops::Range<f64> {
        self.inner.range()
    }

    fn map(&self, v: &f64, limit: (i32, i32)) -> i32 {
        self.inner.map(v, limit)
    }

    fn key_points<H: plotters::coord::ranged1d::KeyPointHint>(&self, hint: H) -> Vec<f64> {
        if hint.weight().allow_light_points() { Vec::new() } else { self.ticks.clone() }
    }
}

/// Opens a group with the given class (several classes separated by
/// spaces); everything drawn until [`end_group`] goes inside it.
pub(crate) fn group<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    class: &str,
) -> Result<(), PlotError> {
    area.draw(&Text::new(format!("{OPEN}{class}"), (0, 0), FONT))
        .map_err(|e| PlotError::draw(format!("{e:?}")))
}

/// Closes the group opened last.
pub(crate) fn end_group<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
) -> Result<(), PlotError> {
    area.draw(&Text::new(CLOSE, (0, 0), FONT)).map_err(|e| PlotError::draw(format!("{e:?}")))
}

/// Turns the group markers of the SVG text into `<g>` elements.
pub(crate) fn finish(svg: &str) -> String {
    let mut out = String::with_capacity(svg.len());
    let mut rest = svg;
    while let Some(i) = rest.find("<text") {
        out.push_str(&rest[..i]);
        let tail = &rest[i..];
        let Some(end) = tail.find("</text>").map(|e| e + "</text>".len()) else {
            rest = tail;
            break;
        };
        let elem = &tail[..end];
        let content =
            elem.split_once('>').map_or("", |(_, c)| c.strip_suffix("</text>").unwrap_or(c).trim());
        if let Some(class) = content.strip_prefix(OPEN) {
            out.push_str(&format!("<g class=\"{class}\">"));
        } else if content == CLOSE {
            out.push_str("</g>");
        } else {
            out.push_str(elem);
        }
        rest = &tail[end..];
    }
    out.push_str(rest);
    out
}

/// The symbol of a legend entry.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Swatch {
    /// A line of that colour and width.
    Line(RGBAColor, u32),
    /// A dashed line.
    Dashed(RGBAColor),
    /// A cross (poles).
    Cross(RGBAColor),
    /// An open circle (zeros).
    Ring(RGBAColor),
    /// A filled dot (samples, marked points).
    Dot(RGBAColor),
    /// A filled band (a tolerance band).
    Band(RGBAColor),
    /// No symbol: a note.
    Note,
}

/// One entry of a legend.
#[derive(Debug, Clone)]
pub(crate) struct Entry {
    pub(crate) swatch: Swatch,
    pub(crate) label: String,
}

impl Entry {
    pub(crate) fn new(swatch: Swatch, label: impl Into<String>) -> Self {
        Entry { swatch, label: label.into() }
    }
}

/// Splits a figure into the plot (left) and the legend column (right).
pub(crate) fn with_legend_column<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
) -> (DrawingArea<DB, Shift>, DrawingArea<DB, Shift>) {
    let w = area.dim_in_pixel().0;
    let lw = LEGEND_WIDTH.min(w / 3);
    area.split_horizontally(w - lw)
}

/// Breaks a label into lines of at most `width` characters at spaces.
fn wrap(label: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in label.split(' ') {
        match lines.last_mut() {
            Some(l) if l.chars().count() + 1 + word.chars().count() <= width => {
                l.push(' ');
                l.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}

/// Draws a legend box at the top of `area` (the legend column), one entry
/// a row, long labels wrapped, in a group of class `legend`.
pub(crate) fn legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[Entry],
    top: i32,
) -> Result<(), PlotError> {
    if entries.is_empty() {
        return Ok(());
    }
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| PlotError::draw(format!("{e:?}"));
    let (w, _) = area.dim_in_pixel();
    let w = w as i32;
    let (x0, x1) = (8, w - 8);
    // Sans-serif at 16 px runs about 8 px a character.
    let chars = ((x1 - x0 - 44) / 8).max(8) as usize;
    // A note has no symbol and takes the whole width.
    let note_chars = ((x1 - x0 - 16) / 8).max(8) as usize;
    let row = 20;
    let rows: Vec<(Swatch, Vec<String>)> = entries
        .iter()
        .map(|e| {
            let width = if matches!(e.swatch, Swatch::Note) { note_chars } else { chars };
            (e.swatch, wrap(&e.label, width))
        })
        .collect();
    let height: i32 = rows.iter().map(|(_, l)| l.len() as i32 * row + 6).sum::<i32>() + 10;
    group(area, "legend")?;
    area.draw(&Rectangle::new([(x0, top), (x1, top + height)], WHITE.filled())).map_err(err)?;
    area.draw(&Rectangle::new([(x0, top), (x1, top + height)], BLACK.stroke_width(1)))
        .map_err(err)?;
    let mut y = top + 8;
    for (swatch, lines) in rows {
        let cy = y + row / 2;
        let (sx, ex) = (x0 + 8, x0 + 32);
        match swatch {
            Swatch::Line(c, width) => area
                .draw(&PathElement::new(vec![(sx, cy), (ex, cy)], c.stroke_width(width)))
                .map_err(err)?,
            Swatch::Dashed(c) => area
                .draw(&DashedPathElement::new(vec![(sx, cy), (ex, cy)], 5, 3, c.stroke_width(2)))
                .map_err(err)?,
            Swatch::Cross(c) => {
                area.draw(&Cross::new((sx + 12, cy), 5, c.stroke_width(2))).map_err(err)?;
            }
            Swatch::Ring(c) => {
                area.draw(&Circle::new((sx + 12, cy), 5, c.stroke_width(2))).map_err(err)?;
            }
            Swatch::Dot(c) => area.draw(&Circle::new((sx + 12, cy), 4, c.filled())).map_err(err)?,
            Swatch::Band(c) => {
                area.draw(&Rectangle::new([(sx, cy - 6), (ex, cy + 6)], c.filled())).map_err(err)?
            }
            Swatch::Note => {}
        }
        let tx = if matches!(swatch, Swatch::Note) { sx } else { ex + 8 };
        for (i, l) in lines.iter().enumerate() {
            let style = TextStyle::from(FONT).pos(Pos::new(HPos::Left, VPos::Center));
            area.draw(&Text::new(l.clone(), (tx, cy + i as i32 * row), style)).map_err(err)?;
        }
        y += lines.len() as i32 * row + 6;
    }
    end_group(area)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markers_become_groups() {
        let svg = "<svg>\n<text x=\"0\">\nzplane-group-open:pole data\n</text>\n<line/>\n<text x=\"0\">\nzplane-group-close\n</text>\n<text x=\"1\">\nRe z\n</text>\n</svg>";
        assert_eq!(
            finish(svg),
            "<svg>\n<g class=\"pole data\">\n<line/>\n</g>\n<text x=\"1\">\nRe z\n</text>\n</svg>"
        );
    }

    // Multiples of 45° around the data; 90° (then 180°) once 45° would
    // give more than eight intervals.
    #[test]
    fn phase_ticks_are_multiples_of_45_or_90_degrees() {
        let (lo, hi, t) = phase_axis(-200.0, -10.0);
        assert_eq!((lo, hi), (-225.0, 0.0));
        assert_eq!(t, vec![-225.0, -180.0, -135.0, -90.0, -45.0, 0.0]);
        let (lo, hi, t) = phase_axis(-500.0, 5.0);
        assert_eq!((lo, hi, t.len()), (-540.0, 90.0, 8));
        assert!(t.iter().all(|v| v % 90.0 == 0.0));
        let (_, _, t) = phase_axis(-1000.0, 0.0);
        assert!(t.iter().all(|v| v % 180.0 == 0.0) && t.len() <= 9, "{t:?}");
        // A flat phase still gets one interval.
        assert_eq!(phase_axis(-90.0, -90.0).2, vec![-90.0, -45.0]);
    }

    #[test]
    fn magnitude_ticks_are_round() {
        assert_eq!(round_ticks(-43.0, 12.0), vec![-40.0, -30.0, -20.0, -10.0, 0.0, 10.0]);
        assert_eq!(round_ticks(-0.3, 0.3), vec![-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3]);
        assert_eq!(round_ticks(1.0, 1.0), vec![1.0]);
    }

    #[test]
    fn ticks_print_no_negative_zero() {
        assert_eq!(tick(&-1e-17), "0.0");
        assert_eq!(tick(&-0.5), "-0.5");
        assert_eq!(tick(&0.005), "0.005");
    }

    #[test]
    fn labels_wrap_at_spaces() {
        assert_eq!(wrap("steady state y(∞) = 2", 12), vec!["steady state", "y(∞) = 2"]);
        assert_eq!(wrap("short", 12), vec!["short"]);
    }
}
