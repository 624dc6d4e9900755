//! The report as a document: sections of paragraphs, equations, coefficient
//! tables and figures, independent of how it is written out.

use zplane_poly::expr::{Expr, NumFormat};

use crate::Quantity;
use crate::prose::{Formula, Prose};

/// A whole report: a title, an opening (parameters, notices) and the
/// sections, one per problem.
///
/// # Examples
/// ```
/// use zplane_motor::report::{Document, Section};
/// let s = Section::new("A-1", "A-1");
/// let d = Document { title: "t".into(), intro: vec![], sections: vec![s] };
/// assert_eq!(d.figure_count(), 0);
/// assert_eq!(d.sections[0].id, "A-1");
/// ```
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
///
/// # Examples
/// ```
/// use zplane_motor::report::Section;
/// let s = Section::default();
/// assert!(s.id.is_empty() && s.blocks.is_empty());
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Section {
    /// The anchor (`"A-1"`, `"P4"`), unique in the document.
    pub id: String,
    /// The heading.
    pub title: Prose,
    /// The content.
    pub blocks: Vec<Block>,
}

/// A piece of a section.
///
/// # Examples
/// ```
/// use zplane_motor::report::{Block, Section};
/// let mut s = Section::new("x", "X");
/// s.heading("Poles");
/// assert_eq!(s.blocks, vec![Block::Heading("Poles".into())]);
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Block {
    /// A subheading.
    Heading(Prose),
    /// A paragraph: text with inline formulas.
    Text(Prose),
    /// A notice set apart from the text (a warning, the seeds' motor).
    Notice(Prose),
    /// A displayed equation from the presentation tree: its LaTeX and its
    /// MathML are written from the same [`Expr`].
    Formula(Formula),
    /// The coefficient table: each quantity's analytic form, value, unit, the
    /// seed's printed value and whether they agree.
    Quantities(Vec<Quantity>),
    /// A plain table; cells are prose as in [`Block::Text`].
    Table {
        /// The column headings.
        header: Vec<Prose>,
        /// The rows.
        rows: Vec<Vec<Prose>>,
    },
    /// A figure.
    Figure(Figure),
}

/// A figure: an SVG drawing and its caption.
///
/// # Examples
/// ```
/// use zplane_motor::report::Figure;
/// let f = Figure { id: "f".into(), caption: "step".into(), svg: "<svg></svg>".into() };
/// assert_eq!(f.caption.text(), "step");
/// assert!(f.svg.starts_with("<svg"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// The anchor, unique in the document (`"C1-step-ia"`).
    pub id: String,
    /// The caption: text with inline formulas.
    pub caption: Prose,
    /// The SVG document (`<svg …>…</svg>`), as `zplane-plot` draws it.
    pub svg: String,
}

impl Section {
    /// An empty section.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::report::Section;
    /// let s = Section::new("A-1", "Problem A-1");
    /// assert_eq!((s.id.as_str(), s.title.text().as_str(), s.blocks.len()), ("A-1", "Problem A-1", 0));
    /// ```
    #[must_use]
    pub fn new(id: &str, title: impl Into<Prose>) -> Self {
        Self { id: id.to_string(), title: title.into(), blocks: Vec::new() }
    }

    /// Append a paragraph.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::report::{Block, Section};
    /// let mut s = Section::new("x", "X");
    /// s.text("a").text("b");
    /// assert_eq!(s.blocks[1], Block::Text("b".into()));
    /// ```
    pub fn text(&mut self, s: impl Into<Prose>) -> &mut Self {
        self.blocks.push(Block::Text(s.into()));
        self
    }

    /// Append a displayed equation from the presentation tree.
    ///
    /// ```
    /// use zplane_motor::report::{Block, Section};
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let mut s = Section::new("A-2", "Problem A-2");
    /// s.formula(Expr::equation(Expr::symbol("T"), Expr::real(2e-4)), NumFormat::default());
    /// assert!(matches!(&s.blocks[0], Block::Formula(f) if f.latex() == "T = 0.0002"));
    /// ```
    pub fn formula(&mut self, expr: Expr, format: NumFormat) -> &mut Self {
        self.blocks.push(Block::Formula(Formula::new(expr, format)));
        self
    }

    /// Append a subheading.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::report::{Block, Section};
    /// let mut s = Section::new("x", "X");
    /// s.heading("Poles");
    /// assert_eq!(s.blocks, vec![Block::Heading("Poles".into())]);
    /// ```
    pub fn heading(&mut self, s: impl Into<Prose>) -> &mut Self {
        self.blocks.push(Block::Heading(s.into()));
        self
    }

    /// Append a coefficient table (nothing when `qs` is empty).
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{report::Section, Quantity, Value};
    /// let mut s = Section::new("x", "X");
    /// s.quantities(vec![]);
    /// assert!(s.blocks.is_empty());
    /// s.quantities(vec![Quantity::plain("x", "a", Value::Real(1.0))]);
    /// assert_eq!(s.blocks.len(), 1);
    /// ```
    pub fn quantities(&mut self, qs: Vec<Quantity>) -> &mut Self {
        if !qs.is_empty() {
            self.blocks.push(Block::Quantities(qs));
        }
        self
    }

    /// Append a figure.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::report::{Block, Figure, Section};
    /// let mut s = Section::new("x", "X");
    /// s.figure(Figure { id: "f".into(), caption: "c".into(), svg: "<svg></svg>".into() });
    /// assert!(matches!(&s.blocks[0], Block::Figure(f) if f.id == "f"));
    /// ```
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
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::report::{Document, Section};
    /// let mut s = Section::new("x", "X");
    /// s.text("a").heading("b");
    /// let d = Document { title: "t".into(), intro: vec![], sections: vec![s] };
    /// assert_eq!(d.blocks().count(), 2);
    /// ```
    pub fn blocks(&self) -> impl Iterator<Item = &Block> {
        self.intro.iter().chain(self.sections.iter().flat_map(|s| s.blocks.iter()))
    }

    /// Every quantity in the document's coefficient tables, in order.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{report::{Document, Section}, Quantity, Value};
    /// let mut s = Section::new("x", "X");
    /// s.quantities(vec![Quantity::plain("x", "a", Value::Real(1.0))]);
    /// let d = Document { title: "t".into(), intro: vec![], sections: vec![s] };
    /// assert_eq!(d.quantities().map(|q| q.name.as_str()).collect::<Vec<_>>(), ["a"]);
    /// ```
    pub fn quantities(&self) -> impl Iterator<Item = &Quantity> {
        self.blocks().flat_map(|b| match b {
            Block::Quantities(qs) => qs.as_slice(),
            _ => &[],
        })
    }
}
