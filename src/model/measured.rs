//! Measured foundation data: storage modulus and loss factor against
//! frequency, as dynamic mechanical analysis of a pad or mat gives them, and
//! the conversion of a pad material's modulus to a foundation modulus per
//! metre of rail (docs/THEORY.md §2.2).

use super::limits::MAX_FIT_ROWS;
use crate::error::{Error, Result};

/// One measured point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DataPoint {
    /// f, Hz.
    pub frequency_hz: f64,
    /// K′(2πf), N/m² (or a material's E′ in Pa before [`PadGeometry::apply`]).
    pub storage_modulus: f64,
    /// η = K″/K′ (= tan δ of the material).
    pub loss_factor: f64,
}

/// The CSV header the data files carry.
pub const DATA_HEADER: &str = "frequency_hz,storage_modulus,loss_factor";

/// Reads `frequency_hz,storage_modulus,loss_factor` rows (a header line and
/// lines starting with `#` are skipped). Refuses, naming the line: a row
/// without three numbers, a non-finite value, a non-positive frequency or
/// modulus, a negative loss factor, a frequency not above the previous one.
pub fn parse_data(text: &str, source: &str) -> Result<Vec<DataPoint>> {
    let mut points: Vec<DataPoint> = Vec::new();
    for (index, raw) in text.lines().enumerate() {
        let line = raw.trim();
        let at = |column: &str| format!("{source} line {} ({column})", index + 1);
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        if points.is_empty() && cells.first().is_some_and(|c| c.parse::<f64>().is_err()) {
            if cells == DATA_HEADER.split(',').collect::<Vec<_>>() {
                continue;
            }
            return Err(Error::invalid(
                format!("{source} line {}", index + 1),
                line,
                format!("the header {DATA_HEADER} or three numbers"),
            ));
        }
        if cells.len() != 3 {
            return Err(Error::invalid(
                format!("{source} line {}", index + 1),
                line,
                "three comma-separated numbers: frequency_hz,storage_modulus,loss_factor",
            ));
        }
        let mut values = [0.0; 3];
        for (k, name) in DATA_HEADER.split(',').enumerate() {
            let v: f64 = cells[k]
                .parse()
                .map_err(|_| Error::invalid(at(name), cells[k], "a number"))?;
            if !v.is_finite() {
                return Err(Error::invalid(at(name), cells[k], "a finite number"));
            }
            values[k] = v;
        }
        let [f, k, eta] = values;
        if f <= 0.0 {
            return Err(Error::invalid(
                at("frequency_hz"),
                cells[0],
                "a frequency > 0 Hz",
            ));
        }
        if k <= 0.0 {
            return Err(Error::invalid(
                at("storage_modulus"),
                cells[1],
                "a modulus > 0",
            ));
        }
        if eta < 0.0 {
            return Err(Error::invalid(
                at("loss_factor"),
                cells[2],
                "a loss factor ≥ 0",
            ));
        }
        if points.len() == MAX_FIT_ROWS {
            return Err(Error::invalid(
                format!("{source} line {}", index + 1),
                format!("row {}", MAX_FIT_ROWS + 1),
                format!(
                    "at most {MAX_FIT_ROWS} rows of data (the fit's work grows with rows × branches)"
                ),
            ));
        }
        if let Some(prev) = points.last()
            && f <= prev.frequency_hz
        {
            return Err(Error::invalid(
                at("frequency_hz"),
                cells[0],
                format!(
                    "frequencies strictly increasing, each once (the line before has {} Hz)",
                    prev.frequency_hz
                ),
            ));
        }
        points.push(DataPoint {
            frequency_hz: f,
            storage_modulus: k,
            loss_factor: eta,
        });
    }
    if points.is_empty() {
        return Err(Error::invalid(
            source,
            "no data",
            "at least one line of data",
        ));
    }
    Ok(points)
}

/// A rail pad under every sleeper, seen as a foundation: the pad of
/// footprint length × width and thickness t, compressed through its
/// thickness, one per sleeper spacing s. A material of Young's modulus E*
/// gives the foundation modulus K* = E* · length · width / (t · s)
/// (docs/THEORY.md §2.2): the pad's stiffness E*A/t smeared over s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PadGeometry {
    /// Pad length along the rail, m.
    pub length: f64,
    /// Pad width across the rail, m.
    pub width: f64,
    /// Pad thickness, m.
    pub thickness: f64,
    /// Sleeper spacing, m.
    pub sleeper_spacing: f64,
}

impl PadGeometry {
    /// The common rail pad of docs/THEORY.md §2.2: 150 × 180 mm, 10 mm thick,
    /// sleepers every 0.6 m.
    pub const COMMON: PadGeometry = PadGeometry {
        length: 0.15,
        width: 0.18,
        thickness: 0.01,
        sleeper_spacing: 0.6,
    };

    /// Checked geometry: every dimension finite and > 0 (named `field.length`, …).
    pub fn new(field: &str, length: f64, width: f64, thickness: f64, spacing: f64) -> Result<Self> {
        for (name, v) in [
            ("length", length),
            ("width", width),
            ("thickness", thickness),
            ("sleeper_spacing", spacing),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::invalid(
                    format!("{field} {name}"),
                    v,
                    "a length > 0 m",
                ));
            }
        }
        let pad = PadGeometry {
            length,
            width,
            thickness,
            sleeper_spacing: spacing,
        };
        let factor = pad.factor();
        if !(factor.is_finite() && factor > 0.0) {
            return Err(Error::invalid(
                format!("{field} factor"),
                factor,
                "lengths whose LENGTH·WIDTH/(THICKNESS·SPACING) is a finite number > 0",
            ));
        }
        Ok(pad)
    }

    /// The material data as foundation data, each converted modulus
    /// checked: finite and > 0 (`field` names the pad in the refusal).
    pub fn apply_checked(&self, data: &[DataPoint], field: &str) -> Result<Vec<DataPoint>> {
        let out = self.apply(data);
        for (p, raw) in out.iter().zip(data) {
            if !(p.storage_modulus.is_finite() && p.storage_modulus > 0.0) {
                return Err(Error::invalid(
                    format!("{field} factor"),
                    self.factor(),
                    format!(
                        "a factor that keeps the moduli finite and > 0 (E′ = {:e} Pa at {:e} Hz becomes {:e})",
                        raw.storage_modulus, raw.frequency_hz, p.storage_modulus
                    ),
                ));
            }
        }
        Ok(out)
    }

    /// K/E = length · width / (thickness · spacing), 1 (N/m² of foundation per Pa).
    pub fn factor(&self) -> f64 {
        self.length * self.width / (self.thickness * self.sleeper_spacing)
    }

    /// The material data as foundation data: E′ × factor, η unchanged.
    pub fn apply(&self, data: &[DataPoint]) -> Vec<DataPoint> {
        data.iter()
            .map(|p| DataPoint {
                storage_modulus: p.storage_modulus * self.factor(),
                ..*p
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_common_pad_gives_four_and_a_half_times_its_modulus() {
        // 0.15 · 0.18 / (0.01 · 0.6) = 0.027 / 0.006 = 4.5.
        assert!((PadGeometry::COMMON.factor() - 4.5).abs() < 1e-12);
    }

    #[test]
    fn bad_lines_are_named() {
        let e = parse_data(
            "frequency_hz,storage_modulus,loss_factor\n1,2e6,0.1\n1,3e6,0.1\n",
            "d.csv",
        )
        .unwrap_err();
        assert!(
            e.to_string().starts_with("d.csv line 3 (frequency_hz) = 1"),
            "{e}"
        );
        let e = parse_data("1,2e6,-0.1\n", "d.csv").unwrap_err();
        assert!(
            e.to_string().starts_with("d.csv line 1 (loss_factor)"),
            "{e}"
        );
        let e = parse_data("1,NaN,0.1\n", "d.csv").unwrap_err();
        assert!(e.to_string().contains("finite"), "{e}");
    }
}
