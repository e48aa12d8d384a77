//! Reading an input file with limits: only a regular file is read (the
//! handle is opened without blocking, so a FIFO never hangs the reader,
//! and its kind is checked on the open handle), at most a stated number of
//! bytes, as UTF-8 text. Every file railvib reads goes through
//! [`read_text`].

use std::fs;
use std::io::{self, Read};
use std::path::Path;

/// Largest preset TOML file read, bytes (1 MiB).
pub const MAX_TOML_BYTES: u64 = 1 << 20;
/// Largest data file read (fit data, a profile, one part of a sweep), bytes (64 MiB).
pub const MAX_DATA_BYTES: u64 = 64 << 20;

/// Why an input file could not be read.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ReadError {
    /// There is no file at the path.
    Missing,
    /// The path is not a regular file (a directory, a FIFO, a device, a socket).
    NotRegular(&'static str),
    /// The file holds more bytes than the limit.
    TooLarge(u64),
    /// The file is not UTF-8 text (the byte offset of the first bad byte).
    NotUtf8(usize),
    /// Another I/O failure (permission denied, …), the system's message.
    Io(String),
}

impl std::fmt::Display for ReadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ReadError::Missing => f.write_str("no such file"),
            ReadError::NotRegular(kind) => write!(f, "not a regular file (it is {kind})"),
            ReadError::TooLarge(limit) => write!(f, "larger than the limit of {}", bytes(*limit)),
            ReadError::NotUtf8(at) => write!(f, "not UTF-8 text (at byte {at})"),
            ReadError::Io(message) => f.write_str(message),
        }
    }
}

/// A byte count as a message says it ("64 MiB").
pub fn bytes(n: u64) -> String {
    if n >= 1 << 20 && n.is_multiple_of(1 << 20) {
        format!("{} MiB", n >> 20)
    } else if n >= 1 << 10 && n.is_multiple_of(1 << 10) {
        format!("{} KiB", n >> 10)
    } else {
        format!("{n} bytes")
    }
}

/// The text of the regular file at `path`, at most `limit` bytes.
pub fn read_text(path: &Path, limit: u64) -> Result<String, ReadError> {
    let mut options = fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        // A FIFO opens at once instead of waiting for a writer; a regular
        // file reads as ever.
        options.custom_flags(libc::O_NONBLOCK);
    }
    let file = options.open(path).map_err(|e| match e.kind() {
        io::ErrorKind::NotFound => ReadError::Missing,
        _ => ReadError::Io(e.to_string()),
    })?;
    let meta = file.metadata().map_err(|e| ReadError::Io(e.to_string()))?;
    if !meta.is_file() {
        return Err(ReadError::NotRegular(crate::atomic::kind_name(
            &meta.file_type(),
        )));
    }
    if meta.len() > limit {
        return Err(ReadError::TooLarge(limit));
    }
    let mut buf = Vec::with_capacity(meta.len() as usize);
    file.take(limit + 1)
        .read_to_end(&mut buf)
        .map_err(|e| ReadError::Io(e.to_string()))?;
    if buf.len() as u64 > limit {
        return Err(ReadError::TooLarge(limit));
    }
    String::from_utf8(buf).map_err(|e| ReadError::NotUtf8(e.utf8_error().valid_up_to()))
}

/// At most the first 200 characters of `text` (a line quoted in a message),
/// with "…" when cut.
pub fn clip(text: &str) -> String {
    const MAX: usize = 200;
    match text.char_indices().nth(MAX) {
        Some((cut, _)) => format!("{}…", &text[..cut]),
        None => text.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_kinds_and_encodings_are_refused_by_name() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.txt");
        std::fs::write(&p, "12345").unwrap();
        assert_eq!(read_text(&p, 5).unwrap(), "12345");
        assert_eq!(read_text(&p, 4), Err(ReadError::TooLarge(4)));
        assert_eq!(
            read_text(dir.path(), 10),
            Err(ReadError::NotRegular("a directory"))
        );
        assert_eq!(
            read_text(&dir.path().join("no"), 10),
            Err(ReadError::Missing)
        );
        std::fs::write(&p, [b'a', 0xff]).unwrap();
        assert_eq!(read_text(&p, 10), Err(ReadError::NotUtf8(1)));
        assert_eq!(clip(&"é".repeat(300)).chars().count(), 201);
        assert_eq!(bytes(MAX_DATA_BYTES), "64 MiB");
    }
}
