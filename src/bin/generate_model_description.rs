//! Writes modelDescription/modelDescription.xml from the variable table, or with `--check`
//! fails when the committed file differs from what the table generates.

use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("modelDescription/modelDescription.xml");
    let xml = headneck::model_description_xml();
    if std::env::args().any(|a| a == "--check") {
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        if committed == xml {
            println!("{} is up to date", path.display());
            ExitCode::SUCCESS
        } else {
            eprintln!("{} is stale: run `cargo run --bin generate-model-description`", path.display());
            ExitCode::FAILURE
        }
    } else {
        if let Err(e) = std::fs::write(&path, xml) {
            eprintln!("cannot write {}: {e}", path.display());
            return ExitCode::FAILURE;
        }
        println!("wrote {}", path.display());
        ExitCode::SUCCESS
    }
}
