use edgt::model::*;
use edgt::solve::integrator::*;
fn main() {
    let gb = Gearbox::reference();
    for tol in [0.005, 0.9] {
        let cfg = ModelConfig {
            input_inertia: 20.0,
            output_inertia: 5000.0,
            ..ModelConfig::default()
        };
        let op = OperatingPoint {
            input_speed: 0.0,
            input_torque: 0.0,
            load_torque: 0.0,
        };
        let settings = Settings {
            speed_mode: SpeedMode::Free,
            speed_tolerance: tol,
            load_tolerance: if tol > 0.5 { 0.9 } else { 0.01 },
            ..Settings::default()
        };
        let mut sim = Simulator::new(&gb, &cfg, settings, &op).unwrap();
        sim.set_torques(4775.0, 0.0).unwrap();
        let s1 = sim.system().layout.sun1 + 2;
        let h = sim.system().layout.carrier + 2;
        for k in 0..10 {
            let a0 = 9.8636 * sim.carrier_angle() + sim.displacement()[s1];
            sim.advance(1e-3, |_| {}).unwrap();
            let a1 = 9.8636 * sim.carrier_angle() + sim.displacement()[s1];
            println!(
                "tol {tol} t={:.3} Ω={:.4} d_s1={:.5} d_H={:.5} mean_in={:.3} re={}",
                sim.time(),
                sim.carrier_speed(),
                sim.displacement()[s1],
                sim.displacement()[h],
                (a1 - a0) / 1e-3,
                sim.reassemblies()
            );
            let _ = k;
        }
    }
}
