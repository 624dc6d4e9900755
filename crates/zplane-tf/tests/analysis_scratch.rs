use zplane_poly::{Poly, Q};
use zplane_tf::analysis::rlocus::root_locus;
use zplane_tf::{Tf, Z};
#[test]
fn scratch() {
    let l = Tf::<Z, Q>::parse("z/((z - 1)(z - 0.368))", Z::new(0.5)).unwrap();
    let rl = root_locus(&l).unwrap();
    eprintln!("{:?}", rl.crossings);
    let e = (-0.1f64).exp();
    let g = Tf::new(Poly::constant(2.0 * (1.0 - e)), Poly::from_descending([1.0, -e]), Z::new(0.1));
    let gw = g.to_w_tustin();
    eprintln!("{gw:?} {:?}", gw.dc_gain());
}
