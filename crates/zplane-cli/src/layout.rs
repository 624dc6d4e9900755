//! Plain-text layout: stacked fractions and aligned tables.

/// A fraction with the numerator and denominator centred over a rule, the
/// way the textbook prints a transfer function:
///
/// ```text
///          z^2 - z + 0.02
/// G(z) = ----------------------
///        z^3 - 2.4z^2 + z - 0.4
/// ```
///
/// A denominator of `1` prints on one line (`G(z) = num`).
pub(crate) fn fraction(lhs: &str, num: &str, den: Option<&str>) -> String {
    let Some(den) = den else {
        return format!("{lhs} = {num}\n");
    };
    let width = num.chars().count().max(den.chars().count());
    let pad = " ".repeat(lhs.chars().count() + 3);
    let centre = |s: &str| {
        let n = s.chars().count();
        let left = (width - n).div_ceil(2);
        format!("{pad}{}{s}", " ".repeat(left)).trim_end().to_string()
    };
    format!("{}\n{lhs} = {}\n{}\n", centre(num), "-".repeat(width), centre(den))
}

/// Rows of cells aligned in columns (two spaces apart), the first row a header.
pub(crate) fn table(rows: &[Vec<String>]) -> String {
    let cols = rows.iter().map(Vec::len).max().unwrap_or(0);
    let mut widths = vec![0; cols];
    for row in rows {
        for (i, cell) in row.iter().enumerate() {
            widths[i] = widths[i].max(cell.chars().count());
        }
    }
    let mut out = String::new();
    for row in rows {
        let mut line = String::new();
        for (i, cell) in row.iter().enumerate() {
            if i > 0 {
                line.push_str("  ");
            }
            line.push_str(cell);
            line.push_str(&" ".repeat(widths[i] - cell.chars().count()));
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fraction_centres_the_shorter_line() {
        let s = fraction("G(z)", "z^2 - z + 0.02", Some("z^3 - 2.4z^2 + z - 0.4"));
        assert_eq!(
            s,
            "           z^2 - z + 0.02\nG(z) = ----------------------\n       z^3 - 2.4z^2 + z - 0.4\n"
        );
        assert_eq!(fraction("G(z)", "z", None), "G(z) = z\n");
    }

    #[test]
    fn table_aligns_columns() {
        let rows = vec![
            vec!["root".to_string(), "|z|".to_string()],
            vec!["0.2 + 0.4j".to_string(), "0.447214".to_string()],
        ];
        assert_eq!(table(&rows), "root        |z|\n0.2 + 0.4j  0.447214\n");
    }
}
