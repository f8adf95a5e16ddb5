//! Writing a `.fmu`: `modelDescription.xml` at the root, the shared library as
//! `binaries/linux64/<modelIdentifier>.so`, and `documentation/index.html` listing the variables.

use std::io::Write;
use std::path::Path;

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

/// `documentation/index.html`: one table row per variable.
pub fn documentation<M: Model>(meta: &Meta<M>) -> String {
    let info = M::INFO;
    let mut h = String::new();
    h.push_str("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n");
    h.push_str(&format!("<title>{} FMU</title>\n", html_escape(info.name)));
    h.push_str("<style>body{font-family:sans-serif}table{border-collapse:collapse}td,th{border:1px solid #999;padding:2px 6px;text-align:left}</style>\n");
    h.push_str("</head><body>\n");
    h.push_str(&format!(
        "<h1>{}</h1>\n<p>{}</p>\n<p>FMI 2.0 Co-Simulation, GUID <code>{}</code>. Default experiment: {} s to {} s, step {} s.</p>\n",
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
    h.push_str("</table>\n</body></html>\n");
    h
}

/// Write `out` (a `.fmu` zip) from the model's description and the built shared library `lib`.
pub fn write_fmu<M: Model>(lib: &Path, out: &Path) -> Result<(), String> {
    let meta = Meta::<M>::new();
    let so = std::fs::read(lib).map_err(|e| format!("cannot read {}: {e}", lib.display()))?;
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
    let entries: [(String, Vec<u8>, u32); 3] = [
        (
            "modelDescription.xml".into(),
            meta.xml.clone().into_bytes(),
            0o644,
        ),
        (format!("binaries/linux64/{}.so", M::INFO.name), so, 0o755),
        (
            "documentation/index.html".into(),
            documentation(&meta).into_bytes(),
            0o644,
        ),
    ];
    for (name, data, mode) in entries {
        z.start_file(name.as_str(), opts.unix_permissions(mode))
            .map_err(|e| format!("zip: {e}"))?;
        z.write_all(&data).map_err(|e| format!("zip: {e}"))?;
    }
    z.finish().map_err(|e| format!("zip: {e}"))?;
    std::fs::rename(&tmp, out).map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    Ok(())
}
