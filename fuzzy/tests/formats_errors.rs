//! Bad `.fis` and `.fll` files: one file per error class in `tests/bad_formats/`, each giving
//! its error variant with the line, column and offending name; and no panic on random or
//! mutated text.
//!
//! Each bad file starts with `% expect: <Variant> at <line>:<col> naming `<name>`` (`#` in
//! `.fll` files), a comment for both readers. The test loads it with `Engine::load` (the
//! reader is picked by extension) and checks the variant (by its `Debug` name), that the
//! message contains `<path>:<line>:<col>`, and that it contains the name.

#![allow(clippy::unwrap_used, clippy::panic)]

use std::path::{Path, PathBuf};

use fuzzy::{Engine, FileFormat, LoadError};
use proptest::prelude::*;

fn bad_files() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad_formats");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "fis" || e == "fll"))
        .collect();
    files.sort();
    files
}

/// (variant, `line:col`, name) from the file's first line.
fn expectation(text: &str) -> Option<(String, String, String)> {
    let line = text.lines().next()?;
    let rest = line
        .strip_prefix("% expect: ")
        .or_else(|| line.strip_prefix("# expect: "))?;
    let (variant, rest) = rest.split_once(" at ")?;
    let (position, name) = rest.split_once(" naming ")?;
    Some((
        variant.to_string(),
        position.to_string(),
        name.trim().trim_matches('`').to_string(),
    ))
}

#[test]
fn every_bad_file_gives_its_error_with_position_and_name() {
    let files = bad_files();
    assert!(files.len() >= 30, "{}", files.len());
    let mut wrong = Vec::new();
    for path in &files {
        let text = std::fs::read_to_string(path).unwrap();
        let e = Engine::load(path).unwrap_err();
        let debug = format!("{e:?}");
        let shown = e.to_string();
        let Some((variant, position, name)) = expectation(&text) else {
            wrong.push(format!(
                "{}: no expect line; got {shown} / {debug}",
                path.display()
            ));
            continue;
        };
        let at = format!("{}:{position}", path.display());
        let ok = debug.starts_with(&format!("{variant} {{"))
            && shown.starts_with(&at)
            && shown.contains(&name);
        if !ok {
            wrong.push(format!(
                "{}: expected {variant} at {position} naming `{name}`, got {shown} / {debug}",
                path.display()
            ));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn cannot_hold_errors_name_the_item() {
    let engine = Engine::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/paper_pd.ron"
    ))
    .unwrap();
    // The paper's rule base has the crate's default fallback (an error), which MATLAB lacks.
    let e = engine.to_string_as(FileFormat::Fis).unwrap_err();
    assert!(
        matches!(e, LoadError::CannotHold { format: ".fis", ref item, .. } if item == "output `u`"),
        "{e}"
    );
    let mut spec = engine.spec().clone();
    spec.outputs[0].fallback = fuzzy::Fallback::Value(0.0);
    spec.rules.rules[3] = "if e is very NB then u is NB".parse().unwrap();
    let e = spec.to_string_as(FileFormat::Fis).unwrap_err();
    assert!(e.to_string().contains("rule 4"), "{e}");
    spec.rules.rules[3] = "if not (e is NB and de is NB) then u is NB"
        .parse()
        .unwrap();
    let e = spec.to_string_as(FileFormat::Fll).unwrap_err();
    assert!(
        matches!(e, LoadError::CannotHold { format: ".fll", ref item, .. } if item.starts_with("rule 4")),
        "{e}"
    );
    spec.rules.rules[3] = "if e is NB or de is NB and e is Z then u is NB"
        .parse()
        .unwrap();
    let e = spec.to_string_as(FileFormat::Fis).unwrap_err();
    assert!(e.to_string().contains("all `and` or all `or`"), "{e}");
    spec.rules.rules.truncate(3);
    spec.rules.conjunction = fuzzy::norm::TNormKind::EinsteinProduct;
    let e = spec.to_string_as(FileFormat::Fis).unwrap_err();
    assert!(e.to_string().contains("EinsteinProduct"), "{e}");
}

fn valid_texts() -> [(FileFormat, String); 2] {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests");
    [
        (
            FileFormat::Fis,
            std::fs::read_to_string(format!("{dir}/formats/tipper.fis")).unwrap(),
        ),
        (
            FileFormat::Fll,
            std::fs::read_to_string(format!("{dir}/compat/08_defuzzifiers_res100.fll")).unwrap(),
        ),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// Random text never panics either reader.
    #[test]
    fn random_text_never_panics(text in "\\PC{0,300}", fis in any::<bool>()) {
        let format = if fis { FileFormat::Fis } else { FileFormat::Fll };
        let _ = Engine::from_str_as(format, &text);
    }

    /// A valid file with bytes replaced, inserted or cut never panics, and what loads still
    /// evaluates without panicking.
    #[test]
    fn mutated_files_never_panic(
        which in 0usize..2,
        edits in proptest::collection::vec((any::<prop::sample::Index>(), 0u8..3, "[\\[\\]:=,()' 0-9a-zA-Z.#%\\n-]{0,4}"), 1..4),
    ) {
        let (format, mut text) = valid_texts()[which].clone();
        for (at, kind, piece) in edits {
            let mut i = at.index(text.len() + 1);
            while !text.is_char_boundary(i) {
                i -= 1;
            }
            match kind {
                0 => text.insert_str(i, &piece),
                1 => text.truncate(i),
                _ => {
                    let end = (i + piece.len()).min(text.len());
                    let end = (end..=text.len()).find(|j| text.is_char_boundary(*j)).unwrap_or(text.len());
                    text.replace_range(i..end, &piece);
                }
            }
        }
        let options = fuzzy::FllOptions::new().unlocked_inputs(fuzzy::UnlockedInputs::Reject);
        let loaded = if format == FileFormat::Fll {
            Engine::from_fll_str_with(&text, options)
        } else {
            Engine::from_str_as(format, &text)
        };
        if let Ok(engine) = loaded {
            let n = engine.inputs().len();
            for x in [0.0, 0.5, 1.0, f64::NAN, 1e300] {
                let _ = engine.evaluate(&vec![x; n]);
            }
        }
    }
}
