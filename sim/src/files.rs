//! The one way the simulator reads a file: a regular file, within a size limit.
//!
//! Every file the `kirchhoff` command and the Python package read (scenario and sweep files,
//! manifests, a shard's `sweep.csv`) goes through [`Bounded`]. A device, a FIFO, a socket or a
//! folder is refused before it is opened (links are followed: a link to `/dev/zero` is a
//! device), and no more than the limit plus one byte is ever read, whatever length the file
//! system reports; a line longer than its own limit is refused without being read whole.
//!
//! ```
//! use kirchhoff_sim::files::Bounded;
//! let dir = std::env::temp_dir().join(format!("kirchhoff-files-doc-{}", std::process::id()));
//! std::fs::create_dir_all(&dir).unwrap();
//! let path = dir.join("a.csv");
//! std::fs::write(&path, "x,y\n1,2\n").unwrap();
//! let mut f = Bounded::open(&path, 1 << 10).unwrap();
//! assert_eq!(f.line(16).unwrap().as_deref(), Some("x,y"));
//! assert_eq!(f.line(16).unwrap().as_deref(), Some("1,2"));
//! assert_eq!(f.line(16).unwrap(), None);
//! assert!(Bounded::open(std::path::Path::new("/dev/zero"), 1 << 10).is_err());
//! // a line over its own limit, and a file over its limit
//! assert!(Bounded::open(&path, 1 << 10).unwrap().line(2).is_err());
//! assert!(Bounded::open(&path, 4).unwrap().text().is_err());
//! # std::fs::remove_dir_all(&dir).unwrap();
//! ```

use std::fmt;
use std::io::{BufRead as _, BufReader, Read as _, Take};
use std::path::Path;

/// Why a file was not read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FileError {
    /// It cannot be opened or read, is not a regular file, has a line over its limit or is
    /// not UTF-8.
    Io {
        /// The file.
        path: String,
        /// What went wrong.
        message: String,
    },
    /// It is larger than it may be.
    TooLarge {
        /// The file.
        path: String,
        /// The most bytes it may have.
        limit: u64,
    },
}

impl fmt::Display for FileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Io { path, message } => write!(f, "cannot read {path}: {message}"),
            Self::TooLarge { path, limit } => {
                write!(f, "{path} has more than the {limit} bytes it may have")
            }
        }
    }
}

impl std::error::Error for FileError {}

/// A regular file opened for reading, with a limit on the bytes it may have.
#[derive(Debug)]
pub struct Bounded {
    path: String,
    limit: u64,
    reader: BufReader<Take<std::fs::File>>,
}

impl Bounded {
    /// Opens `path` if it is a regular file (following links), to read at most `limit` bytes.
    ///
    /// # Errors
    ///
    /// [`FileError::Io`] when it cannot be opened or is not a regular file.
    pub fn open(path: &Path, limit: u64) -> Result<Self, FileError> {
        let shown = path.display().to_string();
        let io = |e: std::io::Error| FileError::Io {
            path: shown.clone(),
            message: e.to_string(),
        };
        let not_regular = || FileError::Io {
            path: shown.clone(),
            message: "not a regular file (it is read from a file, not from a device, a pipe, a \
                      socket or a folder)"
                .into(),
        };
        // checked before opening: opening a FIFO would wait for a writer
        if !std::fs::metadata(path).map_err(io)?.is_file() {
            return Err(not_regular());
        }
        let file = std::fs::File::open(path).map_err(io)?;
        // and on the open file, in case the path was replaced in between
        if !file.metadata().map_err(io)?.is_file() {
            return Err(not_regular());
        }
        Ok(Self {
            path: shown.clone(),
            limit,
            reader: BufReader::new(file.take(limit.saturating_add(1))),
        })
    }

    fn too_large(&self) -> FileError {
        FileError::TooLarge {
            path: self.path.clone(),
            limit: self.limit,
        }
    }

    fn io(&self, message: String) -> FileError {
        FileError::Io {
            path: self.path.clone(),
            message,
        }
    }

    /// The whole file as UTF-8 text.
    ///
    /// # Errors
    ///
    /// [`FileError::TooLarge`] over the limit, [`FileError::Io`] when it cannot be read or
    /// is not UTF-8.
    pub fn text(mut self) -> Result<String, FileError> {
        let mut bytes = Vec::new();
        self.reader
            .read_to_end(&mut bytes)
            .map_err(|e| self.io(e.to_string()))?;
        if bytes.len() as u64 > self.limit {
            return Err(self.too_large());
        }
        String::from_utf8(bytes).map_err(|e| self.io(format!("not UTF-8 text ({e})")))
    }

    /// The next line without its `\n`, or `None` at the end; a line of more than `max` bytes
    /// is refused after reading `max + 1` of them.
    ///
    /// # Errors
    ///
    /// [`FileError::TooLarge`] when the file passes its limit, [`FileError::Io`] when it
    /// cannot be read, a line is too long or is not UTF-8.
    pub fn line(&mut self, max: usize) -> Result<Option<String>, FileError> {
        let mut bytes = Vec::new();
        (&mut self.reader)
            .take(max as u64 + 2)
            .read_until(b'\n', &mut bytes)
            .map_err(|e| self.io(e.to_string()))?;
        // limit + 1 bytes have been taken from the file: it is larger than its limit
        if self.reader.get_ref().limit() == 0 {
            return Err(self.too_large());
        }
        if bytes.is_empty() {
            return Ok(None);
        }
        if bytes.last() == Some(&b'\n') {
            bytes.pop();
        }
        if bytes.len() > max {
            return Err(self.io(format!("a line is longer than the {max} bytes it may have")));
        }
        String::from_utf8(bytes)
            .map(Some)
            .map_err(|e| self.io(format!("not UTF-8 text ({e})")))
    }
}
