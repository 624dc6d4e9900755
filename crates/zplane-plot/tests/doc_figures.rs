//! The figures of the tutorials (docs/figures/*.svg): regenerated with
//! `ZPLANE_WRITE_FIGURES=1 cargo test -p zplane-plot --test tests doc_figures`,
//! otherwise checked against the committed files (same structure).

use num_complex::Complex64;
use zplane_plot::{PlotOptions, Series, bode_svg, root_locus_svg, stem_svg};
use zplane_poly::Poly;
use zplane_tf::analysis::rlocus::{TraceOptions, trace};
use zplane_tf::analysis::{bode, log_grid, step};
use zplane_tf::{Tf, Z};

fn figures() -> Vec<(&'static str, String)> {
    let e = (-0.1f64).exp();
    let g441 =
        Tf::new(Poly::constant(2.0 * (1.0 - e)), Poly::from_descending([1.0, -e]), Z::new(0.2));
    let y = step(&g441, 40).unwrap();
    let opts =
        PlotOptions { title: Some("Example 4.4.1: step response".into()), ..Default::default() };
    let step_fig =
        stem_svg(&[Series::new("y(kT) = 2(1 - e^{-0.1k})", y)], Some(0.2), &opts).unwrap();

    let l = Tf::<Z, f64>::parse("z/((z - 1)(z - 0.368))", Z::new(0.5)).unwrap();
    let t = trace(&l, TraceOptions::default()).unwrap();
    let p: Vec<Complex64> = l.poles().unwrap().iter().map(|r| r.value).collect();
    let z: Vec<Complex64> = l.zeros().unwrap().iter().map(|r| r.value).collect();
    let opts =
        PlotOptions { title: Some("Example 4.6.2: root locus".into()), ..Default::default() };
    let rl_fig = root_locus_svg(&t, &p, &z, &opts).unwrap();

    let g471 =
        Tf::new(Poly::constant(2.0 * (1.0 - e)), Poly::from_descending([1.0, -e]), Z::new(0.1));
    let wn = std::f64::consts::PI / 0.1;
    let b = bode(&g471, &log_grid(0.01, wn, 400)).unwrap();
    let opts =
        PlotOptions { title: Some("Example 4.7.1: Bode diagram".into()), ..Default::default() };
    let bode_fig = bode_svg(&b, Some(wn), &opts).unwrap();
    vec![("step-4-4-1.svg", step_fig), ("rlocus-4-6-2.svg", rl_fig), ("bode-4-7-1.svg", bode_fig)]
}

fn shape(s: &str) -> (usize, usize, usize) {
    (s.matches("<polyline").count(), s.matches("<circle").count(), s.matches("<text").count())
}

#[test]
fn tutorial_figures_are_current() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/figures");
    for (name, svg) in figures() {
        let path = dir.join(name);
        if std::env::var_os("ZPLANE_WRITE_FIGURES").is_some() {
            std::fs::write(&path, &svg).unwrap();
        }
        let committed = std::fs::read_to_string(&path).unwrap();
        assert_eq!(shape(&committed), shape(&svg), "{name} is stale: regenerate it");
    }
}
