use edgt::model::*;
fn main() {
    for min in [1.0, 5.0, 15.0, 35.0] {
        let gb = Gearbox::from_toml_str(
            params::REFERENCE_TOML,
            &[format!("model.min_journal_speed={min}")],
        )
        .unwrap();
        let cfg = ModelConfig {
            input_inertia: 20.0,
            output_inertia: 5000.0,
            ..ModelConfig::default()
        };
        for w in [0.0, 3.18, 31.8] {
            let op = OperatingPoint {
                input_speed: w * 9.8636,
                input_torque: 3183.0,
                load_torque: 0.0,
            };
            let sys = assemble(&gb, &cfg, &op).unwrap();
            let r = &sys.rigid_body;
            let mr = &sys.mass * r;
            let pf = &sys.force - &mr * (r.dot(&sys.force) / r.dot(&mr));
            let q = statics::elastic_deflection(&sys, &pf).unwrap();
            let l = &sys.layout;
            let p1 = l.planets1[0];
            let m1 = l.planets2[0];
            println!(
                "min {min} Ω={w:6.3} d_s1={:+.5} p1=({:+.2e},{:+.2e}) m1=({:+.2e},{:+.2e})",
                q[l.sun1 + 2],
                q[p1],
                q[p1 + 1],
                q[m1],
                q[m1 + 1]
            );
        }
    }
}
