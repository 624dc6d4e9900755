use std::time::Instant;
use zplane_sym::{parse_ratfn, Symbol};
fn main() {
    let p = |s: &str| parse_ratfn(s, &["K", "T", "a"]).unwrap();
    let a = p("(5/2 K^2 T^2 a - 3 K T + 1/3)/(2 T^2 a - K)");
    let by = p("(K T - 4 a + 2/3 K^2 T^2)/(K^2 a + 3 T)");
    let t = Instant::now();
    let r = a.subst(Symbol::new("K"), &by).unwrap();
    println!("subst {:?} {}", t.elapsed(), r.to_string().len());
    let t = Instant::now();
    let d = a.derivative(Symbol::new("T"));
    println!("deriv {:?} {}", t.elapsed(), d);
}
