//! Writes or checks `schema/problem.schema.json`, the JSON Schema of the engine's input
//! ([`impulso_core::Problem`], derived from the types of `spec/`).
//!
//! ```text
//! cargo run --release -p impulso-core --bin problem-schema -- schema           # (re)write
//! cargo run --release -p impulso-core --bin problem-schema -- --check schema   # fail if stale
//! ```

use std::path::PathBuf;
use std::process::ExitCode;

use impulso_core::spec::{problem_schema, PROBLEM_SCHEMA_FILE};

fn main() -> ExitCode {
    let mut check = false;
    let mut dir = PathBuf::from("schema");
    for arg in std::env::args().skip(1) {
        if arg == "--check" {
            check = true;
        } else {
            dir = PathBuf::from(arg);
        }
    }
    let path = dir.join(PROBLEM_SCHEMA_FILE);
    let text = problem_schema();
    if check {
        if std::fs::read_to_string(&path).ok().as_deref() == Some(text.as_str()) {
            println!("{} is up to date.", path.display());
            return ExitCode::SUCCESS;
        }
        eprintln!(
            "{} is out of date: run `make schema` and commit the result.",
            path.display()
        );
        return ExitCode::FAILURE;
    }
    if let Err(e) = std::fs::create_dir_all(&dir).and_then(|()| std::fs::write(&path, text)) {
        eprintln!("cannot write {}: {e}", path.display());
        return ExitCode::FAILURE;
    }
    println!("wrote {}", path.display());
    ExitCode::SUCCESS
}
