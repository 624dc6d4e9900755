//! Symbols: interned names with a canonical order, and atoms.
//!
//! A [`Symbol`] is a name (`K`, `T`, `K_T`, `J_m`) interned in one
//! process-wide table, so two symbols with the same name are the same symbol,
//! comparison by identity is a pointer comparison, and the value is `Copy`.
//! The canonical order of symbols is the byte order of their names (so `J_m <
//! K < K_T < T < a`), which does not depend on the order in which symbols were
//! first created: printing and normal forms are deterministic across programs.
//!
//! An *atom* is a symbol with an attached definition, `f(arg)` for an
//! elementary function `f` ([`AtomFn`]) and a rational-function argument, such
//! as `exp(-T a)`. The algebra treats it as an opaque indeterminate; evaluation
//! computes it from its argument, and differentiation applies the chain rule
//! (`d/dT exp(-a T) = -a exp(-a T)`). Its name is the canonical text of its
//! definition, so equal definitions give the same atom.
//!
//! Interned symbols live for the rest of the process (they are never freed);
//! programs create a bounded number of names, so this costs a few bytes each.

use std::cmp::Ordering;
use std::collections::HashMap;
use std::fmt;
use std::hash::{Hash, Hasher};
use std::sync::{Mutex, OnceLock};

use crate::error::SymError;
use crate::ratfn::RatFn;

/// An elementary function an atom applies to its argument.
///
/// # Examples
/// ```
/// use zplane_sym::AtomFn;
/// assert_eq!(AtomFn::Cos.apply_f64(0.0), 1.0);
/// assert_eq!(AtomFn::Ln.name(), "ln");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[non_exhaustive]
pub enum AtomFn {
    /// The exponential `e^x`.
    Exp,
    /// The sine.
    Sin,
    /// The cosine.
    Cos,
    /// The natural logarithm.
    Ln,
    /// The non-negative square root.
    Sqrt,
}

impl AtomFn {
    /// The plain-text function name (`exp`).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::AtomFn;
    /// assert_eq!(AtomFn::Exp.name(), "exp");
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            AtomFn::Exp => "exp",
            AtomFn::Sin => "sin",
            AtomFn::Cos => "cos",
            AtomFn::Ln => "ln",
            AtomFn::Sqrt => "sqrt",
        }
    }

    /// Applies the function to an `f64`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::AtomFn;
    /// assert_eq!(AtomFn::Sqrt.apply_f64(9.0), 3.0);
    /// ```
    #[must_use]
    pub fn apply_f64(self, x: f64) -> f64 {
        match self {
            AtomFn::Exp => x.exp(),
            AtomFn::Sin => x.sin(),
            AtomFn::Cos => x.cos(),
            AtomFn::Ln => x.ln(),
            AtomFn::Sqrt => x.sqrt(),
        }
    }
}

/// The definition of an atom: a function applied to an argument.
///
/// # Examples
/// ```
/// use zplane_sym::{AtomFn, RatFn, Symbol};
/// let e = Symbol::atom(AtomFn::Sin, RatFn::symbol("x"));
/// let def = e.atom_def().unwrap();
/// assert_eq!((def.func, &def.arg), (AtomFn::Sin, &RatFn::symbol("x")));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Atom {
    /// The function.
    pub func: AtomFn,
    /// Its argument.
    pub arg: RatFn,
}

#[derive(Debug)]
struct SymbolData {
    name: String,
    atom: Option<Atom>,
}

/// An interned symbol: a named indeterminate, possibly an atom.
///
/// # Examples
/// ```
/// use zplane_sym::Symbol;
/// let k = Symbol::new("K");
/// assert_eq!(k, Symbol::new("K"));
/// assert!(Symbol::new("J_m") < k && k < Symbol::new("a"));
/// assert_eq!(Symbol::new("K_T").latex(), "K_{T}");
/// ```
#[derive(Clone, Copy)]
pub struct Symbol(&'static SymbolData);

fn table() -> &'static Mutex<HashMap<String, Symbol>> {
    static TABLE: OnceLock<Mutex<HashMap<String, Symbol>>> = OnceLock::new();
    TABLE.get_or_init(|| Mutex::new(HashMap::new()))
}

/// Whether `name` is an identifier of the expression language: a letter or
/// `_` first, then letters, digits and `_`.
fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    match chars.next() {
        Some(c) if c.is_alphabetic() || c == '_' => {}
        _ => return false,
    }
    chars.all(|c| c.is_alphanumeric() || c == '_')
}

impl Symbol {
    /// The symbol with this name, created on first use.
    ///
    /// # Panics
    /// If `name` is not an identifier (letters, digits and `_`, not starting
    /// with a digit); use [`Symbol::try_new`] for names from user input.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::Symbol;
    /// assert_eq!(Symbol::new("K_T").name(), "K_T");
    /// ```
    #[must_use]
    pub fn new(name: &str) -> Symbol {
        match Symbol::try_new(name) {
            Ok(s) => s,
            Err(e) => panic!("{e}"),
        }
    }

    /// The symbol with this name, or an error if `name` is not an identifier.
    ///
    /// # Errors
    /// [`SymError::InvalidName`] for an empty name or one with characters other
    /// than letters, digits and `_` (or starting with a digit).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::Symbol;
    /// assert!(Symbol::try_new("R_p").is_ok());
    /// assert!(Symbol::try_new("2x").is_err());
    /// ```
    pub fn try_new(name: &str) -> Result<Symbol, SymError> {
        if !is_identifier(name) {
            return Err(SymError::InvalidName { name: name.to_string() });
        }
        Ok(intern(name.to_string(), None))
    }

    /// The atom `func(arg)`; equal definitions give the same symbol.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{AtomFn, RatFn, Symbol};
    /// let arg = -(RatFn::symbol("a") * RatFn::symbol("T"));
    /// let e = Symbol::atom(AtomFn::Exp, arg.clone());
    /// assert_eq!(e.name(), "exp(-T a)");
    /// assert_eq!(e, Symbol::atom(AtomFn::Exp, arg));
    /// ```
    #[must_use]
    pub fn atom(func: AtomFn, arg: RatFn) -> Symbol {
        let name = format!("{}({})", func.name(), crate::fmt::ratfn_key(&arg));
        intern(name, Some(Atom { func, arg }))
    }

    /// The name.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::Symbol;
    /// assert_eq!(Symbol::new("J_m").name(), "J_m");
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        &self.0.name
    }

    /// The definition, when this symbol is an atom.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{AtomFn, RatFn, Symbol};
    /// assert!(Symbol::new("K").atom_def().is_none());
    /// let e = Symbol::atom(AtomFn::Exp, RatFn::symbol("T"));
    /// assert_eq!(e.atom_def().unwrap().func, AtomFn::Exp);
    /// ```
    #[must_use]
    pub fn atom_def(self) -> Option<&'static Atom> {
        self.0.atom.as_ref()
    }

    /// Whether this symbol is an atom.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{AtomFn, RatFn, Symbol};
    /// assert!(Symbol::atom(AtomFn::Exp, RatFn::symbol("T")).is_atom());
    /// assert!(!Symbol::new("T").is_atom());
    /// ```
    #[must_use]
    pub fn is_atom(self) -> bool {
        self.0.atom.is_some()
    }

    /// The LaTeX form: `K_T` → `K_{T}`, Greek names (`alpha`, `omega_n`) as
    /// Greek letters, other multi-letter names upright (`\mathrm{Kp}`), atoms
    /// as functions (`e^{-T a}`).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::Symbol;
    /// assert_eq!(Symbol::new("K_T").latex(), "K_{T}");
    /// ```
    #[must_use]
    pub fn latex(self) -> String {
        crate::fmt::symbol_expr(self).latex(&zplane_poly::expr::NumFormat::default())
    }
}

fn intern(name: String, atom: Option<Atom>) -> Symbol {
    // A poisoned lock only means another thread panicked while inserting; the
    // map itself is always in a consistent state, so keep using it.
    let mut t = table().lock().unwrap_or_else(std::sync::PoisonError::into_inner);
    if let Some(s) = t.get(&name) {
        return *s;
    }
    let data: &'static SymbolData = Box::leak(Box::new(SymbolData { name: name.clone(), atom }));
    let s = Symbol(data);
    t.insert(name, s);
    s
}

impl PartialEq for Symbol {
    fn eq(&self, other: &Self) -> bool {
        std::ptr::eq(self.0, other.0)
    }
}
impl Eq for Symbol {}

impl Hash for Symbol {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.0.name.hash(state);
    }
}

impl PartialOrd for Symbol {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Symbol {
    /// The canonical order: byte order of the names.
    fn cmp(&self, other: &Self) -> Ordering {
        if std::ptr::eq(self.0, other.0) {
            return Ordering::Equal;
        }
        self.0.name.cmp(&other.0.name)
    }
}

impl fmt::Debug for Symbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl fmt::Display for Symbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interned_and_ordered_by_name() {
        // Created out of order; the order is by name regardless.
        let b = Symbol::new("zz_b");
        let a = Symbol::new("zz_a");
        assert!(a < b);
        assert_eq!(a, Symbol::new("zz_a"));
        assert_ne!(a, b);
    }

    #[test]
    fn invalid_names_are_errors() {
        assert!(matches!(Symbol::try_new(""), Err(SymError::InvalidName { .. })));
        assert!(matches!(Symbol::try_new("a b"), Err(SymError::InvalidName { .. })));
        assert!(matches!(Symbol::try_new("exp(x)"), Err(SymError::InvalidName { .. })));
    }

    #[test]
    fn latex_names() {
        assert_eq!(Symbol::new("K_T").latex(), "K_{T}");
        assert_eq!(Symbol::new("J_m").latex(), "J_{m}");
        assert_eq!(Symbol::new("omega_n").latex(), "\\omega_{n}");
        assert_eq!(Symbol::new("Kp").latex(), "\\mathrm{Kp}");
        assert_eq!(Symbol::new("K").latex(), "K");
    }
}
