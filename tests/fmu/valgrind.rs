//! The FMU's shared library under valgrind: a small C harness (tests/c/lifecycle.c) runs the
//! whole life cycle twice — instantiate, initialise, step, FMU states (two left for
//! fmi2FreeInstance to free), an illegal call, a refused value, reset, free — and valgrind must
//! report 0 errors and 0 bytes definitely lost. Needs a C compiler and valgrind (build/system-deps
//! installs valgrind); without them the test says so and skips.

use crate::importer;

use std::path::PathBuf;
use std::process::Command;

fn have(tool: &str) -> bool {
    Command::new(tool)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

#[test]
fn the_life_cycle_is_clean_under_valgrind() {
    for tool in ["cc", "valgrind"] {
        if !have(tool) {
            eprintln!("SKIPPED: {tool} is not installed (build/system-deps installs valgrind)");
            return;
        }
    }
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("valgrind");
    std::fs::create_dir_all(&dir).unwrap();
    let harness = dir.join("lifecycle");
    let source = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/c/lifecycle.c");
    let built = Command::new("cc")
        .args(["-O1", "-g", "-Wall", "-Werror", "-o"])
        .arg(&harness)
        .arg(&source)
        .arg("-ldl")
        .status()
        .unwrap();
    assert!(built.success(), "compiling {}", source.display());
    // The packaged FMU, unzipped by the importer: its binary, resources and GUID.
    let fmu = importer::reference_fmu();
    let unzipped = dir.join("fmu");
    let _ = std::fs::remove_dir_all(&unzipped);
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    zip.extract(&unzipped).unwrap();
    let so = unzipped.join("binaries/linux64/EncasedDifferentialGearbox.so");
    let xml = std::fs::read_to_string(unzipped.join("modelDescription.xml")).unwrap();
    let guid = xml
        .split("guid=\"")
        .nth(1)
        .unwrap()
        .split('"')
        .next()
        .unwrap();
    let resources = format!("file://{}", unzipped.join("resources").display());
    let out = Command::new("valgrind")
        .args([
            "--error-exitcode=99",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite",
            "--show-leak-kinds=definite",
        ])
        .arg(&harness)
        .arg(&so)
        .arg(&resources)
        .arg(guid)
        .output()
        .unwrap();
    let report = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "exit {:?}\n{report}",
        out.status.code()
    );
    assert!(report.contains("ERROR SUMMARY: 0 errors"), "{report}");
    assert!(
        report.contains("definitely lost: 0 bytes")
            || report.contains("All heap blocks were freed"),
        "{report}"
    );
}
