//! The coupled vehicle-beam-foundation system as the steppers see it: modal
//! frequencies and damping for one method (exact or MSE), the foundation's
//! internal-variable rates, and the vehicles with their position laws.
//!
//! Modal equations (paper Eq. 12, EQUATIONS.md §3):
//!   q̈_i + 2ζ_iω_i q̇_i + ω_i² q_i = Σ_k Υ_k F_k φ_i(x_k) − Σ_b κ_b λ_ib,
//!   λ̇_ib = q̇_i − λ_ib/τ_b,      κ_b = K_b/(ρ_bA_b),
//! with F_k = k_k v_k + c_k v̇_k the suspension force of vehicle k (or m_k g for
//! a moving force). MSE: ω_i → ω̃_i, ζ_i → ζ̃_i and no λ (Appendix I).

use serde::{Deserialize, Serialize};

use crate::modal::{ModalBasis, mse_mode};
use crate::model::{Scenario, VehicleKind};

/// Which model of the foundation's damping.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// The paper's method: internal variables, exact frequency dependence.
    Exact,
    /// The Modal Strain Energy approximation (equivalent Kelvin-Voigt modes).
    Mse,
}

impl Method {
    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Method::Exact => "exact",
            Method::Mse => "mse",
        }
    }
}

/// One mode's oscillator parameters for the chosen method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeParameters {
    /// ω_i (exact) or ω̃_i (MSE), rad/s.
    pub omega: f64,
    /// ζ_b (exact) or ζ̃_i (MSE).
    pub damping_ratio: f64,
}

/// A Maxwell branch per unit beam mass: κ = K/(ρ_bA_b) (1/s²) and τ (s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BranchRate {
    /// κ_b = K_b/(ρ_bA_b), 1/s².
    pub kappa: f64,
    /// τ_b, s.
    pub tau: f64,
}

/// A vehicle as the steppers need it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehicleModel {
    /// Oscillator or moving force.
    pub kind: VehicleKind,
    /// m_v, kg.
    pub mass: f64,
    /// ω_v, rad/s.
    pub frequency: f64,
    /// ζ_v.
    pub damping_ratio: f64,
    /// k_v = m_v ω_v², N/m.
    pub stiffness: f64,
    /// c_v = 2ζ_vω_v m_v, N s/m.
    pub damping: f64,
    /// m_v g, N (the force of a moving-force vehicle).
    pub weight: f64,
    /// Distance behind x = 0 at t = 0, m.
    pub offset: f64,
}

impl VehicleModel {
    /// True for a mass-spring-dashpot vehicle (it carries two states).
    pub fn is_oscillator(&self) -> bool {
        self.kind == VehicleKind::Oscillator
    }
}

/// Everything a stepper needs, for one method.
#[derive(Debug, Clone)]
pub struct DynamicModel {
    /// Exact or MSE.
    pub method: Method,
    /// Mode shapes and undamped frequencies.
    pub basis: ModalBasis,
    /// ω and ζ per mode for this method.
    pub modes: Vec<ModeParameters>,
    /// Internal-variable branches (empty for MSE).
    pub branches: Vec<BranchRate>,
    /// The vehicles, lead first.
    pub vehicles: Vec<VehicleModel>,
    /// ẋ_v, m/s (constant).
    pub speed: f64,
    /// g, m/s².
    pub gravity: f64,
    /// End of the simulated window, s.
    pub duration: f64,
}

impl DynamicModel {
    /// Build the model of a (validated) scenario for `method`.
    pub fn new(scenario: &Scenario, method: Method) -> DynamicModel {
        let basis = ModalBasis::of(scenario);
        Self::with_basis(scenario, method, basis)
    }

    /// The same with a basis already computed.
    pub fn with_basis(scenario: &Scenario, method: Method, basis: ModalBasis) -> DynamicModel {
        let rho_a = basis.mass_per_length;
        let zeta_b = scenario.beam.damping_ratio;
        let modes = basis
            .modes
            .iter()
            .map(|m| match method {
                Method::Exact => ModeParameters {
                    omega: m.omega,
                    damping_ratio: zeta_b,
                },
                Method::Mse => {
                    let e = mse_mode(m.alpha, &scenario.foundation, rho_a, zeta_b);
                    ModeParameters {
                        omega: e.omega,
                        damping_ratio: e.damping_ratio,
                    }
                }
            })
            .collect();
        let branches = match method {
            Method::Exact => scenario
                .foundation
                .maxwell
                .iter()
                .map(|b| BranchRate {
                    kappa: b.stiffness / rho_a,
                    tau: b.relaxation_time,
                })
                .collect(),
            Method::Mse => Vec::new(),
        };
        let g = scenario.analysis.gravity;
        let vehicles = scenario
            .vehicles()
            .into_iter()
            .map(|p| VehicleModel {
                kind: p.vehicle.kind,
                mass: p.vehicle.mass,
                frequency: p.vehicle.frequency,
                damping_ratio: p.vehicle.damping_ratio,
                stiffness: p.vehicle.stiffness(),
                damping: p.vehicle.damping(),
                weight: p.vehicle.mass * g,
                offset: p.offset,
            })
            .collect();
        DynamicModel {
            method,
            basis,
            modes,
            branches,
            vehicles,
            speed: scenario.transit.speed,
            gravity: g,
            duration: scenario.duration(),
        }
    }

    /// Span, m.
    pub fn length(&self) -> f64 {
        self.basis.length
    }

    /// x_k(t) = ẋ t − offset_k, m.
    pub fn position(&self, vehicle: usize, t: f64) -> f64 {
        self.speed * t - self.vehicles[vehicle].offset
    }

    /// Υ_k(t): 1 while 0 ≤ x_k(t) ≤ L.
    pub fn in_contact(&self, vehicle: usize, t: f64) -> bool {
        let x = self.position(vehicle, t);
        (0.0..=self.length()).contains(&x)
    }
}

/// The similarity scale of a mode's displacement and internal variables in
/// the schemes' scaled coordinates: ω_i, but at least sqrt(Σ κ_b) so a rigid
/// mode on a purely viscoelastic bed (ω_i = 0) does not blow up κ_b/ω_i.
pub fn modal_scale(omega: f64, model: &DynamicModel) -> f64 {
    let floor = model.branches.iter().map(|b| b.kappa).sum::<f64>().sqrt();
    let w = omega.max(floor);
    if w > 0.0 { w } else { 1.0 }
}
