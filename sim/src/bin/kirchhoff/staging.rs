//! The output folder, written through a temporary folder beside it and swapped in whole, under
//! a lock (see the module documentation of `output`).

use crate::error::{Code, RunError, io_err};
use std::fs::File;
use std::path::{Path, PathBuf};

/// The output folder, written through a temporary folder beside it.
pub struct Staging {
    target: PathBuf,
    /// The temporary folder the run writes into.
    pub temp: PathBuf,
    /// Held for the whole run; the system releases it when the process ends.
    _lock: File,
    committed: bool,
}

impl Staging {
    /// Locks the folder, checks that it may be replaced, and creates the temporary folder.
    pub fn prepare(target: &Path) -> Result<Self, RunError> {
        let name = target
            .file_name()
            .and_then(|n| n.to_str())
            .filter(|n| *n != "." && *n != "..")
            .ok_or_else(|| {
                RunError::new(
                    Code::Invalid,
                    format!("--out {} does not name a folder", target.display()),
                )
            })?
            .to_string();
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        std::fs::create_dir_all(&parent).map_err(|e| io_err("create", &parent, e))?;
        let lock_path = parent.join(format!(".{name}.lock"));
        let lock = File::options()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&lock_path)
            .map_err(|e| io_err("open the lock", &lock_path, e))?;
        match lock.try_lock() {
            Ok(()) => {}
            Err(std::fs::TryLockError::WouldBlock) => {
                return Err(RunError::new(
                    Code::Busy,
                    format!(
                        "another run is writing {} (it holds {}); wait for it or choose another --out",
                        target.display(),
                        lock_path.display()
                    ),
                ));
            }
            Err(std::fs::TryLockError::Error(e)) => {
                return Err(io_err("lock", &lock_path, e));
            }
        }
        check_replaceable(target)?;
        let temp = parent.join(format!(".{name}.tmp-{}", std::process::id()));
        if temp.exists() {
            std::fs::remove_dir_all(&temp).map_err(|e| io_err("remove", &temp, e))?;
        }
        std::fs::create_dir(&temp).map_err(|e| io_err("create", &temp, e))?;
        Ok(Self {
            target: target.to_path_buf(),
            temp,
            _lock: lock,
            committed: false,
        })
    }

    pub fn path(&self, file: &str) -> PathBuf {
        self.temp.join(file)
    }

    /// Moves the complete temporary folder into place.
    pub fn commit(mut self) -> Result<(), RunError> {
        if self.target.exists() {
            exchange(&self.temp, &self.target)
                .map_err(|e| io_err("move the new results into", &self.target, e))?;
            // the temporary path now holds the previous results
            let _ = std::fs::remove_dir_all(&self.temp);
        } else {
            std::fs::rename(&self.temp, &self.target)
                .map_err(|e| io_err("move the new results into", &self.target, e))?;
        }
        self.committed = true;
        Ok(())
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.temp);
        }
    }
}

/// Swaps two folders atomically (Linux `renameat2(RENAME_EXCHANGE)`); where the system cannot,
/// moves the old one aside first (a crash in between leaves it as `.NAME.old`).
fn exchange(new: &Path, target: &Path) -> std::io::Result<()> {
    #[cfg(target_os = "linux")]
    {
        use rustix::fs::{CWD, RenameFlags, renameat_with};
        match renameat_with(CWD, new, CWD, target, RenameFlags::EXCHANGE) {
            Ok(()) => return Ok(()),
            Err(e) if e == rustix::io::Errno::INVAL || e == rustix::io::Errno::NOSYS => {}
            Err(e) => return Err(e.into()),
        }
    }
    let old = new.with_extension("old");
    std::fs::rename(target, &old)?;
    if let Err(e) = std::fs::rename(new, target) {
        let _ = std::fs::rename(&old, target);
        return Err(e);
    }
    std::fs::rename(&old, new)
}

/// An existing output folder may be replaced only if it is empty or holds nothing but what a
/// kirchhoff run wrote: a kirchhoff `manifest.json` and the regular files its `files` list
/// names. Anything else in it (a user's file, a folder, a link) refuses the replacement,
/// naming the first such entry, so that no file a run did not write is ever deleted.
fn check_replaceable(target: &Path) -> Result<(), RunError> {
    let Ok(meta) = std::fs::symlink_metadata(target) else {
        return Ok(());
    };
    let refuse = |why: String| {
        Err(RunError::new(
            Code::Invalid,
            format!(
                "refusing to replace {}: {why}; choose another --out or remove it",
                target.display()
            ),
        ))
    };
    if !meta.is_dir() {
        return refuse("it is not a folder".into());
    }
    let mut entries: Vec<(String, std::fs::FileType)> = Vec::new();
    for e in std::fs::read_dir(target).map_err(|e| io_err("read", target, e))? {
        let e = e.map_err(|e| io_err("read", target, e))?;
        let kind = e
            .file_type()
            .map_err(|err| io_err("read", &e.path(), err))?;
        entries.push((e.file_name().to_string_lossy().into_owned(), kind));
    }
    if entries.is_empty() {
        return Ok(());
    }
    entries.sort_by(|a, b| a.0.cmp(&b.0));
    let listed = match written_files(&target.join("manifest.json")) {
        Some(files) => files,
        None => {
            return refuse(
                "it is not the output of a kirchhoff run (no kirchhoff manifest.json)".into(),
            );
        }
    };
    for (name, kind) in &entries {
        if !kind.is_file() || !listed.iter().any(|f| f == name) {
            return refuse(format!(
                "it holds {}, which a kirchhoff run did not write",
                target.join(name).display()
            ));
        }
    }
    Ok(())
}

/// The files a kirchhoff manifest (of a run or of a sweep) says its run wrote, the manifest
/// itself included; `None` when the file is missing, too large or not such a manifest.
fn written_files(path: &Path) -> Option<Vec<String>> {
    let meta = std::fs::symlink_metadata(path).ok()?;
    if !meta.is_file() || meta.len() > kirchhoff_sim::config::MAX_CONFIG_BYTES {
        return None;
    }
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).ok()?).ok()?;
    if !v["generator"]
        .as_str()
        .is_some_and(|g| g.starts_with("kirchhoff "))
    {
        return None;
    }
    let mut files: Vec<String> = v["files"]
        .as_array()?
        .iter()
        .map(|f| f.as_str().map(str::to_string))
        .collect::<Option<_>>()?;
    files.push("manifest.json".into());
    Some(files)
}
