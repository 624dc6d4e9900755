//! The tree's structure walked without recursion, or with a bounded one:
//! its depth, the depth limit of the renderers, `Clone`, `PartialEq` and
//! `Debug` that any depth of tree survives, and [`Expr::drop_deep`] (see
//! "Deep trees" in the module docs of [`expr`](super)).
//!
//! Two functions know the shape of every node: [`Expr::child`] gives a
//! node's subtrees in order, [`Expr::map_children`] builds a node like
//! another from new subtrees in that order. The walks here are written on
//! them: recursive for the first levels, where that is faster, and with an
//! explicit work stack below.

use std::fmt;

use super::Expr;

/// The deepest tree the renderers write: [`Expr::try_text`],
/// [`Expr::try_latex`] and [`Expr::try_mathml`] return a [`DepthError`]
/// for a deeper one, and the infallible renderers (`text`, `latex`,
/// `mathml`, `Display`) print the marker [`Expr::too_deep_marker`] in its
/// place.
///
/// The renderers recurse once per level of the tree. The limit is a quarter
/// to a half of the depth at which they were measured to overflow a 2 MiB
/// thread stack (Rust's default for spawned threads and tests) in an
/// unoptimised build, about 470 levels for the deepest-reaching node kinds;
/// optimised builds reach 1,000 to 3,600 levels on that stack. A formula of
/// the textbook is 5 to 30 levels deep; the parser's
/// [`MAX_DEPTH`](crate::parse::MAX_DEPTH) of 200 nested parentheses stays
/// below it.
///
/// ```
/// use zplane_poly::expr::{Expr, MAX_DEPTH, NumFormat};
/// // z^2^2^…: MAX_DEPTH - 1 powers over the leaf z.
/// let mut e = Expr::symbol("z");
/// for _ in 1..MAX_DEPTH {
///     e = Expr::Pow(Box::new(e), 2);
/// }
/// assert_eq!(e.depth(), MAX_DEPTH);
/// assert!(e.try_text(&NumFormat::default()).is_ok());
/// let deeper = Expr::Pow(Box::new(e), 2);
/// assert!(deeper.try_text(&NumFormat::default()).is_err());
/// ```
pub const MAX_DEPTH: usize = 256;

/// A tree too deep to render: its depth and the limit [`MAX_DEPTH`].
///
/// ```
/// use zplane_poly::expr::{DepthError, Expr, MAX_DEPTH, NumFormat};
/// let mut e = Expr::symbol("x");
/// for _ in 0..1000 {
///     e = Expr::Neg(Box::new(e));
/// }
/// let err = e.try_latex(&NumFormat::default()).unwrap_err();
/// assert_eq!(err, DepthError { depth: 1001, limit: MAX_DEPTH });
/// assert_eq!(
///     err.to_string(),
///     "expression nested 1001 levels deep: the renderers write at most 256 levels"
/// );
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct DepthError {
    /// The depth of the tree ([`Expr::depth`]).
    pub depth: usize,
    /// The deepest tree the renderers write, [`MAX_DEPTH`].
    pub limit: usize,
}

impl fmt::Display for DepthError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "expression nested {} levels deep: the renderers write at most {} levels",
            self.depth, self.limit
        )
    }
}

impl std::error::Error for DepthError {}

impl Expr {
    /// The `i`-th direct subtree of the node, in the order the node holds
    /// them (a relation's first side, then its right-hand sides; an applied
    /// function's name, then its arguments; a script's base, then its
    /// subscript and superscript), or `None` past the last.
    fn child(&self, i: usize) -> Option<&Expr> {
        match self {
            Expr::Number(_)
            | Expr::Symbol(_)
            | Expr::Text(_)
            | Expr::Complex(..)
            | Expr::Verbatim { .. } => None,
            Expr::Call(_, a)
            | Expr::Neg(a)
            | Expr::Pow(a, _)
            | Expr::Fenced(_, a)
            | Expr::Accent(_, a)
            | Expr::Unit(a, _)
            | Expr::Labelled(_, a) => (i == 0).then_some(&**a),
            Expr::Sum(v)
            | Expr::FreeSum(v)
            | Expr::Product(v)
            | Expr::Dot(v)
            | Expr::List(v)
            | Expr::Concat { parts: v, .. } => v.get(i),
            Expr::Frac(a, b) => [a, b].get(i).map(|e| &***e),
            Expr::Relation(first, rest) => match i {
                0 => Some(first),
                _ => rest.get(i - 1).map(|(_, e)| e),
            },
            Expr::Apply(name, args) => match i {
                0 => Some(name),
                _ => args.get(i - 1),
            },
            Expr::Script { base, sub, sup } => {
                [Some(base), sub.as_ref(), sup.as_ref()].into_iter().flatten().nth(i).map(|e| &**e)
            }
        }
    }

    /// Calls `f` on each direct subtree of the node, in the order of
    /// [`Expr::child`].
    fn for_each_child<'a>(&'a self, mut f: impl FnMut(&'a Expr)) {
        let mut i = 0;
        while let Some(c) = self.child(i) {
            f(c);
            i += 1;
        }
    }

    /// A node like `self` (its variant, names, numbers and flags) whose
    /// subtrees are `f` of its subtrees, called in the order of
    /// [`Expr::child`].
    fn map_children(&self, f: &mut dyn FnMut(&Expr) -> Expr) -> Expr {
        let mut one = |e: &Expr| Box::new(f(e));
        match self {
            Expr::Number(n) => Expr::Number(n.clone()),
            Expr::Symbol(s) => Expr::Symbol(s.clone()),
            Expr::Text(t) => Expr::Text(t.clone()),
            Expr::Complex(re, im, style) => Expr::Complex(*re, *im, *style),
            Expr::Verbatim { text, latex, atomic } => {
                Expr::Verbatim { text: text.clone(), latex: latex.clone(), atomic: *atomic }
            }
            Expr::Call(name, a) => Expr::Call(name.clone(), one(a)),
            Expr::Neg(a) => Expr::Neg(one(a)),
            Expr::Pow(a, p) => Expr::Pow(one(a), *p),
            Expr::Fenced(fence, a) => Expr::Fenced(*fence, one(a)),
            Expr::Accent(accent, a) => Expr::Accent(*accent, one(a)),
            Expr::Unit(a, unit) => Expr::Unit(one(a), unit.clone()),
            Expr::Labelled(label, a) => Expr::Labelled(label.clone(), one(a)),
            Expr::Frac(a, b) => {
                let num = one(a);
                Expr::Frac(num, one(b))
            }
            Expr::Relation(first, rest) => {
                let first = one(first);
                Expr::Relation(first, rest.iter().map(|(rel, e)| (*rel, *one(e))).collect())
            }
            Expr::Script { base, sub, sup } => {
                let base = one(base);
                let sub = sub.as_deref().map(&mut one);
                Expr::Script { base, sub, sup: sup.as_deref().map(&mut one) }
            }
            Expr::Apply(name, args) => {
                let name = one(name);
                Expr::Apply(name, args.iter().map(|e| *one(e)).collect())
            }
            Expr::Sum(v) => Expr::Sum(v.iter().map(f).collect()),
            Expr::FreeSum(v) => Expr::FreeSum(v.iter().map(f).collect()),
            Expr::Product(v) => Expr::Product(v.iter().map(f).collect()),
            Expr::Dot(v) => Expr::Dot(v.iter().map(f).collect()),
            Expr::List(v) => Expr::List(v.iter().map(f).collect()),
            Expr::Concat { parts, dotted } => {
                Expr::Concat { parts: parts.iter().map(f).collect(), dotted: *dotted }
            }
        }
    }

    /// Whether the tree is at most `levels` levels deep, by a recursion
    /// that stops `levels` down: the renderers' fast check.
    fn within(&self, levels: usize) -> bool {
        let Some(below) = levels.checked_sub(1) else { return false };
        match self {
            // The common nodes first, without the generic walk.
            Expr::Number(_) | Expr::Symbol(_) => true,
            Expr::Sum(v) | Expr::FreeSum(v) | Expr::Product(v) => v.iter().all(|c| c.within(below)),
            _ => {
                let mut i = 0;
                while let Some(c) = self.child(i) {
                    if !c.within(below) {
                        return false;
                    }
                    i += 1;
                }
                true
            }
        }
    }

    /// Whether two nodes agree apart from their subtrees: the same variant
    /// with the same names, numbers and flags, and a script's subscript and
    /// superscript present alike. (How many subtrees each has is compared
    /// by [`PartialEq`].)
    #[allow(clippy::float_cmp, reason = "structural equality, as derived: 0.0 == -0.0, NaN != NaN")]
    fn same_node(&self, other: &Expr) -> bool {
        match (self, other) {
            (Expr::Number(a), Expr::Number(b)) => a == b,
            (Expr::Symbol(a), Expr::Symbol(b)) | (Expr::Text(a), Expr::Text(b)) => a == b,
            (Expr::Complex(a, b, s), Expr::Complex(c, d, t)) => a == c && b == d && s == t,
            (
                Expr::Verbatim { text, latex, atomic },
                Expr::Verbatim { text: t, latex: l, atomic: a },
            ) => text == t && latex == l && atomic == a,
            (Expr::Call(a, _), Expr::Call(b, _))
            | (Expr::Unit(_, a), Expr::Unit(_, b))
            | (Expr::Labelled(a, _), Expr::Labelled(b, _)) => a == b,
            (Expr::Pow(_, a), Expr::Pow(_, b)) => a == b,
            (Expr::Fenced(a, _), Expr::Fenced(b, _)) => a == b,
            (Expr::Accent(a, _), Expr::Accent(b, _)) => a == b,
            (Expr::Relation(_, a), Expr::Relation(_, b)) => {
                a.len() == b.len() && a.iter().zip(b).all(|((r, _), (s, _))| r == s)
            }
            (Expr::Script { sub, sup, .. }, Expr::Script { sub: b, sup: p, .. }) => {
                sub.is_some() == b.is_some() && sup.is_some() == p.is_some()
            }
            (Expr::Concat { dotted: a, .. }, Expr::Concat { dotted: b, .. }) => a == b,
            (Expr::Neg(_), Expr::Neg(_))
            | (Expr::Frac(..), Expr::Frac(..))
            | (Expr::Apply(..), Expr::Apply(..))
            | (Expr::Sum(_), Expr::Sum(_))
            | (Expr::FreeSum(_), Expr::FreeSum(_))
            | (Expr::Product(_), Expr::Product(_))
            | (Expr::Dot(_), Expr::Dot(_))
            | (Expr::List(_), Expr::List(_)) => true,
            _ => false,
        }
    }

    /// The tree rebuilt bottom-up without recursion: each node for which
    /// `f` gives a replacement is replaced (its subtrees are not visited),
    /// every other node is rebuilt from its rebuilt subtrees. With an `f`
    /// that replaces nothing it is a copy of the tree.
    pub(super) fn rebuild(&self, f: &mut dyn FnMut(&Expr) -> Option<Expr>) -> Expr {
        enum Step<'a> {
            Enter(&'a Expr),
            /// Build the node from the last `usize` rebuilt subtrees.
            Leave(&'a Expr, usize),
        }
        let mut work = vec![Step::Enter(self)];
        let mut done: Vec<Expr> = Vec::new();
        while let Some(step) = work.pop() {
            match step {
                Step::Enter(e) => {
                    if let Some(r) = f(e) {
                        done.push(r);
                        continue;
                    }
                    work.push(Step::Leave(e, 0));
                    let mark = work.len();
                    e.for_each_child(|c| work.push(Step::Enter(c)));
                    let n = work.len() - mark;
                    // The first child is entered first, so its copy lands first.
                    work[mark..].reverse();
                    work[mark - 1] = Step::Leave(e, n);
                }
                Step::Leave(e, n) => {
                    let mut kids = done.split_off(done.len() - n).into_iter();
                    let node = e.map_children(&mut |_| {
                        kids.next().expect("one rebuilt subtree per child of the node")
                    });
                    done.push(node);
                }
            }
        }
        done.pop().expect("the root is rebuilt last")
    }

    /// How many levels deep the tree is: 1 for a number or a name, one more
    /// than its deepest subtree for any other node. It is measured without
    /// recursion, so any tree may be measured; the renderers write trees up
    /// to [`MAX_DEPTH`] levels.
    ///
    /// ```
    /// use zplane_poly::expr::Expr;
    /// let z = || Expr::symbol("z");
    /// assert_eq!(z().depth(), 1);
    /// // (z + 1)/z^2: a fraction over a sum and a power.
    /// let e = Expr::frac(Expr::sum(vec![z(), Expr::int(1)]), Expr::pow(z(), 2));
    /// assert_eq!(e.depth(), 3);
    /// ```
    #[must_use]
    pub fn depth(&self) -> usize {
        let mut deepest = 0;
        let mut work = vec![(self, 1)];
        while let Some((e, d)) = work.pop() {
            deepest = deepest.max(d);
            e.for_each_child(|c| work.push((c, d + 1)));
        }
        deepest
    }

    /// `Ok` when the renderers write the tree (it is at most [`MAX_DEPTH`]
    /// levels deep), the [`DepthError`] otherwise: the check that
    /// [`Expr::try_text`] and its siblings make, for callers of the other
    /// renderers (`text_spaced`, `text_ratio`, `to_mathml_element`).
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, MAX_DEPTH};
    /// let mut e = Expr::symbol("x");
    /// assert!(e.check_depth().is_ok());
    /// for _ in 0..MAX_DEPTH {
    ///     e = Expr::call("exp", e);
    /// }
    /// assert_eq!(e.check_depth().unwrap_err().depth, MAX_DEPTH + 1);
    /// ```
    pub fn check_depth(&self) -> Result<(), DepthError> {
        if self.within(MAX_DEPTH) {
            Ok(())
        } else {
            Err(DepthError { depth: self.depth(), limit: MAX_DEPTH })
        }
    }

    /// Drops the tree node by node, without recursion (when it is deeper
    /// than a few dozen levels): a tree of any depth is dropped. A plain `drop` recurses once per level (the compiler's
    /// drop of the boxes and vectors; see "Deep trees" in the
    /// [module docs](super)); this is for a tree that may be deeper than
    /// a few thousand levels.
    ///
    /// ```
    /// use zplane_poly::expr::Expr;
    /// let mut e = Expr::symbol("x");
    /// for _ in 0..1_000_000 {
    ///     e = Expr::Neg(Box::new(e));
    /// }
    /// e.drop_deep();
    /// ```
    pub fn drop_deep(self) {
        if self.within(RECURSE) {
            // Shallow: the compiler's drop, without the work stack.
            return;
        }
        let mut work = vec![self];
        while let Some(e) = work.pop() {
            // Each node goes with its subtrees moved out, so its own drop is shallow.
            match e {
                Expr::Call(_, a)
                | Expr::Neg(a)
                | Expr::Pow(a, _)
                | Expr::Fenced(_, a)
                | Expr::Accent(_, a)
                | Expr::Unit(a, _)
                | Expr::Labelled(_, a) => work.push(*a),
                Expr::Sum(v)
                | Expr::FreeSum(v)
                | Expr::Product(v)
                | Expr::Dot(v)
                | Expr::List(v)
                | Expr::Concat { parts: v, .. } => work.extend(v),
                Expr::Frac(a, b) => work.extend([*a, *b]),
                Expr::Relation(first, rest) => {
                    work.push(*first);
                    work.extend(rest.into_iter().map(|(_, e)| e));
                }
                Expr::Apply(name, args) => {
                    work.push(*name);
                    work.extend(args);
                }
                Expr::Script { base, sub, sup } => {
                    work.push(*base);
                    work.extend(sub.map(|e| *e));
                    work.extend(sup.map(|e| *e));
                }
                Expr::Number(_)
                | Expr::Symbol(_)
                | Expr::Text(_)
                | Expr::Complex(..)
                | Expr::Verbatim { .. } => {}
            }
        }
    }
}

/// How many levels `Clone` and `PartialEq` recurse before they go on with
/// an explicit work stack: ordinary trees (a few dozen levels) take the
/// fast recursive path, which allocates as the derived code does.
const RECURSE: usize = 64;

/// A copy of `e`, recursing at most `levels` levels.
fn clone_within(e: &Expr, levels: usize) -> Expr {
    match levels.checked_sub(1) {
        Some(below) => e.map_children(&mut |c| clone_within(c, below)),
        None => e.rebuild(&mut |_| None),
    }
}

/// Whether `a` equals `b`, recursing at most `levels` levels: the
/// comparisons of the derived code, variant by variant.
#[allow(clippy::float_cmp, reason = "structural equality, as derived: 0.0 == -0.0, NaN != NaN")]
fn eq_within(a: &Expr, b: &Expr, levels: usize) -> bool {
    let Some(below) = levels.checked_sub(1) else { return eq_iter(a, b) };
    let eq = |x: &Expr, y: &Expr| eq_within(x, y, below);
    let all = |x: &[Expr], y: &[Expr]| x.len() == y.len() && x.iter().zip(y).all(|(x, y)| eq(x, y));
    let opt = |x: &Option<Box<Expr>>, y: &Option<Box<Expr>>| match (x, y) {
        (Some(x), Some(y)) => eq(x, y),
        (x, y) => x.is_none() && y.is_none(),
    };
    match (a, b) {
        (Expr::Call(n, x), Expr::Call(m, y)) => n == m && eq(x, y),
        (Expr::Neg(x), Expr::Neg(y)) => eq(x, y),
        (Expr::Pow(x, j), Expr::Pow(y, k)) => j == k && eq(x, y),
        (Expr::Fenced(j, x), Expr::Fenced(k, y)) => j == k && eq(x, y),
        (Expr::Accent(j, x), Expr::Accent(k, y)) => j == k && eq(x, y),
        (Expr::Unit(x, u), Expr::Unit(y, v)) => eq(x, y) && u == v,
        (Expr::Labelled(l, x), Expr::Labelled(m, y)) => l == m && eq(x, y),
        (Expr::Frac(x, u), Expr::Frac(y, v)) => eq(x, y) && eq(u, v),
        (Expr::Sum(x), Expr::Sum(y))
        | (Expr::FreeSum(x), Expr::FreeSum(y))
        | (Expr::Product(x), Expr::Product(y))
        | (Expr::Dot(x), Expr::Dot(y))
        | (Expr::List(x), Expr::List(y)) => all(x, y),
        (Expr::Concat { parts: x, dotted: j }, Expr::Concat { parts: y, dotted: k }) => {
            j == k && all(x, y)
        }
        (Expr::Apply(n, x), Expr::Apply(m, y)) => eq(n, m) && all(x, y),
        (Expr::Relation(x, r), Expr::Relation(y, s)) => {
            eq(x, y)
                && r.len() == s.len()
                && r.iter().zip(s).all(|((j, x), (k, y))| j == k && eq(x, y))
        }
        (Expr::Script { base: x, sub: u, sup: p }, Expr::Script { base: y, sub: v, sup: q }) => {
            eq(x, y) && opt(u, v) && opt(p, q)
        }
        (Expr::Number(x), Expr::Number(y)) => x == y,
        (Expr::Symbol(x), Expr::Symbol(y)) | (Expr::Text(x), Expr::Text(y)) => x == y,
        (Expr::Complex(..), Expr::Complex(..)) | (Expr::Verbatim { .. }, Expr::Verbatim { .. }) => {
            a.same_node(b)
        }
        _ => false,
    }
}

/// Whether `a` equals `b`, compared with an explicit work stack.
fn eq_iter(a: &Expr, b: &Expr) -> bool {
    let mut work = vec![(a, b)];
    while let Some((a, b)) = work.pop() {
        if !a.same_node(b) {
            return false;
        }
        let mut i = 0;
        loop {
            match (a.child(i), b.child(i)) {
                (Some(x), Some(y)) => work.push((x, y)),
                (None, None) => break,
                _ => return false,
            }
            i += 1;
        }
    }
    true
}

impl Clone for Expr {
    /// A copy, made by recursion for the first levels and with an explicit
    /// work stack below them, so that a tree of any depth is copied.
    fn clone(&self) -> Expr {
        clone_within(self, RECURSE)
    }
}

impl PartialEq for Expr {
    /// Structural equality, as derived (the same variants, names, numbers
    /// and flags throughout; `0.0 == -0.0`, a NaN equals nothing), by
    /// recursion for the first levels and with an explicit work stack below
    /// them.
    fn eq(&self, other: &Expr) -> bool {
        eq_within(self, other, RECURSE)
    }
}

/// `Debug` of a subtree with `levels` more levels to write before the cut.
struct Dbg<'a>(&'a Expr, usize);

/// `Debug` of a list of subtrees, as a `Vec` writes it.
struct DbgList<'a>(&'a [Expr], usize);

impl fmt::Debug for DbgList<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_list().entries(self.0.iter().map(|e| Dbg(e, self.1))).finish()
    }
}

impl<'a> fmt::Debug for Dbg<'a> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let Dbg(e, levels) = *self;
        if levels == 0 {
            return write!(f, "⟨deeper than {MAX_DEPTH} levels⟩");
        }
        let sub = |x: &'a Expr| Dbg(x, levels - 1);
        // Each arm writes what `#[derive(Debug)]` writes for the variant.
        match e {
            Expr::Number(n) => f.debug_tuple("Number").field(n).finish(),
            Expr::Symbol(s) => f.debug_tuple("Symbol").field(s).finish(),
            Expr::Text(t) => f.debug_tuple("Text").field(t).finish(),
            Expr::Complex(re, im, style) => {
                f.debug_tuple("Complex").field(re).field(im).field(style).finish()
            }
            Expr::Verbatim { text, latex, atomic } => f
                .debug_struct("Verbatim")
                .field("text", text)
                .field("latex", latex)
                .field("atomic", atomic)
                .finish(),
            Expr::Call(name, a) => f.debug_tuple("Call").field(name).field(&sub(a)).finish(),
            Expr::Neg(a) => f.debug_tuple("Neg").field(&sub(a)).finish(),
            Expr::Sum(v) => f.debug_tuple("Sum").field(&DbgList(v, levels - 1)).finish(),
            Expr::FreeSum(v) => f.debug_tuple("FreeSum").field(&DbgList(v, levels - 1)).finish(),
            Expr::Product(v) => f.debug_tuple("Product").field(&DbgList(v, levels - 1)).finish(),
            Expr::Frac(a, b) => f.debug_tuple("Frac").field(&sub(a)).field(&sub(b)).finish(),
            Expr::Pow(a, k) => f.debug_tuple("Pow").field(&sub(a)).field(k).finish(),
            Expr::Relation(first, rest) => {
                let rest = Rest(rest, levels - 1);
                f.debug_tuple("Relation").field(&sub(first)).field(&rest).finish()
            }
            Expr::Apply(name, args) => {
                f.debug_tuple("Apply").field(&sub(name)).field(&DbgList(args, levels - 1)).finish()
            }
            Expr::Script { base, sub: lo, sup: hi } => f
                .debug_struct("Script")
                .field("base", &sub(base))
                .field("sub", &lo.as_deref().map(sub))
                .field("sup", &hi.as_deref().map(sub))
                .finish(),
            Expr::Dot(v) => f.debug_tuple("Dot").field(&DbgList(v, levels - 1)).finish(),
            Expr::Fenced(fence, a) => f.debug_tuple("Fenced").field(fence).field(&sub(a)).finish(),
            Expr::List(v) => f.debug_tuple("List").field(&DbgList(v, levels - 1)).finish(),
            Expr::Accent(accent, a) => {
                f.debug_tuple("Accent").field(accent).field(&sub(a)).finish()
            }
            Expr::Unit(a, unit) => f.debug_tuple("Unit").field(&sub(a)).field(unit).finish(),
            Expr::Labelled(label, a) => {
                f.debug_tuple("Labelled").field(label).field(&sub(a)).finish()
            }
            Expr::Concat { parts, dotted } => f
                .debug_struct("Concat")
                .field("parts", &DbgList(parts, levels - 1))
                .field("dotted", dotted)
                .finish(),
        }
    }
}

/// `Debug` of a relation's right-hand sides, as a `Vec<(Rel, Expr)>` writes it.
struct Rest<'a>(&'a [(super::Rel, Expr)], usize);

impl fmt::Debug for Rest<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_list().entries(self.0.iter().map(|(rel, e)| (rel, Dbg(e, self.1)))).finish()
    }
}

impl fmt::Debug for Expr {
    /// What `#[derive(Debug)]` writes, `{:#?}` included, for a tree up to
    /// [`MAX_DEPTH`] levels deep; below that depth each subtree is written
    /// `⟨deeper than 256 levels⟩`, so that a tree of any depth is written
    /// without overflowing the stack.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(&Dbg(self, MAX_DEPTH), f)
    }
}
