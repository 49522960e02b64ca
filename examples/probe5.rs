use edgt::model::*;
fn main() {
    let gb = Gearbox::reference();
    let a = OperatingPoint::from_power(&gb, 3000.0, 1e6);
    let b = OperatingPoint {
        input_speed: -a.input_speed,
        input_torque: -a.input_torque,
        load_torque: -a.load_torque,
    };
    let sa = assemble(&gb, &ModelConfig::default(), &a).unwrap();
    let sb = assemble(&gb, &ModelConfig::default(), &b).unwrap();
    let fa = modes::natural_frequencies(&sa).unwrap();
    let fb = modes::natural_frequencies(&sb).unwrap();
    for (x, y) in fa.iter().zip(&fb) {
        if (x - y).abs() > 1e-6 * x {
            println!("{x} {y}");
        }
    }
    println!("max {} {}", fa.last().unwrap(), fb.last().unwrap());
    let st_a = statics::solve(&sa).unwrap();
    let st_b = statics::solve(&sb).unwrap();
    for (m1, m2) in st_a.meshes.iter().zip(&st_b.meshes) {
        print!("{:.3}/{:.3} ", m1.force, m2.force);
    }
    println!();
    for (b1, b2) in st_a.bearings.iter().zip(&st_b.bearings) {
        print!("{:?}/{:?} ", b1.force.as_slice(), b2.force.as_slice());
    }
    println!();
    println!("cb {:?}\n   {:?}", sa.carrier_bearing, sb.carrier_bearing);
}
