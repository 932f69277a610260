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
    /// Held for the whole run.
    _lock: Lock,
    committed: bool,
}

impl Staging {
    /// Locks the folder, checks that it may be replaced, and creates the temporary folder.
    pub fn prepare(target: &Path) -> Result<Self, RunError> {
        // `Path` drops a trailing `.` (`base/.` has the file name `base`, and no parent to
        // swap it in): refused as it is written
        let written = target.as_os_str().to_string_lossy();
        let last = written
            .trim_end_matches('/')
            .rsplit('/')
            .next()
            .unwrap_or("");
        if last == "." || last == ".." {
            return Err(RunError::new(
                Code::Invalid,
                format!(
                    "--out {} ends in {last:?}, which names no folder of its own; name the folder \
                     (for example {}/out)",
                    target.display(),
                    written.trim_end_matches('/')
                ),
            ));
        }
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
        let lock = Lock::take(parent.join(format!(".{name}.lock")), target)?;
        check_replaceable(target)?;
        remove_orphans(&parent, &name);
        let temp = parent.join(format!(".{name}.tmp-{}", std::process::id()));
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
    ///
    /// The folder at `--out` is checked again at the moment of the swap, and the previous
    /// results are removed file by file afterwards (only the files their manifest lists), so
    /// that a file or folder someone put there while the run was going is never deleted. If
    /// one is found, nothing is replaced: the new results are kept beside it, in
    /// `NAME.new-PID`, and the error names both.
    pub fn commit(mut self) -> Result<(), RunError> {
        let keep = |this: &mut Self, why: String| -> RunError {
            let kept = this.kept_path();
            let at = match std::fs::rename(&this.temp, &kept) {
                Ok(()) => {
                    this.committed = true;
                    format!(
                        "the new results (the summary above) are in {}",
                        kept.display()
                    )
                }
                Err(e) => format!("the new results could not be kept ({e})"),
            };
            RunError::new(
                Code::Invalid,
                format!(
                    "{} changed while the run was going and was not replaced: {why}; {at}",
                    this.target.display()
                ),
            )
        };
        if std::fs::symlink_metadata(&self.target).is_ok() {
            if let Err(why) = foreign_entry(&self.target, &self.target) {
                return Err(keep(&mut self, why));
            }
            exchange(&self.temp, &self.target)
                .map_err(|e| io_err("move the new results into", &self.target, e))?;
            // the temporary path now holds the previous results; an entry added between the
            // check and the swap is found here, and the swap is undone
            if let Err(why) = foreign_entry(&self.temp, &self.target) {
                exchange(&self.temp, &self.target)
                    .map_err(|e| io_err("restore the previous results in", &self.target, e))?;
                return Err(keep(&mut self, why));
            }
            remove_written(&self.temp);
        } else if let Err(e) = rename_new(&self.temp, &self.target) {
            if e.kind() == std::io::ErrorKind::AlreadyExists {
                // created while the run was going: checked like any existing folder
                return self.commit();
            }
            return Err(io_err("move the new results into", &self.target, e));
        }
        self.committed = true;
        Ok(())
    }

    /// Where results that could not replace `--out` are kept: `NAME.new-PID` beside it.
    fn kept_path(&self) -> PathBuf {
        let mut name = self.target.file_name().unwrap_or_default().to_os_string();
        name.push(format!(".new-{}", std::process::id()));
        self.target.with_file_name(name)
    }
}

/// Renames a folder to a path that must not exist (Linux `renameat2(RENAME_NOREPLACE)`; where
/// the system cannot, a check before an ordinary rename, which refuses a non-empty folder).
fn rename_new(from: &Path, to: &Path) -> std::io::Result<()> {
    #[cfg(target_os = "linux")]
    {
        use rustix::fs::{CWD, RenameFlags, renameat_with};
        match renameat_with(CWD, from, CWD, to, RenameFlags::NOREPLACE) {
            Ok(()) => return Ok(()),
            Err(e) if e == rustix::io::Errno::EXIST => {
                return Err(std::io::ErrorKind::AlreadyExists.into());
            }
            Err(e) if e == rustix::io::Errno::INVAL || e == rustix::io::Errno::NOSYS => {}
            Err(e) => return Err(e.into()),
        }
    }
    if std::fs::symlink_metadata(to).is_ok() {
        return Err(std::io::ErrorKind::AlreadyExists.into());
    }
    std::fs::rename(from, to)
}

/// Removes a previous run's folder: the files its manifest lists, then the folder if nothing
/// else is in it. Whatever else is there stays.
fn remove_written(dir: &Path) {
    if let Some(files) = written_files(&dir.join("manifest.json")) {
        for f in files {
            let _ = std::fs::remove_file(dir.join(f));
        }
    }
    let _ = std::fs::remove_dir(dir);
}

/// Removes the temporary folders `.NAME.tmp-PID` (and `.NAME.tmp-PID.old`) that runs killed
/// before they finished left beside `--out`. Called with the lock held: a live run of the same
/// `NAME` would hold it, so every such folder is an orphan.
fn remove_orphans(parent: &Path, name: &str) {
    let Ok(entries) = std::fs::read_dir(parent) else {
        return;
    };
    let prefix = format!(".{name}.tmp-");
    for e in entries.flatten() {
        let file = e.file_name();
        let Some(rest) = file.to_str().and_then(|f| f.strip_prefix(&prefix)) else {
            continue;
        };
        let pid = rest.strip_suffix(".old").unwrap_or(rest);
        if !pid.is_empty()
            && pid.bytes().all(|b| b.is_ascii_digit())
            && e.file_type().is_ok_and(|t| t.is_dir())
        {
            let _ = std::fs::remove_dir_all(e.path());
        }
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.temp);
        }
    }
}

/// The lock file `.NAME.lock` beside `--out`, held for the whole run and removed when the
/// run ends (if the process is killed, the system releases the lock and the next run takes the
/// file over).
struct Lock {
    path: PathBuf,
    _file: File,
}

impl Lock {
    fn take(path: PathBuf, target: &Path) -> Result<Self, RunError> {
        // a run that ends removes its lock file while it holds it; a file opened just before
        // that is then locked but no longer at the path, so the lock is taken again
        for _ in 0..8 {
            let file = File::options()
                .create(true)
                .truncate(false)
                .write(true)
                .open(&path)
                .map_err(|e| io_err("open the lock", &path, e))?;
            match file.try_lock() {
                Ok(()) => {}
                Err(std::fs::TryLockError::WouldBlock) => {
                    return Err(RunError::new(
                        Code::Busy,
                        format!(
                            "another run is writing {} (it holds {}); wait for it or choose \
                             another --out",
                            target.display(),
                            path.display()
                        ),
                    ));
                }
                Err(std::fs::TryLockError::Error(e)) => return Err(io_err("lock", &path, e)),
            }
            if same_file(&file, &path) {
                return Ok(Self { path, _file: file });
            }
        }
        Err(RunError::new(
            Code::Busy,
            format!("other runs keep taking {}; try again", path.display()),
        ))
    }
}

impl Drop for Lock {
    fn drop(&mut self) {
        // removed while still held (the file is closed after this)
        let _ = std::fs::remove_file(&self.path);
    }
}

/// Whether the open file is the one at `path`.
fn same_file(file: &File, path: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt as _;
        match (file.metadata(), std::fs::metadata(path)) {
            (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
            _ => false,
        }
    }
    #[cfg(not(unix))]
    {
        let _ = (file, path);
        true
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
    foreign_entry(target, target).map_err(|why| {
        RunError::new(
            Code::Invalid,
            format!(
                "refusing to replace {}: {why}; choose another --out or remove it",
                target.display()
            ),
        )
    })
}

/// Why the folder at `dir` may not be replaced (see [`check_replaceable`]), naming its entries
/// as if `dir` were at `shown`.
fn foreign_entry(dir: &Path, shown: &Path) -> Result<(), String> {
    let target = dir;
    let Ok(meta) = std::fs::symlink_metadata(target) else {
        return Ok(());
    };
    let refuse = |why: String| Err(why);
    if !meta.is_dir() {
        return refuse("it is not a folder".into());
    }
    let mut entries: Vec<(String, std::fs::FileType)> = Vec::new();
    let unreadable = |e: std::io::Error| format!("it cannot be read ({e})");
    for e in std::fs::read_dir(target).map_err(unreadable)? {
        let e = e.map_err(unreadable)?;
        let kind = e.file_type().map_err(unreadable)?;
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
                shown.join(name).display()
            ));
        }
    }
    Ok(())
}

/// The files a kirchhoff manifest (of a run or of a sweep) says its run wrote, the manifest
/// itself included; `None` when the file is missing, too large or not such a manifest.
fn written_files(path: &Path) -> Option<Vec<String>> {
    if !std::fs::symlink_metadata(path).ok()?.is_file() {
        return None;
    }
    let text = kirchhoff_sim::config::read_limited(path).ok()?;
    let v: serde_json::Value = kirchhoff_sim::config::json_without_duplicates(&text).ok()?;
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
