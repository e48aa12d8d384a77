//! Provenance (docs/CLI.md "Provenance"): every JSON document carries
//! `railvib_version` and `scenario_hash`, every CSV document a comment line
//! with both; the hash is one scenario's however it is written down and
//! changes with any number.

use serde_json::Value;

mod common;
use common::ok;

fn hash_of(args: &[&str]) -> String {
    let mut all = vec!["show", "--format", "json"];
    all.extend_from_slice(args);
    let v: Value = serde_json::from_str(&ok(&all)).unwrap();
    let h = v["scenario_hash"].as_str().expect("show prints the hash");
    assert!(
        h.len() == 64 && h.chars().all(|c| c.is_ascii_hexdigit()),
        "{h}"
    );
    h.to_string()
}

/// The package version leads the version string.
fn version_ok(v: &Value) {
    let version = v["railvib_version"].as_str().expect("railvib_version");
    assert!(version.starts_with(env!("CARGO_PKG_VERSION")), "{version}");
}

/// One scenario by name, by path, by an SI `--set` of the value it has and
/// by the Π group of that value: one hash. A mass changed in its 4th digit,
/// or its Π group rounded to 2 digits, or another boundary: other hashes.
#[test]
fn one_scenario_given_four_ways_has_one_hash_and_a_changed_mass_another() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("copy.toml");
    let toml = ok(&["show", "--format", "toml"]).replace("uic60-soft", "renamed");
    std::fs::write(&path, toml).unwrap();
    let shown: Value = serde_json::from_str(&ok(&["show", "--format", "json"])).unwrap();
    let mass = shown["oscillator"]["mass"].as_f64().unwrap();
    let pi3 = shown["pi"]["pi3"].as_f64().unwrap();
    let base = hash_of(&[]);
    assert_eq!(hash_of(&["--preset", "uic60-soft"]), base);
    assert_eq!(hash_of(&["--preset", path.to_str().unwrap()]), base);
    assert_eq!(
        hash_of(&["--set", &format!("oscillator.mass={mass}")]),
        base
    );
    assert_eq!(hash_of(&["--set", &format!("pi3={pi3}")]), base);
    let changed = hash_of(&["--set", &format!("oscillator.mass={}", mass * 1.001)]);
    assert_ne!(changed, base);
    assert_ne!(
        hash_of(&["--set", "pi3=0.38"]),
        base,
        "Π3 rounded is another mass"
    );
    assert_ne!(hash_of(&["--set", "beam.boundary=clamped-clamped"]), base);
    assert_ne!(hash_of(&["--preset", "uic60-stiff"]), base);
}

/// run, modes, sweep, study and show: the two fields at the top level, the
/// hash the scenario's; CSV: the comment line with the same pair.
#[test]
fn every_json_and_csv_output_names_the_build_and_the_scenario() {
    let base = hash_of(&[]);
    let sweep = [
        "sweep", "--param", "pi3", "--from", "0.1", "--to", "0.3", "--points", "2", "--quiet",
    ];
    let commands: [&[&str]; 4] = [&["run"], &["modes"], &sweep, &["show", "--format", "json"]];
    for args in commands {
        let v: Value = serde_json::from_str(&ok(args)).unwrap();
        version_ok(&v);
        assert_eq!(v["scenario_hash"], base.as_str(), "{args:?}");
    }
    let study: Value = serde_json::from_str(&ok(&["study", "fig7", "--quiet"])).unwrap();
    version_ok(&study);
    assert!(
        study["scenario_hash"]
            .as_str()
            .is_some_and(|h| h.len() == 64)
    );
    for args in [
        vec!["run", "--format", "csv"],
        vec!["modes", "--format", "csv"],
        [&sweep[..], &["--format", "csv"]].concat(),
    ] {
        let text = ok(&args);
        let first = text.lines().next().unwrap();
        assert!(
            first.starts_with(&format!("# railvib_version={}", env!("CARGO_PKG_VERSION"))),
            "{args:?}: {first}"
        );
        assert!(first.contains(&format!(" scenario_hash={base}")), "{first}");
    }
}
