//! Oracle test: a second integrator written here, independent of railvib's
//! state-space assembly and exponential schemes.
//!
//! Classical fourth-order Runge-Kutta with a small fixed step integrates the
//! second-order equations of docs/THEORY.md §3–4 in the relative formulation,
//! with the simply supported mode shapes sin(iπx/L)·sqrt(2/(ρAL)) and the
//! frequencies sqrt(EJ(iπ/L)⁴/ρA + K0/ρA) computed here:
//!   q̈_i = −(2ζ_bω_i + c/ρA) q̇_i − ω_i² q_i + Σ_k Υ_k (k_k v_k + c_k v̇_k) φ_i(x_k) − Σ_b (K_b/ρA) λ_ib,
//!   v̈_k = g − 2ζ_kω_k v̇_k − ω_k² v_k − Υ_k Σ_i [φ_i q̈_i + 2φ′_i ẋ q̇_i + φ″_i ẋ² q_i](x_k),
//!   λ̇_ib = q̇_i − λ_ib/τ_b,
//! (c the Kelvin-Voigt dashpot of the bed), starting from static equilibrium v_k = g/ω_k² with the beam at rest; Υ_k is
//! judged on each step's open interval and, where it jumps, the mass's
//! absolute displacement and velocity stay continuous (no impulse acts). The RK4 solution is checked against itself at half the step (so the
//! oracle is converged), then railvib's peaks — beam over 201 span points,
//! under the vehicles, at midspan, and the masses' absolute acceleration
//! g − 2ζωv̇ − ω²v while on the span — sampled at the same step points (`analysis.max_step`
//! = 1e-4 s), must agree to 1e-4 relative, for both schemes; so must the
//! midspan and lead-acceleration histories, relative to their peaks.
//!
//! Cases: the paper's §6.4 case ("uic60-soft"), with free vibration after the
//! exit, with beam and suspension damping and a second Maxwell branch, two
//! vehicles (two 250 kg oscillators 6 m apart, `two_oscillators`), and the MSE model (ω̃_i and ζ̃_i of §7 solved
//! here). For the other boundaries ("uic60-clamped", the two oscillators on CF, CP,
//! FF) the RK4 right-hand side uses railvib's mode shapes, which
//! oracle_modes.rs checks independently (orthonormality, finite differences,
//! tabulated roots); the integrator and the equations of motion stay this
//! file's own.

use railvib::dynamics::{Peaks, RunResult};
use railvib::modal::ModalBasis;
use railvib::model::{MaxwellBranch, TrailingVehicle};
use railvib::{
    Boundary, Control, Methods, RunOptions, Scenario, Scheme, load_preset, run_scenario,
};
use std::f64::consts::PI;

const STEP: f64 = 1e-4;

/// What the oracle gives at the sample times.
struct Solution {
    peaks: Peaks,
    midspan: Vec<f64>,
    lead_acceleration: Vec<f64>,
}

/// max |a − b| over a history, relative to max |b|.
fn history_error(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
        / scale
}

struct Vehicle {
    offset: f64,
    w: f64,
    zeta: f64,
    k: f64,
    c: f64,
}

struct Problem {
    m: usize,
    l: f64,
    speed: f64,
    g: f64,
    amp: f64,
    omega: Vec<f64>,
    /// Modal damping ratios (ζ_b, or ζ̃_i for MSE).
    zeta: Vec<f64>,
    /// c/ρA of the Kelvin-Voigt dashpot, 1/s (0 for MSE, whose ζ̃_i holds it).
    dashpot: f64,
    /// Maxwell branches (K_b/ρA, τ_b).
    branches: Vec<(f64, f64)>,
    vehicles: Vec<Vehicle>,
    /// For boundaries other than simply supported: railvib's mode shapes
    /// (checked on their own in oracle_modes.rs); None uses the sines here.
    basis: Option<ModalBasis>,
}

impl Problem {
    /// The exact model, or with `mse` the Modal Strain Energy one: each mode
    /// an oscillator of frequency ω̃_i = sqrt(α_i + Re K(ω̃_i)/ρA) and damping
    /// ζ̃_i = ζ_b + Im K(ω̃_i)/(2ω̃_i²ρA) with no internal variables (§7),
    /// Re K and Im K written here from §2 and ω̃ found by fixed-point iteration.
    fn of(s: &Scenario, mse: bool) -> Problem {
        let rho_a = s.beam.density * s.beam.area;
        let ej = s.beam.youngs_modulus * s.beam.second_moment;
        let l = s.beam.length;
        let k0 = s.foundation.equilibrium_modulus;
        let m = s.analysis.modes;
        let basis = (s.beam.boundary != Boundary::SimplySupported).then(|| ModalBasis::of(s));
        let gamma = |i: usize| match &basis {
            Some(b) => b.modes[i - 1].gamma,
            None => i as f64 * PI,
        };
        let alpha: Vec<f64> = (1..=m)
            .map(|i| ej / rho_a * (gamma(i) / l).powi(4))
            .collect();
        let branches: Vec<(f64, f64)> = s
            .foundation
            .maxwell
            .iter()
            .map(|b| (b.stiffness, b.relaxation_time))
            .collect();
        let re_k = |w: f64| {
            k0 + branches
                .iter()
                .map(|&(k, tau)| k * (tau * w).powi(2) / (1.0 + (tau * w).powi(2)))
                .sum::<f64>()
        };
        let c = s.foundation.damping;
        let im_k = |w: f64| {
            w * c
                + branches
                    .iter()
                    .map(|&(k, tau)| k * tau * w / (1.0 + (tau * w).powi(2)))
                    .sum::<f64>()
        };
        let zeta_b = s.beam.damping_ratio;
        let (omega, zeta): (Vec<f64>, Vec<f64>) = alpha
            .iter()
            .map(|&a| {
                let mut w = (a + k0 / rho_a).sqrt();
                if !mse {
                    return (w, zeta_b);
                }
                for _ in 0..500 {
                    w = (a + re_k(w) / rho_a).sqrt();
                }
                assert!((w - (a + re_k(w) / rho_a).sqrt()).abs() < 1e-12 * w);
                (w, zeta_b + im_k(w) / (2.0 * w * w * rho_a))
            })
            .unzip();
        let vehicle = |offset: f64, mass: f64, w: f64, zeta: f64| Vehicle {
            offset,
            w,
            zeta,
            k: mass * w * w,
            c: 2.0 * zeta * w * mass,
        };
        let o = s.oscillator.unwrap();
        let mut vehicles = vec![vehicle(0.0, o.mass, o.frequency, o.damping_ratio)];
        for t in &s.trailing {
            vehicles.push(vehicle(t.offset, t.mass, t.frequency, t.damping_ratio));
        }
        Problem {
            m,
            l,
            speed: s.transit.speed,
            g: s.analysis.gravity,
            amp: (2.0 / (rho_a * l)).sqrt(),
            omega,
            zeta,
            dashpot: if mse { 0.0 } else { c / rho_a },
            branches: if mse {
                Vec::new()
            } else {
                branches.iter().map(|&(k, tau)| (k / rho_a, tau)).collect()
            },
            vehicles,
            basis,
        }
    }

    /// (φ, φ′, φ″) of mode i (1-based) at x.
    fn shape(&self, i: usize, x: f64) -> (f64, f64, f64) {
        if let Some(basis) = &self.basis {
            let v = basis.modes[i - 1].shape.eval(x);
            return (v.phi, v.slope, v.curvature);
        }
        let b = i as f64 * PI / self.l;
        let (s, c) = (b * x).sin_cos();
        (self.amp * s, self.amp * b * c, -self.amp * b * b * s)
    }

    fn position(&self, k: usize, t: f64) -> f64 {
        self.speed * t - self.vehicles[k].offset
    }

    /// Υ_k on the open interval (a, b): judged at its midpoint.
    fn contact(&self, a: f64, b: f64) -> Vec<bool> {
        (0..self.vehicles.len())
            .map(|k| (0.0..=self.l).contains(&self.position(k, 0.5 * (a + b))))
            .collect()
    }

    /// State y = [v_k, v̇_k per vehicle | q_1…q_m | q̇_1…q̇_m | λ_ib, mode-major].
    fn rhs(&self, t: f64, on: &[bool], y: &[f64], dy: &mut [f64]) {
        let m = self.m;
        let nv = self.vehicles.len();
        let base = 2 * nv;
        let (q, qd, lam) = (
            &y[base..base + m],
            &y[base + m..base + 2 * m],
            &y[base + 2 * m..],
        );
        let shapes: Vec<Vec<(f64, f64, f64)>> = (0..nv)
            .map(|k| {
                let x = self.position(k, t);
                (1..=m)
                    .map(|i| {
                        if on[k] {
                            self.shape(i, x)
                        } else {
                            (0.0, 0.0, 0.0)
                        }
                    })
                    .collect()
            })
            .collect();
        let forces: Vec<f64> = self
            .vehicles
            .iter()
            .enumerate()
            .map(|(k, v)| v.k * y[2 * k] + v.c * y[2 * k + 1])
            .collect();
        let mut qdd = vec![0.0; m];
        for i in 0..m {
            let w = self.omega[i];
            let load: f64 = (0..nv).map(|k| forces[k] * shapes[k][i].0).sum();
            let nb = self.branches.len();
            let mut foundation = 0.0;
            for (b, &(kappa, tau)) in self.branches.iter().enumerate() {
                let l = lam[i * nb + b];
                foundation += kappa * l;
                dy[base + 2 * m + i * nb + b] = qd[i] - l / tau;
            }
            qdd[i] =
                -(2.0 * self.zeta[i] * w + self.dashpot) * qd[i] - w * w * q[i] + load - foundation;
            dy[base + i] = qd[i];
            dy[base + m + i] = qdd[i];
        }
        let c = self.speed;
        for (k, v) in self.vehicles.iter().enumerate() {
            let coupling: f64 = (0..m)
                .map(|i| {
                    let (phi, dphi, ddphi) = shapes[k][i];
                    phi * qdd[i] + 2.0 * dphi * c * qd[i] + ddphi * c * c * q[i]
                })
                .sum();
            let (vk, vdk) = (y[2 * k], y[2 * k + 1]);
            dy[2 * k] = vdk;
            dy[2 * k + 1] = self.g - 2.0 * v.zeta * v.w * vdk - v.w * v.w * vk - coupling;
        }
    }

    fn rk4_step(&self, t: f64, h: f64, on: &[bool], y: &mut [f64]) {
        let n = y.len();
        let (mut k1, mut k2, mut k3, mut k4) =
            (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let mut tmp = vec![0.0; n];
        self.rhs(t, on, y, &mut k1);
        for j in 0..n {
            tmp[j] = y[j] + 0.5 * h * k1[j];
        }
        self.rhs(t + 0.5 * h, on, &tmp, &mut k2);
        for j in 0..n {
            tmp[j] = y[j] + 0.5 * h * k2[j];
        }
        self.rhs(t + 0.5 * h, on, &tmp, &mut k3);
        for j in 0..n {
            tmp[j] = y[j] + h * k3[j];
        }
        self.rhs(t + h, on, &tmp, &mut k4);
        for j in 0..n {
            y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
    }

    /// Where Υ_k jumps at t, the mass's absolute y_k = v_k + Υ_k u(x_k) and
    /// ẏ_k stay continuous (no impulse acts): v_k, v̇_k take the jump of the
    /// rail's displacement and velocity under the contact,
    /// u̇_c = Σ_i [φ_i q̇_i + ẋ φ′_i q_i](x_k).
    fn keep_absolute(&self, t: f64, was: &[bool], on: &[bool], y: &mut [f64]) {
        let m = self.m;
        let base = 2 * self.vehicles.len();
        for k in 0..self.vehicles.len() {
            if was[k] == on[k] {
                continue;
            }
            let x = self.position(k, t).clamp(0.0, self.l);
            let (mut u, mut ud) = (0.0, 0.0);
            for i in 1..=m {
                let (phi, dphi, _) = self.shape(i, x);
                u += phi * y[base + i - 1];
                ud += phi * y[base + m + i - 1] + self.speed * dphi * y[base + i - 1];
            }
            let sign = if on[k] { -1.0 } else { 1.0 };
            y[2 * k] += sign * u;
            y[2 * k + 1] += sign * ud;
        }
    }

    /// Peaks at the sample times `times` (which start at 0), each interval
    /// integrated with `sub` RK4 steps. The contact flags of a sample are
    /// those of the interval that ends there, as railvib records them.
    fn solve(&self, times: &[f64], sub: usize) -> Solution {
        let m = self.m;
        let nv = self.vehicles.len();
        let base = 2 * nv;
        let mut y = vec![0.0; base + (2 + self.branches.len()) * m];
        for (k, v) in self.vehicles.iter().enumerate() {
            y[2 * k] = self.g / (v.w * v.w);
        }
        let xs: Vec<f64> = (0..201).map(|j| self.l * j as f64 / 200.0).collect();
        let table: Vec<Vec<f64>> = xs
            .iter()
            .map(|&x| (1..=m).map(|i| self.shape(i, x).0).collect())
            .collect();
        let mut p = Peaks {
            oscillator_acceleration_peak: Some(0.0),
            ..Peaks::default()
        };
        let mut midspan = Vec::with_capacity(times.len());
        let mut lead_acceleration = Vec::with_capacity(times.len());
        let mut record = |t: f64, on: &[bool], y: &[f64]| {
            let q = &y[base..base + m];
            let u = |row: &[f64]| row.iter().zip(q).map(|(a, b)| a * b).sum::<f64>();
            for row in &table {
                p.beam_displacement_peak = p.beam_displacement_peak.max(u(row).abs());
            }
            p.midspan_displacement_peak = p.midspan_displacement_peak.max(u(&table[100]).abs());
            midspan.push(u(&table[100]));
            for (k, v) in self.vehicles.iter().enumerate() {
                if on[k] {
                    let x = self.position(k, t);
                    let under: f64 = (1..=m).map(|i| self.shape(i, x).0 * q[i - 1]).sum();
                    p.contact_displacement_peak = p.contact_displacement_peak.max(under.abs());
                }
                let acc = self.g - 2.0 * v.zeta * v.w * y[2 * k + 1] - v.w * v.w * y[2 * k];
                // The contract's acceleration peak is taken while the mass is on the span.
                if on[k] {
                    let a = p.oscillator_acceleration_peak.as_mut().unwrap();
                    *a = a.max(acc.abs());
                }
                if k == 0 {
                    lead_acceleration.push(acc);
                }
            }
        };
        let mut was = self.contact(times[0], times[1]);
        record(times[0], &was, &y);
        for w in times.windows(2) {
            let on = self.contact(w[0], w[1]);
            self.keep_absolute(w[0], &was, &on, &mut y);
            was.clone_from(&on);
            let h = (w[1] - w[0]) / sub as f64;
            for k in 0..sub {
                self.rk4_step(w[0] + k as f64 * h, h, &on, &mut y);
            }
            record(w[1], &on, &y);
        }
        Solution {
            peaks: p,
            midspan,
            lead_acceleration,
        }
    }
}

fn run(s: &Scenario, scheme: Scheme, mse: bool) -> RunResult {
    let options = RunOptions {
        scheme,
        keep_history: true,
        ..RunOptions::default()
    };
    let methods = if mse { Methods::Mse } else { Methods::Exact };
    let r = run_scenario(s, methods, &options, Control::default()).expect("run");
    if mse { r.mse } else { r.exact }.expect("result")
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn errors(a: &Peaks, b: &Peaks) -> [f64; 4] {
    [
        rel(a.beam_displacement_peak, b.beam_displacement_peak),
        rel(a.contact_displacement_peak, b.contact_displacement_peak),
        rel(a.midspan_displacement_peak, b.midspan_displacement_peak),
        rel(
            a.oscillator_acceleration_peak.unwrap(),
            b.oscillator_acceleration_peak.unwrap(),
        ),
    ]
}

/// Two 250 kg oscillators (Π3 = 0.190) 6 m apart on the uic60-soft rail.
fn two_oscillators() -> Scenario {
    let mut s = load_preset("uic60-soft").expect("embedded preset");
    s.name = "two-oscillators".into();
    let lead = s.oscillator.as_mut().unwrap();
    lead.mass = 249.830278;
    let lead = *lead;
    s.trailing = vec![TrailingVehicle {
        offset: 6.0,
        kind: lead.kind,
        mass: lead.mass,
        frequency: lead.frequency,
        damping_ratio: lead.damping_ratio,
    }];
    s
}

fn check_against_rk4(preset: &str, tail: f64, scheme: Scheme) {
    check_scenario(
        preset,
        load_preset(preset).expect("embedded preset"),
        tail,
        scheme,
    );
}

fn check_scenario(preset: &str, s: Scenario, tail: f64, scheme: Scheme) {
    check_with_step(preset, s, tail, scheme, STEP, false);
}

fn check_with_step(preset: &str, mut s: Scenario, tail: f64, scheme: Scheme, step: f64, mse: bool) {
    s.analysis.max_step = Some(step);
    s.analysis.tail = tail;
    let problem = Problem::of(&s, mse);
    let result = run(&s, scheme, mse);
    let history = result.history.as_ref().expect("history");
    let times = &history.time;
    assert_eq!(times.len(), result.steps + 1);
    assert!(result.dt <= step * (1.0 + 1e-12));

    let solution = problem.solve(times, 1);
    let oracle = solution.peaks;
    let finer = problem.solve(times, 2).peaks;
    let self_err = errors(&oracle, &finer);
    assert!(
        self_err.iter().all(|&e| e < 1e-5),
        "the RK4 oracle itself is not converged: {self_err:?}"
    );
    let err = errors(&result.peaks, &oracle);
    let hist = [
        history_error(&history.midspan_displacement, &solution.midspan),
        history_error(&history.acceleration, &solution.lead_acceleration),
    ];
    eprintln!(
        "{preset} (tail {tail} s) {scheme:?} vs RK4 (h = {step:e} s, {} steps): relative peak errors \
         beam {:.2e}, contact {:.2e}, midspan {:.2e}, acceleration {:.2e} \
         (RK4 h vs h/2: max {:.2e}); histories: midspan {:.2e}, acceleration {:.2e}; peaks {:?}",
        result.steps,
        err[0],
        err[1],
        err[2],
        err[3],
        self_err.iter().fold(0.0f64, |a, &b| a.max(b)),
        hist[0],
        hist[1],
        oracle
    );
    assert!(
        hist.iter().all(|&e| e < 1e-4),
        "{preset} {scheme:?}: histories differ from RK4 by {hist:?} of their peaks"
    );
    let names = ["beam", "contact", "midspan", "acceleration"];
    for (name, e) in names.iter().zip(err) {
        assert!(
            e < 1e-4,
            "{preset} {scheme:?}: {name} peak differs from RK4 by {e:e} ({:?} vs {oracle:?})",
            result.peaks
        );
    }
}

#[test]
fn fast_scheme_matches_rk4_on_paper_case() {
    check_against_rk4("uic60-soft", 0.0, Scheme::Fast);
}

#[test]
fn reference_scheme_matches_rk4_on_paper_case() {
    check_against_rk4("uic60-soft", 0.0, Scheme::Reference);
}

/// The vehicle leaves at t = 1 s and the beam rings on: exit handling.
#[test]
fn both_schemes_match_rk4_after_the_vehicle_leaves() {
    check_against_rk4("uic60-soft", 0.25, Scheme::Fast);
    check_against_rk4("uic60-soft", 0.25, Scheme::Reference);
}

/// Two oscillators 6 m apart: a trailing vehicle entering mid-run.
#[test]
fn both_schemes_match_rk4_with_two_vehicles() {
    check_scenario("two oscillators", two_oscillators(), 0.0, Scheme::Fast);
    check_scenario("two oscillators", two_oscillators(), 0.0, Scheme::Reference);
}

/// Both ends clamped (preset "uic60-clamped"): mode shapes with hyperbolic
/// terms and curvature at the contact point.
#[test]
fn both_schemes_match_rk4_on_a_clamped_beam() {
    check_against_rk4("uic60-clamped", 0.1, Scheme::Fast);
    check_against_rk4("uic60-clamped", 0.1, Scheme::Reference);
}

/// Beam and suspension damping (ζ_b = 0.02, ζ_v = 0.1: the c_v v̇ force and
/// the damping terms of both rows) and a second Maxwell branch with another τ.
#[test]
fn both_schemes_match_rk4_with_damping_and_two_branches() {
    let mut s = load_preset("uic60-soft").expect("embedded preset");
    s.beam.damping_ratio = 0.02;
    s.oscillator.as_mut().unwrap().damping_ratio = 0.1;
    s.foundation.maxwell.push(MaxwellBranch {
        stiffness: 0.2 * s.foundation.equilibrium_modulus,
        relaxation_time: 0.05,
    });
    check_scenario(
        "uic60-soft damped, 2 branches",
        s.clone(),
        0.1,
        Scheme::Fast,
    );
    check_scenario("uic60-soft damped, 2 branches", s, 0.1, Scheme::Reference);
}

/// Two vehicles on the other boundaries. On free and clamped-free ends the
/// beam moves where a vehicle enters or leaves, so this exercises keeping the
/// masses' absolute displacement and velocity continuous at the window's jumps.
#[test]
fn both_schemes_match_rk4_with_two_vehicles_on_other_boundaries() {
    for boundary in [
        Boundary::ClampedFree,
        Boundary::ClampedPinned,
        Boundary::FreeFree,
    ] {
        let mut s = two_oscillators();
        s.beam.boundary = boundary;
        let name = format!("two oscillators {}", boundary.short());
        check_scenario(&name, s.clone(), 0.1, Scheme::Fast);
        if boundary == Boundary::FreeFree {
            // The paper's scheme is second order; on the free-free beam its
            // acceleration error is 1.3e-4 of the peak at h = 1e-4 s, 3.2e-5 at
            // 5e-5 s and 8e-6 at 2.5e-5 s (measured), so it runs at 5e-5 s.
            check_with_step(&name, s, 0.1, Scheme::Reference, 5e-5, false);
        }
    }
}

/// The MSE model (Methods::Mse) against RK4 on the Kelvin-Voigt modal
/// equations with ω̃_i, ζ̃_i computed here.
#[test]
fn both_schemes_match_rk4_for_the_mse_model() {
    for scheme in [Scheme::Fast, Scheme::Reference] {
        let s = load_preset("uic60-soft").expect("embedded preset");
        check_with_step("uic60-soft MSE", s.clone(), 0.1, scheme, STEP, true);
        let mut s = two_oscillators();
        s.foundation.maxwell.push(MaxwellBranch {
            stiffness: 0.2 * s.foundation.equilibrium_modulus,
            relaxation_time: 0.05,
        });
        check_with_step(
            "two oscillators MSE, 2 branches",
            s,
            0.0,
            scheme,
            STEP,
            true,
        );
    }
}

/// A Kelvin-Voigt bed (K0 and a dashpot c = 9000 N s/m², no Maxwell branch)
/// and a Kelvin-Voigt dashpot beside the paper's branch: the dashpot's rate
/// c/ρA on every mode, for both schemes; and the MSE model of the pure
/// Kelvin-Voigt bed, whose ω̃_i and ζ̃_i (solved here) are the exact ones.
#[test]
fn both_schemes_match_rk4_on_kelvin_voigt_beds() {
    let mut kv = load_preset("uic60-soft").expect("embedded preset");
    kv.foundation.maxwell.clear();
    kv.foundation.damping = 9000.0;
    let mut both = load_preset("uic60-soft").expect("embedded preset");
    both.foundation.damping = 4000.0;
    for scheme in [Scheme::Fast, Scheme::Reference] {
        check_scenario("uic60-soft Kelvin-Voigt", kv.clone(), 0.1, scheme);
        check_scenario("uic60-soft SLS + dashpot", both.clone(), 0.0, scheme);
        check_with_step(
            "uic60-soft Kelvin-Voigt MSE",
            kv.clone(),
            0.0,
            scheme,
            STEP,
            true,
        );
    }
}

/// The largest law accepted: 32 Maxwell branches (τ log-spaced from 2 ms to
/// 2 s, K_k = 0.35 K0/32 each) beside a dashpot, both schemes against RK4 on
/// the same 32 internal variables per mode (the fast scheme at 12 modes).
#[test]
fn both_schemes_match_rk4_with_32_branches() {
    let mut s = load_preset("uic60-soft").expect("embedded preset");
    let k0 = s.foundation.equilibrium_modulus;
    s.foundation.damping = 3000.0;
    s.foundation.maxwell = (0..railvib::model::MAX_BRANCHES)
        .map(|k| railvib::model::MaxwellBranch {
            stiffness: 0.35 * k0 / 32.0,
            relaxation_time: 2e-3 * 1000f64.powf(k as f64 / 31.0),
        })
        .collect();
    assert_eq!(s.foundation.maxwell.len(), 32);
    check_scenario("uic60-soft, 32 branches", s.clone(), 0.0, Scheme::Fast);
    // The dense reference scheme costs O((m(2+N))³) a step: 2 modes and a
    // 2 ms step keep it inside its work budget.
    s.analysis.modes = 2;
    for scheme in [Scheme::Fast, Scheme::Reference] {
        check_with_step(
            "uic60-soft, 32 branches, 2 modes",
            s.clone(),
            0.0,
            scheme,
            2e-3,
            false,
        );
    }
}
