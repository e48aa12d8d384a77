//! Files that are not regular files, on both sides (docs/CLI.md, "Files"):
//! an output that is a FIFO or a character device is written in place (a
//! full device is exit 1 with the system's message), a symbolic link is
//! followed and kept, a directory or a socket is refused with exit 2;
//! standard output is checked to the last byte; every input is read only
//! when it is a regular file, up to its size limit, and never blocks.
//!
//! Device nodes are made in a temporary directory (`mknod`, when the tests
//! run as root; skipped otherwise), never the machine's /dev.

use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::Command as Std;
use std::time::{Duration, Instant};

use assert_cmd::Command;
use assert_cmd::cargo::cargo_bin;

mod common;
use common::{ok, railvib};

/// What a finished command gave, and how long it took.
struct Out {
    code: Option<i32>,
    stdout: String,
    stderr: String,
    elapsed: Duration,
}

/// `railvib ARGS` with an empty config directory, killed after `kill_after`;
/// stdout to `stdout` when given.
fn run_with(args: &[&str], kill_after: Duration, stdout: Option<fs::File>) -> Out {
    let config = tempfile::tempdir().unwrap();
    let mut cmd = Command::cargo_bin("railvib").unwrap();
    cmd.env("RAILVIB_CONFIG_DIR", config.path())
        .args(args)
        .timeout(kill_after);
    let started = Instant::now();
    let out = match stdout {
        // std's `output` keeps a stdout that was set (assert_cmd's would not).
        Some(f) => Std::new(cargo_bin("railvib"))
            .env("RAILVIB_CONFIG_DIR", config.path())
            .args(args)
            .stdout(f)
            .output()
            .unwrap(),
        None => cmd.output().unwrap(),
    };
    Out {
        code: out.status.code(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        elapsed: started.elapsed(),
    }
}

fn run(args: &[&str]) -> Out {
    run_with(args, Duration::from_secs(30), None)
}

fn mkfifo(path: &Path) {
    let status = Std::new("mkfifo").arg(path).status().expect("mkfifo runs");
    assert!(status.success(), "mkfifo {path:?}");
}

/// A character device node `c MAJOR MINOR` at `path`, when this process may
/// make one (root); false otherwise.
fn mknod(path: &Path, major: u32, minor: u32) -> bool {
    Std::new("mknod")
        .arg(path)
        .args(["c", &major.to_string(), &minor.to_string()])
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

#[cfg(unix)]
fn is_fifo(path: &Path) -> bool {
    use std::os::unix::fs::FileTypeExt;
    fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_fifo())
}

#[cfg(unix)]
fn is_char_device(path: &Path) -> bool {
    use std::os::unix::fs::FileTypeExt;
    fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_char_device())
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A refusal: exit 2, nothing on stdout, the message holding every needle.
fn assert_refused(out: &Out, what: &str, needles: &[&str]) {
    assert_eq!(out.code, Some(2), "{what}: {}", out.stderr);
    assert!(out.stdout.is_empty(), "{what}: stdout {:?}", out.stdout);
    for n in needles {
        assert!(out.stderr.contains(n), "{what}: no {n:?} in {}", out.stderr);
    }
}

/// A failure at run time: exit 1, nothing on stdout, the message holding every needle.
fn assert_failed(out: &Out, what: &str, needles: &[&str]) {
    assert_eq!(out.code, Some(1), "{what}: {}", out.stderr);
    assert!(out.stdout.is_empty(), "{what}: stdout {:?}", out.stdout);
    assert!(!out.stderr.contains("panicked"), "{what}: {}", out.stderr);
    for n in needles {
        assert!(out.stderr.contains(n), "{what}: no {n:?} in {}", out.stderr);
    }
}

const MAP: [&str; 15] = [
    "sweep", "--param", "pi9", "--from", "1e-3", "--to", "1e-1", "--points", "2", "--param2",
    "pi7", "--from2", "0.1", "--to2", "0.2",
];

/// The two JSON parts of a small map, in `dir`.
fn map_parts(dir: &Path) -> Vec<PathBuf> {
    (1..=2)
        .map(|k| {
            let f = dir.join(format!("part{k}.json"));
            let shard = format!("{k}/2");
            let text = ok(&[&MAP[..], &["--points2", "2", "--quiet", "--shard", &shard]].concat());
            fs::write(&f, text).unwrap();
            f
        })
        .collect()
}

/// Every command that writes an SVG, writing it to `svg`.
fn svg_commands(dir: &Path, svg: &str) -> Vec<Vec<String>> {
    let parts = map_parts(dir);
    let own = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    vec![
        own(&["receptance", "--points", "5", "--svg", svg]),
        own(&["study", "fig4", "--quiet", "--svg", svg]),
        own(&[&MAP[..], &["--points2", "2", "--quiet", "--svg", svg]].concat()),
        own(&["merge", s(&parts[0]), s(&parts[1]), "--svg", svg]),
        own(&["run", "--history", svg]),
    ]
}

#[cfg(unix)]
#[test]
fn a_fifo_output_is_written_in_place_for_its_reader() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("history.fifo");
    mkfifo(&fifo);
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || {
            let mut text = String::new();
            fs::File::open(&fifo)
                .unwrap()
                .read_to_string(&mut text)
                .unwrap();
            text
        })
    };
    let out = run(&["run", "--history", s(&fifo)]);
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    let text = reader.join().unwrap();
    assert!(text.lines().nth(1).unwrap().starts_with("t_s,"), "{text}");
    assert!(is_fifo(&fifo), "the FIFO is still a FIFO");
}

#[cfg(unix)]
#[test]
fn a_fifo_output_nobody_reads_fails_instead_of_hanging() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("nobody.fifo");
    mkfifo(&fifo);
    let out = run_with(
        &["run", "--history", s(&fifo)],
        Duration::from_secs(30),
        None,
    );
    assert_failed(&out, "FIFO without a reader", &["--history", "FIFO"]);
    assert!(out.elapsed < Duration::from_secs(15));
    assert!(is_fifo(&fifo));
}

#[cfg(unix)]
#[test]
fn character_devices_are_written_in_place_and_a_full_one_is_exit_1() {
    let dir = tempfile::tempdir().unwrap();
    let (null, full) = (dir.path().join("null"), dir.path().join("full"));
    if !(mknod(&null, 1, 3) && mknod(&full, 1, 7)) {
        eprintln!("skipped: mknod needs root");
        return;
    }
    let out = run(&["run", "--history", s(&null)]);
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    assert!(is_char_device(&null), "the node is still a device");
    for args in svg_commands(dir.path(), s(&full)) {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = run(&args);
        assert_failed(&out, &format!("{args:?}"), &[s(&full), "No space left"]);
        assert!(is_char_device(&full), "{args:?} replaced the device node");
    }
    // Standard output on a full device: exit 1 and a message.
    let device = fs::OpenOptions::new().write(true).open(&full).unwrap();
    let out = run_with(&["show"], Duration::from_secs(30), Some(device));
    assert_eq!(out.code, Some(1), "{}", out.stderr);
    assert!(
        out.stderr.contains("stdout") && out.stderr.contains("No space left"),
        "{}",
        out.stderr
    );
}

#[cfg(unix)]
#[test]
fn a_closed_stdout_is_exit_1_with_a_message() {
    let out = Std::new("sh")
        .args(["-c", "exec \"$0\" show >&-"])
        .arg(cargo_bin("railvib"))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("stdout") && stderr.contains("closed"),
        "{stderr}"
    );
}

#[cfg(unix)]
#[test]
fn a_symbolic_link_is_followed_and_kept() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("target.csv");
    fs::write(&target, "old").unwrap();
    let link = dir.path().join("link.csv");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let out = run(&["run", "--history", s(&link)]);
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    assert!(fs::symlink_metadata(&link).unwrap().is_symlink());
    assert!(fs::read_to_string(&target).unwrap().contains("t_s,"));
}

#[cfg(unix)]
#[test]
fn a_socket_or_a_directory_as_output_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let sock = dir.path().join("out.sock");
    let _listener = std::os::unix::net::UnixListener::bind(&sock).unwrap();
    let out = run(&["run", "--history", s(&sock)]);
    assert_refused(&out, "socket", &["--history", s(&sock), "a socket"]);
    let out = run(&["receptance", "--svg", s(dir.path())]);
    assert_refused(&out, "directory", &["--svg", "a directory"]);
}

/// One fault, one exit code: an SVG or history path in a folder that does
/// not exist is exit 2 in every command, refused before any work.
#[test]
fn an_unwritable_output_is_exit_2_in_every_command() {
    let dir = tempfile::tempdir().unwrap();
    let nowhere = dir.path().join("no/such/dir/out.svg");
    for args in svg_commands(dir.path(), s(&nowhere)) {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = run(&args);
        assert_refused(&out, &format!("{args:?}"), &[s(&nowhere)]);
        assert!(
            out.elapsed < Duration::from_secs(2),
            "{args:?}: refused late"
        );
    }
}

// --- inputs ---------------------------------------------------------------

const FIT_DATA: &str =
    "frequency_hz,storage_modulus,loss_factor\n1,2e7,0.1\n10,3e7,0.2\n100,5e7,0.3\n";

/// A fit file that is missing, a directory or not UTF-8 is bad input (exit
/// 2, naming the file), as for `--preset` and profiles.
#[test]
fn a_fit_file_that_cannot_be_read_is_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let binary = dir.path().join("binary.csv");
    fs::write(&binary, [0xff, 0xfe, 0x00, 0x80]).unwrap();
    let missing = dir.path().join("missing.csv");
    for (file, why) in [
        (binary.as_path(), "UTF-8"),
        (missing.as_path(), "no such file"),
        (dir.path(), "a directory"),
    ] {
        let out = run(&["foundation", "fit", s(file), "--branches", "1"]);
        assert_refused(&out, why, &[s(file), why]);
    }
}

/// A FIFO given as a fit file, a preset or a profile is refused at once
/// (it is not a regular file), never waited on.
#[cfg(unix)]
#[test]
fn a_fifo_as_an_input_is_refused_without_blocking() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("data.fifo");
    mkfifo(&fifo);
    let profile_kind = "track.irregularity.kind=profile";
    let profile_file = format!("track.irregularity.file={}", s(&fifo));
    let cases: [Vec<&str>; 3] = [
        vec!["foundation", "fit", s(&fifo), "--branches", "1"],
        vec!["show", "--preset", s(&fifo)],
        vec!["run", "--set", profile_kind, "--set", &profile_file],
    ];
    for args in cases {
        let out = run_with(&args, Duration::from_secs(20), None);
        assert_refused(&out, &format!("{args:?}"), &[s(&fifo)]);
        assert!(out.elapsed < Duration::from_secs(5), "{args:?}");
    }
}

/// A FIFO among the user presets is listed as unusable; listing and "did
/// you mean" never wait on it.
#[cfg(unix)]
#[test]
fn a_fifo_among_the_user_presets_never_hangs() {
    let config = tempfile::tempdir().unwrap();
    fs::create_dir_all(config.path().join("presets")).unwrap();
    mkfifo(&config.path().join("presets/stuck.toml"));
    let timed = |args: &[&str]| {
        let started = Instant::now();
        let out = Command::cargo_bin("railvib")
            .unwrap()
            .env("RAILVIB_CONFIG_DIR", config.path())
            .args(args)
            .timeout(Duration::from_secs(20))
            .output()
            .unwrap();
        (out, started.elapsed())
    };
    let (out, took) = timed(&["presets"]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("stuck") && text.contains("not a regular file"),
        "{text}"
    );
    assert!(took < Duration::from_secs(5));
    let (out, took) = timed(&["show", "--preset", "stuk"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(took < Duration::from_secs(5));
}

/// Inputs beyond their size limit are refused by the limit, before they
/// are read whole: a sparse 65 MiB fit file and profile, a 2 MiB preset.
#[test]
fn an_input_beyond_its_size_limit_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let sparse = |name: &str, len: u64| {
        let p = dir.path().join(name);
        fs::File::create(&p).unwrap().set_len(len).unwrap();
        p
    };
    let data = sparse("big.csv", 65 << 20);
    let preset = sparse("big.toml", 2 << 20);
    let profile = format!("track.irregularity.file={}", s(&data));
    let cases: [Vec<&str>; 3] = [
        vec!["foundation", "fit", s(&data), "--branches", "1"],
        vec!["show", "--preset", s(&preset)],
        vec![
            "run",
            "--set",
            "track.irregularity.kind=profile",
            "--set",
            &profile,
        ],
    ];
    for args in cases {
        let out = run(&args);
        assert_refused(&out, &format!("{args:?}"), &["larger than the limit of"]);
        assert!(out.elapsed < Duration::from_secs(3), "{args:?}");
    }
}

/// A character device as an input (here a zero device made in a temporary
/// directory) is refused: it is not a regular file.
#[cfg(unix)]
#[test]
fn a_device_as_an_input_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let zero = dir.path().join("zero");
    if !mknod(&zero, 1, 5) {
        eprintln!("skipped: mknod needs root");
        return;
    }
    let out = run(&["foundation", "fit", s(&zero), "--branches", "1"]);
    assert_refused(&out, "zero device", &["not a regular file"]);
}

/// A 10 MB line is quoted by its first 200 characters, not echoed whole.
#[test]
fn a_long_bad_line_is_quoted_short() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("one-line.csv");
    fs::write(&file, "x".repeat(10_000_000)).unwrap();
    let out = run(&["foundation", "fit", s(&file), "--branches", "1"]);
    assert_refused(&out, "one long line", &["line 1"]);
    assert!(out.stderr.len() < 1000, "{} bytes", out.stderr.len());
}

/// 100 000 rows with 32 branches and --refine: refused by the row cap (or
/// done) within a few seconds.
#[test]
fn a_huge_fit_is_bounded() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("rows.csv");
    let mut text = String::from("frequency_hz,storage_modulus,loss_factor\n");
    for i in 0..100_000 {
        let f = 0.1 * 1.0001f64.powi(i);
        text.push_str(&format!(
            "{f:e},{:e},0.1\n",
            1e7 * (1.0 + f.ln().abs() * 0.01)
        ));
    }
    fs::write(&file, text).unwrap();
    let out = run(&[
        "foundation",
        "fit",
        s(&file),
        "--branches",
        "32",
        "--refine",
    ]);
    assert!(out.elapsed < Duration::from_secs(5), "{:?}", out.elapsed);
    assert!(matches!(out.code, Some(0) | Some(2)), "{}", out.stderr);
    if out.code == Some(2) {
        assert!(out.stderr.contains("rows"), "{}", out.stderr);
    }
}

/// The fit data of the shared tests is read as ever.
#[test]
fn ordinary_inputs_still_read() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("fit.csv");
    fs::write(&file, FIT_DATA).unwrap();
    let out = railvib(&["foundation", "fit", s(&file), "--branches", "1"]);
    assert_eq!(out.code, Some(0), "{}", out.stderr);
}
