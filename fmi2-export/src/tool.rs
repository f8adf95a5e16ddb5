//! The command-line tool each FMU crate ships as its binary (`src/main.rs` calls [`main`]):
//!
//! ```text
//! <fmu-crate> xml                              print modelDescription.xml
//! <fmu-crate> guid                             print the GUID
//! <fmu-crate> package --lib L.so --out X.fmu [--binaries DIR]
//!                                              write the .fmu, adding DIR/binaries/<platform>/<model>.<ext>
//! <fmu-crate> check FILE                       exit 1 if FILE differs from the generated description
//! ```

use std::path::PathBuf;

use crate::instance::Meta;
use crate::model::Model;

fn usage(name: &str) -> ! {
    eprintln!(
        "usage: {name} xml | guid | package --lib <lib.so> --out <X.fmu> [--binaries <dir>] | check <modelDescription.xml>"
    );
    std::process::exit(2)
}

/// Compare a checked-in description with the generated one.
pub fn check<M: Model>(path: &std::path::Path) -> Result<(), String> {
    let meta = Meta::<M>::new();
    let on_disk = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    if on_disk != meta.xml {
        return Err(format!(
            "{} is stale: it differs from the description generated from the {} variable table; regenerate it with scripts/update-model-descriptions",
            path.display(),
            M::INFO.name
        ));
    }
    Ok(())
}

/// Entry point of an FMU crate's tool binary.
pub fn main<M: Model>(docs: crate::package::Docs) {
    let args: Vec<String> = std::env::args().collect();
    let name = args.first().cloned().unwrap_or_else(|| "fmu-tool".into());
    match args.get(1).map(String::as_str) {
        Some("xml") => print!("{}", Meta::<M>::new().xml),
        Some("guid") => println!("{}", Meta::<M>::new().guid),
        Some("check") => {
            let Some(p) = args.get(2) else { usage(&name) };
            if let Err(e) = check::<M>(std::path::Path::new(p)) {
                eprintln!("{e}");
                std::process::exit(1);
            }
        }
        Some("package") => {
            let mut lib = None;
            let mut out = None;
            let mut other = None;
            let mut it = args[2..].iter();
            while let Some(a) = it.next() {
                match a.as_str() {
                    "--lib" => lib = it.next().map(PathBuf::from),
                    "--out" => out = it.next().map(PathBuf::from),
                    "--binaries" => other = it.next().map(PathBuf::from),
                    _ => usage(&name),
                }
            }
            let (Some(lib), Some(out)) = (lib, out) else {
                usage(&name)
            };
            if let Err(e) = crate::package::write_fmu::<M>(&lib, &out, other.as_deref(), &docs) {
                eprintln!("{name}: {e}");
                std::process::exit(1);
            }
            println!("wrote {}", out.display());
        }
        _ => usage(&name),
    }
}
