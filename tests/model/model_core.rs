//! Assembly, statics and modes of the whole train.
//!
//! Independent checks (closed forms of docs/model.md §1.1/§8, Lin & Parker 1999 structure) are in
//! `mod independent`; structural and regression checks in `mod structure`.
//!
//! § and decision numbers without a document name refer to the theory manual, docs/model.md.

use crate::common;
use common::rel;

use edgt::model::assembly::{MeshKind, StageId};
use edgt::model::dofs::{THETA, X, Y};
use edgt::model::{
    CarrierSupport, Gearbox, ModelConfig, OperatingPoint, PlanetSupport, assemble, modes, statics,
};
use nalgebra::DMatrix;

fn reference() -> Gearbox {
    Gearbox::reference()
}

fn with(overrides: &[&str]) -> Gearbox {
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    Gearbox::from_toml_str(edgt::model::params::REFERENCE_TOML, &o).expect("valid overrides")
}

fn springs() -> ModelConfig {
    ModelConfig {
        planet_support: PlanetSupport::Spring,
        carrier_support: CarrierSupport::Spring,
        gyroscopic: false,
        ..ModelConfig::default()
    }
}

fn asymmetry(k: &DMatrix<f64>) -> f64 {
    (k - k.transpose()).amax() / k.amax()
}

mod independent {
    use super::*;

    /// docs/model.md §1.1: i = 1 + u1(1+u2) = 1 + 2.6·(1 + 106/44) = 9.8636…; §11.1 quotes 9.864 and
    /// 36.5 % of the power straight through the carrier.
    #[test]
    fn overall_ratio_and_power_split() {
        let gb = reference();
        let r = edgt::model::kinematics::Ratios::new(&gb);
        let expected = 1.0 + 2.6 * (1.0 + 106.0 / 44.0);
        assert!(rel(r.overall, expected) < 1e-15);
        assert!((r.overall - 9.864).abs() < 5e-4);
        assert!((r.direct_power_fraction() - 0.365).abs() < 5e-4);
    }

    /// docs/model.md §11.1/§11.3 operating-point table (derived there): mesh frequencies 1572.6 / 537.3 Hz
    /// at 3000 r/min, 3145.2 / 1074.7 Hz at 6000; differential planet spin 705.8 rad/s and star
    /// planet spin 217.8 rad/s at 6000 r/min; f_m1/f_m2 = Zr1(Zs2+Zr2)/(Zs2 Zr2) = 2.9267.
    #[test]
    fn speeds_and_mesh_frequencies() {
        let gb = reference();
        let (f1, f2) = edgt::model::kinematics::mesh_frequencies(
            &gb,
            edgt::model::kinematics::rpm_to_rad_s(3000.0),
        );
        assert!(
            (f1 - 1572.6).abs() < 0.1 && (f2 - 537.3).abs() < 0.1,
            "{f1} {f2}"
        );
        let w = edgt::model::kinematics::rpm_to_rad_s(6000.0);
        let (f1, f2) = edgt::model::kinematics::mesh_frequencies(&gb, w);
        assert!((f1 - 3145.2).abs() < 0.1 && (f2 - 1074.7).abs() < 0.1);
        assert!(rel(f1 / f2, 91.0 * 150.0 / (44.0 * 106.0)) < 1e-12);
        let s = edgt::model::kinematics::speeds(&gb, w);
        assert!((s.planet_relative.abs() - 705.8).abs() < 0.1);
        assert!((s.star_planet.abs() - 217.8).abs() < 0.1);
        assert!(s.planet_relative < 0.0 && s.star_planet > 0.0 && s.sun2 < 0.0);
        assert!(rel(s.ring2, s.carrier) < 1e-15);
    }

    /// docs/model.md §8 and §11.3: F_s1 = T_s1/(N r_bs1) = 14.80 kN, F_s2 = 14.70 kN at 3000 r/min, 1 MW;
    /// every static mesh force equals its stage's value (cyclic symmetry, no errors, mean stiffness).
    #[test]
    fn static_mesh_forces_equal_closed_form() {
        for config in [ModelConfig::default(), springs()] {
            let gb = reference();
            let op = OperatingPoint::from_power(&gb, 3000.0, 1.0e6);
            let sys = assemble(&gb, &config, &op).unwrap();
            let sol = statics::solve(&sys).unwrap();
            let g = &sys.geometry;
            let f1 = op.input_torque / (3.0 * g[0].sun_base_radius);
            let f2 = 2.6 * op.input_torque / (5.0 * g[1].sun_base_radius);
            assert!(
                (f1 - 14.80e3).abs() < 10.0 && (f2 - 14.70e3).abs() < 10.0,
                "{f1} {f2}"
            );
            for m in &sol.meshes {
                let expected = if m.stage == StageId::Differential {
                    f1
                } else {
                    f2
                };
                assert!(
                    rel(m.force, expected) < 1e-9,
                    "{} {} vs {}",
                    m.name,
                    m.force,
                    expected
                );
            }
            assert!((sol.load_sharing[0] - 1.0).abs() < 1e-9);
            assert!((sol.load_sharing[1] - 1.0).abs() < 1e-9);
        }
    }

    /// docs/model.md §1.1, §13 item 5: output torque i·T_s1, pins carry (1+u1)·T_s1, the f2–H sleeve
    /// u1·u2·T_s1; planet bearing reactions (M_p r_c ω_H², 2F cos α_t) and (0, −2F cos α_t).
    #[test]
    fn torque_split_and_bearing_reactions() {
        for speed in [500.0, 3000.0, 6000.0] {
            let gb = reference();
            let op = OperatingPoint::from_power(&gb, speed, 1.0e6);
            let sys = assemble(&gb, &ModelConfig::default(), &op).unwrap();
            let sol = statics::solve(&sys).unwrap();
            let t = op.input_torque;
            let (u1, u2) = (2.6, 106.0 / 44.0);
            assert!(rel(sol.output_torque, sys.ratios.overall * t) < 1e-9);
            assert!(rel(sol.pin_torque, (1.0 + u1) * t) < 1e-9);
            assert!(rel(sol.sleeve_torque, u1 * u2 * t) < 1e-9);
            assert!(sol.constraint_torque.abs() < 1e-6 * t);
            let alpha = sys.geometry[0].pressure_angle;
            let wh = sys.speeds.carrier;
            for b in &sol.bearings {
                let (fs, g) = if b.stage == StageId::Differential {
                    (sys.static_mesh_force[0], &sys.geometry[0])
                } else {
                    (sys.static_mesh_force[1], &sys.geometry[1])
                };
                let tangential = 2.0 * fs * g.pressure_angle.cos();
                if b.stage == StageId::Differential {
                    let radial = gb.differential.planet.mass * g.centre_distance * wh * wh;
                    assert!(
                        (b.force.x - radial).abs() < 1e-6 * tangential,
                        "{:?} {radial}",
                        b.force
                    );
                    assert!(rel(b.force.y, tangential) < 1e-9);
                } else {
                    assert!(b.force.x.abs() < 1e-6 * tangential);
                    assert!(rel(b.force.y, -tangential) < 1e-9);
                }
            }
            let _ = alpha;
        }
    }

    /// Lin & Parker (1999), eqs. for δ_sn, δ_rn (docs/model.md §3.1), written out independently of the
    /// generic n/ρ construction of the assembly: w = cosβ_b·∂δ/∂q with u = r θ.
    #[test]
    fn differential_mesh_gradients_match_lin_parker() {
        let gb = reference();
        let op = OperatingPoint::from_power(&gb, 3000.0, 1.0e6);
        let sys = assemble(&gb, &springs(), &op).unwrap();
        let g = &sys.geometry[0];
        let a = g.pressure_angle;
        let cb = g.base_helix_angle.cos();
        let l = &sys.layout;
        for (i, &p) in l.planets1.iter().enumerate() {
            let psi = 2.0 * std::f64::consts::PI * i as f64 / 3.0;
            let mut ws = vec![0.0; sys.dof()];
            let (pss, psr) = (psi - a, psi + a);
            ws[l.sun1 + X] = -pss.sin();
            ws[l.sun1 + Y] = pss.cos();
            ws[p + X] = -a.sin();
            ws[p + Y] = -a.cos();
            ws[l.sun1 + THETA] = g.sun_base_radius;
            ws[p + THETA] = g.planet_base_radius;
            let mut wr = vec![0.0; sys.dof()];
            wr[l.ring1 + X] = -psr.sin();
            wr[l.ring1 + Y] = psr.cos();
            wr[p + X] = a.sin();
            wr[p + Y] = -a.cos();
            wr[l.ring1 + THETA] = g.ring_base_radius;
            wr[p + THETA] = -g.planet_base_radius;
            let ms = &sys.meshes[2 * i];
            let mr = &sys.meshes[2 * i + 1];
            assert_eq!(ms.kind, MeshKind::External);
            assert_eq!(mr.kind, MeshKind::Internal);
            for k in 0..sys.dof() {
                assert!((ms.w[k] - cb * ws[k]).abs() < 1e-12, "sun mesh {i} dof {k}");
                assert!(
                    (mr.w[k] - cb * wr[k]).abs() < 1e-12,
                    "ring mesh {i} dof {k}"
                );
            }
        }
    }

    /// Lin & Parker (1999) carrier–planet bearing blocks with isotropic k_p (docs/model.md §3.1):
    /// carrier–carrier k_p·T_nᵀT_n and carrier–planet −k_p·T_nᵀ, T_n = [[cosψ, sinψ, 0], [−sinψ, cosψ, r_c]]
    /// (decision 9: r_c because the carrier coordinate is an angle).
    #[test]
    fn planet_bearing_blocks_match_lin_parker() {
        let gb = reference();
        let op = OperatingPoint::from_power(&gb, 3000.0, 1.0e6);
        let sys = assemble(&gb, &springs(), &op).unwrap();
        let kp = gb.model.planet_spring_stiffness;
        let rc = sys.geometry[0].centre_distance;
        let l = &sys.layout;
        let h = l.carrier;
        for (i, b) in sys.planet_bearings.iter().take(3).enumerate() {
            let psi = 2.0 * std::f64::consts::PI * i as f64 / 3.0;
            let t = DMatrix::from_row_slice(
                2,
                3,
                &[psi.cos(), psi.sin(), 0.0, -psi.sin(), psi.cos(), rc],
            );
            let hh = t.transpose() * &t * kp;
            let contribution = b.b.transpose() * &b.b * kp;
            for r in 0..3 {
                for c in 0..3 {
                    assert!((contribution[(h + r, h + c)] - hh[(r, c)]).abs() < 1e-6 * kp);
                }
                for c in 0..2 {
                    let p = l.planets1[i];
                    assert!((contribution[(h + r, p + c)] + kp * t[(c, r)]).abs() < 1e-6 * kp);
                }
            }
        }
    }

    /// Lin & Parker (1999) modal structure with isotropic planet springs, the carrier-spring option
    /// and no gyroscopic terms (docs/model.md §13 item 6, decision 12): rotational modes are simple,
    /// translational modes come in pairs and planet modes have multiplicity N−3 per stage.
    #[test]
    fn modal_multiplicities_follow_lin_parker() {
        for (n1, extra) in [
            (3, vec![]),
            (
                4,
                vec![
                    "differential.sun_teeth=34",
                    "differential.ring_teeth=90",
                    "differential.planets=4",
                ],
            ),
        ] {
            for m2 in [5u32, 6] {
                let mut o: Vec<String> = extra.iter().map(|s| s.to_string()).collect();
                o.push(format!("encased.planets={m2}"));
                let gb = Gearbox::from_toml_str(edgt::model::params::REFERENCE_TOML, &o).unwrap();
                let op = OperatingPoint::from_power(&gb, 3000.0, 1.0e6);
                let sys = assemble(&gb, &springs(), &op).unwrap();
                assert!(asymmetry(&sys.stiffness) < 1e-14);
                let an = modes::analyse(&sys).unwrap();
                check_structure(&sys, &an, n1, m2 as usize);
            }
        }
    }

    fn check_structure(sys: &edgt::model::System, an: &modes::ModalAnalysis, n1: usize, n2: usize) {
        let l = &sys.layout;
        let f: Vec<f64> = an.undamped.iter().map(|m| m.frequency_hz).collect();
        let multiplicity = |k: usize| {
            f.iter()
                .filter(|&&x| (x - f[k]).abs() <= 1e-6 * f[k].max(1e-9))
                .count()
        };
        let central_translation = [l.sun1, l.ring1, l.carrier, l.sun2, l.ring2];
        let mut counts = [0usize; 4];
        for (k, mode) in an.undamped.iter().enumerate().skip(1) {
            let s = &mode.shape;
            let tr = central_translation
                .iter()
                .map(|&b| s[b + X].abs().max(s[b + Y].abs()))
                .fold(0.0, f64::max);
            let rot = central_translation
                .iter()
                .map(|&b| s[b + THETA].abs())
                .chain([l.g1, l.f1, l.g2, l.f2].iter().map(|&i| s[i].abs()))
                .fold(0.0, f64::max);
            let tol = 1e-6;
            let mult = multiplicity(k);
            if tr < tol {
                if rot < tol {
                    // Planet mode: only the planets of one stage move.
                    let stage1 = l
                        .planets1
                        .iter()
                        .any(|&p| (0..3).any(|c| s[p + c].abs() > tol));
                    let expected = if stage1 { n1 - 3 } else { n2 - 3 };
                    assert_eq!(mult, expected, "planet mode at {} Hz", f[k]);
                    counts[2] += 1;
                } else {
                    assert_eq!(mult, 1, "rotational mode at {} Hz", f[k]);
                    // Planets of a stage move identically.
                    for planets in [&l.planets1, &l.planets2] {
                        for &p in planets.iter() {
                            for c in 0..3 {
                                assert!(
                                    (s[p + c] - s[planets[0] + c]).abs() < 1e-6,
                                    "rotational mode {k}"
                                );
                            }
                        }
                    }
                    counts[0] += 1;
                }
            } else {
                assert!(
                    rot < tol,
                    "mode {k} at {} Hz mixes translation and rotation",
                    f[k]
                );
                assert_eq!(mult, 2, "translational mode at {} Hz", f[k]);
                counts[1] += 1;
            }
        }
        // Rotational DOFs: 5 central + 4 floating + one per planet-set of each stage: the count of
        // rotational modes is 3 per stage group (Lin–Parker) coupled by torsion; check totals.
        assert_eq!(counts.iter().sum::<usize>(), sys.dof() - 1);
        assert!(counts[2] == (n1 - 3) * 3 + (n2 - 3) * 3, "{counts:?}");
    }
}

mod structure {
    use super::*;

    /// DOF count 19 + 3(N+M) (docs/model.md §1).
    #[test]
    fn dof_count() {
        for (n, zs, zr) in [
            (3u32, 35u32, 91u32),
            (1, 35, 91),
            (2, 35, 91),
            (4, 34, 90),
            (6, 35, 91),
        ] {
            for m in [1u32, 2, 3, 5, 6] {
                let gb = with(&[
                    &format!("differential.planets={n}"),
                    &format!("differential.sun_teeth={zs}"),
                    &format!("differential.ring_teeth={zr}"),
                    &format!("encased.planets={m}"),
                ]);
                let op = OperatingPoint::from_power(&gb, 3000.0, 1.0e6);
                let sys = assemble(&gb, &ModelConfig::default(), &op).unwrap();
                assert_eq!(sys.dof(), 19 + 3 * (n + m) as usize);
                assert_eq!(sys.meshes.len(), 2 * (n + m) as usize);
            }
        }
    }

    #[test]
    fn mass_matrix_is_symmetric_positive_definite() {
        let gb = reference();
        let op = OperatingPoint::from_power(&gb, 3000.0, 1.0e6);
        let sys = assemble(&gb, &ModelConfig::default(), &op).unwrap();
        assert_eq!(asymmetry(&sys.mass), 0.0);
        assert!(nalgebra::Cholesky::new(sys.mass.clone()).is_some());
    }

    /// Mean K is symmetric when every bearing (planets and carrier) is an isotropic spring, and not
    /// with journal bearings (cross-coupled oil film).
    #[test]
    fn stiffness_symmetry() {
        let gb = reference();
        let op = OperatingPoint::from_power(&gb, 3000.0, 1.0e6);
        let sym = assemble(&gb, &springs(), &op).unwrap();
        assert!(asymmetry(&sym.stiffness) < 1e-14);
        let journal = assemble(&gb, &ModelConfig::default(), &op).unwrap();
        assert!(asymmetry(&journal.stiffness) > 1e-3);
        let carrier_journal = assemble(
            &gb,
            &ModelConfig {
                planet_support: PlanetSupport::Spring,
                ..ModelConfig::default()
            },
            &op,
        )
        .unwrap();
        assert!(asymmetry(&carrier_journal.stiffness) > 1e-6);
    }

    /// The kinematic rigid-body rotation produces no deflection anywhere: K r = 0, C r = 0.
    #[test]
    fn rigid_body_is_in_the_null_space() {
        let gb = reference();
        for config in [ModelConfig::default(), springs()] {
            let op = OperatingPoint::from_power(&gb, 4000.0, 1.0e6);
            let sys = assemble(&gb, &config, &op).unwrap();
            let r = &sys.rigid_body;
            let kr = &sys.stiffness * r;
            let cr = &sys.damping * r;
            assert!(kr.amax() < 1e-12 * sys.stiffness.amax() * r.amax());
            assert!(cr.amax() < 1e-12 * sys.damping.amax() * r.amax());
            for m in &sys.meshes {
                assert!(m.w.dot(r).abs() < 1e-12 * r.amax());
            }
        }
    }

    /// A parameter file with a bad value names the field, the value and the range.
    #[test]
    fn bad_parameters_are_named() {
        let cases = [
            (
                "differential.planet_bearing.eccentricity=1.2",
                "differential.planet_bearing.eccentricity",
            ),
            (
                "encased.planet_bearing.clearance_ratio=-0.001",
                "encased.planet_bearing.clearance_ratio",
            ),
            ("differential.planet.mass=0", "differential.planet.mass"),
            ("encased.planets=13", "encased.planets"),
            ("encased.planets=4", "assembly condition"),
            ("model.mesh_damping_ratio=nan", "model.mesh_damping_ratio"),
            ("couplings.r1_g1.radius=-1", "couplings.r1_g1.radius"),
        ];
        for (o, needle) in cases {
            let e = Gearbox::from_toml_str(edgt::model::params::REFERENCE_TOML, &[o.to_string()])
                .expect_err(o)
                .to_string();
            assert!(e.contains(needle), "{o}: {e}");
            assert!(e.contains("range") || e.contains("allowed"), "{o}: {e}");
        }
        let e = Gearbox::from_toml_str(
            edgt::model::params::REFERENCE_TOML,
            &["differential.nope=1".into()],
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("unknown parameter path 'differential.nope'"),
            "{e}"
        );
    }

    /// Below the minimum journal speed the direct oil-film terms are held and a note says so;
    /// the cross-coupling, which the rotation creates, falls linearly with the speed, so the
    /// coefficients pass continuously through a standstill.
    #[test]
    fn low_speed_hold() {
        let gb = reference();
        let min = gb.model.min_journal_speed;
        let op = OperatingPoint::from_power(&gb, 5.0, 1.0e3);
        let sys = assemble(&gb, &ModelConfig::default(), &op).unwrap();
        assert!(sys.notes.iter().any(|n| n.contains("min_journal_speed")));
        for b in &sys.planet_bearings {
            assert_eq!(b.journal_speed, min);
        }
        let op2 = OperatingPoint::from_power(&gb, 2.0, 1.0e3);
        let sys2 = assemble(&gb, &ModelConfig::default(), &op2).unwrap();
        // Rotation invariants (the load direction differs): the trace (direct terms) is held,
        // the skew part (k_ηζ − k_ζη)/2 scales with the journal speed, here 2/5.
        let skew = |k: &nalgebra::Matrix2<f64>| 0.5 * (k[(1, 0)] - k[(0, 1)]);
        for (a, b) in sys.planet_bearings.iter().zip(&sys2.planet_bearings) {
            assert!(rel(a.k.trace(), b.k.trace()) < 1e-12);
            assert!(rel(a.d.trace(), b.d.trace()) < 1e-12);
            assert!(
                rel(skew(&b.k), 0.4 * skew(&a.k)) < 1e-9,
                "{} {}",
                skew(&b.k),
                skew(&a.k)
            );
        }
        let fast = assemble(
            &gb,
            &ModelConfig::default(),
            &OperatingPoint::from_power(&gb, 3000.0, 1.0e6),
        )
        .unwrap();
        assert!(fast.notes.is_empty(), "{:?}", fast.notes);
    }

    /// Journal-bearing model: the damped problem is stable at the reference point, and the
    /// self-consistent mode gives the eccentricities of docs/model.md §11.3 (3000 r/min, ψ = 1 ‰: 0.34 / 0.48).
    #[test]
    fn damped_roots_and_self_consistent_mode() {
        let gb = with(&[
            "differential.planet_bearing.mode=self-consistent",
            "encased.planet_bearing.mode=self-consistent",
        ]);
        let op = OperatingPoint::from_power(&gb, 3000.0, 1.0e6);
        let sys = assemble(&gb, &ModelConfig::default(), &op).unwrap();
        let e1 = sys.planet_bearings[0].eccentricity.unwrap();
        let e2 = sys.planet_bearings[3].eccentricity.unwrap();
        assert!(
            (e1 - 0.34).abs() < 0.01 && (e2 - 0.48).abs() < 0.01,
            "{e1} {e2}"
        );
        let an = modes::analyse(&sys).unwrap();
        assert_eq!(an.undamped.len(), sys.dof());
        assert!(an.undamped[0].frequency_hz == 0.0);
        assert!(
            an.undamped
                .windows(2)
                .all(|w| w[0].frequency_hz <= w[1].frequency_hz)
        );
    }

    /// The cheap stability check agrees with the full modal analysis, also at a point where the
    /// Schur iteration needs its retries (encased ε = 0.73 at 500 r/min).
    #[test]
    fn stability_matches_modal_analysis() {
        for (overrides, rpm) in [
            (vec![], 500.0),
            (vec![], 3000.0),
            (
                vec!["encased.planet_bearing.clearance_ratio=0.0001"],
                6000.0,
            ),
            (
                vec!["differential.planet_bearing.eccentricity=0.01"],
                4000.0,
            ),
            (vec!["encased.planet_bearing.eccentricity=0.73"], 500.0),
        ] {
            let gb = with(&overrides);
            let op = OperatingPoint::from_power(&gb, rpm, 1.0e6);
            let sys = assemble(&gb, &ModelConfig::default(), &op).unwrap();
            let an = modes::analyse(&sys).unwrap();
            let st = modes::stability(&sys).unwrap();
            assert_eq!(st.unstable, an.unstable);
            assert!(
                (st.max_relative_growth - an.max_relative_growth).abs() < 1e-7,
                "{overrides:?} {rpm}"
            );
            let decay = modes::slowest_decay_rate(&an);
            assert!(
                (st.slowest_decay - decay).abs() < 1e-4 * decay,
                "{overrides:?} {rpm}"
            );
        }
    }

    /// The damped modes (the Campbell diagram's modes, §19) are eigenvectors of their roots: the
    /// residual (λ²M + λ(C+G) + K)φ of the full equations lies along M r, the rigid-body
    /// constraint's reaction (the reduced problem is Vᵀ(…)Vz = 0 with V ⟂ M r), to round-off;
    /// they are M-normalised, a repeated root's members M-orthogonal with one class, and the
    /// class of a repeated root's eigenspace does not change when its basis is rotated
    /// (the shares (M B Bᴴ)_ii are invariant). Expected values from the definitions.
    #[test]
    fn damped_modes_are_eigenvectors_of_their_roots() {
        use num_complex::Complex64 as C;
        for (config, rpm) in [(ModelConfig::default(), 3000.0), (springs(), 1000.0)] {
            let gb = reference();
            let op = OperatingPoint::from_power(&gb, rpm, 1.0e6);
            let sys = assemble(&gb, &config, &op).unwrap();
            let an = modes::analyse(&sys).unwrap();
            let dm = modes::damped_modes(&sys, &an).unwrap();
            assert_eq!(
                dm.len(),
                an.damped
                    .iter()
                    .filter(|r| modes::is_oscillatory(r))
                    .count()
            );
            let c = |m: &DMatrix<f64>| m.map(|x| C::new(x, 0.0));
            let (mass, damping, stiffness) = (
                c(&sys.mass),
                c(&(&sys.damping + &sys.gyroscopic)),
                c(&sys.stiffness),
            );
            let mr = &mass * sys.rigid_body.map(|x| C::new(x, 0.0));
            let mr = &mr / C::new(mr.norm(), 0.0);
            for m in &dm {
                let l = m.root.eigenvalue;
                let forces = [
                    &mass * &m.shape * (l * l),
                    &damping * &m.shape * l,
                    &stiffness * &m.shape,
                ];
                let scale = forces.iter().map(|f| f.norm()).fold(0.0, f64::max);
                let mut residual = &forces[0] + &forces[1] + &forces[2];
                residual -= &mr * mr.dotc(&residual);
                assert!(
                    residual.norm() < 1e-8 * scale,
                    "{rpm} r/min, {} Hz: residual {:e} of the largest force",
                    m.root.frequency_hz,
                    residual.norm() / scale
                );
                assert!((m.shape.dotc(&(&mass * &m.shape)).re - 1.0).abs() < 1e-9);
            }
            let mut repeated = 0;
            for g in 0..=dm.last().unwrap().group {
                let members: Vec<&modes::DampedMode> = dm.iter().filter(|m| m.group == g).collect();
                if members.len() < 2 {
                    continue;
                }
                repeated += 1;
                let (a, b) = (&members[0].shape, &members[1].shape);
                assert!(a.dotc(&(&mass * b)).norm() < 1e-9);
                assert!(members.iter().all(|m| m.class == members[0].class));
                let s = std::f64::consts::FRAC_1_SQRT_2;
                let rotated = [(a + b) * C::new(s, 0.0), (a - b) * C::new(0.0, s)];
                let again =
                    modes::classify_eigenspace(&sys, &rotated, members[0].root.frequency_hz);
                if members.len() == 2 {
                    assert_eq!(again.class, members[0].class.class);
                    // Equal shares (symmetric members) may swap places: compare by member.
                    let by_member = |d: &[(String, f64)]| {
                        let mut d = d.to_vec();
                        d.sort_by(|x, y| x.0.cmp(&y.0));
                        d
                    };
                    let (d0, d1) = (
                        by_member(&again.dominant),
                        by_member(&members[0].class.dominant),
                    );
                    assert_eq!(d0.len(), d1.len());
                    for ((n0, s0), (n1, s1)) in d0.iter().zip(&d1) {
                        assert_eq!(n0, n1);
                        assert!((s0 - s1).abs() < 1e-9);
                    }
                }
            }
            assert!(repeated >= 3, "{rpm} r/min: {repeated} repeated roots");
        }
    }

    /// Every mesh's stiffness series has mean k0 and the meshes carry the Parker–Lin phases of §11.1.
    #[test]
    fn mesh_phases_in_assembly() {
        let gb = reference();
        let op = OperatingPoint::from_power(&gb, 3000.0, 1.0e6);
        let sys = assemble(&gb, &ModelConfig::default(), &op).unwrap();
        let expect1 = [0.0, 2.0 / 3.0, 1.0 / 3.0];
        let expect2 = [0.0, 0.2, 0.4, 0.6, 0.8];
        for m in &sys.meshes {
            let e = if m.stage == StageId::Differential {
                expect1[m.planet - 1]
            } else {
                expect2[m.planet - 1]
            };
            assert!((m.phase - e).abs() < 1e-12, "{} {}", m.name, m.phase);
        }
        assert_eq!(sys.meshes[0].name, "differential_external_1");
        assert_eq!(sys.meshes.last().unwrap().name, "encased_internal_5");
    }
}
