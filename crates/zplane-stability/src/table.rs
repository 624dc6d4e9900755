//! A stability table as people and programs read it: aligned text in the
//! textbook's layout, a LaTeX array, and JSON-ready rows.
//!
//! Every test (Jury, Raible, Routh) renders into this one shape, so the
//! command line and the tutorials print them the same way.

use serde_json::{Value, json};

use num_traits::One;

use crate::coeff::WorkCoeff;

/// One entry of a table.
///
/// # Examples
/// The first entries of the Routh tables of Examples 4.5.3 and 4.5.4 of the
/// textbook: `4.8` (golden `002.4.5.3.routh`) and `2.736 - 6.32K` (golden
/// `002.4.5.4.w_poly`; printed as the textbook prints it, a positive term
/// first), which has no numeric value.
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::routh_z;
/// use zplane_sym::parse_poly_sym;
/// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
/// let c = &routh_z(&p).unwrap().table().rows[0].cells[0];
/// assert_eq!((c.text.as_str(), c.latex.as_str(), c.value), ("4.8", "4.8", Some(4.8)));
/// let k = parse_poly_sym("z^2 + (6.32K - 1.368)z + 0.368", &["K"]).unwrap();
/// let c = &routh_z(&k).unwrap().table().rows[0].cells[0];
/// assert_eq!((c.text.as_str(), c.value), ("2.736 - 6.32K", None));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    /// Plain text, exact where the entry is exact (`-12/5`, `2.736 - 6.32K`).
    pub text: String,
    /// LaTeX.
    pub latex: String,
    /// The numeric value, where the entry is numeric.
    pub value: Option<f64>,
}

impl Cell {
    pub(crate) fn of<W: WorkCoeff>(w: &W) -> Self {
        let text = w.text();
        // An integer's LaTeX is its digits: format it once.
        let latex = match w.as_rational() {
            Some(q) if q.denom().is_one() => text.clone(),
            _ => w.latex(),
        };
        Cell { text, latex, value: w.value() }
    }

    #[cfg(test)]
    pub(crate) fn symbol(text: &str, latex: &str) -> Self {
        Cell { text: text.to_string(), latex: latex.to_string(), value: None }
    }
}

/// One row: a label (`row 3`, `w^2`), its entries, and a note (a multiplier,
/// a special-case annotation), which may be empty.
///
/// # Examples
/// Example 4.5.7's Raible array: row 2 is row 1 reversed with `α_3 = -0.3`
/// (golden `002.4.5.7.raible_alphas`).
/// ```
/// use zplane_poly::{Poly, Q};
/// let p: Poly<Q> = "z^3 + 0.7z^2 + 0.5z - 0.3".parse().unwrap();
/// let t = zplane_stability::raible(&p).unwrap().table();
/// let r = &t.rows[1];
/// assert_eq!((r.label.as_str(), r.label_latex.as_str()), ("row 2", "\\text{row } 2"));
/// assert_eq!((r.note.as_str(), r.note_latex.as_str()), ("α_3 = -0.3", "\\alpha_{3} = -0.3"));
/// assert_eq!(r.cells[0].text, "-0.3");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The row's label as the textbook writes it.
    pub label: String,
    /// The label in LaTeX.
    pub label_latex: String,
    /// The entries.
    pub cells: Vec<Cell>,
    /// A note in plain text (`α_3 = -0.3`), or empty.
    pub note: String,
    /// The note in LaTeX, or empty.
    pub note_latex: String,
}

/// A rendered table.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::routh_z;
/// // Example 4.5.3 of the textbook.
/// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
/// let t = routh_z(&p).unwrap().table();
/// assert_eq!(t.rows_text()[2], ["2", "0"]);
/// assert!(t.to_text().contains("w^0"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Rows in order.
    pub rows: Vec<Row>,
    /// Notes printed under the table (special cases, scaling).
    pub notes: Vec<String>,
}

impl Table {
    /// The entries of every row as exact strings.
    ///
    /// # Examples
    /// Example 4.5.3's Routh table (golden `002.4.5.3.routh`: rows `4.8 0.8`,
    /// `3.2 -0.8`, `2 0`, `-0.8`).
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
    /// let t = zplane_stability::routh_z(&p).unwrap().table();
    /// assert_eq!(t.rows_text(), [vec!["4.8", "0.8"], vec!["3.2", "-0.8"], vec!["2", "0"], vec!["-0.8"]]);
    /// ```
    #[must_use]
    pub fn rows_text(&self) -> Vec<Vec<String>> {
        self.rows.iter().map(|r| r.cells.iter().map(|c| c.text.clone()).collect()).collect()
    }

    /// The entries of every row as numbers (`None` where an entry is symbolic).
    ///
    /// # Examples
    /// Example 4.5.3's Routh table (golden `002.4.5.3.routh`), and Example
    /// 4.5.4's, whose `w^2` row starts with `2.736 - 6.32K` (golden `002.4.5.4.w_poly`).
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::routh_z;
    /// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
    /// let t = routh_z(&p).unwrap().table();
    /// assert_eq!(t.rows_f64()[0], [Some(4.8), Some(0.8)]);
    /// let k = zplane_sym::parse_poly_sym("z^2 + (6.32K - 1.368)z + 0.368", &["K"]).unwrap();
    /// assert_eq!(routh_z(&k).unwrap().table().rows_f64()[0][0], None);
    /// ```
    #[must_use]
    pub fn rows_f64(&self) -> Vec<Vec<Option<f64>>> {
        self.rows.iter().map(|r| r.cells.iter().map(|c| c.value).collect()).collect()
    }

    /// Aligned plain text: label column, right-aligned entries, then notes.
    ///
    /// A table whose aligned lines would be wider than
    /// [`MAX_ALIGNED_WIDTH`] characters (the exact tables of degree 50 and
    /// more, whose columns are as wide as their widest elided entry) is
    /// printed one row per line without column padding, entries separated
    /// by two spaces, under a line saying so: the degree-100 Jury table of
    /// the benches' polynomial is then about 0.3 MB instead of 1.15 MB.
    ///
    /// ```
    /// use zplane_stability::{Cell, Row, Table, MAX_ALIGNED_WIDTH};
    /// let cell = |t: &str| Cell { text: t.into(), latex: t.into(), value: None };
    /// let row = |cells: Vec<Cell>| Row { label: "row 1".into(), label_latex: "row 1".into(),
    ///                                    cells, note: String::new(), note_latex: String::new() };
    /// // Narrow: aligned in columns.
    /// let t = Table { rows: vec![row(vec![cell("1"), cell("-22")]), row(vec![cell("333")])],
    ///                 notes: vec![] };
    /// assert_eq!(t.to_text(), "row 1    1  -22\nrow 1  333\n");
    /// // Wide: one row per line, unpadded.
    /// let wide = "9".repeat(MAX_ALIGNED_WIDTH);
    /// let t = Table { rows: vec![row(vec![cell(&wide), cell("1")]), row(vec![cell("2")])],
    ///                 notes: vec![] };
    /// assert!(t.to_text().ends_with("\nrow 1  2\n"));
    /// ```
    #[must_use]
    pub fn to_text(&self) -> String {
        let ncol = self.rows.iter().map(|r| r.cells.len()).max().unwrap_or(0);
        let lw = self.rows.iter().map(|r| r.label.chars().count()).max().unwrap_or(0);
        let mut w = vec![0usize; ncol];
        for r in &self.rows {
            for (j, c) in r.cells.iter().enumerate() {
                w[j] = w[j].max(c.text.chars().count());
            }
        }
        if lw + w.iter().map(|x| x + 2).sum::<usize>() > MAX_ALIGNED_WIDTH {
            return self.to_text_unaligned(lw);
        }
        self.write_rows(String::new(), lw, Some(&w))
    }

    /// One row per line, entries separated by two spaces (labels padded to
    /// `lw`), under a line saying that the columns are not aligned.
    fn to_text_unaligned(&self, lw: usize) -> String {
        let head = format!(
            "(rows wider than {MAX_ALIGNED_WIDTH} characters: one row per line, entries separated by two spaces, not aligned in columns)\n"
        );
        self.write_rows(head, lw, None)
    }

    /// The rows after `out`, labels padded to `lw`; with `widths`, every
    /// column right-aligned to its width (missing cells blank), without,
    /// each row's own entries two spaces apart; then the notes.
    fn write_rows(&self, mut out: String, lw: usize, widths: Option<&[usize]>) -> String {
        // Padding pushed as one slice of spaces (a `{:>width$}` format writes
        // its fill one character at a time, and wide tables have long runs).
        let widest = widths.unwrap_or(&[]).iter().copied().chain([lw]).max().unwrap_or(0);
        let spaces = " ".repeat(widest);
        let pad = |line: &mut String, n: usize| line.push_str(&spaces[..n]);
        for r in &self.rows {
            let mut line = String::with_capacity(
                lw + widths.unwrap_or(&[]).iter().map(|x| x + 2).sum::<usize>(),
            );
            line.push_str(&r.label);
            pad(&mut line, lw.saturating_sub(r.label.chars().count()));
            match widths {
                Some(w) => {
                    for (j, width) in w.iter().enumerate() {
                        let t = r.cells.get(j).map_or("", |c| c.text.as_str());
                        line.push_str("  ");
                        pad(&mut line, width.saturating_sub(t.chars().count()));
                        line.push_str(t);
                    }
                }
                None => {
                    for c in &r.cells {
                        line.push_str("  ");
                        line.push_str(&c.text);
                    }
                }
            }
            if !r.note.is_empty() {
                line.push_str("    ");
                line.push_str(&r.note);
            }
            out.push_str(line.trim_end());
            out.push('\n');
        }
        for n in &self.notes {
            out.push_str(n);
            out.push('\n');
        }
        out
    }

    /// The table with every number of more than `max_digits` digits in its
    /// entries and notes replaced by `≈ 1.2346e-340 (812 digits)`
    /// ([`elide_long_numbers`]): for text and LaTeX, whose readers cannot use
    /// an 800-digit entry; JSON keeps the exact entries.
    ///
    /// ```
    /// use zplane_stability::{Cell, Row, Table};
    /// let big = format!("1{}", "0".repeat(70));
    /// let cell = Cell { text: big.clone(), latex: big, value: Some(1e70) };
    /// let row = Row { label: "row 1".into(), label_latex: "row 1".into(), cells: vec![cell],
    ///                 note: String::new(), note_latex: String::new() };
    /// let t = Table { rows: vec![row], notes: vec![] }.elided(60);
    /// assert_eq!(t.rows[0].cells[0].text, "≈ 1.0000e70 (71 digits)");
    /// ```
    ///
    /// Then every entry still longer than [`MAX_SHOWN_CHARS`] characters (a
    /// symbolic entry of a high-degree table: 37,000 characters in row 1 of
    /// `z^30 + K z^3 + 0.5 z + 0.1`) is cut to its head and its size,
    /// `-0.1K^30 + … (37094 characters)` ([`elide_long_text`]).
    #[must_use]
    pub fn elided(mut self, max_digits: usize) -> Table {
        let latex = |s: &str| {
            elide_long_text(&elide_long_numbers(s, max_digits), MAX_SHOWN_CHARS)
                .replace('≈', "\\approx ")
                .replace('…', "\\ldots")
        };
        let text = |s: &str| elide_long_text(&elide_long_numbers(s, max_digits), MAX_SHOWN_CHARS);
        for r in &mut self.rows {
            for c in &mut r.cells {
                c.text = text(&c.text);
                c.latex = latex(&c.latex);
            }
            r.note = text(&r.note);
            r.note_latex = latex(&r.note_latex);
        }
        for n in &mut self.notes {
            *n = text(n);
        }
        self
    }

    /// A LaTeX `array`, labels in the first column and notes in the last.
    ///
    /// # Examples
    /// Example 4.5.3's Routh table (golden `002.4.5.3.routh`): two entry columns, no notes.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
    /// let l = zplane_stability::routh_z(&p).unwrap().table().to_latex();
    /// assert!(l.starts_with("\\begin{array}{l|rr}\nw^{3} & 4.8 & 0.8 \\\\\n"));
    /// assert!(l.ends_with("w^{0} & -0.8 &  \\\\\n\\end{array}"));
    /// ```
    #[must_use]
    pub fn to_latex(&self) -> String {
        let ncol = self.rows.iter().map(|r| r.cells.len()).max().unwrap_or(0);
        let has_notes = self.rows.iter().any(|r| !r.note_latex.is_empty());
        let mut spec = String::from("l|");
        spec.push_str(&"r".repeat(ncol));
        if has_notes {
            spec.push_str("|l");
        }
        let mut out = format!("\\begin{{array}}{{{spec}}}\n");
        for r in &self.rows {
            let mut parts = vec![r.label_latex.clone()];
            for j in 0..ncol {
                parts.push(r.cells.get(j).map_or(String::new(), |c| c.latex.clone()));
            }
            if has_notes {
                parts.push(r.note_latex.clone());
            }
            out.push_str(&parts.join(" & "));
            out.push_str(" \\\\\n");
        }
        out.push_str("\\end{array}");
        out
    }

    /// JSON-ready data: `{"rows": [{"label", "entries", "values", "note"}], "notes": [...]}`.
    ///
    /// # Examples
    /// Example 4.5.3's Routh table (golden `002.4.5.3.routh`).
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use serde_json::json;
    /// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
    /// let v = zplane_stability::routh_z(&p).unwrap().table().to_json();
    /// let row = json!({"label": "w^3", "entries": ["4.8", "0.8"], "values": [4.8, 0.8], "note": null});
    /// assert_eq!(v["rows"][0], row);
    /// assert_eq!(v["rows"].as_array().map(Vec::len), Some(4));
    /// ```
    #[must_use]
    pub fn to_json(&self) -> Value {
        let rows: Vec<Value> = self
            .rows
            .iter()
            .map(|r| {
                json!({
                    "label": r.label,
                    "entries": r.cells.iter().map(|c| c.text.clone()).collect::<Vec<_>>(),
                    "values": r.cells.iter().map(|c| c.value).collect::<Vec<_>>(),
                    "note": if r.note.is_empty() { Value::Null } else { Value::from(r.note.clone()) },
                })
            })
            .collect();
        json!({ "rows": rows, "notes": self.notes })
    }
}

/// The widest aligned line [`Table::to_text`] prints, in characters: a
/// table whose aligned lines would be wider is printed one row per line,
/// unpadded (some 40 columns of elided 26-character entries; every
/// textbook table is under 160).
///
/// ```
/// assert_eq!(zplane_stability::MAX_ALIGNED_WIDTH, 1000);
/// ```
pub const MAX_ALIGNED_WIDTH: usize = 1000;

/// The longest entry [`Table::elided`] shows whole, in characters.
///
/// ```
/// use zplane_stability::{Cell, Row, Table, MAX_SHOWN_CHARS};
/// let cell = |t: String| Cell { text: t.clone(), latex: t, value: None };
/// let row = |cells| Row { label: "row 1".into(), label_latex: "row 1".into(), cells,
///                         note: String::new(), note_latex: String::new() };
/// let (fits, long) = ("K".repeat(MAX_SHOWN_CHARS), "K".repeat(MAX_SHOWN_CHARS + 1));
/// let t = Table { rows: vec![row(vec![cell(fits.clone()), cell(long)])], notes: vec![] }.elided(60);
/// assert_eq!(t.rows[0].cells[0].text, fits);
/// assert!(t.rows[0].cells[1].text.ends_with(" … (201 characters)"));
/// ```
pub const MAX_SHOWN_CHARS: usize = 200;

/// Characters of an entry kept by [`elide_long_text`] before the marker.
const HEAD_CHARS: usize = 60;

/// `s` itself when it has at most `max_chars` characters; otherwise its
/// first 60 characters (fewer when `max_chars` is smaller), cut at a space
/// when one is near, followed by ` … (N characters)` with `N` the length of
/// `s`. For text whose full form is too long to read (`--full` prints it).
///
/// ```
/// use zplane_stability::elide_long_text;
/// let long = vec!["K"; 100].join(" + "); // 397 characters
/// let cut = elide_long_text(&long, 200);
/// assert!(cut.starts_with("K + K + "));
/// assert!(cut.ends_with(" … (397 characters)"));
/// assert_eq!(elide_long_text("K + 1", 200), "K + 1");
/// ```
#[must_use]
pub fn elide_long_text(s: &str, max_chars: usize) -> String {
    let n = s.chars().count();
    if n <= max_chars {
        return s.to_string();
    }
    let keep = HEAD_CHARS.min(max_chars);
    let end = s.char_indices().nth(keep).map_or(s.len(), |(i, _)| i);
    let mut head = &s[..end];
    if let Some(sp) = head.rfind(' ') {
        if sp >= end / 2 {
            head = &s[..sp];
        }
    }
    format!("{} … ({n} characters)", head.trim_end())
}

/// Replaces each number of more than `max_digits` digits in `s` — an
/// integer, a decimal `123.45` or a fraction `n/d` of such — by its value to
/// five significant digits and its length, `≈ -1.2346e-340 (812 digits)`.
/// The value is read from the leading digits and the lengths, so it is
/// exact to the digits shown (within one unit of the last); numbers of up to
/// `max_digits` digits are left as they are.
///
/// ```
/// use zplane_stability::elide_long_numbers;
/// let n = format!("-{}/{}", "12345678".repeat(10), "9".repeat(30));
/// // -1.2345678…e79 / (1e30 - 1) ≈ -1.2346e49.
/// assert_eq!(elide_long_numbers(&n, 60), "≈ -1.2346e49 (110 digits)");
/// assert_eq!(elide_long_numbers("x = 3/4", 60), "x = 3/4");
/// ```
#[must_use]
pub fn elide_long_numbers(s: &str, max_digits: usize) -> String {
    let b = s.as_bytes();
    if b.iter().filter(|c| c.is_ascii_digit()).count() <= max_digits {
        return s.to_string();
    }
    let mut out = String::with_capacity(s.len().min(4096));
    let mut i = 0;
    let mut last = 0;
    while i < b.len() {
        if !b[i].is_ascii_digit() {
            i += 1;
            continue;
        }
        // A token: digits, optionally one '.' and one '/' joining digit runs.
        let start = i;
        let mut end = i;
        let mut parts: Vec<(usize, usize)> = Vec::new(); // digit runs
        let mut seps: Vec<u8> = Vec::new();
        loop {
            let run = end;
            while end < b.len() && b[end].is_ascii_digit() {
                end += 1;
            }
            parts.push((run, end));
            if end + 1 < b.len()
                && (b[end] == b'.' || b[end] == b'/')
                && b[end + 1].is_ascii_digit()
            {
                seps.push(b[end]);
                end += 1;
            } else {
                break;
            }
        }
        i = end;
        let digits: usize = parts.iter().map(|(a, e)| e - a).sum();
        if digits <= max_digits {
            continue;
        }
        let negative = start > 0 && b[start - 1] == b'-';
        let cut = if negative { start - 1 } else { start };
        // Numerator and denominator as (leading digits, decimal exponent).
        let mut num: Option<(f64, i64)> = None;
        let mut den: Option<(f64, i64)> = None;
        let mut k = 0;
        let mut in_den = false;
        while k < parts.len() {
            let (a, e) = parts[k];
            let mut int = &s[a..e];
            let mut frac = "";
            if seps.get(k) == Some(&b'.') {
                let (fa, fe) = parts[k + 1];
                frac = &s[fa..fe];
                k += 1;
            }
            int = int.trim_start_matches('0');
            let all = format!("{int}{frac}");
            let sig = all.trim_start_matches('0');
            let head: f64 =
                sig.get(..17.min(sig.len())).and_then(|h| h.parse().ok()).unwrap_or(0.0);
            // value = head * 10^(len(sig) - len(head) - len(frac)) with the leading zeros.
            let exp = sig.len() as i64 - 17.min(sig.len()) as i64 - frac.len() as i64;
            let v = (head, exp);
            if in_den {
                den = Some(v)
            } else {
                num = Some(v)
            }
            if seps.get(k) == Some(&b'/') {
                in_den = true;
            }
            k += 1;
        }
        let (nh, ne) = num.unwrap_or((0.0, 0));
        let (dh, de) = den.unwrap_or((1.0, 0));
        let text = if nh == 0.0 {
            "0".to_string()
        } else {
            let m = nh / dh;
            let mut e10 = ne - de + m.abs().log10().floor() as i64;
            let mut mant = m / 10f64.powi(m.abs().log10().floor() as i32);
            if mant.abs() >= 9.99995 {
                mant /= 10.0;
                e10 += 1;
            }
            format!("{mant:.4}e{e10}")
        };
        out.push_str(&s[last..cut]);
        out.push_str(&format!("≈ {}{text} ({digits} digits)", if negative { "-" } else { "" }));
        last = end;
    }
    out.push_str(&s[last..]);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(label: &str, cells: &[&str], note: &str) -> Row {
        Row {
            label: label.into(),
            label_latex: label.into(),
            cells: cells.iter().map(|t| Cell::symbol(t, t)).collect(),
            note: note.into(),
            note_latex: note.into(),
        }
    }

    #[test]
    fn text_is_aligned_and_latex_is_an_array() {
        let t = Table {
            rows: vec![row("w^2", &["-12/5", "1"], ""), row("w^1", &["3"], "n")],
            notes: vec![],
        };
        assert_eq!(t.to_text(), "w^2  -12/5  1\nw^1      3       n\n");
        assert_eq!(
            t.to_latex(),
            "\\begin{array}{l|rr|l}\nw^2 & -12/5 & 1 &  \\\\\nw^1 & 3 &  & n \\\\\n\\end{array}"
        );
    }
}
