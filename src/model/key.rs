//! Keys: the text that names a field (its path in the preset schema, list
//! items with their index in brackets) or a Π group (`pi3`), parsed once at
//! the edge into a typed [`Key`]; reading, writing and sweeping then work on
//! the type.

use super::fields::{self, Access, FieldKey, Value};
use super::pi::{PiGroups, pi_group, pi_index, set_pi};
use super::scenario::Scenario;
use super::suggest::did_you_mean;
use crate::error::{Error, Result};

/// A settable quantity of a scenario.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Key {
    /// A field of the preset schema.
    Field(FieldKey),
    /// A Π group, 1 … 9.
    Pi(usize),
}

/// Every key spelled out (list fields with `[0]`), then the Π groups.
pub fn known_keys() -> Vec<String> {
    fields::ALL
        .iter()
        .map(|f| f.key(0))
        .chain((1..=9).map(|k| pi_group(k).key.to_string()))
        .collect()
}

/// `list[2].name` → ("list", 2, "name").
fn indexed(path: &str) -> Option<(&str, usize, &str)> {
    let (head, rest) = path.split_once('[')?;
    let (index, field) = rest.split_once("].")?;
    Some((head, index.parse().ok()?, field))
}

fn unknown(text: &str) -> Error {
    let keys = known_keys();
    let refs: Vec<&str> = keys.iter().map(String::as_str).collect();
    Error::UnknownKey {
        key: text.to_string(),
        suggestion: did_you_mean(text, &refs).map(str::to_string),
        example: fields::VEHICLE_MASS.key(0),
    }
}

impl Key {
    /// Parse a key's text; an unknown one is refused with the closest known key.
    pub fn parse(text: &str) -> Result<Key> {
        if let Some(k) = pi_index(text) {
            return Ok(Key::Pi(k));
        }
        if let Some(field) = fields::ALL
            .iter()
            .find(|f| f.list.is_none() && f.path == text)
        {
            return Ok(Key::Field(FieldKey::of(field)));
        }
        let Some((head, index, name)) = indexed(text) else {
            return Err(unknown(text));
        };
        fields::ALL
            .iter()
            .find(|f| f.list.is_some_and(|l| l.path == head) && f.section_and_name().1 == name)
            .map(|&field| Key::Field(FieldKey { field, index }))
            .ok_or_else(|| unknown(text))
    }

    /// The key's text.
    pub fn text(&self) -> String {
        match self {
            Key::Field(f) => f.key(),
            Key::Pi(k) => pi_group(*k).key.to_string(),
        }
    }

    /// True for keys that hold numbers (sweepable).
    pub fn is_numeric(&self) -> bool {
        match self {
            Key::Field(f) => f.field.is_numeric(),
            Key::Pi(_) => true,
        }
    }

    /// Refuse an item the scenario does not have, naming the range that exists.
    fn check_index(&self, s: &Scenario) -> Result<()> {
        let Key::Field(f) = self else { return Ok(()) };
        if f.field.present.is_some_and(|p| !p(s)) {
            return Err(Error::invalid(
                f.key(),
                "(absent)",
                fields::absent_reason(f.field),
            ));
        }
        let Some(list) = f.field.list else {
            return Ok(());
        };
        let len = (list.len)(s);
        if f.index < len {
            return Ok(());
        }
        Err(Error::invalid(
            f.key(),
            format!("(no item {} in {})", f.index, list.path),
            if len == 0 {
                format!("an existing item of {} (this scenario has none)", list.what)
            } else {
                format!(
                    "an index from 0 to {} in the brackets: the scenario's {} number {len}",
                    len - 1,
                    list.what
                )
            },
        ))
    }

    /// The current value as a number (a Π group, or a numeric field).
    pub fn number(&self, s: &Scenario) -> Result<f64> {
        self.check_index(s)?;
        match self {
            Key::Pi(k) => Ok(PiGroups::of(s).get(*k)),
            Key::Field(f) => f.number(s).ok_or_else(|| {
                Error::invalid(f.key(), "(not a number)", "a numeric key for a sweep")
            }),
        }
    }

    /// The current value.
    pub fn value(&self, s: &Scenario) -> Result<Value> {
        self.check_index(s)?;
        match self {
            Key::Pi(k) => Ok(Value::Number(PiGroups::of(s).get(*k))),
            Key::Field(f) => Ok(f.get(s).unwrap_or(Value::Absent)),
        }
    }

    /// Set a number directly (sweeps, steps): whole-number fields take the
    /// nearest whole number ≥ 1. The caller validates the scenario after.
    pub fn set_number(&self, s: &mut Scenario, value: f64) -> Result<()> {
        self.check_index(s)?;
        let f = match self {
            Key::Pi(k) => return set_pi(s, *k, value),
            Key::Field(f) => f,
        };
        if !value.is_finite() {
            return Err(Error::invalid(
                f.key(),
                value,
                "a finite number (NaN and infinity are refused)",
            ));
        }
        match f.field.access {
            Access::Number { set, .. } => set(s, f.index, value),
            Access::Count { set, .. } => {
                if value < 0.5 {
                    return Err(Error::invalid(f.key(), value, "a whole number ≥ 1"));
                }
                set(s, value.round() as usize)
            }
            Access::Optional { set, .. } => set(s, Some(value)),
            Access::Choice { .. } | Access::Text { .. } => {
                return Err(Error::invalid(f.key(), value, "a numeric key"));
            }
        }
        Ok(())
    }

    /// Set the value from its text, as typed after `KEY=`.
    pub fn set_text(&self, s: &mut Scenario, text: &str) -> Result<()> {
        self.check_index(s)?;
        let f = match self {
            Key::Pi(k) => return set_pi(s, *k, parse_number(&self.text(), text)?),
            Key::Field(f) => f,
        };
        let key = f.key();
        let k = f.index;
        match f.field.access {
            Access::Number { set, .. } => set(s, k, parse_number(&key, text)?),
            Access::Count {
                auto: Some((_, to_auto)),
                ..
            } if text == "auto" => to_auto(s),
            Access::Count { set, auto, .. } => set(
                s,
                text.parse().map_err(|_| {
                    let word = if auto.is_some() { " or auto" } else { "" };
                    Error::invalid(
                        &key,
                        format!("{text:?}"),
                        format!("a whole number, e.g. 12{word}"),
                    )
                })?,
            ),
            Access::Optional { set, .. } => match text {
                "" | "none" => set(s, None),
                _ => set(s, Some(parse_number(&key, text)?)),
            },
            Access::Choice { options, set, .. } => {
                if !set(s, k, text) {
                    return Err(Error::invalid(
                        &key,
                        format!("{text:?}"),
                        format!("one of {}", options().join(", ")),
                    ));
                }
            }
            Access::Text { set, .. } => set(s, text.to_string()),
        }
        Ok(())
    }
}

/// Parse a number for `key`: finite, no NaN or infinity; the field's unit in
/// the message when it has one.
pub fn parse_number(key: &str, value: &str) -> Result<f64> {
    let v: f64 = value.parse().map_err(|_| {
        let unit = match Key::parse(key) {
            Ok(Key::Field(f)) if !f.field.unit.is_empty() => {
                format!(" in SI units ({}), without a unit suffix", f.field.unit)
            }
            _ => String::new(),
        };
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::preset::{DEFAULT_PRESET, load_preset};

    #[test]
    fn keys_parse_to_their_fields_and_groups() {
        assert_eq!(Key::parse("pi3").unwrap(), Key::Pi(3));
        let third = fields::BRANCH_STIFFNESS.key(2);
        assert_eq!(Key::parse(&third).unwrap().text(), third);
        assert!(Key::parse(fields::BOUNDARY.path).is_ok());
        assert!(Key::parse(&third.replace('2', "x")).is_err());
    }

    #[test]
    fn an_unknown_key_says_so_and_what_was_meant() {
        let first = fields::BRANCH_STIFFNESS.key(0);
        let dotted = first.replace("[0]", ".0");
        let err = Key::parse(&dotted).unwrap_err().to_string();
        assert!(err.starts_with("unknown key"), "{err}");
        assert!(err.contains(&format!("did you mean {first}?")), "{err}");
    }

    #[test]
    fn a_sweep_sets_whole_numbers_and_refuses_text_fields() {
        let mut s = load_preset(DEFAULT_PRESET).unwrap();
        let modes = Key::Field(FieldKey::of(&fields::MODES));
        modes.set_number(&mut s, 7.4).unwrap();
        assert_eq!(s.analysis.modes, 7);
        let boundary = Key::Field(FieldKey::of(&fields::BOUNDARY));
        assert!(boundary.set_number(&mut s, 1.0).is_err());
    }
}
