//! Rational transfer functions typed by domain: algebra, forms, bilinear maps.
