//! Oracle test: a second integrator written here, independent of railvib's
//! state-space assembly and exponential schemes.
//!
//! Classical fourth-order Runge-Kutta with a small fixed step integrates the
//! second-order equations of EQUATIONS.md §3–4 in the relative formulation,
//! with the simply supported mode shapes sin(iπx/L)·sqrt(2/(ρAL)) and the
//! frequencies sqrt(EJ(iπ/L)⁴/ρA + K0/ρA) computed here:
//!   q̈_i = −2ζ_bω_i q̇_i − ω_i² q_i + (k_v v + c_v v̇) φ_i(x_v) − (K1/ρA) λ_i,
//!   v̈   = g − 2ζ_vω_v v̇ − ω_v² v − Σ_i [φ_i q̈_i + 2φ′_i ẋ q̇_i + φ″_i ẋ² q_i],
//!   λ̇_i = q̇_i − λ_i/τ1,
//! starting from static equilibrium v = g/ω_v² with the beam at rest. The RK4
//! solution is checked against itself at half the step (so the oracle is
//! converged), then railvib's peaks — beam over 201 span points, under the
//! vehicle, at midspan, and the mass's absolute acceleration g − 2ζωv̇ − ω²v —
//! sampled at the same step points, must agree to 1e-4 relative, for both
//! schemes, on the paper's §6.4 case (preset "uic60-soft"), on the same case
//! with free vibration after the exit, and on two vehicles ("two-bogies").
//! The midspan and lead-acceleration histories must agree to 1e-4 of their peaks.

use railvib::dynamics::{Peaks, RunResult};
use railvib::{load_preset, run_scenario, Control, Methods, RunOptions, Scenario, Scheme};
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
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / scale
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
    zeta_b: f64,
    kappa: f64,
    tau: f64,
    vehicles: Vec<Vehicle>,
}

impl Problem {
    fn of(s: &Scenario) -> Problem {
        let rho_a = s.beam.density * s.beam.area;
        let ej = s.beam.youngs_modulus * s.beam.second_moment;
        let l = s.beam.length;
        let k0 = s.foundation.equilibrium_modulus;
        assert_eq!(s.foundation.maxwell.len(), 1);
        let branch = s.foundation.maxwell[0];
        let m = s.analysis.modes;
        let omega = (1..=m)
            .map(|i| (ej / rho_a * (i as f64 * PI / l).powi(4) + k0 / rho_a).sqrt())
            .collect();
        let vehicle = |offset: f64, mass: f64, w: f64, zeta: f64| Vehicle {
            offset,
            w,
            zeta,
            k: mass * w * w,
            c: 2.0 * zeta * w * mass,
        };
        let o = s.oscillator;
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
            zeta_b: s.beam.damping_ratio,
            kappa: branch.stiffness / rho_a,
            tau: branch.relaxation_time,
            vehicles,
        }
    }

    /// (φ, φ′, φ″) of mode i (1-based) at x.
    fn shape(&self, i: usize, x: f64) -> (f64, f64, f64) {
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

    /// State y = [v_k, v̇_k per vehicle | q_1…q_m | q̇_1…q̇_m | λ_1…λ_m].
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
                    .map(|i| if on[k] { self.shape(i, x) } else { (0.0, 0.0, 0.0) })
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
            qdd[i] = -2.0 * self.zeta_b * w * qd[i] - w * w * q[i] + load - self.kappa * lam[i];
            dy[base + i] = qd[i];
            dy[base + m + i] = qdd[i];
            dy[base + 2 * m + i] = qd[i] - lam[i] / self.tau;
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

    /// Peaks at the sample times `times` (which start at 0), each interval
    /// integrated with `sub` RK4 steps. The contact flags of a sample are
    /// those of the interval that ends there, as railvib records them.
    fn solve(&self, times: &[f64], sub: usize) -> Solution {
        let m = self.m;
        let nv = self.vehicles.len();
        let base = 2 * nv;
        let mut y = vec![0.0; base + 3 * m];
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
                let a = p.oscillator_acceleration_peak.as_mut().unwrap();
                *a = a.max(acc.abs());
                if k == 0 {
                    lead_acceleration.push(acc);
                }
            }
        };
        record(times[0], &self.contact(times[0], times[1]), &y);
        for w in times.windows(2) {
            let on = self.contact(w[0], w[1]);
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

fn run(s: &Scenario, scheme: Scheme) -> RunResult {
    let options = RunOptions {
        scheme,
        keep_history: true,
        ..RunOptions::default()
    };
    run_scenario(s, Methods::Exact, &options, Control::default())
        .expect("run")
        .exact
        .expect("exact result")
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

fn check_against_rk4(preset: &str, tail: f64, scheme: Scheme) {
    let mut s = load_preset(preset).expect("embedded preset");
    s.analysis.max_step = Some(STEP);
    s.analysis.tail = tail;
    let problem = Problem::of(&s);
    let result = run(&s, scheme);
    let history = result.history.as_ref().expect("history");
    let times = &history.time;
    assert_eq!(times.len(), result.steps + 1);
    assert!(result.dt <= STEP * (1.0 + 1e-12));

    let solution = problem.solve(times, 1);
    let oracle = solution.peaks;
    let finer = problem.solve(times, 2).peaks;
    let self_err = errors(&oracle, &finer);
    assert!(
        self_err.iter().all(|&e| e < 1e-7),
        "the RK4 oracle itself is not converged: {self_err:?}"
    );
    let err = errors(&result.peaks, &oracle);
    let hist = [
        history_error(&history.midspan_displacement, &solution.midspan),
        history_error(&history.acceleration, &solution.lead_acceleration),
    ];
    eprintln!(
        "{preset} (tail {tail} s) {scheme:?} vs RK4 (h = {STEP:e} s, {} steps): relative peak errors \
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
    check_against_rk4("two-bogies", 0.0, Scheme::Fast);
    check_against_rk4("two-bogies", 0.0, Scheme::Reference);
}
