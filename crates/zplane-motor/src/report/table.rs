//! The coefficients as an aligned plain-text table, for `zplane motor`
//! without `--out`.

use super::format::{format_value, series_text};
use crate::{Quantity, Value};

/// Every quantity as one row of an aligned text table: name, value, unit,
/// the seed's printed value and the agreement. Columns are padded to their
/// widest cell (counted in characters), the last column is not padded, and
/// no line ends in spaces.
///
/// So that the table stays readable in a terminal, a seed text longer than
/// [`SEED_WIDTH`] characters is cut with `…`, and the notes (why a value
/// differs, or what the comparison needed) are numbered in the agreement
/// column and listed in full below the table.
///
/// # Examples
/// ```
/// use zplane_motor::{report::text_table, Quantity, Value};
/// let qs = [
///     Quantity::plain("000.B1.wn", "B1.wn", Value::Real(551.2494617))
///         .unit("rad/s")
///         .seed("551.2495", true, None),
///     Quantity::plain("001.P4.CFF", "P4.CFF.gain", Value::Real(22.87249174))
///         .seed("22.8833", false, Some("B1 rounded to 0.0437")),
///     Quantity::plain("000.B2.W_over_Ia", "B2.b0", Value::Real(0.9531131267)),
///     Quantity::plain("001.P3", "P3.ia", Value::Series(vec![0.0, 0.5, 0.75, 0.875])),
/// ];
/// assert_eq!(
///     text_table(&qs),
///     "\
/// name         value                          unit   seed      agreement
/// B1.wn        551.2494617                    rad/s  551.2495  agrees
/// P4.CFF.gain  22.87249174                           22.8833   differs [1]
/// B2.b0        0.9531131267                          -         not printed
/// P3.ia        [0, 0.5, 0.75, …] (4 samples)         -         not printed
///
/// [1] P4.CFF.gain: B1 rounded to 0.0437
/// "
/// );
/// ```
#[must_use]
pub fn text_table(quantities: &[Quantity]) -> String {
    let mut rows: Vec<[String; 5]> =
        vec![["name", "value", "unit", "seed", "agreement"].map(str::to_string)];
    let mut notes: Vec<String> = Vec::new();
    for q in quantities {
        let (seed, verdict) = match &q.seed {
            Some(s) => {
                let word = if s.agrees { "agrees" } else { "differs" };
                let v = match &s.note {
                    None => word.to_string(),
                    Some(n) => {
                        notes.push(format!("{}: {}", q.name, one_line(&n.text())));
                        format!("{word} [{}]", notes.len())
                    }
                };
                (cut(&one_line(&s.printed.text()), SEED_WIDTH), v)
            }
            None => ("-".to_string(), "not printed".to_string()),
        };
        rows.push([
            q.name.clone(),
            cell_value(&q.value),
            q.unit.unwrap_or("").to_string(),
            seed,
            verdict,
        ]);
    }
    let mut width = [0usize; 5];
    for r in &rows {
        for (w, c) in width.iter_mut().zip(r) {
            *w = (*w).max(c.chars().count());
        }
    }
    let mut out = String::new();
    for r in &rows {
        let mut line = String::new();
        for (i, c) in r.iter().enumerate() {
            line.push_str(c);
            if i + 1 < r.len() {
                let pad = width[i] - c.chars().count() + 2;
                line.extend(std::iter::repeat_n(' ', pad));
            }
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    if !notes.is_empty() {
        out.push('\n');
        for (i, n) in notes.iter().enumerate() {
            out.push_str(&format!("[{}] {n}\n", i + 1));
        }
    }
    out
}

/// The widest seed text a table row shows; longer ones are cut with `…`
/// (the HTML report and `--json` carry them whole).
///
/// # Examples
/// ```
/// assert_eq!(zplane_motor::report::SEED_WIDTH, 28);
/// ```
pub const SEED_WIDTH: usize = 28;

/// The first `max` characters of `s`, with `…` in place of the rest.
fn cut(s: &str, max: usize) -> String {
    if s.chars().count() <= max {
        return s.to_string();
    }
    let head: String = s.chars().take(max - 1).collect();
    format!("{}…", head.trim_end())
}

/// How many samples of a long series a row shows.
const SERIES_SHOWN: usize = 3;

/// A value for a table cell: as [`format_value`], with long series cut to
/// their first samples so that the column stays narrow.
fn cell_value(v: &Value) -> String {
    match v {
        Value::Series(y) => series_text(y, SERIES_SHOWN),
        _ => format_value(v),
    }
}

/// Notes may hold line breaks; a table row may not.
fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}
