//! Writing a `.fmu`: `modelDescription.xml` at the root, the shared library as
//! `binaries/<platform>/<modelIdentifier>.<ext>` (`binaries/linux64/<modelIdentifier>.so` on this
//! workspace's builds), the libraries of other platforms built elsewhere next to it, and
//! `documentation/`: `index.html` (the crate README rendered from Markdown, the variable table and
//! the license) and the license texts.

use std::io::Write;
use std::path::{Path, PathBuf};

use zip::CompressionMethod;
use zip::write::SimpleFileOptions;

use crate::instance::Meta;
use crate::model::{Kind, Model};

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// What an FMU's `documentation/` folder is made of besides the variable table: the crate README
/// (Markdown) and the license texts, compiled into the crate's packaging tool (`src/main.rs`), so
/// that the packaged documentation is the README of the same commit.
#[derive(Debug, Clone, Copy)]
pub struct Docs {
    /// The crate's `README.md`.
    pub readme: &'static str,
    /// `(file name under documentation/, text)` of each license.
    pub licenses: &'static [(&'static str, &'static str)],
}

/// The project's licenses (the crates declare `MIT OR Apache-2.0`), from the repository's top.
pub const LICENSES: &[(&str, &str)] = &[
    ("LICENSE-MIT.txt", include_str!("../../LICENSE-MIT")),
    ("LICENSE-APACHE.txt", include_str!("../../LICENSE-APACHE")),
];

/// The README rendered to HTML (CommonMark with tables, by `pulldown-cmark`).
fn markdown_to_html(md: &str) -> String {
    let mut opts = pulldown_cmark::Options::empty();
    opts.insert(pulldown_cmark::Options::ENABLE_TABLES);
    let mut html = String::new();
    pulldown_cmark::html::push_html(&mut html, pulldown_cmark::Parser::new_ext(md, opts));
    html
}

/// `documentation/index.html`: the README, one table row per variable, the license.
pub fn documentation<M: Model>(meta: &Meta<M>, docs: &Docs) -> String {
    let info = M::INFO;
    let mut h = String::new();
    h.push_str("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n");
    h.push_str(&format!("<title>{} FMU</title>\n", html_escape(info.name)));
    h.push_str("<style>body{font-family:sans-serif}table{border-collapse:collapse}td,th{border:1px solid #999;padding:2px 6px;text-align:left}</style>\n");
    h.push_str("</head><body>\n");
    h.push_str(&markdown_to_html(docs.readme));
    h.push_str(
        "<p><em>Links to other files of the project (<code>../docs/</code>, source files) refer to \
         its repository; this page is the crate README of the packaged version.</em></p>\n",
    );
    h.push_str(&format!(
        "<h1>{} model variables</h1>\n<p>{}</p>\n<p>FMI 2.0 Co-Simulation, GUID <code>{}</code>. Default experiment: {} s to {} s, step {} s.</p>\n",
        html_escape(info.name),
        html_escape(info.description),
        html_escape(&meta.guid),
        info.start_time,
        info.stop_time,
        info.step_size
    ));
    h.push_str("<table>\n<tr><th>name</th><th>vr</th><th>causality</th><th>variability</th><th>type</th><th>unit</th><th>start</th><th>min</th><th>max</th><th>description</th></tr>\n");
    h.push_str("<tr><td>time</td><td>0</td><td>independent</td><td>continuous</td><td>Real</td><td>s</td><td></td><td></td><td></td><td>Simulation time</td></tr>\n");
    for (i, v) in meta.table.vars().iter().enumerate() {
        let (ty, unit, start, min, max) = match &v.kind {
            Kind::Real {
                unit,
                start,
                min,
                max,
                ..
            } => (
                "Real",
                unit.to_string(),
                start.map(|x| x.to_string()).unwrap_or_default(),
                min.map(|x| x.to_string()).unwrap_or_default(),
                max.map(|x| x.to_string()).unwrap_or_default(),
            ),
            Kind::Integer {
                start, min, max, ..
            } => (
                "Integer",
                String::new(),
                start.map(|x| x.to_string()).unwrap_or_default(),
                min.map(|x| x.to_string()).unwrap_or_default(),
                max.map(|x| x.to_string()).unwrap_or_default(),
            ),
            Kind::Boolean { start, .. } => (
                "Boolean",
                String::new(),
                start.map(|x| x.to_string()).unwrap_or_default(),
                String::new(),
                String::new(),
            ),
            Kind::Str { start, .. } => (
                "String",
                String::new(),
                start.clone().unwrap_or_default(),
                String::new(),
                String::new(),
            ),
        };
        h.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            html_escape(v.name),
            i + 1,
            v.causality.as_str(),
            v.variability.as_str(),
            ty,
            html_escape(&unit),
            html_escape(&start),
            min,
            max,
            html_escape(v.description)
        ));
    }
    h.push_str("</table>\n<h2>License</h2>\n<p>");
    h.push_str(&html_escape(env!("CARGO_PKG_LICENSE")));
    h.push_str(", at your option:");
    for (name, _) in docs.licenses {
        h.push_str(&format!(" <a href=\"{0}\">{0}</a>", html_escape(name)));
    }
    h.push_str(".</p>\n</body></html>\n");
    h
}

/// The platform folders FMI 2.0 defines under `binaries/`, with the extension of the shared library each
/// holds.
pub const PLATFORMS: [(&str, &str); 6] = [
    ("win32", "dll"),
    ("win64", "dll"),
    ("linux32", "so"),
    ("linux64", "so"),
    ("darwin32", "dylib"),
    ("darwin64", "dylib"),
];

/// The shared-library extension of an FMI 2.0 platform folder, `None` for a name FMI 2.0 does not define.
pub fn library_extension(platform: &str) -> Option<&'static str> {
    PLATFORMS
        .iter()
        .find(|(p, _)| *p == platform)
        .map(|(_, ext)| *ext)
}

/// The platform folder of the target this crate is compiled for (the tool's `--lib` goes there).
pub fn native_platform() -> Option<&'static str> {
    let bits64 = cfg!(target_pointer_width = "64");
    match std::env::consts::OS {
        "windows" => Some(if bits64 { "win64" } else { "win32" }),
        "linux" => Some(if bits64 { "linux64" } else { "linux32" }),
        "macos" => Some(if bits64 { "darwin64" } else { "darwin32" }),
        _ => None,
    }
}

/// The libraries of the model `name` for platforms other than `native`, built elsewhere: every
/// `<dir>/binaries/<platform>/<name>.<ext>`, as (entry name in the `.fmu`, file), sorted. Every
/// sub-folder of `<dir>/binaries` must be an FMI 2.0 platform folder other than `native`, and a file
/// named `<name>.*` in it must have that platform's extension; files of other models are left alone.
pub fn other_platform_libraries(
    dir: &Path,
    name: &str,
    native: &str,
) -> Result<Vec<(String, PathBuf)>, String> {
    let binaries = dir.join("binaries");
    let list = |d: &Path| -> Result<Vec<PathBuf>, String> {
        let mut v = std::fs::read_dir(d)
            .map_err(|e| format!("cannot read {}: {e}", d.display()))?
            .map(|e| e.map(|e| e.path()))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| format!("cannot read {}: {e}", d.display()))?;
        v.sort();
        Ok(v)
    };
    let mut found = Vec::new();
    for folder in list(&binaries)? {
        let platform = folder
            .file_name()
            .and_then(|f| f.to_str())
            .unwrap_or_default()
            .to_string();
        let Some(ext) = library_extension(&platform).filter(|_| folder.is_dir()) else {
            return Err(format!(
                "{}: not an FMI 2.0 platform folder (one of {})",
                folder.display(),
                PLATFORMS.map(|(p, _)| p).join(", ")
            ));
        };
        if platform == native {
            return Err(format!(
                "{}: {native} is the platform of the library being packaged (--lib); leave it out",
                folder.display()
            ));
        }
        for file in list(&folder)? {
            let file_name = file.file_name().and_then(|f| f.to_str()).unwrap_or("");
            if file_name.split('.').next() != Some(name) {
                continue;
            }
            if file_name != format!("{name}.{ext}") || !file.is_file() {
                return Err(format!(
                    "{}: the {platform} library of {name} is the file {name}.{ext}",
                    file.display()
                ));
            }
            found.push((format!("binaries/{platform}/{file_name}"), file));
        }
    }
    Ok(found)
}

/// Write `out` (a `.fmu` zip) from the model's description and the built shared library `lib` (of the
/// platform this crate is compiled for), adding the other platforms' libraries found in `other` (see
/// [`other_platform_libraries`]).
pub fn write_fmu<M: Model>(
    lib: &Path,
    out: &Path,
    other: Option<&Path>,
    docs: &Docs,
) -> Result<(), String> {
    let meta = Meta::<M>::new();
    let platform = native_platform()
        .ok_or_else(|| format!("no FMI 2.0 platform folder for {}", std::env::consts::OS))?;
    let ext = library_extension(platform).expect("native_platform gives an FMI 2.0 platform");
    let so = std::fs::read(lib).map_err(|e| format!("cannot read {}: {e}", lib.display()))?;
    let mut libraries = vec![(format!("binaries/{platform}/{}.{ext}", M::INFO.name), so)];
    if let Some(dir) = other {
        for (entry, file) in other_platform_libraries(dir, M::INFO.name, platform)? {
            let data =
                std::fs::read(&file).map_err(|e| format!("cannot read {}: {e}", file.display()))?;
            libraries.push((entry, data));
        }
    }
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let tmp = out.with_extension("fmu.partial");
    let file =
        std::fs::File::create(&tmp).map_err(|e| format!("cannot create {}: {e}", tmp.display()))?;
    let mut z = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let mut entries: Vec<(String, Vec<u8>, u32)> = vec![(
        "modelDescription.xml".into(),
        meta.xml.clone().into_bytes(),
        0o644,
    )];
    entries.extend(
        libraries
            .into_iter()
            .map(|(name, data)| (name, data, 0o755)),
    );
    entries.push((
        "documentation/index.html".into(),
        documentation(&meta, docs).into_bytes(),
        0o644,
    ));
    for (name, text) in docs.licenses {
        entries.push((
            format!("documentation/{name}"),
            text.as_bytes().to_vec(),
            0o644,
        ));
    }
    for (name, data, mode) in entries {
        z.start_file(name.as_str(), opts.unix_permissions(mode))
            .map_err(|e| format!("zip: {e}"))?;
        z.write_all(&data).map_err(|e| format!("zip: {e}"))?;
    }
    z.finish().map_err(|e| format!("zip: {e}"))?;
    std::fs::rename(&tmp, out).map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fresh folder holding `files` (paths relative to it), removed on drop.
    struct Tree(PathBuf);

    impl Tree {
        fn new(tag: &str, files: &[&str]) -> Tree {
            let root = std::env::temp_dir()
                .join(format!("fmi2-export-package-{tag}-{}", std::process::id()));
            let _ = std::fs::remove_dir_all(&root);
            for f in files {
                let p = root.join(f);
                std::fs::create_dir_all(p.parent().unwrap()).unwrap();
                std::fs::write(&p, f.as_bytes()).unwrap();
            }
            std::fs::create_dir_all(root.join("binaries")).unwrap();
            Tree(root)
        }
    }

    impl Drop for Tree {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    #[test]
    fn platform_folders_and_extensions() {
        #[cfg(all(target_os = "linux", target_arch = "x86_64"))]
        assert_eq!(native_platform(), Some("linux64"));
        #[cfg(all(target_os = "windows", target_arch = "x86_64"))]
        assert_eq!(native_platform(), Some("win64"));
        assert_eq!(library_extension("linux64"), Some("so"));
        assert_eq!(library_extension("win64"), Some("dll"));
        assert_eq!(library_extension("darwin64"), Some("dylib"));
        assert_eq!(library_extension("x86_64-linux"), None);
    }

    #[test]
    fn other_platforms_are_collected_for_their_model_only() {
        let t = Tree::new(
            "collect",
            &[
                "binaries/win64/Aircraft.dll",
                "binaries/win64/Ugv.dll",
                "binaries/darwin64/Aircraft.dylib",
            ],
        );
        let got = other_platform_libraries(&t.0, "Aircraft", "linux64").unwrap();
        let names: Vec<&str> = got.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(
            names,
            [
                "binaries/darwin64/Aircraft.dylib",
                "binaries/win64/Aircraft.dll"
            ]
        );
        assert_eq!(got[1].1, t.0.join("binaries/win64/Aircraft.dll"));
        assert!(
            other_platform_libraries(&t.0, "Channel", "linux64")
                .unwrap()
                .is_empty()
        );
    }

    #[test]
    fn other_platforms_refuse_what_an_importer_would_not_find() {
        for (tag, file, why) in [
            (
                "unknown",
                "binaries/windows/Aircraft.dll",
                "not an FMI 2.0 platform",
            ),
            (
                "ext",
                "binaries/win64/Aircraft.so",
                "is the file Aircraft.dll",
            ),
            ("native", "binaries/linux64/Aircraft.so", "leave it out"),
        ] {
            let t = Tree::new(tag, &[file]);
            let e = other_platform_libraries(&t.0, "Aircraft", "linux64").unwrap_err();
            assert!(e.contains(why), "{file}: {e}");
        }
        let t = Tree::new("empty", &[]);
        std::fs::remove_dir(t.0.join("binaries")).unwrap();
        assert!(other_platform_libraries(&t.0, "Aircraft", "linux64").is_err());
    }
}
