//! A [`Document`] as one self-contained HTML page: inline CSS, math as
//! MathML, figures as inline SVG; no script, no external resource.
//!
//! The `<body>` carries `data-figures` and `data-math`, the numbers of
//! figures and formulas written, so that a browser check can compare them
//! with what the browser parsed and laid out.

use std::fmt::Write as _;

use zplane_poly::expr::escape_xml;

use super::doc::{Block, Document, Figure, Section};
use super::format::value_html;
use crate::prose::{Formula, Inline, Prose};
use crate::{Quantity, Value};

/// `s` escaped for HTML text and attribute values (`&`, `<`, `>`, `"`).
fn escape_html(s: &str) -> String {
    escape_xml(s)
}

/// The rendered page and what it holds.
///
/// # Examples
/// ```
/// use zplane_motor::report::{render_document, Document};
/// let r = render_document(&Document::default(), true);
/// assert_eq!((r.figures, r.math), (0, 0));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Rendered {
    /// The HTML document.
    pub html: String,
    /// The number of figures (each one inline `<svg>`).
    pub figures: usize,
    /// The number of `<math>` elements.
    pub math: usize,
}

const CSS: &str = r#"
:root { color-scheme: light; }
body { font-family: "DejaVu Sans", "Noto Sans", "Segoe UI", Helvetica, Arial, sans-serif;
  max-width: 1280px; margin: 0 auto; padding: 1.5rem 2rem 4rem; line-height: 1.55;
  color: #1b1b1f; background: #fff; }
h1 { font-size: 1.9rem; margin-bottom: .2rem; }
h2 { font-size: 1.45rem; margin-top: 2.6rem; padding-bottom: .25rem; border-bottom: 2px solid #c9cbe0; }
h3 { font-size: 1.1rem; margin-top: 1.6rem; color: #2b2d6e; }
p { margin: .55rem 0; }
math { font-family: "Latin Modern Math", "STIX Two Math", "Cambria Math", math; font-size: 1.12em; }
math[display="block"] { margin: .7rem 0 .7rem 1.5rem; font-size: 1.2em; }
.eq { overflow-x: auto; overflow-y: hidden; scrollbar-width: thin; }
.notice { background: #fff7dc; border-left: 5px solid #d9a400; padding: .6rem 1rem; margin: 1rem 0; }
nav.toc { background: #f5f6fb; border: 1px solid #dfe1ee; padding: .5rem 1.2rem; margin: 1rem 0; }
nav.toc ol { margin: .3rem 0; padding-left: 1.4rem; columns: 2; }
table { border-collapse: collapse; margin: .9rem 0 1.3rem; font-size: .9rem; }
table.q { width: 100%; }
th { text-align: left; background: #eef0f8; border-bottom: 2px solid #c9cbe0; padding: .4rem .6rem; }
td { border-bottom: 1px solid #e3e4ee; padding: .35rem .6rem; vertical-align: middle; }
td.name { max-width: 12rem; }
td.name code { font-size: .82rem; color: #3b3d7a; overflow-wrap: anywhere; }
td.analytic { min-width: 9rem; }
td .scroll.seed { max-width: 11rem; overflow-x: auto; overflow-y: hidden; }
td.analytic .scroll { max-width: 20rem; overflow-x: auto; overflow-y: hidden; padding: .15rem 0; }
td.analytic math { math-style: normal; font-size: 1em; }
td.num { font-variant-numeric: tabular-nums; white-space: nowrap; }
td.list { font-variant-numeric: tabular-nums; max-width: 15rem; font-size: .85rem; }
td.seed { font-variant-numeric: tabular-nums; min-width: 6rem; max-width: 11rem; overflow-wrap: break-word; }
td.verdict { min-width: 11rem; max-width: 18rem; }
.hint { color: #6b6d80; font-size: .8rem; }
.ok { color: #17692b; font-weight: 600; }
.bad { color: #a3141a; font-weight: 600; }
.na { color: #76788a; }
.note { display: block; color: #3d3f50; font-size: .82rem; margin-top: .15rem; }
code.tex { background: #fbecec; color: #8a1010; padding: 0 .2rem; }
figure { margin: 1.4rem 0 1.8rem; }
figure svg { display: block; width: 100%; max-width: 820px; height: auto; margin: 0 auto;
  border: 1px solid #e3e4ee; }
figcaption { text-align: center; font-size: .9rem; color: #34364a; margin-top: .4rem; }
figcaption b { color: #1b1b1f; }
"#;

struct Writer {
    out: String,
    math: usize,
    figures: usize,
}

impl Writer {
    /// A formula as a `<math>` element.
    fn math(&mut self, f: &Formula, block: bool) {
        self.math += 1;
        self.out.push_str(&f.mathml_element(block));
    }

    /// Text with inline formulas.
    fn prose(&mut self, p: &Prose) {
        for piece in &p.0 {
            match piece {
                Inline::Text(t) => self.out.push_str(&escape_html(t)),
                Inline::Math(f) => self.math(f, false),
            }
        }
    }

    fn block(&mut self, b: &Block, seed_motor: bool) {
        match b {
            Block::Heading(h) => {
                self.out.push_str("<h3>");
                self.prose(h);
                self.out.push_str("</h3>\n");
            }
            Block::Text(t) => {
                self.out.push_str("<p>");
                self.prose(t);
                self.out.push_str("</p>\n");
            }
            Block::Notice(t) => {
                self.out.push_str("<p class=\"notice\">");
                self.prose(t);
                self.out.push_str("</p>\n");
            }
            Block::Formula(f) => {
                self.out.push_str("<div class=\"eq\">");
                self.math(f, true);
                self.out.push_str("</div>\n");
            }
            Block::Quantities(qs) => self.quantities(qs, seed_motor),
            Block::Table { header, rows } => {
                self.out.push_str("<table class=\"plain\"><thead><tr>");
                for h in header {
                    self.out.push_str("<th>");
                    self.prose(h);
                    self.out.push_str("</th>");
                }
                self.out.push_str("</tr></thead><tbody>\n");
                for r in rows {
                    self.out.push_str("<tr>");
                    for c in r {
                        self.out.push_str("<td>");
                        self.prose(c);
                        self.out.push_str("</td>");
                    }
                    self.out.push_str("</tr>\n");
                }
                self.out.push_str("</tbody></table>\n");
            }
            Block::Figure(f) => self.figure(f),
        }
    }

    fn quantities(&mut self, qs: &[Quantity], seed_motor: bool) {
        let seed_head = if seed_motor { "Seed prints" } else { "Seed prints (seeds' motor)" };
        let _ = writeln!(
            self.out,
            "<table class=\"q\"><thead><tr><th>Quantity</th><th>Analytic</th><th>Value</th>\
             <th>{seed_head}</th><th>Agreement</th></tr></thead><tbody>"
        );
        for (i, q) in qs.iter().enumerate() {
            let _ = write!(
                self.out,
                "<tr id=\"q-{}\"><td class=\"name\"><code>{}</code></td>",
                escape_html(&q.name),
                escape_html(&q.name)
            );
            // Consecutive rows with the same analytic form (a numerator and
            // its denominator) share one cell.
            let same_as_previous =
                i > 0 && q.analytic.is_some() && qs[i - 1].analytic == q.analytic;
            if !same_as_previous {
                let run = if q.analytic.is_none() {
                    1
                } else {
                    qs[i..].iter().take_while(|r| r.analytic == q.analytic).count()
                };
                if run > 1 {
                    let _ = write!(self.out, "<td class=\"analytic\" rowspan=\"{run}\">");
                } else {
                    self.out.push_str("<td class=\"analytic\">");
                }
                if let Some(f) = &q.analytic {
                    // A block of bounded width, so that a long formula
                    // scrolls inside its cell instead of widening the table.
                    self.out.push_str("<div class=\"scroll\">");
                    self.math(f, false);
                    self.out.push_str("</div>");
                }
                self.out.push_str("</td>");
            }
            let class = match q.value {
                Value::Real(_) | Value::Complex { .. } => "num",
                _ => "list",
            };
            let _ = write!(self.out, "<td class=\"{class}\">");
            self.out.push_str(&value_html(&q.value));
            if let Some(u) = q.unit {
                let _ = write!(self.out, " <span class=\"unit\">{}</span>", escape_html(u));
            }
            self.out.push_str("</td><td class=\"seed\">");
            match &q.seed {
                Some(s) => {
                    self.out.push_str("<div class=\"scroll seed\">");
                    self.prose(&s.printed);
                    self.out.push_str("</div>");
                }
                None => self.out.push_str("<span class=\"na\">—</span>"),
            }
            self.out.push_str("</td><td class=\"verdict\">");
            match &q.seed {
                Some(s) if !seed_motor => {
                    self.out.push_str("<span class=\"na\">not compared: another motor</span>");
                    if let Some(n) = &s.note {
                        self.out.push_str("<span class=\"note\">");
                        self.prose(n);
                        self.out.push_str("</span>");
                    }
                }
                Some(s) => {
                    if s.agrees {
                        self.out.push_str("<span class=\"ok\">✓ agrees</span>");
                    } else {
                        self.out.push_str("<span class=\"bad\">✗ seed differs</span>");
                    }
                    if let Some(n) = &s.note {
                        self.out.push_str("<span class=\"note\">");
                        self.prose(n);
                        self.out.push_str("</span>");
                    }
                }
                None => self.out.push_str("<span class=\"na\">not printed</span>"),
            }
            self.out.push_str("</td></tr>\n");
        }
        self.out.push_str("</tbody></table>\n");
    }

    fn figure(&mut self, f: &Figure) {
        self.figures += 1;
        let _ = write!(
            self.out,
            "<figure id=\"fig-{}\" data-fig=\"{}\">",
            escape_html(&f.id),
            escape_html(&f.id)
        );
        // The SVG goes in as it is: plotters writes a complete element with
        // a viewBox, so CSS can scale it. An XML declaration, if any, is
        // dropped (it is not allowed inside HTML).
        let svg = f.svg.trim();
        let svg = match svg.find("<svg") {
            Some(i) => &svg[i..],
            None => svg,
        };
        self.out.push_str(svg);
        // "Plot", not "Figure": the seeds' Fig. 2 to Fig. 5 are block
        // diagrams that the captions name, and a "Figure 4" of the report
        // beside the seeds' "Fig. 4" would confuse the reader.
        let _ = write!(self.out, "<figcaption><b>Plot {}.</b> ", self.figures);
        self.prose(&f.caption);
        self.out.push_str("</figcaption></figure>\n");
    }

    fn section(&mut self, s: &Section, seed_motor: bool) {
        let _ = write!(self.out, "<section id=\"{}\">\n<h2>", escape_html(&s.id));
        self.prose(&s.title);
        self.out.push_str("</h2>\n");
        for b in &s.blocks {
            self.block(b, seed_motor);
        }
        self.out.push_str("</section>\n");
    }
}

/// Write a document as one HTML page. `seed_motor` says whether the motor is
/// the seeds' own: when it is not, the seed columns are labelled as
/// referring to the seeds' motor and no agreement is claimed.
///
/// # Examples
/// ```
/// use zplane_motor::report::{render_document, Document, Section};
/// use zplane_motor::{Inline, Prose, Quantity, Value};
/// use zplane_poly::expr::Expr;
///
/// let mut s = Section::new("A-2", "Problem A-2");
/// let nsd = Expr::apply("NSD", vec![Expr::symbol("z")]);
/// s.text(Prose(vec![Inline::from("The pole of "), Inline::from(nsd), Inline::from(":")]));
/// let rt = Expr::frac(Expr::product(vec![Expr::symbol("R_p"), Expr::symbol("T")]), Expr::symbol("L_p"));
/// s.quantities(vec![
///     Quantity::new("000.A2.exp", "A2.a", Expr::call("exp", rt.negate()), Value::Real(0.8860957781))
///         .seed("0.8861", true, None),
/// ]);
/// let doc = Document { title: "Motor".into(), intro: vec![], sections: vec![s] };
/// let r = render_document(&doc, true);
/// assert_eq!((r.math, r.figures), (2, 0));
/// assert!(r.html.contains("data-math=\"2\"") && r.html.contains("✓ agrees"));
/// ```
#[must_use]
pub fn render_document(doc: &Document, seed_motor: bool) -> Rendered {
    let mut w = Writer { out: String::new(), math: 0, figures: 0 };
    let _ = write!(w.out, "<header><h1>");
    w.out.push_str(&escape_html(&doc.title));
    w.out.push_str("</h1></header>\n");
    for b in &doc.intro {
        w.block(b, seed_motor);
    }
    if !doc.sections.is_empty() {
        w.out.push_str("<nav class=\"toc\"><b>Contents</b><ol>");
        for s in &doc.sections {
            let _ = write!(w.out, "<li><a href=\"#{}\">", escape_html(&s.id));
            w.prose(&s.title);
            w.out.push_str("</a></li>");
        }
        w.out.push_str("</ol></nav>\n");
    }
    for s in &doc.sections {
        w.section(s, seed_motor);
    }
    let title = escape_html(&doc.title);
    let html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{title}</title>\n<style>{CSS}</style>\n</head>\n\
         <body data-figures=\"{}\" data-math=\"{}\">\n{}</body>\n</html>\n",
        w.figures, w.math, w.out
    );
    Rendered { html, figures: w.figures, math: w.math }
}
