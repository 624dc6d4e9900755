//! Cross-crate tests of zplane, through the facade crate.

// Every worked example of the textbook chapter that the library reaches.
mod textbook;

// Snapshots of printed polynomials and rational functions, in text and LaTeX.
mod printing;

// Bad input gets an error value with a span and a message, never a panic.
mod parse_errors;

// Arbitrary strings never make the parser panic.
mod parse_fuzz;

// What the README and CI promise about each other.
mod repo;
