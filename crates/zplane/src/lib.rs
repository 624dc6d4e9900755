//! zplane facade.
