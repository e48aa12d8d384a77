//! `--set KEY=VALUE`: change one field of a scenario by its preset path
//! (`oscillator.mass=500`, `beam.boundary=clamped-clamped`,
//! `foundation.maxwell[0].relaxation_time=0.01`) or one Π group (`pi3=0.2`).

use super::pi::{PI_KEYS, pi_index, set_pi};
use super::scenario::{Boundary, Scenario, VehicleKind};
use super::suggest::did_you_mean;
use crate::error::{Error, Result};

/// Every key `--set` accepts (indexed keys shown with `[0]`).
pub fn settable_keys() -> Vec<String> {
    let mut keys: Vec<String> = [
        "name",
        "description",
        "beam.density",
        "beam.youngs_modulus",
        "beam.area",
        "beam.second_moment",
        "beam.length",
        "beam.damping_ratio",
        "beam.boundary",
        "foundation.equilibrium_modulus",
        "foundation.maxwell[0].stiffness",
        "foundation.maxwell[0].relaxation_time",
        "oscillator.kind",
        "oscillator.mass",
        "oscillator.frequency",
        "oscillator.damping_ratio",
        "trailing[0].offset",
        "trailing[0].kind",
        "trailing[0].mass",
        "trailing[0].frequency",
        "trailing[0].damping_ratio",
        "transit.speed",
        "analysis.modes",
        "analysis.gravity",
        "analysis.tail",
        "analysis.max_step",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    keys.extend(PI_KEYS.iter().map(|(k, _)| k.to_string()));
    keys
}

/// Split `KEY=VALUE`, refusing a malformed assignment by name.
pub fn split_assignment(text: &str) -> Result<(&str, &str)> {
    let (key, value) = text.split_once('=').ok_or_else(|| {
        Error::invalid(
            "--set",
            format!("{text:?}"),
            "KEY=VALUE, e.g. oscillator.mass=500 or pi3=0.2 (no '=' found)",
        )
    })?;
    let key = key.trim();
    if key.is_empty() {
        return Err(Error::invalid(
            "--set",
            format!("{text:?}"),
            "KEY=VALUE with a key before the '='",
        ));
    }
    Ok((key, value.trim()))
}

/// Parse a number for `key`: finite, no NaN or infinity.
pub fn parse_number(key: &str, value: &str) -> Result<f64> {
    let v: f64 = value.parse().map_err(|_| {
        let unit = super::preset::unit_of(key)
            .map(|u| format!(" in SI units ({u}), without a unit suffix"))
            .unwrap_or_default();
        Error::invalid(
            key,
            format!("{value:?}"),
            format!("a number{unit}, e.g. 500 or 1.2e-3"),
        )
    })?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::invalid(
            key,
            value,
            "a finite number (NaN and infinity are refused)",
        ))
    }
}

fn parse_count(key: &str, value: &str) -> Result<usize> {
    value
        .parse()
        .map_err(|_| Error::invalid(key, format!("{value:?}"), "a whole number, e.g. 12"))
}

fn parse_kind(key: &str, value: &str) -> Result<VehicleKind> {
    match value {
        "oscillator" => Ok(VehicleKind::Oscillator),
        "force" => Ok(VehicleKind::Force),
        _ => Err(Error::invalid(
            key,
            format!("{value:?}"),
            "one of oscillator, force",
        )),
    }
}

/// `maxwell[2].stiffness` → ("maxwell", 2, "stiffness").
fn indexed(path: &str) -> Option<(&str, usize, &str)> {
    let (head, rest) = path.split_once('[')?;
    let (index, field) = rest.split_once("].")?;
    Some((head, index.parse().ok()?, field))
}

fn index_error(key: &str, index: usize, len: usize, what: &str) -> Error {
    Error::invalid(
        key,
        index,
        if len == 0 {
            format!("an existing {what} (this scenario has none)")
        } else {
            format!("an index from 0 to {} ({len} {what})", len - 1)
        },
    )
}

fn unknown_key(key: &str) -> Error {
    let keys = settable_keys();
    let refs: Vec<&str> = keys.iter().map(String::as_str).collect();
    let hint = did_you_mean(key, &refs)
        .map(|s| format!(" (did you mean {s}?)"))
        .unwrap_or_default();
    Error::invalid(
        "--set",
        key,
        format!(
            "a known key{hint}: a preset path such as oscillator.mass or a group pi1 … pi9 (`railvib show --format toml` lists the paths)"
        ),
    )
}

/// Apply one `KEY=VALUE` to the scenario. The caller validates the result.
pub fn apply_set(scenario: &mut Scenario, assignment: &str) -> Result<()> {
    let (key, value) = split_assignment(assignment)?;
    apply_key(scenario, key, value)
}

/// Apply `value` to `key` (see [`apply_set`]).
pub fn apply_key(scenario: &mut Scenario, key: &str, value: &str) -> Result<()> {
    if let Some(k) = pi_index(key) {
        return set_pi(scenario, k, parse_number(key, value)?);
    }
    let num = || parse_number(key, value);
    match key {
        "name" => scenario.name = value.to_string(),
        "description" => scenario.description = value.to_string(),
        "beam.density" => scenario.beam.density = num()?,
        "beam.youngs_modulus" => scenario.beam.youngs_modulus = num()?,
        "beam.area" => scenario.beam.area = num()?,
        "beam.second_moment" => scenario.beam.second_moment = num()?,
        "beam.length" => scenario.beam.length = num()?,
        "beam.damping_ratio" => scenario.beam.damping_ratio = num()?,
        "beam.boundary" => {
            scenario.beam.boundary = Boundary::parse(value)
                .ok_or_else(|| Error::invalid(key, format!("{value:?}"), Boundary::allowed()))?
        }
        "foundation.equilibrium_modulus" => scenario.foundation.equilibrium_modulus = num()?,
        "oscillator.kind" => scenario.oscillator.kind = parse_kind(key, value)?,
        "oscillator.mass" => scenario.oscillator.mass = num()?,
        "oscillator.frequency" => scenario.oscillator.frequency = num()?,
        "oscillator.damping_ratio" => scenario.oscillator.damping_ratio = num()?,
        "transit.speed" => scenario.transit.speed = num()?,
        "analysis.modes" => scenario.analysis.modes = parse_count(key, value)?,
        "analysis.gravity" => scenario.analysis.gravity = num()?,
        "analysis.tail" => scenario.analysis.tail = num()?,
        "analysis.max_step" => {
            scenario.analysis.max_step = match value {
                "" | "none" => None,
                _ => Some(num()?),
            }
        }
        _ => return apply_indexed(scenario, key, value),
    }
    Ok(())
}

fn apply_indexed(scenario: &mut Scenario, key: &str, value: &str) -> Result<()> {
    let Some((head, index, field)) = indexed(key) else {
        return Err(unknown_key(key));
    };
    let num = || parse_number(key, value);
    match head {
        "foundation.maxwell" => {
            let len = scenario.foundation.maxwell.len();
            let branch = scenario
                .foundation
                .maxwell
                .get_mut(index)
                .ok_or_else(|| index_error(key, index, len, "Maxwell branches"))?;
            match field {
                "stiffness" => branch.stiffness = num()?,
                "relaxation_time" => branch.relaxation_time = num()?,
                _ => return Err(unknown_key(key)),
            }
        }
        "trailing" => {
            let len = scenario.trailing.len();
            let t = scenario
                .trailing
                .get_mut(index)
                .ok_or_else(|| index_error(key, index, len, "trailing vehicles"))?;
            match field {
                "offset" => t.offset = num()?,
                "kind" => t.kind = parse_kind(key, value)?,
                "mass" => t.mass = num()?,
                "frequency" => t.frequency = num()?,
                "damping_ratio" => t.damping_ratio = num()?,
                _ => return Err(unknown_key(key)),
            }
        }
        _ => return Err(unknown_key(key)),
    }
    Ok(())
}

/// Apply every assignment in order, then validate the result.
pub fn apply_all<S: AsRef<str>>(scenario: &mut Scenario, assignments: &[S]) -> Result<()> {
    for a in assignments {
        apply_set(scenario, a.as_ref())?;
    }
    scenario.validate()
}

/// Read the current value of a settable key as a number (for sweeps and forms).
pub fn get_number(scenario: &Scenario, key: &str) -> Result<f64> {
    if let Some(k) = pi_index(key) {
        return Ok(super::pi::PiGroups::of(scenario).get(k));
    }
    let v = match key {
        "beam.density" => scenario.beam.density,
        "beam.youngs_modulus" => scenario.beam.youngs_modulus,
        "beam.area" => scenario.beam.area,
        "beam.second_moment" => scenario.beam.second_moment,
        "beam.length" => scenario.beam.length,
        "beam.damping_ratio" => scenario.beam.damping_ratio,
        "foundation.equilibrium_modulus" => scenario.foundation.equilibrium_modulus,
        "oscillator.mass" => scenario.oscillator.mass,
        "oscillator.frequency" => scenario.oscillator.frequency,
        "oscillator.damping_ratio" => scenario.oscillator.damping_ratio,
        "transit.speed" => scenario.transit.speed,
        "analysis.modes" => scenario.analysis.modes as f64,
        "analysis.gravity" => scenario.analysis.gravity,
        "analysis.tail" => scenario.analysis.tail,
        _ => {
            let Some((head, index, field)) = indexed(key) else {
                return Err(unknown_key(key));
            };
            match (head, field) {
                ("foundation.maxwell", "stiffness" | "relaxation_time") => {
                    let len = scenario.foundation.maxwell.len();
                    let b = scenario
                        .foundation
                        .maxwell
                        .get(index)
                        .ok_or_else(|| index_error(key, index, len, "Maxwell branches"))?;
                    if field == "stiffness" {
                        b.stiffness
                    } else {
                        b.relaxation_time
                    }
                }
                ("trailing", "offset" | "mass" | "frequency" | "damping_ratio") => {
                    let len = scenario.trailing.len();
                    let t = scenario
                        .trailing
                        .get(index)
                        .ok_or_else(|| index_error(key, index, len, "trailing vehicles"))?;
                    match field {
                        "offset" => t.offset,
                        "mass" => t.mass,
                        "frequency" => t.frequency,
                        _ => t.damping_ratio,
                    }
                }
                _ => {
                    return Err(Error::invalid(
                        key,
                        "(not a number)",
                        "a numeric key for a sweep",
                    ));
                }
            }
        }
    };
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::preset::{DEFAULT_PRESET, load_preset};

    #[test]
    fn pi3_round_trips_through_the_mass() {
        let mut s = load_preset(DEFAULT_PRESET).unwrap();
        apply_set(&mut s, "pi3=0.0761").unwrap();
        // Π3 = m_v / (ρA L0): 0.0761 · 60.3665 kg/m · 21.7819 m = 100.06 kg.
        assert!((s.oscillator.mass - 0.0761 * 60.3665 * 21.781_885_6).abs() < 1e-3);
        apply_set(&mut s, "oscillator.mass=499.660555").unwrap();
        assert!((crate::model::pi::PiGroups::of(&s).pi3 - 0.380).abs() < 1e-6);
    }

    #[test]
    fn malformed_assignments_are_named() {
        let mut s = load_preset(DEFAULT_PRESET).unwrap();
        let msg = |a: &str| apply_set(&mut s.clone(), a).unwrap_err().to_string();
        assert!(msg("oscillator.mass").contains("no '=' found"));
        assert!(msg("oscillator.mas=3").contains("did you mean oscillator.mass"));
        assert!(msg("oscillator.mass=abc").contains("a number"));
        assert!(msg("oscillator.mass=NaN").contains("NaN"));
        assert!(msg("oscillator.mass=inf").contains("infinity"));
        assert!(msg("beam.boundary=hinged").contains("simply-supported"));
        assert!(msg("foundation.maxwell[3].stiffness=1").contains("index from 0 to 0"));
        apply_set(&mut s, "beam.boundary=CC").unwrap();
        assert_eq!(s.beam.boundary, Boundary::ClampedClamped);
    }
}
