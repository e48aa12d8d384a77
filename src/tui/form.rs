//! The Parameters form: every field of a scenario with its unit and, where
//! there is one, the matching Π group; how each is shown, edited and stepped
//! by +/-. Values change only through the library's `apply_key`.

use crate::model::pi::{PI_KEYS, PiGroups};
use crate::model::set::get_number;
use crate::model::{Boundary, Scenario, VehicleKind};

use super::format;

/// Which side of a row has the focus.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Column {
    /// The SI value.
    Si,
    /// The Π group.
    Pi,
}

/// What kind of value a field holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A real number.
    Number,
    /// A damping ratio (stepped by ±0.01).
    Ratio,
    /// A number that may be absent ("none").
    Optional,
    /// A whole number.
    Count,
    /// One of a few names.
    Choice(&'static [&'static str]),
    /// Free text.
    Text,
}

const BOUNDARIES: &[&str] = &[
    "simply-supported",
    "clamped-clamped",
    "clamped-free",
    "clamped-pinned",
    "free-free",
];
const KINDS: &[&str] = &["oscillator", "force"];

/// One row of the form.
#[derive(Debug, Clone, PartialEq)]
pub struct Field {
    /// The group heading ("beam", "oscillator", …).
    pub group: String,
    /// The `--set` key that changes it.
    pub key: String,
    /// Its name on screen.
    pub label: String,
    /// SI unit ("" for pure numbers).
    pub unit: &'static str,
    /// What it holds.
    pub kind: Kind,
    /// The Π group it maps to (1 … 9).
    pub pi: Option<usize>,
}

fn field(
    group: &str,
    key: &str,
    label: &str,
    unit: &'static str,
    kind: Kind,
    pi: Option<usize>,
) -> Field {
    Field {
        group: group.to_string(),
        key: key.to_string(),
        label: label.to_string(),
        unit,
        kind,
        pi,
    }
}

/// The rows of the form for this scenario (Maxwell branches and trailing
/// vehicles as it has them).
pub fn fields(s: &Scenario) -> Vec<Field> {
    let mut f = vec![
        field(
            "beam",
            "beam.density",
            "ρ_b density",
            "kg/m³",
            Kind::Number,
            None,
        ),
        field(
            "beam",
            "beam.youngs_modulus",
            "E_b Young's modulus",
            "Pa",
            Kind::Number,
            None,
        ),
        field("beam", "beam.area", "A_b area", "m²", Kind::Number, None),
        field(
            "beam",
            "beam.second_moment",
            "J_b second moment",
            "m⁴",
            Kind::Number,
            None,
        ),
        field(
            "beam",
            "beam.length",
            "L_b length",
            "m",
            Kind::Number,
            Some(1),
        ),
        field(
            "beam",
            "beam.damping_ratio",
            "ζ_b damping ratio",
            "",
            Kind::Ratio,
            Some(2),
        ),
        field(
            "beam",
            "beam.boundary",
            "boundary",
            "",
            Kind::Choice(BOUNDARIES),
            None,
        ),
        field(
            "foundation",
            "foundation.equilibrium_modulus",
            "K_0 equilibrium modulus",
            "N/m²",
            Kind::Number,
            Some(7),
        ),
    ];
    for k in 0..s.foundation.maxwell.len() {
        let first = k == 0;
        f.push(field(
            "foundation",
            &format!("foundation.maxwell[{k}].stiffness"),
            &format!("K_{} branch stiffness", k + 1),
            "N/m²",
            Kind::Number,
            first.then_some(8),
        ));
        f.push(field(
            "foundation",
            &format!("foundation.maxwell[{k}].relaxation_time"),
            &format!("τ_{} relaxation time", k + 1),
            "s",
            Kind::Number,
            first.then_some(9),
        ));
    }
    f.extend([
        field(
            "oscillator",
            "oscillator.kind",
            "kind",
            "",
            Kind::Choice(KINDS),
            None,
        ),
        field(
            "oscillator",
            "oscillator.mass",
            "m_v mass",
            "kg",
            Kind::Number,
            Some(3),
        ),
        field(
            "oscillator",
            "oscillator.frequency",
            "ω_v frequency",
            "rad/s",
            Kind::Number,
            Some(4),
        ),
        field(
            "oscillator",
            "oscillator.damping_ratio",
            "ζ_v damping ratio",
            "",
            Kind::Ratio,
            Some(5),
        ),
    ]);
    for k in 0..s.trailing.len() {
        let g = format!("vehicle {}", k + 2);
        let key = |name: &str| format!("trailing[{k}].{name}");
        f.extend([
            field(&g, &key("offset"), "offset behind", "m", Kind::Number, None),
            field(&g, &key("kind"), "kind", "", Kind::Choice(KINDS), None),
            field(&g, &key("mass"), "mass", "kg", Kind::Number, None),
            field(
                &g,
                &key("frequency"),
                "frequency",
                "rad/s",
                Kind::Number,
                None,
            ),
            field(
                &g,
                &key("damping_ratio"),
                "damping ratio",
                "",
                Kind::Ratio,
                None,
            ),
        ]);
    }
    f.extend([
        field(
            "transit",
            "transit.speed",
            "speed",
            "m/s",
            Kind::Number,
            Some(6),
        ),
        field(
            "analysis",
            "analysis.modes",
            "modes m",
            "",
            Kind::Count,
            None,
        ),
        field(
            "analysis",
            "analysis.gravity",
            "g gravity",
            "m/s²",
            Kind::Number,
            None,
        ),
        field(
            "analysis",
            "analysis.tail",
            "tail after exit",
            "s",
            Kind::Number,
            None,
        ),
        field(
            "analysis",
            "analysis.max_step",
            "max time step",
            "s",
            Kind::Optional,
            None,
        ),
        field("scenario", "name", "name", "", Kind::Text, None),
        field(
            "scenario",
            "description",
            "description",
            "",
            Kind::Text,
            None,
        ),
    ]);
    f
}

fn text_value(s: &Scenario, key: &str) -> Option<String> {
    let trailing_kind = |k: &str| -> Option<VehicleKind> {
        let index: usize = k
            .strip_prefix("trailing[")?
            .strip_suffix("].kind")?
            .parse()
            .ok()?;
        s.trailing.get(index).map(|t| t.kind)
    };
    Some(match key {
        "name" => s.name.clone(),
        "description" => s.description.clone(),
        "beam.boundary" => s.beam.boundary.name().to_string(),
        "oscillator.kind" => s.oscillator.kind.name().to_string(),
        "analysis.max_step" => s
            .analysis
            .max_step
            .map_or_else(|| "none".to_string(), format::full),
        k => return trailing_kind(k).map(|kind| kind.name().to_string()),
    })
}

/// The SI value as the form shows it.
pub fn shown(s: &Scenario, f: &Field) -> String {
    if let Some(t) = text_value(s, &f.key) {
        return match (f.kind, s.analysis.max_step) {
            (Kind::Optional, Some(v)) => format::num(v),
            _ => t,
        };
    }
    match get_number(s, &f.key) {
        Ok(v) if f.kind == Kind::Count => format!("{v:.0}"),
        Ok(v) => format::num(v),
        Err(_) => "?".into(),
    }
}

/// The SI value as an edit starts from (full precision).
pub fn editable(s: &Scenario, f: &Field) -> String {
    if let Some(t) = text_value(s, &f.key) {
        return t;
    }
    match get_number(s, &f.key) {
        Ok(v) if f.kind == Kind::Count => format!("{v:.0}"),
        Ok(v) => format::full(v),
        Err(_) => String::new(),
    }
}

/// The `--set` key of a row's column (`pi3` for the Π side).
pub fn key_of(f: &Field, column: Column) -> String {
    match (column, f.pi) {
        (Column::Pi, Some(k)) => format!("pi{k}"),
        _ => f.key.clone(),
    }
}

/// The column actually focused: Π only where the row has one.
pub fn effective(f: &Field, column: Column) -> Column {
    if f.pi.is_some() { column } else { Column::Si }
}

/// What Π group `k` is (from the library's table).
pub fn pi_description(k: usize) -> &'static str {
    PI_KEYS.get(k.wrapping_sub(1)).map_or("", |(_, d)| d)
}

/// The text that +/- would apply to the focused value, or why not.
pub fn stepped(s: &Scenario, f: &Field, column: Column, up: bool) -> Result<String, String> {
    let column = effective(f, column);
    if column == Column::Pi {
        let k = f.pi.unwrap_or(0);
        let v = PiGroups::of(s).get(k);
        return Ok(match k {
            2 | 5 => format::full(ratio_step(v, up)),
            _ if v == 0.0 => return Err(format!("Π{k} is 0: type a value with Enter")),
            _ => format::full(factor_step(v, up)),
        });
    }
    match f.kind {
        Kind::Text => Err("a text field: edit it with Enter".into()),
        Kind::Choice(names) => {
            let now = text_value(s, &f.key).unwrap_or_default();
            let i = names.iter().position(|n| *n == now).unwrap_or(0);
            let n = names.len();
            let next = if up { (i + 1) % n } else { (i + n - 1) % n };
            Ok(names[next].to_string())
        }
        Kind::Count => {
            let v = get_number(s, &f.key).map_err(|e| e.to_string())?;
            let next = if up { v + 1.0 } else { (v - 1.0).max(1.0) };
            Ok(format!("{next:.0}"))
        }
        Kind::Ratio => {
            let v = get_number(s, &f.key).map_err(|e| e.to_string())?;
            Ok(format::full(ratio_step(v, up)))
        }
        Kind::Optional => match s.analysis.max_step {
            Some(v) => Ok(format::full(factor_step(v, up))),
            None => Err("no maximum step set: type one with Enter".into()),
        },
        Kind::Number => {
            let v = get_number(s, &f.key).map_err(|e| e.to_string())?;
            if v == 0.0 {
                if f.key == "analysis.tail" && up {
                    return Ok("0.1".into());
                }
                return Err(format!("{} is 0: type a value with Enter", f.key));
            }
            Ok(format::full(factor_step(v, up)))
        }
    }
}

/// ×1.1 or ÷1.1, rounded to 6 significant digits so steps read cleanly.
fn factor_step(v: f64, up: bool) -> f64 {
    let next = if up { v * 1.1 } else { v / 1.1 };
    round_sig(next, 6)
}

/// ±0.01, not below 0.
fn ratio_step(v: f64, up: bool) -> f64 {
    let next = if up { v + 0.01 } else { (v - 0.01).max(0.0) };
    (next * 1e6).round() / 1e6
}

fn round_sig(v: f64, digits: i32) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let scale = 10f64.powi(digits - 1 - v.abs().log10().floor() as i32);
    (v * scale).round() / scale
}

/// The boundary names, for the help line of the boundary field.
pub fn boundary_names() -> String {
    Boundary::allowed()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::preset::{DEFAULT_PRESET, load_preset};
    use crate::model::set::apply_key;

    #[test]
    fn every_row_reads_and_its_edit_text_applies_back() {
        for name in ["uic60-soft", "two-bogies", "moving-force"] {
            let s = load_preset(name).unwrap();
            for f in fields(&s) {
                let mut t = s.clone();
                apply_key(&mut t, &f.key, &editable(&s, &f))
                    .unwrap_or_else(|e| panic!("{name} {}: {e}", f.key));
                assert_eq!(t, s, "{name} {} round-trips", f.key);
            }
        }
    }

    #[test]
    fn steps_move_by_ten_percent_or_one() {
        let s = load_preset(DEFAULT_PRESET).unwrap();
        let rows = fields(&s);
        let by_key = |k: &str| rows.iter().find(|f| f.key == k).unwrap().clone();
        assert_eq!(
            stepped(&s, &by_key("analysis.modes"), Column::Si, true).unwrap(),
            "13"
        );
        assert_eq!(
            stepped(&s, &by_key("beam.boundary"), Column::Si, true).unwrap(),
            "clamped-clamped"
        );
        assert_eq!(
            stepped(&s, &by_key("oscillator.mass"), Column::Pi, true).unwrap(),
            "0.418"
        );
    }
}
