//! Exact multivariate polynomials and rational functions in named symbols.
