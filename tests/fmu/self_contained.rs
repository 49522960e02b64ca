//! The project explains itself: no file of the repository and no file of a packaged FMU cites a
//! path outside the repository (the team's material next to it, a build machine's directories)
//! or a document that is not in it. The theory manual is docs/model.md, shipped in every FMU as
//! documentation/model.md. No exception: the FMI Compliance Checker is built from third_party/.

use crate::importer;

use edgt::fmi2::partner::Kind;
use edgt::model::params::REFERENCE_TOML;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::Command;

/// What no text may contain.
const FORBIDDEN: [&str; 4] = ["../shared", "physics.md", "/work/", "/root/"];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The repository's files: git's list when this is a checkout, else a walk without the build
/// and tool directories.
fn tracked_files() -> Vec<PathBuf> {
    if let Ok(out) = Command::new("git")
        .args([
            "ls-files",
            "-z",
            "--cached",
            "--others",
            "--exclude-standard",
        ])
        .current_dir(root())
        .output()
        && out.status.success()
    {
        return out
            .stdout
            .split(|&b| b == 0)
            .filter(|p| !p.is_empty())
            .map(|p| PathBuf::from(String::from_utf8_lossy(p).into_owned()))
            .collect();
    }
    fn walk(dir: &Path, base: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap().flatten() {
            let p = e.path();
            let name = e.file_name().to_string_lossy().into_owned();
            if p.is_dir() {
                if !["target", ".git", ".venv", ".tools", "out"].contains(&name.as_str()) {
                    walk(&p, base, out);
                }
            } else {
                out.push(p.strip_prefix(base).unwrap().to_path_buf());
            }
        }
    }
    let mut out = Vec::new();
    walk(&root(), &root(), &mut out);
    out
}

fn offences(text: &str) -> Vec<String> {
    text.lines()
        .enumerate()
        .filter(|(_, l)| FORBIDDEN.iter().any(|f| l.contains(f)))
        .map(|(i, l)| format!("line {}: {}", i + 1, l.trim()))
        .collect()
}

#[test]
fn no_file_of_the_repository_cites_a_path_outside_it() {
    let files = tracked_files();
    assert!(
        files.iter().any(|f| f == Path::new("docs/model.md")),
        "the theory manual is in the tree"
    );
    let this = Path::new("tests/fmu/self_contained.rs");
    let mut found = Vec::new();
    for f in files {
        let Ok(bytes) = std::fs::read(root().join(&f)) else {
            continue; // listed but deleted in the work tree
        };
        let Ok(text) = String::from_utf8(bytes) else {
            continue; // binary (figures)
        };
        if f == this {
            continue;
        }
        found.extend(
            offences(&text)
                .into_iter()
                .map(|l| format!("{}: {l}", f.display())),
        );
    }
    assert!(
        found.is_empty(),
        "citations outside the repository:\n{}",
        found.join("\n")
    );
}

fn text_entries(fmu: &Path) -> Vec<(String, String)> {
    let mut z = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    (0..z.len())
        .filter_map(|i| {
            let mut f = z.by_index(i).unwrap();
            let name = f.name().to_string();
            if name.starts_with("binaries/") {
                return None; // checked on the shipped build by tests/python/test_fmu.py
            }
            let mut text = String::new();
            f.read_to_string(&mut text).unwrap();
            Some((name, text))
        })
        .collect()
}

#[test]
fn every_packaged_fmu_explains_itself() {
    let gearbox = importer::package("self-contained", REFERENCE_TOML);
    let fmus: Vec<PathBuf> = std::iter::once(gearbox)
        .chain(Kind::ALL.map(|k| importer::partner_fmu(k).to_path_buf()))
        .collect();
    for fmu in fmus {
        let entries = text_entries(&fmu);
        let names: Vec<&str> = entries.iter().map(|e| e.0.as_str()).collect();
        assert!(
            names.contains(&"documentation/model.md"),
            "{}: {names:?}",
            fmu.display()
        );
        for (name, text) in &entries {
            let bad = offences(text);
            assert!(bad.is_empty(), "{} {name}: {bad:?}", fmu.display());
        }
        let index = &entries
            .iter()
            .find(|e| e.0 == "documentation/index.html")
            .unwrap()
            .1;
        assert!(
            index.contains("href=\"model.md\""),
            "{}: the index links the manual",
            fmu.display()
        );
    }
}
