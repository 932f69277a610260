//! The output folder, written through a temporary folder beside it and swapped in whole, under
//! a lock (see the module documentation of `output`).

use crate::output::{Code, RunError};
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

pub fn io_err(what: &str, path: &Path, e: impl std::fmt::Display) -> RunError {
    RunError::new(Code::Io, format!("cannot {what} {}: {e}", path.display()))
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

/// An existing output folder may be replaced only if it is empty or was written by kirchhoff.
fn check_replaceable(target: &Path) -> Result<(), RunError> {
    let Ok(meta) = std::fs::symlink_metadata(target) else {
        return Ok(());
    };
    let refuse = |why: &str| {
        Err(RunError::new(
            Code::Invalid,
            format!(
                "refusing to replace {}: {why}; choose another --out or remove it",
                target.display()
            ),
        ))
    };
    if !meta.is_dir() {
        return refuse("it is not a folder");
    }
    let empty = std::fs::read_dir(target)
        .map_err(|e| io_err("read", target, e))?
        .next()
        .is_none();
    if empty {
        return Ok(());
    }
    let manifest = std::fs::read_to_string(target.join("manifest.json")).unwrap_or_default();
    match serde_json::from_str::<serde_json::Value>(&manifest) {
        Ok(v)
            if v["generator"]
                .as_str()
                .is_some_and(|g| g.starts_with("kirchhoff ")) =>
        {
            Ok(())
        }
        _ => refuse("it is not the output of a kirchhoff run (no kirchhoff manifest.json)"),
    }
}
