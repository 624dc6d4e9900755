//! The report as a document: sections of paragraphs, equations, coefficient
//! tables and figures, independent of how it is written out.

use zplane_poly::expr::{Expr, NumFormat};

use crate::Quantity;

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
    pub title: String,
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
    Heading(String),
    /// A paragraph of text; `$…$` encloses inline LaTeX (write `\$` for a
    /// dollar sign).
    Text(String),
    /// A notice set apart from the text (a warning, the seeds' motor).
    Notice(String),
    /// A displayed equation in LaTeX (a derivation's form that has no tree
    /// yet).
    Math(String),
    /// A displayed equation from the presentation tree: its LaTeX and its
    /// MathML are written from the same [`Expr`].
    Formula(Formula),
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

/// A formula of the presentation tree with the format of its numbers.
///
/// ```
/// use zplane_motor::report::Formula;
/// use zplane_poly::expr::{Expr, NumFormat};
/// let f = Formula::new(Expr::equation(Expr::symbol("T"), Expr::real(2e-4)), NumFormat::default());
/// assert_eq!(f.latex(), "T = 0.0002");
/// assert!(f.mathml_element(true).starts_with("<math display=\"block\">"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Formula {
    /// The tree.
    pub expr: Expr,
    /// How its floats print.
    pub format: NumFormat,
}

impl Formula {
    /// A formula.
    ///
    /// ```
    /// use zplane_motor::report::Formula;
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let f = Formula::new(Expr::real(1.0 / 3.0), NumFormat::significant(3));
    /// assert_eq!(f.latex(), "0.333");
    /// ```
    #[must_use]
    pub fn new(expr: Expr, format: NumFormat) -> Self {
        Self { expr, format }
    }

    /// The LaTeX form.
    ///
    /// ```
    /// use zplane_motor::report::Formula;
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let f = Formula::new(Expr::symbol("K_T"), NumFormat::default());
    /// assert_eq!(f.latex(), "K_{T}");
    /// ```
    #[must_use]
    pub fn latex(&self) -> String {
        self.expr.latex(&self.format)
    }

    /// A whole `<math>` element, `display="block"` when `block`.
    ///
    /// ```
    /// use zplane_motor::report::Formula;
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let f = Formula::new(Expr::symbol("K_T"), NumFormat::default());
    /// assert_eq!(f.mathml_element(false), "<math><msub><mi>K</mi><mi>T</mi></msub></math>");
    /// ```
    #[must_use]
    pub fn mathml_element(&self, block: bool) -> String {
        self.expr.to_mathml_element(block, &self.format)
    }
}

/// A figure: an SVG drawing and its caption.
///
/// # Examples
/// ```
/// use zplane_motor::report::Figure;
/// let f = Figure { id: "f".into(), caption: "step".into(), svg: "<svg></svg>".into() };
/// assert!(f.svg.starts_with("<svg"));
/// ```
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
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::report::Section;
    /// let s = Section::new("A-1", "Problem A-1");
    /// assert_eq!((s.id.as_str(), s.title.as_str(), s.blocks.len()), ("A-1", "Problem A-1", 0));
    /// ```
    #[must_use]
    pub fn new(id: &str, title: &str) -> Self {
        Self { id: id.to_string(), title: title.to_string(), blocks: Vec::new() }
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
    pub fn text(&mut self, s: impl Into<String>) -> &mut Self {
        self.blocks.push(Block::Text(s.into()));
        self
    }

    /// Append a displayed equation.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::report::{Block, Section};
    /// let mut s = Section::new("x", "X");
    /// s.math("T = 2/T");
    /// assert_eq!(s.blocks, vec![Block::Math("T = 2/T".into())]);
    /// ```
    pub fn math(&mut self, latex: impl Into<String>) -> &mut Self {
        self.blocks.push(Block::Math(latex.into()));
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
    pub fn heading(&mut self, s: impl Into<String>) -> &mut Self {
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
    /// s.quantities(vec![Quantity::new("x", "a", "a", Value::Real(1.0))]);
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
    /// s.text("a").math("b");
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
    /// s.quantities(vec![Quantity::new("x", "a", "a", Value::Real(1.0))]);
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
