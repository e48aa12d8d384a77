//! Checks that a scenario describes something the method can solve: every
//! number finite, positive where the physics needs it, counts within limits.

use super::pi::{PiGroups, Scales};
use super::scenario::{Scenario, Vehicle, VehicleKind};
use crate::error::{Error, Result};
use crate::modal::{ModeShape, highest_frequency, mse_mode};

/// Largest number of modes accepted (the dense reference scheme is O((3m)³) a step).
pub const MAX_MODES: usize = 200;
/// Fastest transit accepted, m/s.
pub const MAX_SPEED: f64 = 1e4;
/// Largest number of vehicles accepted.
pub const MAX_VEHICLES: usize = 32;
/// Largest number of Maxwell branches accepted.
pub const MAX_BRANCHES: usize = 8;

fn finite(field: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::invalid(field, v, "a finite number"))
    }
}

fn positive(field: &str, v: f64) -> Result<()> {
    if finite(field, v)? > 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(field, v, "a number > 0"))
    }
}

fn non_negative(field: &str, v: f64) -> Result<()> {
    if finite(field, v)? >= 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(field, v, "a number ≥ 0"))
    }
}

fn ratio(field: &str, v: f64) -> Result<()> {
    if (0.0..1.0).contains(&finite(field, v)?) {
        Ok(())
    } else {
        Err(Error::invalid(field, v, "a damping ratio in [0, 1)"))
    }
}

fn vehicle(prefix: &str, v: &Vehicle) -> Result<()> {
    positive(&format!("{prefix}.mass"), v.mass)?;
    if v.kind == VehicleKind::Oscillator {
        positive(&format!("{prefix}.frequency"), v.frequency)?;
        non_negative(&format!("{prefix}.damping_ratio"), v.damping_ratio)?;
        if v.damping_ratio > 10.0 {
            return Err(Error::invalid(
                format!("{prefix}.damping_ratio"),
                v.damping_ratio,
                "a damping ratio in [0, 10]",
            ));
        }
    } else {
        finite(&format!("{prefix}.frequency"), v.frequency)?;
        finite(&format!("{prefix}.damping_ratio"), v.damping_ratio)?;
    }
    Ok(())
}

impl Scenario {
    /// Refuse anything the method cannot solve, naming the field, the value
    /// and what is allowed.
    pub fn validate(&self) -> Result<()> {
        let b = &self.beam;
        positive("beam.density", b.density)?;
        positive("beam.youngs_modulus", b.youngs_modulus)?;
        positive("beam.area", b.area)?;
        positive("beam.second_moment", b.second_moment)?;
        positive("beam.length", b.length)?;
        ratio("beam.damping_ratio", b.damping_ratio)?;

        non_negative(
            "foundation.equilibrium_modulus",
            self.foundation.equilibrium_modulus,
        )?;
        if self.foundation.maxwell.len() > MAX_BRANCHES {
            return Err(Error::invalid(
                "foundation.maxwell",
                format!("{} branches", self.foundation.maxwell.len()),
                format!("at most {MAX_BRANCHES} branches"),
            ));
        }
        for (k, br) in self.foundation.maxwell.iter().enumerate() {
            positive(&format!("foundation.maxwell[{k}].stiffness"), br.stiffness)?;
            positive(
                &format!("foundation.maxwell[{k}].relaxation_time"),
                br.relaxation_time,
            )?;
        }

        vehicle("oscillator", &self.oscillator)?;
        if self.trailing.len() + 1 > MAX_VEHICLES {
            return Err(Error::invalid(
                "trailing",
                format!("{} vehicles", self.trailing.len()),
                format!("at most {} trailing vehicles", MAX_VEHICLES - 1),
            ));
        }
        for (k, t) in self.trailing.iter().enumerate() {
            non_negative(&format!("trailing[{k}].offset"), t.offset)?;
            vehicle(&format!("trailing[{k}]"), &t.vehicle())?;
        }

        positive("transit.speed", self.transit.speed)?;
        if self.transit.speed > MAX_SPEED {
            return Err(Error::invalid(
                "transit.speed",
                self.transit.speed,
                format!(
                    "a speed up to {MAX_SPEED:e} m/s (far above any vehicle and any track's critical speed)"
                ),
            ));
        }

        let a = &self.analysis;
        if a.modes == 0 || a.modes > MAX_MODES {
            return Err(Error::invalid(
                "analysis.modes",
                a.modes,
                format!("a whole number from 1 to {MAX_MODES}"),
            ));
        }
        positive("analysis.gravity", a.gravity)?;
        non_negative("analysis.tail", a.tail)?;
        if let Some(h) = a.max_step {
            positive("analysis.max_step", h)?;
        }
        if self.name.trim().is_empty() {
            return Err(Error::invalid("name", "\"\"", "a non-empty name"));
        }
        self.validate_derived()
    }

    /// Values each fine alone can still combine into infinities or zeros
    /// (1e-300 m spans, 1e300 stiffnesses): refuse those too, naming the field.
    fn validate_derived(&self) -> Result<()> {
        let out_of_range = "values of physical magnitude (the combination overflows or underflows)";
        let s = Scales::of(self);
        for (name, v) in [
            ("L0", s.length),
            ("T0", s.time),
            ("M0", s.mass),
            ("M0/(L0 T0²)", s.modulus),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::invalid(
                    "beam",
                    format!(
                        "ρA = {:.4e} kg/m, EJ = {:.4e} N m², g = {:.4e} m/s² (scale {name} = {v:.4e})",
                        self.beam.mass_per_length(),
                        self.beam.flexural_stiffness(),
                        self.analysis.gravity
                    ),
                    out_of_range,
                ));
            }
        }
        let pi = PiGroups::of(self);
        for k in 1..=9 {
            if !pi.get(k).is_finite() {
                return Err(Error::invalid(format!("pi{k}"), pi.get(k), out_of_range));
            }
        }
        for (field, v) in [
            ("transit.speed", self.travel_time()),
            ("transit.speed", self.duration()),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::invalid(
                    field,
                    self.transit.speed,
                    format!("{out_of_range}: travel time {v:e} s"),
                ));
            }
        }
        let w_m = highest_frequency(self);
        if !w_m.is_finite() {
            return Err(Error::invalid(
                "beam.length",
                self.beam.length,
                format!(
                    "{out_of_range}: ω of mode {} = {w_m:e} rad/s",
                    self.analysis.modes
                ),
            ));
        }
        for p in self.vehicles() {
            let k = p.vehicle.stiffness();
            let weight = p.vehicle.mass * self.analysis.gravity;
            if !(weight.is_finite() && weight > 0.0) {
                return Err(Error::invalid(
                    "oscillator.mass",
                    p.vehicle.mass,
                    format!("{out_of_range}: the weight m_v g = {weight:e} N"),
                ));
            }
            if p.vehicle.kind == VehicleKind::Oscillator {
                let sag = self.analysis.gravity / (p.vehicle.frequency * p.vehicle.frequency);
                if !(k.is_finite() && k > 0.0 && p.vehicle.damping().is_finite() && sag.is_finite())
                {
                    return Err(Error::invalid(
                        "oscillator.frequency",
                        p.vehicle.frequency,
                        format!(
                            "{out_of_range}: k_v = {k:e} N/m, static spring compression g/ω_v² = {sag:e} m"
                        ),
                    ));
                }
            }
        }
        let rho_a = self.beam.mass_per_length();
        for i in [1, self.analysis.modes] {
            let gamma = ModeShape::new(self.beam.boundary, i, self.beam.length).gamma;
            let alpha = self.beam.flexural_stiffness() / rho_a * (gamma / self.beam.length).powi(4);
            let m = mse_mode(alpha, &self.foundation, rho_a, self.beam.damping_ratio);
            if !(m.omega.is_finite() && m.damping_ratio.is_finite()) {
                return Err(Error::invalid(
                    "foundation",
                    format!(
                        "K0 = {:e} N/m², K(∞) = {:e} N/m²",
                        self.foundation.equilibrium_modulus,
                        self.foundation.instantaneous_modulus()
                    ),
                    format!(
                        "{out_of_range}: MSE ω̃_{i} = {:e}, ζ̃_{i} = {:e}",
                        m.omega, m.damping_ratio
                    ),
                ));
            }
        }
        Ok(())
    }
}
