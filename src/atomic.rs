//! Writing an output file. A regular file (or a path that does not exist
//! yet) is written so that it is either wholly the old or wholly the new
//! text: a temporary file beside it, written to the last byte and synced,
//! then a rename; a crash or a full disk never leaves half a file. A
//! symbolic link is followed: its target is replaced, the link kept. A FIFO
//! or a character device (`/dev/null`, a terminal) is written in place,
//! never renamed over; a directory, a block device or a socket is refused.

use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// How long a write into a FIFO waits for a process to read it.
pub const FIFO_READER_WAIT: Duration = Duration::from_secs(5);

/// Why an output could not be written.
#[derive(Debug)]
pub enum WriteError {
    /// The path is of a kind railvib does not write (a directory, a block
    /// device, a socket), or its folder does not take a new file: the
    /// user's choice of path (bad input).
    Refused(String),
    /// Writing failed (a full disk, a device that refuses data, no reader
    /// on a FIFO, an I/O error): a failure at run time.
    Failed(io::Error),
}

impl std::fmt::Display for WriteError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            WriteError::Refused(why) => f.write_str(why),
            WriteError::Failed(e) => write!(f, "{e}"),
        }
    }
}

/// What the path is once its links are followed, and so how it is written.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Target {
    /// A regular file or none yet at this path: replaced atomically.
    Replace(PathBuf),
    /// A FIFO at this path: opened for writing, in place.
    Fifo(PathBuf),
    /// A character device at this path: opened for writing, in place.
    CharDevice(PathBuf),
}

/// The path a chain of symbolic links ends at (at most 40 links).
fn follow_links(path: &Path) -> io::Result<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..40 {
        match fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let next = fs::read_link(&p)?;
                p = match p.parent() {
                    Some(dir) if next.is_relative() => dir.join(next),
                    _ => next,
                };
            }
            _ => return Ok(p),
        }
    }
    Err(io::Error::other("more than 40 symbolic links"))
}

/// The kind of an existing file, as a message says it.
pub fn kind_name(t: &fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO";
        }
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_dir() {
        "a directory"
    } else if t.is_file() {
        "a regular file"
    } else if t.is_symlink() {
        "a symbolic link"
    } else {
        "not a regular file"
    }
}

/// Decide how `path` is written, without writing it: a regular file or a
/// new one (its folder must take a new file), a FIFO or a character device;
/// anything else is refused.
pub fn plan(path: &Path) -> Result<Target, WriteError> {
    let target = follow_links(path).map_err(|e| WriteError::Refused(e.to_string()))?;
    match fs::metadata(&target) {
        Ok(m) => {
            let t = m.file_type();
            #[cfg(unix)]
            {
                use std::os::unix::fs::FileTypeExt;
                if t.is_fifo() {
                    return Ok(Target::Fifo(target));
                }
                if t.is_char_device() {
                    return Ok(Target::CharDevice(target));
                }
            }
            if !t.is_file() {
                return Err(WriteError::Refused(format!(
                    "it is {} (outputs are regular files, FIFOs or character devices)",
                    kind_name(&t)
                )));
            }
        }
        Err(e) if e.kind() == io::ErrorKind::NotFound => {}
        Err(e) => return Err(WriteError::Refused(e.to_string())),
    }
    // The temporary file goes beside the target: that folder must take it.
    let tmp = temporary(&target);
    fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&tmp)
        .map_err(|e| WriteError::Refused(e.to_string()))?;
    let _ = fs::remove_file(&tmp);
    Ok(Target::Replace(target))
}

fn temporary(target: &Path) -> PathBuf {
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "file".into());
    target.with_file_name(format!(".{name}.tmp{}", std::process::id()))
}

/// Write all of `bytes`, waiting while a non-blocking pipe is full.
fn write_fully(f: &mut fs::File, mut bytes: &[u8]) -> io::Result<()> {
    while !bytes.is_empty() {
        match f.write(bytes) {
            Ok(0) => return Err(io::ErrorKind::WriteZero.into()),
            Ok(n) => bytes = &bytes[n..],
            Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
            Err(e) if e.kind() == io::ErrorKind::WouldBlock => {
                std::thread::sleep(Duration::from_millis(1));
            }
            Err(e) => return Err(e),
        }
    }
    f.flush()
}

/// Open a FIFO for writing without blocking: a process must be reading it
/// (waited for up to [`FIFO_READER_WAIT`]).
fn open_fifo(path: &Path) -> io::Result<fs::File> {
    let started = Instant::now();
    loop {
        let mut options = fs::OpenOptions::new();
        options.write(true);
        #[cfg(unix)]
        {
            use std::os::unix::fs::OpenOptionsExt;
            options.custom_flags(libc::O_NONBLOCK);
        }
        match options.open(path) {
            Ok(f) => return Ok(f),
            #[cfg(unix)]
            Err(e) if e.raw_os_error() == Some(libc::ENXIO) => {
                if started.elapsed() > FIFO_READER_WAIT {
                    return Err(io::Error::other(format!(
                        "a FIFO that no process read within {} s",
                        FIFO_READER_WAIT.as_secs()
                    )));
                }
                std::thread::sleep(Duration::from_millis(10));
            }
            Err(e) => return Err(e),
        }
    }
}

/// Write `text` to `path` as [`plan`] says: atomically for a regular file,
/// in place for a FIFO or a character device; every byte checked, a
/// regular file synced before it replaces the old one.
pub fn write_output(path: &Path, text: &str) -> Result<(), WriteError> {
    match plan(path)? {
        Target::Replace(target) => replace(&target, text).map_err(WriteError::Failed),
        Target::Fifo(target) => open_fifo(&target)
            .and_then(|mut f| write_fully(&mut f, text.as_bytes()))
            .map_err(WriteError::Failed),
        Target::CharDevice(target) => fs::OpenOptions::new()
            .write(true)
            .open(&target)
            .and_then(|mut f| write_fully(&mut f, text.as_bytes()))
            .map_err(WriteError::Failed),
    }
}

/// Temporary file, written, synced, renamed over `target` (keeping an
/// existing file's permissions). On failure the temporary file is removed.
fn replace(target: &Path, text: &str) -> io::Result<()> {
    let tmp = temporary(target);
    let result = (|| {
        let mut f = fs::File::create(&tmp)?;
        write_fully(&mut f, text.as_bytes())?;
        f.sync_all()?;
        if let Ok(m) = fs::metadata(target) {
            fs::set_permissions(&tmp, m.permissions())?;
        }
        fs::rename(&tmp, target)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}

/// Write `text` to `path` atomically (see [`write_output`]), as an I/O result.
pub fn write_atomically(path: &Path, text: &str) -> io::Result<()> {
    write_output(path, text).map_err(|e| match e {
        WriteError::Refused(why) => io::Error::other(why),
        WriteError::Failed(e) => e,
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn replaces_the_whole_file_and_leaves_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.txt");
        std::fs::write(&path, "old text that is longer").unwrap();
        super::write_atomically(&path, "new").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
        let missing = dir.path().join("no/such/dir/b.txt");
        assert!(super::write_atomically(&missing, "x").is_err());
    }

    #[cfg(unix)]
    #[test]
    fn a_symbolic_link_is_followed_and_kept() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("target.txt");
        std::fs::write(&target, "old").unwrap();
        let link = dir.path().join("link.txt");
        std::os::unix::fs::symlink("target.txt", &link).unwrap();
        super::write_atomically(&link, "new").unwrap();
        assert!(std::fs::symlink_metadata(&link).unwrap().is_symlink());
        assert_eq!(std::fs::read_to_string(&target).unwrap(), "new");
        let refused = super::plan(dir.path()).unwrap_err().to_string();
        assert!(refused.contains("a directory"), "{refused}");
    }
}
