//! Rail-pad materials from published generalised-Maxwell parameters: the Rail
//! Track Modelling Toolbox of HEIG-VD (public) gives each pad's shear and
//! bulk moduli as Prony series sharing their relaxation times, in MPa and s.
//! Their complex Young's modulus is E*(ω) = 9K*G*/(3K* + G*) (isotropic
//! elasticity with complex moduli, the correspondence principle;
//! docs/THEORY.md §2.3).

use std::f64::consts::PI;
use std::sync::LazyLock;

use nalgebra::Complex;
use serde::Deserialize;

use super::foundation::{maxwell_loss, maxwell_storage};
use super::measured::DataPoint;

/// A pad material: G*(ω) = μ0 + Σ μ_i jωτ_i/(1 + jωτ_i) and
/// K*(ω) = k0 + Σ k_i jωτ_i/(1 + jωτ_i), in MPa (a `[[material]]` of
/// `data/pads.toml`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PadMaterial {
    /// Short name ("eva", "pu").
    pub name: String,
    /// The shipped preset whose foundation was fitted to it.
    pub preset: String,
    /// What it is and where its numbers come from.
    pub source: String,
    /// μ0, MPa.
    pub shear_equilibrium: f64,
    /// μ_i, MPa.
    pub shear: [f64; 4],
    /// k0, MPa.
    pub bulk_equilibrium: f64,
    /// k_i, MPa.
    pub bulk: [f64; 4],
    /// τ_i, s.
    pub relaxation_times: [f64; 4],
}

/// The materials file as shipped.
const MATERIALS_TOML: &str = include_str!("../../data/pads.toml");

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct MaterialsFile {
    material: Vec<PadMaterial>,
}

/// The materials railvib ships, read once from `data/pads.toml` (embedded
/// in the binary; a unit test reads it, so a release cannot ship it broken).
pub fn materials() -> &'static [PadMaterial] {
    static MATERIALS: LazyLock<Vec<PadMaterial>> = LazyLock::new(|| {
        toml::from_str::<MaterialsFile>(MATERIALS_TOML)
            .expect("data/pads.toml is read by a unit test")
            .material
    });
    &MATERIALS
}

impl PadMaterial {
    /// By short name.
    pub fn named(name: &str) -> Option<&'static PadMaterial> {
        materials().iter().find(|m| m.name == name)
    }

    fn prony(&self, equilibrium: f64, moduli: &[f64; 4], omega: f64) -> Complex<f64> {
        let mut sum = Complex::new(equilibrium, 0.0);
        // m jx/(1 + jx) = m (x² + jx)/(1 + x²), x = ωτ, without overflow at large x.
        for (&m, &tau) in moduli.iter().zip(&self.relaxation_times) {
            let x = omega * tau;
            sum += Complex::new(maxwell_storage(m, x), maxwell_loss(m, x));
        }
        sum
    }

    /// E*(ω) = 9K*G*/(3K* + G*) in Pa: (E′, E″).
    pub fn young_modulus(&self, omega: f64) -> (f64, f64) {
        let g = self.prony(self.shear_equilibrium, &self.shear, omega);
        let k = self.prony(self.bulk_equilibrium, &self.bulk, omega);
        let e = 9.0 * k * g / (3.0 * k + g) * 1e6;
        (e.re, e.im)
    }

    /// E′ and tan δ = E″/E′ at `points` log-spaced frequencies from `f_from` to
    /// `f_to` Hz (both included).
    pub fn sample(&self, f_from: f64, f_to: f64, points: usize) -> Vec<DataPoint> {
        (0..points)
            .map(|j| {
                let t = if points > 1 {
                    j as f64 / (points - 1) as f64
                } else {
                    0.0
                };
                let ratio = f_to / f_from;
                let f = if ratio.is_finite() {
                    f_from * ratio.powf(t)
                } else if j == 0 {
                    f_from
                } else if j + 1 == points {
                    f_to
                } else {
                    (f_from.ln() + t * (f_to.ln() - f_from.ln())).exp()
                };
                let (re, im) = self.young_modulus(2.0 * PI * f);
                DataPoint {
                    frequency_hz: f,
                    storage_modulus: re,
                    loss_factor: im / re,
                }
            })
            .collect()
    }
}

/// The data a shipped pad preset was fitted to, as foundation data: its
/// material sampled as its data file was (60 log-spaced points, 1 … 2000
/// Hz) and put through the common pad.
pub fn preset_fit_data(preset: &str) -> Option<Vec<DataPoint>> {
    let m = materials().iter().find(|m| m.preset == preset)?;
    Some(super::measured::PadGeometry::COMMON.apply(&m.sample(1.0, 2000.0, 60)))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The embedded file parses, names each material once, and each names
    /// a preset that ships and reads its fit data.
    #[test]
    fn the_shipped_materials_file_reads_and_names_shipped_presets() {
        let names: Vec<&str> = materials().iter().map(|m| m.name.as_str()).collect();
        assert_eq!(names, ["eva", "pu"]);
        for m in materials() {
            assert!(
                crate::model::preset::load_preset(&m.preset).is_ok(),
                "{}",
                m.preset
            );
            assert_eq!(preset_fit_data(&m.preset).map(|d| d.len()), Some(60));
            assert!(m.relaxation_times.iter().all(|&t| t > 0.0));
        }
    }
}
