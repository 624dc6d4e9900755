#[test]
fn dump() {
    let qs = zplane_motor::report::quantities(&zplane_motor::DcMotor::default()).unwrap();
    for q in &qs {
        println!("{} | {} | {}", q.id, q.name, q.latex);
    }
    println!("{}", zplane_motor::report::text_table(&qs));
}
