//! A tour of the textbook's chapter in one program: a plant sampled behind a
//! zero-order hold, the closed loop, its stability range in the gain, its
//! step response and its w-plane image.
//!
//! Run it with `cargo run --example tour`. Every number it prints is checked
//! in the tests against the golden file (`shared/golden`); this program only
//! shows the calls a user makes.

use zplane::prelude::*;

fn main() -> Result<(), zplane::Error> {
    // Example 4.7.1: G(s) = 2/(s + 1) behind a zero-order hold, T = 0.1 s.
    let g = c2d(&"2/(s + 1)".parse()?, 0.1, &C2dOptions::default())?;
    println!("G(z)          = {g:.6}");
    println!("G(z^-1)       = {:.6}", g.zinv());

    // The unity-feedback loop and its step response.
    let y = unity_feedback(&g, Sign::Negative)?;
    println!("Y(z)/R(z)     = {y:.6}");
    println!("{}", step_info(&y, StepInfoOptions::default())?);

    // Example 4.5.5: 1 + K z/((z - 1)(z - 0.4)) = 0, decided exactly by Jury's
    // test over the gain K.
    let chi = parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"])?;
    println!("stable for    {}", jury(&chi)?.region()?);

    // The same characteristic polynomial at K = 2, with exact roots.
    let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse()?;
    println!("roots at K=2  {}", p.exact_roots());

    // Example 4.7.1 again: the w-plane image by Tustin's map, 2/T = 20.
    println!("G(w)          = {:.6}", g.to_w_tustin());
    Ok(())
}
