//! The rendered interface and the package: the checked-in design card equals the rendering, the
//! XML reads back and satisfies the FMI 2.0 rules the XSD cannot express, the GUID is a
//! deterministic hash, the .fmu is byte-for-byte reproducible, and the cdylib exports exactly
//! the 34 FMI 2.0 Co-Simulation functions.
//!
//! The XSD check itself runs in tests/python/test_fmu.py (fmpy validate, fmutool -check, xmllint).

use crate::common;
use common::library;

use edgt::fmi2::core::description::guid_of;
use edgt::fmi2::core::variable::{Causality, UNITS};
use edgt::fmi2::exports::EXPORTED;
use edgt::fmi2::gearbox::description::{describe, render};
use edgt::fmi2::gearbox::variables::Role;
use edgt::model::Gearbox;
use edgt::model::params::REFERENCE_TOML;
use edgt::package::{FMU_FILE, PackageError, describe_gearbox, package};
use fmi::fmi2::schema::{Causality as XmlCausality, Fmi2ModelDescription, ScalarVariableElement};
use std::collections::{BTreeSet, HashSet};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::str::FromStr;

fn tmp(tag: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("fmu_description")
        .join(tag);
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn checked_in_model_description_is_the_rendering_of_the_reference_gearbox() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription.xml");
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    let rendered = describe(&Gearbox::reference()).unwrap().xml;
    assert!(
        on_disk == rendered,
        "{} differs from the rendering of gearboxes/reference.toml; regenerate it with\n    \
         cargo run --release -- package --description-only --out .",
        path.display()
    );
}

#[test]
fn guid_is_the_hash_of_the_description_without_guid() {
    let gb = Gearbox::reference();
    let d = describe(&gb).unwrap();
    assert_eq!(
        d.guid,
        guid_of(&render(&d.table, &gb, "", &d.model_identifier))
    );
    assert_eq!(d.xml, render(&d.table, &gb, &d.guid, &d.model_identifier));
    assert_eq!(describe(&gb).unwrap().guid, d.guid, "deterministic");
    let g = d.guid.as_bytes();
    assert_eq!(g.len(), 38);
    assert_eq!((g[0], g[37]), (b'{', b'}'));
    for i in [9, 14, 19, 24] {
        assert_eq!(g[i], b'-');
    }
    assert_eq!(g[15], b'8', "UUID version 8");
    assert!(!d.xml.contains("generationDateAndTime"));
    // Another parameter file, another GUID.
    let other = Gearbox::from_toml_str(
        REFERENCE_TOML,
        &["encased.planet_bearing.viscosity=0.03".into()],
    )
    .unwrap();
    assert_ne!(describe(&other).unwrap().guid, d.guid);
    // Also a field that is no variable (through the parameter fingerprint).
    let hidden =
        Gearbox::from_toml_str(REFERENCE_TOML, &["model.max_eccentricity=0.99".into()]).unwrap();
    assert_ne!(describe(&hidden).unwrap().guid, d.guid);
    // Comments do not count.
    let commented = format!("# another comment\n{REFERENCE_TOML}");
    assert_eq!(describe_gearbox(&commented, None).unwrap().1.guid, d.guid);
}

/// Parses the XML back and checks the FMI 2.0 §2.2 rules on it.
fn check_rules(xml: &str) -> Fmi2ModelDescription {
    let md = Fmi2ModelDescription::from_str(xml).expect("the description parses");
    assert_eq!(md.fmi_version, "2.0");
    let vars = &md.model_variables.variables;
    let names: HashSet<&str> = vars.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(names.len(), vars.len(), "unique names");
    let refs: HashSet<u32> = vars.iter().map(|v| v.value_reference).collect();
    assert_eq!(refs.len(), vars.len(), "unique value references");
    assert!(!names.contains("time"), "no independent variable");
    let position = |i: u32| i as usize - 1;
    let outputs: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == XmlCausality::Output)
        .map(|(i, _)| i + 1)
        .collect();
    let inputs: BTreeSet<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == XmlCausality::Input)
        .map(|(i, _)| i + 1)
        .collect();
    assert_eq!(inputs.len(), 2);
    let listed: Vec<usize> = md
        .model_structure
        .outputs
        .unknowns
        .iter()
        .map(|u| u.index as usize)
        .collect();
    assert_eq!(
        listed, outputs,
        "<Outputs> lists exactly the outputs, in order"
    );
    for u in &md.model_structure.outputs.unknowns {
        // In Co-Simulation the knowns of an output are the inputs only (no tool checks this).
        for d in &u.dependencies {
            assert!(
                inputs.contains(&(*d as usize)),
                "output {} depends on {d}, not an input",
                u.index
            );
        }
        assert_eq!(u.dependencies.len(), u.dependencies_kind.len());
    }
    let initial: Vec<usize> = md
        .model_structure
        .initial_unknowns
        .unknowns
        .iter()
        .map(|u| u.index as usize)
        .collect();
    let mut expected: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            matches!(
                v.causality,
                XmlCausality::Output | XmlCausality::CalculatedParameter
            )
        })
        .map(|(i, _)| i + 1)
        .collect();
    expected.sort();
    assert_eq!(
        initial, expected,
        "<InitialUnknowns> = the outputs (all initial=calculated) and the calculated parameters"
    );
    for u in &md.model_structure.initial_unknowns.unknowns {
        for d in &u.dependencies {
            let v = &vars[position(*d)];
            assert!(
                matches!(v.causality, XmlCausality::Input | XmlCausality::Parameter),
                "initial unknown {} depends on {}",
                u.index,
                v.name
            );
        }
    }
    assert!(md.model_structure.derivatives.unknowns.is_empty());
    // Units: every unit used is defined (read from the XML text: the schema crate drops them).
    let defined: HashSet<&str> = UNITS.iter().map(|u| u.0).collect();
    for chunk in xml.split(" unit=\"").skip(1) {
        let unit = &chunk[..chunk.find('"').unwrap()];
        assert!(defined.contains(unit), "unit {unit} is not defined");
    }
    for chunk in xml.split("<Unit name=\"").skip(1) {
        let unit = &chunk[..chunk.find('"').unwrap()];
        assert!(defined.contains(unit));
    }
    // Start values: inputs and parameters have one; calculated outputs and calculated
    // parameters (initial = calculated) none (FMI 2.0 §2.2.7).
    for v in vars {
        let start = match &v.elem {
            ScalarVariableElement::Real(r) => r.start.is_some(),
            ScalarVariableElement::Integer(i) => i.start.is_some(),
            other => panic!("{}: unexpected type {other:?}", v.name),
        };
        let calculated = matches!(
            v.causality,
            XmlCausality::Output | XmlCausality::CalculatedParameter
        );
        assert_eq!(start, !calculated, "{}", v.name);
    }
    md
}

#[test]
fn model_description_follows_the_fmi_rules() {
    let d = describe(&Gearbox::reference()).unwrap();
    let md = check_rules(&d.xml);
    let cs = md.co_simulation.as_ref().unwrap();
    assert_eq!(cs.model_identifier, "EncasedDifferentialGearbox");
    for flag in [
        "canHandleVariableCommunicationStepSize=\"true\"",
        "canGetAndSetFMUstate=\"true\"",
        "canSerializeFMUstate=\"true\"",
        "<DefaultExperiment ",
        "<DisplayUnit name=\"rpm\" factor=\"9.549296585513721\"/>",
        "<Category name=\"logStatusError\"",
        "<Category name=\"logCalls\"",
    ] {
        assert!(d.xml.contains(flag), "{flag}");
    }
    // XSD element order.
    let order = [
        "<CoSimulation",
        "<UnitDefinitions>",
        "<LogCategories>",
        "<DefaultExperiment",
        "<VendorAnnotations>",
        "<ModelVariables>",
        "<ModelStructure>",
        "<Outputs>",
        "<InitialUnknowns>",
    ];
    let at: Vec<usize> = order.iter().map(|e| d.xml.find(e).unwrap()).collect();
    assert!(at.windows(2).all(|w| w[0] < w[1]), "element order {at:?}");
    assert!(!d.xml.contains("<Derivatives"));
    assert!(
        !d.xml.contains("Enumeration"),
        "libcosim ignores Enumeration"
    );
    // The XML and the table agree (names, value references, causality, start values).
    assert_eq!(md.model_variables.variables.len(), d.table.variables.len());
    for (x, t) in md.model_variables.variables.iter().zip(&d.table.variables) {
        assert_eq!(x.name, t.name);
        assert_eq!(x.value_reference, t.value_reference);
        let causality = match t.causality {
            Causality::Input => XmlCausality::Input,
            Causality::Output => XmlCausality::Output,
            Causality::Parameter => XmlCausality::Parameter,
            Causality::CalculatedParameter => XmlCausality::CalculatedParameter,
        };
        assert_eq!(x.causality, causality, "{}", t.name);
        if let (ScalarVariableElement::Real(r), Some(s)) = (&x.elem, t.start) {
            assert_eq!(
                r.start.unwrap().to_bits(),
                s.to_bits(),
                "{} start reads back exactly",
                t.name
            );
        }
    }
    // Parameters, as the brief names them.
    for name in [
        "planet_bearing_model",
        "differential_eccentricity",
        "differential_clearance_ratio",
        "differential_viscosity",
        "encased_eccentricity",
        "encased_clearance_ratio",
        "encased_viscosity",
        "planet_spring_stiffness",
        "mesh_damping_ratio",
        "differential_error_amplitude",
        "encased_error_amplitude",
        "steps_per_period",
        "rho_inf",
        "initial_speed",
        "speed_mode",
        "statistics_start_time",
        "input_inertia",
        "output_inertia",
    ] {
        let v = d.table.by_name(name).unwrap_or_else(|| panic!("{name}"));
        assert_eq!(v.causality, Causality::Parameter);
    }
    let eccentricity = edgt::model::Gearbox::PATHS
        .differential
        .planet_bearing
        .eccentricity;
    assert_eq!(
        d.table.by_name("differential_eccentricity").unwrap().role,
        Role::GearboxField(eccentricity)
    );
    assert_eq!(
        eccentricity.dotted(),
        "differential.planet_bearing.eccentricity"
    );
}

#[test]
fn the_variable_list_follows_the_gearbox_file() {
    // N = 2 differential and M = 3 encased planets ((Zs+Zr)/N integer: 126/2, 150/3).
    let toml = REFERENCE_TOML
        .replacen("planets = 3 ", "planets = 2 ", 1)
        .replacen("planets = 5 ", "planets = 3 ", 1);
    assert_ne!(toml, REFERENCE_TOML);
    let (gb, d) = describe_gearbox(&toml, None).unwrap();
    assert_eq!((gb.differential.planets, gb.encased.planets), (2, 3));
    check_rules(&d.xml);
    assert_eq!(d.table.meshes.len(), 2 * (2 + 3));
    assert!(
        d.table
            .by_name("mesh_force_differential_internal_2")
            .is_some()
    );
    assert!(
        d.table
            .by_name("mesh_force_differential_internal_3")
            .is_none()
    );
    assert!(d.table.by_name("bearing_force_encased_3_radial").is_some());
    assert!(d.table.by_name("bearing_force_encased_4_radial").is_none());
    let reference = describe(&Gearbox::reference()).unwrap();
    assert_ne!(d.guid, reference.guid);
    // The fixed-size part keeps its value references.
    for v in reference.table.variables.iter().take(30) {
        assert_eq!(
            d.table.by_name(&v.name).unwrap().value_reference,
            v.value_reference
        );
    }
}

fn entries(fmu: &Path) -> Vec<(String, Vec<u8>, Option<u32>)> {
    let mut z = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    (0..z.len())
        .map(|i| {
            let mut f = z.by_index(i).unwrap();
            let mut data = Vec::new();
            f.read_to_end(&mut data).unwrap();
            (f.name().to_string(), data, f.unix_mode())
        })
        .collect()
}

#[test]
fn package_is_deterministic_and_complete() {
    let lib = library();
    let a = package(REFERENCE_TOML, &lib, &tmp("a"), None).unwrap();
    let b = package(REFERENCE_TOML, &lib, &tmp("b"), None).unwrap();
    assert_eq!(a.file_name().unwrap(), FMU_FILE);
    assert_eq!(
        std::fs::read(&a).unwrap(),
        std::fs::read(&b).unwrap(),
        "same inputs, same bytes"
    );
    // The .fmu and its OSP-IS description, nothing else (no partial file left).
    let mut files: Vec<String> = std::fs::read_dir(a.parent().unwrap())
        .unwrap()
        .map(|f| f.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    files.sort();
    assert_eq!(
        files,
        [
            FMU_FILE,
            "EncasedDifferentialGearbox_OspModelDescription.xml"
        ]
    );
    let e = entries(&a);
    let names: Vec<&str> = e.iter().map(|x| x.0.as_str()).collect();
    assert_eq!(
        names,
        [
            "modelDescription.xml",
            "binaries/linux64/EncasedDifferentialGearbox.so",
            "documentation/index.html",
            "documentation/model.md",
            "resources/gearbox.toml",
        ]
    );
    assert_eq!(e[3].1, edgt::package::THEORY_MANUAL.as_bytes());
    let d = describe(&Gearbox::reference()).unwrap();
    assert_eq!(e[0].1, d.xml.as_bytes());
    assert_eq!(e[1].1, std::fs::read(&lib).unwrap());
    assert_eq!(e[4].1, REFERENCE_TOML.as_bytes());
    assert_eq!(e[1].2.map(|m| m & 0o777), Some(0o755));
    assert_eq!(e[0].2.map(|m| m & 0o777), Some(0o644));
    let doc = String::from_utf8(e[2].1.clone()).unwrap();
    for v in &d.table.variables {
        assert!(
            doc.contains(&format!("<code>{}</code>", v.name)),
            "{} not documented",
            v.name
        );
    }
    for word in ["References", "Limitations", "N.m", "rpm", &d.guid] {
        assert!(doc.contains(word), "{word}");
    }
    let mut z = zip::ZipArchive::new(std::fs::File::open(&a).unwrap()).unwrap();
    for i in 0..z.len() {
        let f = z.by_index(i).unwrap();
        let t = f.last_modified().unwrap();
        assert_eq!(
            (t.year(), t.month(), t.day(), t.hour(), t.minute()),
            (1980, 1, 1, 0, 0)
        );
        assert!(!f.name().contains('\\'));
    }
}

#[test]
fn package_refuses_bad_inputs() {
    let out = tmp("bad");
    let missing = Path::new("/nonexistent/libedgt.so");
    assert!(matches!(
        package(REFERENCE_TOML, missing, &out, None),
        Err(PackageError::Library { .. })
    ));
    let not_elf = tmp("not-elf-src");
    std::fs::create_dir_all(&not_elf).unwrap();
    let fake = not_elf.join("libedgt.so");
    std::fs::write(&fake, b"not a library").unwrap();
    let e = package(REFERENCE_TOML, &fake, &out, None).unwrap_err();
    assert!(e.to_string().contains("ELF"), "{e}");
    let bad_toml = REFERENCE_TOML.replacen("eccentricity = 0.37", "eccentricity = 1.37", 1);
    let e = package(&bad_toml, &library(), &out, None).unwrap_err();
    assert!(matches!(e, PackageError::Gearbox(_)));
    assert!(e.to_string().contains("eccentricity"), "{e}");
    assert!(!out.join(FMU_FILE).exists());
}

/// Defined, global, default-visibility symbols of an ELF64 little-endian shared object, read
/// from its .dynsym section.
fn exported_symbols(path: &Path) -> BTreeSet<String> {
    let f = std::fs::read(path).unwrap();
    assert_eq!(&f[..4], b"\x7fELF");
    assert_eq!((f[4], f[5]), (2, 1), "ELF64 little-endian");
    let u16_at = |o: usize| u16::from_le_bytes(f[o..o + 2].try_into().unwrap()) as usize;
    let u32_at = |o: usize| u32::from_le_bytes(f[o..o + 4].try_into().unwrap()) as usize;
    let u64_at = |o: usize| u64::from_le_bytes(f[o..o + 8].try_into().unwrap()) as usize;
    let (shoff, shentsize, shnum) = (u64_at(0x28), u16_at(0x3a), u16_at(0x3c));
    let section = |i: usize| shoff + i * shentsize;
    let dynsym = (0..shnum)
        .find(|&i| u32_at(section(i) + 4) == 11)
        .expect("a .dynsym section");
    let s = section(dynsym);
    let (off, size, link, entsize) = (
        u64_at(s + 24),
        u64_at(s + 32),
        u32_at(s + 40),
        u64_at(s + 56),
    );
    let strtab = u64_at(section(link) + 24);
    let mut out = BTreeSet::new();
    for k in 0..size / entsize {
        let e = off + k * entsize;
        let (name, info, other, shndx) = (u32_at(e), f[e + 4], f[e + 5], u16_at(e + 6));
        let bind = info >> 4;
        if shndx != 0 && (bind == 1 || bind == 2) && other & 3 == 0 {
            let start = strtab + name;
            let end = start + f[start..].iter().position(|&b| b == 0).unwrap();
            out.insert(String::from_utf8_lossy(&f[start..end]).into_owned());
        }
    }
    out
}

#[test]
fn the_library_exports_exactly_the_34_fmi2_functions() {
    let exported = exported_symbols(&library());
    let mut expected: BTreeSet<String> = EXPORTED.iter().map(|s| s.to_string()).collect();
    assert_eq!(expected.len(), 34);
    // And the packager's GUID check (not an FMI function).
    expected.insert("edgt_resource_guid".to_string());
    assert_eq!(exported, expected);
    // Cross-check with binutils where it is installed.
    if let Ok(out) = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(library())
        .output()
    {
        let text = String::from_utf8_lossy(&out.stdout);
        let nm: BTreeSet<String> = text
            .lines()
            .filter_map(|l| l.split_whitespace().nth(2))
            .map(str::to_string)
            .collect();
        assert_eq!(nm, expected, "nm -D --defined-only");
    }
}

/// Co-simulation dependencies are the direct feedthrough at a communication point: only
/// input_power (= input_torque × input_speed) depends on an input there.
#[test]
fn output_dependencies_are_the_direct_feedthrough() {
    let d = edgt::fmi2::gearbox::description::describe(&edgt::model::Gearbox::reference()).unwrap();
    let outputs = d
        .xml
        .split("<Outputs>")
        .nth(1)
        .unwrap()
        .split("</Outputs>")
        .next()
        .unwrap();
    let names: Vec<&str> = d
        .xml
        .split("<ScalarVariable name=\"")
        .skip(1)
        .map(|s| s.split('"').next().unwrap())
        .collect();
    let input_torque = names.iter().position(|n| *n == "input_torque").unwrap() + 1;
    let mut count = 0;
    for u in outputs.split("<Unknown ").skip(1) {
        let index: usize = u
            .split("index=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap()
            .parse()
            .unwrap();
        let deps = u
            .split("dependencies=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap();
        // Computed from the input torque itself: input_power = T_D·ω_in, F_s = T_D/(N r_b).
        if names[index - 1] == "input_power" || names[index - 1].starts_with("static_mesh_force_") {
            assert_eq!(deps, input_torque.to_string());
        } else {
            assert_eq!(deps, "", "{}", names[index - 1]);
        }
        count += 1;
    }
    assert!(count > 50);
}
