//! A stability table as people and programs read it: aligned text in the
//! textbook's layout, a LaTeX array, and JSON-ready rows.
//!
//! Every test (Jury, Raible, Routh) renders into this one shape, so the
//! command line and the tutorials print them the same way.

use serde_json::{Value, json};

use num_traits::One;

use crate::coeff::WorkCoeff;

/// One entry of a table.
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
        let latex = match crate::exact::as_q_ref(w) {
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
    #[must_use]
    pub fn rows_text(&self) -> Vec<Vec<String>> {
        self.rows.iter().map(|r| r.cells.iter().map(|c| c.text.clone()).collect()).collect()
    }

    /// The entries of every row as numbers (`None` where an entry is symbolic).
    #[must_use]
    pub fn rows_f64(&self) -> Vec<Vec<Option<f64>>> {
        self.rows.iter().map(|r| r.cells.iter().map(|c| c.value).collect()).collect()
    }

    /// Aligned plain text: label column, right-aligned entries, then notes.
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
        let mut out = String::new();
        // Padding pushed as one slice of spaces (a `{:>width$}` format writes
        // its fill one character at a time, and wide tables have long runs).
        let spaces = " ".repeat(w.iter().copied().chain([lw]).max().unwrap_or(0));
        let pad = |line: &mut String, n: usize| line.push_str(&spaces[..n]);
        for r in &self.rows {
            let mut line = String::with_capacity(lw + w.iter().map(|x| x + 2).sum::<usize>());
            line.push_str(&r.label);
            pad(&mut line, lw.saturating_sub(r.label.chars().count()));
            for (j, width) in w.iter().enumerate() {
                let t = r.cells.get(j).map_or("", |c| c.text.as_str());
                line.push_str("  ");
                pad(&mut line, width.saturating_sub(t.chars().count()));
                line.push_str(t);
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

    /// A LaTeX `array`, labels in the first column and notes in the last.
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
