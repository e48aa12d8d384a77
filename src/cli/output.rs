//! Output files named by a flag (`--history`, `--svg`, `--svg-dir`'s
//! figures) and standard output: one fault, one exit code in every command.
//! A path that cannot be an output (a directory, a socket, a block device,
//! a folder that does not exist or takes no file) is bad input, refused
//! before any work (exit 2); a write that fails (a full disk, a FIFO nobody
//! reads) is a failure at run time (exit 1). Both name the flag and the path.

use std::path::Path;

use crate::atomic::{self, WriteError};
use crate::error::{Error, Result};

fn refused(flag: &str, path: &Path, why: &str) -> Error {
    Error::invalid(
        flag,
        path.display(),
        format!(
            "a file path that can be written: a regular file, a FIFO or a character device ({why})"
        ),
    )
}

/// Refuse, before any work, a path that cannot take the output.
pub fn check(flag: &str, path: &Path) -> Result<()> {
    atomic::plan(path).map(|_| ()).map_err(|e| match e {
        WriteError::Refused(why) => refused(flag, path, &why),
        WriteError::Failed(e) => failed(flag, path, &e),
    })
}

fn failed(flag: &str, path: &Path, e: &std::io::Error) -> Error {
    Error::Io {
        path: format!("{flag} {}", path.display()),
        message: format!("writing failed: {e}"),
    }
}

/// Write `text` to the output `path` named by `flag` (`atomic::write_output`).
pub fn write(flag: &str, path: &Path, text: &str) -> Result<()> {
    atomic::write_output(path, text).map_err(|e| match e {
        WriteError::Refused(why) => refused(flag, path, &why),
        WriteError::Failed(e) => failed(flag, path, &e),
    })
}

/// True when the caller closed standard output (`>&-`): Rust's runtime
/// then puts `/dev/null` on it, opened for reading and writing, which no
/// shell redirection does (`>/dev/null` opens it write-only). Linux only.
pub fn stdout_closed() -> bool {
    if !cfg!(target_os = "linux") {
        return false;
    }
    let is_null = std::fs::read_link("/proc/self/fd/1").is_ok_and(|p| p == Path::new("/dev/null"));
    if !is_null {
        return false;
    }
    let Ok(info) = std::fs::read_to_string("/proc/self/fdinfo/1") else {
        return false;
    };
    info.lines()
        .find_map(|l| l.strip_prefix("flags:"))
        .and_then(|f| u32::from_str_radix(f.trim(), 8).ok())
        .is_some_and(|flags| flags & 0o3 == 0o2)
}
