//! The glTF-Validator's own test inputs (../shared/gltf-samples/validator-tests): every input whose expected
//! report lists errors must give glint an error or a warning — never a panic, an abort or a hang. The test prints
//! the tally and each input glint accepts silently.

mod support;

use std::path::{Path, PathBuf};
use std::time::Duration;

use glint_gltf::GltfScene;

fn inputs(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    let mut entries: Vec<_> = entries.flatten().map(|e| e.path()).collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            inputs(&path, out);
        } else if path.extension().is_some_and(|e| e == "gltf" || e == "glb") {
            out.push(path);
        }
    }
}

/// The number of errors the validator's report expects for `input` (`None` when there is no report).
fn expected_errors(input: &Path) -> Option<u64> {
    let report = input.with_file_name(format!("{}.report.json", input.file_name()?.to_str()?));
    let text = std::fs::read_to_string(report).ok()?;
    let marker = "\"numErrors\":";
    let at = text.find(marker)? + marker.len();
    text[at..]
        .trim_start()
        .split(|c: char| !c.is_ascii_digit())
        .next()?
        .parse()
        .ok()
}

/// Inputs about skins and morph targets: the skin folders, and mesh inputs on joints, weights and morph targets.
fn is_skin_or_morph(path: &Path) -> bool {
    let p = path.to_string_lossy();
    p.contains("/skin/")
        || p.contains("/skin_data/")
        || p.contains("morph")
        || p.contains("joints")
        || p.contains("weights")
}

#[derive(Default, Debug)]
struct Tally {
    refused: usize,
    warned: usize,
    silent: Vec<PathBuf>,
    valid_loaded: usize,
    valid_refused: Vec<(PathBuf, String)>,
}

#[test]
fn every_invalid_validator_input_gives_an_error_or_a_warning_and_none_panics() {
    let Some(samples) = support::samples() else { return };
    let mut files = Vec::new();
    inputs(&samples.join("validator-tests"), &mut files);
    assert!(files.len() >= 200, "the corpus has {} inputs", files.len());
    // Each file loads on its own thread, so that a hang shows up as a timeout naming the file, not a stuck test.
    let mut tally = Tally::default();
    let mut skin_and_morph = Vec::new();
    for file in &files {
        let errors = expected_errors(file).unwrap_or(0);
        let (send, receive) = std::sync::mpsc::channel();
        let path = file.clone();
        let worker = std::thread::spawn(move || {
            let result = GltfScene::load(&path).map(|s| s.warnings().len());
            let _ = send.send(result.map_err(|e| e.to_string()));
        });
        let result = receive
            .recv_timeout(Duration::from_secs(20))
            .unwrap_or_else(|_| panic!("{}: no answer in 20 s (a panic or a hang)", file.display()));
        worker.join().expect("the loader thread ended");
        if is_skin_or_morph(file) {
            let outcome = match &result {
                Err(e) => format!("refused: {}", e.rsplit(": ").take(2).collect::<Vec<_>>().join(" ← ")),
                Ok(0) => "loaded, no warning".to_string(),
                Ok(w) => format!("loaded, {w} warnings"),
            };
            skin_and_morph.push((errors, file.clone(), outcome));
        }
        match (errors > 0, result) {
            (true, Err(_)) => tally.refused += 1,
            (true, Ok(w)) if w > 0 => tally.warned += 1,
            (true, Ok(_)) => tally.silent.push(file.clone()),
            (false, Ok(_)) => tally.valid_loaded += 1,
            (false, Err(e)) => tally.valid_refused.push((file.clone(), e)),
        }
    }
    let invalid = tally.refused + tally.warned + tally.silent.len();
    println!(
        "{} inputs: {invalid} with errors in their report — {} refused with an error, {} loaded with warnings, {} \
         accepted silently; {} without errors — {} loaded, {} refused",
        files.len(),
        tally.refused,
        tally.warned,
        tally.silent.len(),
        files.len() - invalid,
        tally.valid_loaded,
        tally.valid_refused.len()
    );
    let invalid_sm: Vec<_> = skin_and_morph.iter().filter(|(e, _, _)| *e > 0).collect();
    println!(
        "skin and morph inputs: {} ({} with errors in their report: {} refused, {} loaded with warnings)",
        skin_and_morph.len(),
        invalid_sm.len(),
        invalid_sm.iter().filter(|(_, _, o)| o.starts_with("refused")).count(),
        invalid_sm
            .iter()
            .filter(|(_, _, o)| o.starts_with("loaded, ") && !o.contains("no warning"))
            .count()
    );
    for (errors, file, outcome) in &skin_and_morph {
        let name = file.strip_prefix(samples.join("validator-tests")).unwrap_or(file);
        println!("  {} ({errors} errors expected): {outcome}", name.display());
    }
    for f in &tally.silent {
        println!("accepted silently: {}", f.display());
    }
    for (f, e) in &tally.valid_refused {
        println!("valid but refused: {}: {e}", f.display());
    }
    assert!(
        tally.silent.is_empty(),
        "{} invalid inputs were accepted without a warning",
        tally.silent.len()
    );
}
