//! The DC-motor case study of the seeds: the current loop's model held by a
//! zero-order hold (problem A-2) and the whole motor with its back EMF
//! (problem B-1), for the default motor and for one with twice the armature
//! resistance.
//!
//! Run it with `cargo run --example motor`; `zplane motor` prints the whole
//! study with the seeds' values beside it.

use zplane::motor::{DcMotor, project};

fn main() -> Result<(), zplane::motor::MotorError> {
    let mut motors = vec![("default motor", DcMotor::default())];
    let mut other = DcMotor::default();
    other.set("Rp", "5.2")?;
    motors.push(("R_p = 5.2 ohm", other));

    for (name, m) in &motors {
        let a2 = project::a2(m)?;
        let b1 = project::b1(m)?;
        println!("{name}: R_p = {}, L_p = {}, T = {}", m.rp, m.lp, m.t);
        println!("  A-2  NSD(z)  = {:.5}", a2.nsd.zinv());
        println!("  B-1  omega_n = {:.6} rad/s, zeta = {:.6}", b1.omega_n, b1.zeta);
        println!("       {:.5}", b1.eq5);
    }
    Ok(())
}
