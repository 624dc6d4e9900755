use zplane_poly::Poly;
use zplane_tf::c2d::*;
#[test]
fn scratch() {
    let den = Poly::from_roots(&[-1.0, -2.0, -3.0, -4.0, -5.0, -6.0, -7.0, -8.0]);
    let num = Poly::constant(40320.0);
    let (n, d) = c2d_via_expm(&num, &den, 0.1, C2dMethod::Foh).unwrap();
    eprintln!("expm  {:?}", n.to_descending());
    let (n, d2) =
        c2d_parts(&num, &den, 0.1, &C2dOptions { method: C2dMethod::Foh, ..Default::default() })
            .unwrap();
    eprintln!("parts {:?}", n.to_descending());
    let z = Zpk::new(
        vec![],
        (1..=8).map(|k| num_complex::Complex64::new(-(k as f64), 0.0)).collect(),
        40320.0,
    );
    let r = c2d_zpk(&z, 0.1, &C2dOptions { method: C2dMethod::Foh, ..Default::default() }).unwrap();
    eprintln!("zpk   {:?}", r.num().to_descending());
    let _ = (d, d2);
}
