//! Jury, Raible and Routh-Hurwitz stability tests.
