use std::time::Instant;
use zplane_poly::{Poly, Q};
fn main() {
    for s in std::env::args().skip(1) {
        let p: Poly<Q> = s.parse().unwrap();
        let t = Instant::now();
        let j = zplane_stability::jury(&p).unwrap();
        let tj = t.elapsed();
        let t = Instant::now();
        let r = zplane_stability::raible(&p).unwrap();
        let tr = t.elapsed();
        let t = Instant::now();
        let h = zplane_stability::routh_z(&p).unwrap();
        let th = t.elapsed();
        println!("{s}\n  jury {:?} {tj:?}\n  raible {:?} {tr:?}\n  routh {:?} {th:?}", j.verdict(), r.verdict(), h.verdict());
    }
}
