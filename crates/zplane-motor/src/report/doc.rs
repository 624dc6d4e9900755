//! The report as a document: sections of paragraphs, equations, coefficient
//! tables and figures, independent of how it is written out.

use crate::Quantity;

/// A whole report: a title, an opening (parameters, notices) and the
/// sections, one per problem.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Document {
    /// The page title.
    pub title: String,
    /// Blocks before the first section.
    pub intro: Vec<Block>,
    /// The sections in reading order.
    pub sections: Vec<Section>,
}

/// One problem of the seeds (or a group of related results).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Section {
    /// The anchor (`"A-1"`, `"P4"`), unique in the document.
    pub id: String,
    /// The heading.
    pub title: String,
    /// The content.
    pub blocks: Vec<Block>,
}

/// A piece of a section.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Block {
    /// A subheading.
    Heading(String),
    /// A paragraph of text; `$…$` encloses inline LaTeX (write `\$` for a
    /// dollar sign).
    Text(String),
    /// A notice set apart from the text (a warning, the seeds' motor).
    Notice(String),
    /// A displayed equation in LaTeX.
    Math(String),
    /// The coefficient table: each quantity's analytic form, value, unit, the
    /// seed's printed value and whether they agree.
    Quantities(Vec<Quantity>),
    /// A plain table; cells are text with `$…$` inline LaTeX as in
    /// [`Block::Text`].
    Table {
        /// The column headings.
        header: Vec<String>,
        /// The rows.
        rows: Vec<Vec<String>>,
    },
    /// A figure.
    Figure(Figure),
}

/// A figure: an SVG drawing and its caption.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// The anchor, unique in the document (`"C1-step-ia"`).
    pub id: String,
    /// The caption: text with `$…$` inline LaTeX.
    pub caption: String,
    /// The SVG document (`<svg …>…</svg>`), as `zplane-plot` draws it.
    pub svg: String,
}

impl Section {
    /// An empty section.
    #[must_use]
    pub fn new(id: &str, title: &str) -> Self {
        Self { id: id.to_string(), title: title.to_string(), blocks: Vec::new() }
    }

    /// Append a paragraph.
    pub fn text(&mut self, s: impl Into<String>) -> &mut Self {
        self.blocks.push(Block::Text(s.into()));
        self
    }

    /// Append a displayed equation.
    pub fn math(&mut self, latex: impl Into<String>) -> &mut Self {
        self.blocks.push(Block::Math(latex.into()));
        self
    }

    /// Append a subheading.
    pub fn heading(&mut self, s: impl Into<String>) -> &mut Self {
        self.blocks.push(Block::Heading(s.into()));
        self
    }

    /// Append a coefficient table (nothing when `qs` is empty).
    pub fn quantities(&mut self, qs: Vec<Quantity>) -> &mut Self {
        if !qs.is_empty() {
            self.blocks.push(Block::Quantities(qs));
        }
        self
    }

    /// Append a figure.
    pub fn figure(&mut self, f: Figure) -> &mut Self {
        self.blocks.push(Block::Figure(f));
        self
    }
}

impl Document {
    /// The number of figures in the document.
    ///
    /// ```
    /// use zplane_motor::report::{Document, Figure, Section};
    /// let mut s = Section::new("x", "X");
    /// s.figure(Figure { id: "f".into(), caption: "c".into(), svg: "<svg></svg>".into() });
    /// let d = Document { title: "t".into(), intro: vec![], sections: vec![s] };
    /// assert_eq!(d.figure_count(), 1);
    /// ```
    #[must_use]
    pub fn figure_count(&self) -> usize {
        self.blocks().filter(|b| matches!(b, Block::Figure(_))).count()
    }

    /// Every block, intro first, then section by section.
    pub fn blocks(&self) -> impl Iterator<Item = &Block> {
        self.intro.iter().chain(self.sections.iter().flat_map(|s| s.blocks.iter()))
    }

    /// Every quantity in the document's coefficient tables, in order.
    pub fn quantities(&self) -> impl Iterator<Item = &Quantity> {
        self.blocks().flat_map(|b| match b {
            Block::Quantities(qs) => qs.as_slice(),
            _ => &[],
        })
    }
}
