//! Where the files of a system live: a `.ssp` zip, a folder holding `SystemStructure.ssd`, or the
//! folder of a bare `.ssd` file. Sources named in the SSD (`resources/x.fmu`, `x.ssv`) are relative
//! to the SSD (for a zip: entries relative to its root).

use std::fs::File;
use std::io::Read;
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};

/// The file name of the system description inside a `.ssp` or a folder.
pub const SSD_NAME: &str = "SystemStructure.ssd";

/// A system container, able to read the files the SSD refers to.
pub enum Container {
    /// A folder; sources are relative to it.
    Dir { dir: PathBuf, ssd: PathBuf },
    /// A `.ssp` zip archive.
    Zip {
        path: PathBuf,
        archive: zip::ZipArchive<File>,
    },
}

impl std::fmt::Debug for Container {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Container({})", self.describe())
    }
}

/// Normalise a relative path: `/` separators, no `.` parts, `..` resolved. `None` if it climbs above
/// the root.
pub fn normalize(rel: &str) -> Option<String> {
    let mut parts: Vec<&str> = Vec::new();
    for p in rel.split(['/', '\\']) {
        match p {
            "" | "." => {}
            ".." => {
                parts.pop()?;
            }
            p => parts.push(p),
        }
    }
    Some(parts.join("/"))
}

impl Container {
    /// Open a system path: a `.ssp` zip, a folder with `SystemStructure.ssd`, or an `.ssd` file.
    pub fn open(path: &Path) -> Result<Container> {
        let shown = path.display();
        if !path.exists() {
            return Err(Error::system(format!("system {shown} does not exist")));
        }
        if path.is_dir() {
            let ssd = path.join(SSD_NAME);
            if !ssd.is_file() {
                return Err(Error::system(format!(
                    "folder {shown} has no {SSD_NAME} (a system folder holds {SSD_NAME} and the \
                     files it names)"
                )));
            }
            return Ok(Container::Dir {
                dir: path.to_path_buf(),
                ssd,
            });
        }
        let is_ssd = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("ssd"));
        if is_ssd {
            let dir = path
                .parent()
                .map(Path::to_path_buf)
                .unwrap_or_else(|| PathBuf::from("."));
            return Ok(Container::Dir {
                dir,
                ssd: path.to_path_buf(),
            });
        }
        let file = File::open(path).map_err(|e| Error::io(format!("cannot open {shown}"), &e))?;
        let archive = zip::ZipArchive::new(file).map_err(|e| {
            Error::system(format!(
                "{shown} is not a readable .ssp zip archive ({e}); give a .ssp, a folder with \
                 {SSD_NAME}, or an .ssd file"
            ))
        })?;
        let mut c = Container::Zip {
            path: path.to_path_buf(),
            archive,
        };
        if let Container::Zip { archive, .. } = &mut c
            && archive.by_name(SSD_NAME).is_err()
        {
            let names: Vec<&str> = archive.file_names().take(8).collect();
            return Err(Error::system(format!(
                "{shown} has no {SSD_NAME} at the root of the archive (its entries start with: {})",
                if names.is_empty() {
                    "<empty archive>".to_string()
                } else {
                    names.join(", ")
                }
            )));
        }
        Ok(c)
    }

    /// What the container is, for messages.
    pub fn describe(&self) -> String {
        match self {
            Container::Dir { dir, .. } => format!("folder {}", dir.display()),
            Container::Zip { path, .. } => format!("archive {}", path.display()),
        }
    }

    /// How the SSD is named in messages.
    pub fn ssd_label(&self) -> String {
        match self {
            Container::Dir { ssd, .. } => ssd.display().to_string(),
            Container::Zip { path, .. } => format!("{}!/{SSD_NAME}", path.display()),
        }
    }

    /// Read the SSD text.
    pub fn read_ssd(&mut self) -> Result<String> {
        let label = self.ssd_label();
        let bytes = match self {
            Container::Dir { ssd, .. } => {
                std::fs::read(&*ssd).map_err(|e| Error::io(format!("cannot read {label}"), &e))?
            }
            Container::Zip { .. } => self.read(SSD_NAME)?.1,
        };
        String::from_utf8(bytes)
            .map_err(|_| Error::syntax(format!("{label}: malformed XML: the file is not UTF-8")))
    }

    /// Read a file named relative to the SSD. Returns a label for messages and the bytes.
    pub fn read(&mut self, rel: &str) -> Result<(String, Vec<u8>)> {
        match self {
            Container::Dir { dir, .. } => {
                let p = if Path::new(rel).is_absolute() {
                    PathBuf::from(rel)
                } else {
                    dir.join(rel)
                };
                let label = p.display().to_string();
                if !p.is_file() {
                    return Err(Error::system(format!("{label} not found")));
                }
                let bytes =
                    std::fs::read(&p).map_err(|e| Error::io(format!("cannot read {label}"), &e))?;
                Ok((label, bytes))
            }
            Container::Zip { path, archive } => {
                let entry = normalize(rel).ok_or_else(|| {
                    Error::system(format!(
                        "'{rel}' points outside the archive {}",
                        path.display()
                    ))
                })?;
                let label = format!("{}!/{entry}", path.display());
                let mut f = archive.by_name(&entry).map_err(|_| {
                    Error::system(format!(
                        "{label} not found (no entry '{entry}' in the archive)"
                    ))
                })?;
                let mut bytes = Vec::with_capacity(f.size() as usize);
                f.read_to_end(&mut bytes)
                    .map_err(|e| Error::io(format!("cannot read {label}"), &e))?;
                Ok((label, bytes))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalize_resolves_dots() {
        assert_eq!(
            normalize("./resources/a.fmu").as_deref(),
            Some("resources/a.fmu")
        );
        assert_eq!(normalize("x/../b.ssv").as_deref(), Some("b.ssv"));
        assert_eq!(normalize("../b.ssv"), None);
    }
}
