//! Output helpers: aligned text tables, SI/oilfield value pairs, CSV, atomic writes.

use std::io::Write as _;
use std::path::Path;

use super::{CliError, UnitSystem};
use crate::present::{self, Quantity};

/// An aligned text table: the first column left-aligned, the others right-aligned.
#[derive(Default)]
pub struct Table {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Table {
    pub fn new<S: Into<String>>(header: impl IntoIterator<Item = S>) -> Self {
        Table {
            header: header.into_iter().map(Into::into).collect(),
            rows: Vec::new(),
        }
    }

    pub fn row<S: Into<String>>(&mut self, cells: impl IntoIterator<Item = S>) {
        self.rows.push(cells.into_iter().map(Into::into).collect());
    }

    pub fn render(&self) -> String {
        let cols = self
            .header
            .len()
            .max(self.rows.iter().map(Vec::len).max().unwrap_or(0));
        let mut width = vec![0; cols];
        for r in std::iter::once(&self.header).chain(&self.rows) {
            for (i, c) in r.iter().enumerate() {
                width[i] = width[i].max(c.chars().count());
            }
        }
        let mut out = String::new();
        let line = |r: &Vec<String>, out: &mut String| {
            let mut s = String::new();
            for (i, w) in width.iter().enumerate() {
                let c = r.get(i).map(String::as_str).unwrap_or("");
                let pad = w - c.chars().count();
                if i == 0 {
                    s.push_str(c);
                    s.push_str(&" ".repeat(pad));
                } else {
                    s.push_str("  ");
                    s.push_str(&" ".repeat(pad));
                    s.push_str(c);
                }
            }
            out.push_str(s.trim_end());
            out.push('\n');
        };
        if !self.header.is_empty() {
            line(&self.header, &mut out);
            let total: usize = width.iter().sum::<usize>() + 2 * cols.saturating_sub(1);
            out.push_str(&"-".repeat(total));
            out.push('\n');
        }
        for r in &self.rows {
            line(r, &mut out);
        }
        out
    }
}

/// Cells for a value in the chosen order: (primary, secondary); "none required" when
/// there is no value (an unbounded window, no requirement).
pub fn cells(v: Option<f64>, q: Quantity, units: UnitSystem) -> [String; 2] {
    match v {
        None => ["none required".to_string(), String::new()],
        Some(v) => {
            let a = present::units::show(v, q, units);
            let b = present::units::show(v, q, present::units::secondary(units));
            if a == b {
                [a, String::new()]
            } else {
                [a, b]
            }
        }
    }
}

/// Write new files (`init`'s copies): into `dir`, which must be a directory or not exist;
/// none is written when one of them exists already, unless `force`. Names each file written.
pub fn write_new_files(
    dir: &Path,
    files: &[(std::path::PathBuf, &str)],
    force: bool,
) -> Result<(), CliError> {
    if dir.exists() && !dir.is_dir() {
        return Err(CliError::Write {
            path: dir.display().to_string(),
            message: "exists and is not a directory".into(),
        });
    }
    if !force {
        let existing: Vec<String> = files
            .iter()
            .filter(|(p, _)| p.exists())
            .map(|(p, _)| p.display().to_string())
            .collect();
        if !existing.is_empty() {
            return Err(CliError::Write {
                path: existing.join(", "),
                message: "already exists; use --force to overwrite".into(),
            });
        }
    }
    for (path, text) in files {
        write_atomic(path, text.as_bytes())?;
        super::emitln(&format!("wrote {}", path.display()))?;
    }
    Ok(())
}

/// Write `bytes` to `path` atomically: a temporary file in the same directory, then a
/// rename. Missing parent directories are created. A failure leaves an existing file as
/// it was and no temporary file behind.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    let err = |m: String| CliError::Write {
        path: path.display().to_string(),
        message: m,
    };
    if path.as_os_str().is_empty() {
        return Err(err("an empty file name".into()));
    }
    if path.is_dir() {
        return Err(err("it is a directory".into()));
    }
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => std::path::PathBuf::from("."),
    };
    std::fs::create_dir_all(&parent).map_err(|e| err(e.to_string()))?;
    let name = path
        .file_name()
        .ok_or_else(|| err("no file name".into()))?
        .to_string_lossy()
        .to_string();
    let tmp = parent.join(format!(".{name}.tmp-{}", std::process::id()));
    let result = (|| -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(err(e.to_string()));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_aligns() {
        let mut t = Table::new(["a", "bb"]);
        t.row(["xxx", "1"]);
        let s = t.render();
        assert_eq!(s, "a    bb\n-------\nxxx   1\n");
    }

    #[test]
    fn atomic_write_replaces_and_cleans_up() {
        let dir = std::env::temp_dir().join(format!("stickslip-atomic-{}", std::process::id()));
        let p = dir.join("sub").join("x.csv");
        write_atomic(&p, b"one").unwrap();
        write_atomic(&p, b"two").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"two");
        assert_eq!(std::fs::read_dir(p.parent().unwrap()).unwrap().count(), 1);
        assert!(write_atomic(&dir, b"x").is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
