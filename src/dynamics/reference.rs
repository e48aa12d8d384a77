//! The paper's single-step scheme (§4.2, after Muscolino), exactly, on the
//! dense state-space form of EQUATIONS.md §5 (relative formulation).
//!
//! State z = [v_k, v̇_k (each oscillator) | q_i, q̇_i (each mode) | λ_ib], ż = D(t) z + f(t).
//! On [t_n, t_n + Δt], with D_n = D(t_n + Δt/2) and the remainder
//! [D(t) − D_n] z + f taken linear in t:
//!   Θ = e^{D_nΔt}, L = Δt φ1(D_nΔt), Γ1 = Δt φ2(D_nΔt), Γ0 = L − Γ1,
//!   (I − Γ1 [D(t_{n+1}) − D_n]) z_{n+1} = Θ z_n + Γ0 ([D(t_n) − D_n] z_n + f_n) + Γ1 f_{n+1},
//! which for constant f is the paper's z_{n+1} = J_n{Θ + Γ0[D(t_n) − D_n]} z_n + J_n L f.
//!
//! The work is done in the similar coordinates z̃ = S z with S scaling q_i and
//! λ_ib by ω_i and v_k by ω_vk (EQUATIONS.md §6 numerical notes): the scheme is
//! invariant under the similarity, and ‖D̃Δt‖ ~ ω_mΔt instead of ω_m²Δt, which
//! saves squarings and digits.

use nalgebra::{DMatrix, DVector};

use super::lu::solve_in_place;
use super::model::{DynamicModel, modal_scale};
use super::phi::PhiWorkspace;
use super::response::VehicleSample;
use super::stepper::Stepper;
use crate::modal::ShapeValues;

/// Where each variable sits in the state, and its similarity scale.
struct Layout {
    /// Index of v_k in the state for oscillator vehicles.
    vehicle_state: Vec<Option<usize>>,
    mode_base: usize,
    lambda_base: usize,
    scale: Vec<f64>,
}

/// The paper's scheme on the dense (3m+2)-state system.
pub struct ReferenceStepper<'a> {
    model: &'a DynamicModel,
    layout: Layout,
    n: usize,
    z: DVector<f64>,
    d_start: DMatrix<f64>,
    d_mid: DMatrix<f64>,
    d_end: DMatrix<f64>,
    /// D(t_{n+1}) of the last step and the (time, window) it is for.
    d_end_saved: DMatrix<f64>,
    end_at: Option<(f64, u64)>,
    f_start: DVector<f64>,
    f_end: DVector<f64>,
    f_scratch: DVector<f64>,
    x: DMatrix<f64>,
    phi: PhiWorkspace,
    system: DMatrix<f64>,
    rhs: DVector<f64>,
    w: DVector<f64>,
    pivots: Vec<usize>,
    shapes: Vec<Vec<ShapeValues>>,
}

impl<'a> ReferenceStepper<'a> {
    /// The scheme at t = 0: every oscillator in static equilibrium, beam at rest.
    pub fn new(model: &'a DynamicModel) -> ReferenceStepper<'a> {
        let m = model.basis.len();
        let nb = model.branches.len();
        let mut vehicle_state = Vec::new();
        let mut next = 0;
        for v in &model.vehicles {
            if v.is_oscillator() {
                vehicle_state.push(Some(next));
                next += 2;
            } else {
                vehicle_state.push(None);
            }
        }
        let mode_base = next;
        let lambda_base = mode_base + 2 * m;
        let n = lambda_base + m * nb;
        let mut scale = vec![1.0; n];
        for (k, v) in model.vehicles.iter().enumerate() {
            if let Some(s) = vehicle_state[k] {
                scale[s] = v.frequency;
            }
        }
        for (i, md) in model.modes.iter().enumerate() {
            let w = modal_scale(md.omega, model);
            scale[mode_base + 2 * i] = w;
            for b in 0..nb {
                scale[lambda_base + i * nb + b] = w;
            }
        }
        let mut z = DVector::zeros(n);
        for (k, v) in model.vehicles.iter().enumerate() {
            if let Some(s) = vehicle_state[k] {
                z[s] = scale[s] * model.gravity / (v.frequency * v.frequency);
            }
        }
        ReferenceStepper {
            model,
            layout: Layout {
                vehicle_state,
                mode_base,
                lambda_base,
                scale,
            },
            n,
            z,
            d_start: DMatrix::zeros(n, n),
            d_mid: DMatrix::zeros(n, n),
            d_end: DMatrix::zeros(n, n),
            d_end_saved: DMatrix::zeros(n, n),
            end_at: None,
            f_start: DVector::zeros(n),
            f_end: DVector::zeros(n),
            f_scratch: DVector::zeros(n),
            x: DMatrix::zeros(n, n),
            phi: PhiWorkspace::new(n, 2),
            system: DMatrix::zeros(n, n),
            rhs: DVector::zeros(n),
            w: DVector::zeros(n),
            pivots: vec![0; n],
            shapes: vec![vec![ShapeValues::default(); m]; model.vehicles.len()],
        }
    }

    /// D̃(t) and f̃(t) (scaled) with the window flags `contact`.
    fn assemble(
        layout: &Layout,
        model: &DynamicModel,
        shapes: &mut [Vec<ShapeValues>],
        t: f64,
        contact: &[bool],
        d: &mut DMatrix<f64>,
        f: &mut DVector<f64>,
    ) {
        let (vehicle_state, mb, lb) = (&layout.vehicle_state, layout.mode_base, layout.lambda_base);
        let scale = &layout.scale;
        let nb = model.branches.len();
        let speed = model.speed;
        d.as_mut_slice().fill(0.0);
        f.as_mut_slice().fill(0.0);
        for (k, s) in shapes.iter_mut().enumerate() {
            if contact[k] {
                model.basis.eval_into(model.position(k, t), s);
            }
        }
        // Beam-foundation rows (q, q̇, λ) and the vehicles' forces on the modes.
        for (i, md) in model.modes.iter().enumerate() {
            let (q, qd) = (mb + 2 * i, mb + 2 * i + 1);
            d[(q, qd)] = 1.0;
            d[(qd, q)] = -md.omega * md.omega;
            d[(qd, qd)] = -2.0 * md.damping_ratio * md.omega;
            for (b, br) in model.branches.iter().enumerate() {
                let l = lb + i * nb + b;
                d[(qd, l)] = -br.kappa;
                d[(l, qd)] = 1.0;
                d[(l, l)] = -1.0 / br.tau;
            }
            for (k, v) in model.vehicles.iter().enumerate() {
                if !contact[k] {
                    continue;
                }
                let phi = shapes[k][i].phi;
                match vehicle_state[k] {
                    Some(s) => {
                        d[(qd, s)] += phi * v.stiffness;
                        d[(qd, s + 1)] += phi * v.damping;
                    }
                    None => f[qd] += phi * v.weight,
                }
            }
        }
        // Oscillator rows: v̈_j = g − ω²v − 2ζωv̇ − Υ_j Σ_i [φ_i q̈_i + 2φ'_i ẋ q̇_i + φ''_i ẋ² q_i],
        // with q̈_i replaced by its modal equation.
        for (j, v) in model.vehicles.iter().enumerate() {
            let Some(s) = vehicle_state[j] else { continue };
            d[(s, s + 1)] = 1.0;
            d[(s + 1, s)] = -v.frequency * v.frequency;
            d[(s + 1, s + 1)] = -2.0 * v.damping_ratio * v.frequency;
            f[s + 1] = model.gravity;
            if !contact[j] {
                continue;
            }
            for (i, md) in model.modes.iter().enumerate() {
                let sh = shapes[j][i];
                let (q, qd) = (mb + 2 * i, mb + 2 * i + 1);
                d[(s + 1, q)] += sh.phi * md.omega * md.omega - sh.curvature * speed * speed;
                d[(s + 1, qd)] +=
                    sh.phi * 2.0 * md.damping_ratio * md.omega - 2.0 * sh.slope * speed;
                for (b, br) in model.branches.iter().enumerate() {
                    d[(s + 1, lb + i * nb + b)] += sh.phi * br.kappa;
                }
            }
            for (k, vk) in model.vehicles.iter().enumerate() {
                if !contact[k] {
                    continue;
                }
                let overlap: f64 = shapes[j]
                    .iter()
                    .zip(&shapes[k])
                    .map(|(a, b)| a.phi * b.phi)
                    .sum();
                match vehicle_state[k] {
                    Some(sk) => {
                        d[(s + 1, sk)] -= overlap * vk.stiffness;
                        d[(s + 1, sk + 1)] -= overlap * vk.damping;
                    }
                    None => f[s + 1] -= overlap * vk.weight,
                }
            }
        }
        // Similarity scaling D̃ = S D S⁻¹, f̃ = S f.
        let n = scale.len();
        for (column, s_c) in d.as_mut_slice().chunks_exact_mut(n).zip(scale) {
            let inv = 1.0 / s_c;
            for (e, s_r) in column.iter_mut().zip(scale) {
                *e *= s_r * inv;
            }
        }
        for (e, s) in f.as_mut_slice().iter_mut().zip(scale) {
            *e *= s;
        }
    }
}

/// The window flags as a bit set (up to 64 vehicles; the limit is lower).
fn contact_key(contact: &[bool]) -> u64 {
    contact
        .iter()
        .enumerate()
        .fold(0, |k, (i, &c)| k | (u64::from(c) << i))
}

/// out = a · X · S for a dense X and an S that is mostly zeros (here the
/// change of D over half a step: the oscillator rows and columns only). The
/// same product as a dense gemm, skipping the zero terms.
fn sparse_product(out: &mut DMatrix<f64>, a: f64, x: &DMatrix<f64>, s: &DMatrix<f64>) {
    let n = x.nrows();
    out.as_mut_slice().fill(0.0);
    let xs = x.as_slice();
    for (out_col, s_col) in out
        .as_mut_slice()
        .chunks_exact_mut(n)
        .zip(s.as_slice().chunks_exact(n))
    {
        for (r, &src) in s_col.iter().enumerate() {
            if src != 0.0 {
                let k = a * src;
                for (o, xv) in out_col.iter_mut().zip(&xs[r * n..(r + 1) * n]) {
                    *o += k * xv;
                }
            }
        }
    }
}

impl Stepper for ReferenceStepper<'_> {
    fn step(&mut self, t: f64, h: f64, contact: &[bool]) -> bool {
        let (l, m, sh) = (&self.layout, self.model, &mut self.shapes);
        // D(t_n) is the last step's D(t_{n+1}) unless the window changed in between.
        if self.end_at.is_some_and(|(at, key)| {
            super::stepper::same_time(at, t) && key == contact_key(contact)
        }) {
            std::mem::swap(&mut self.d_start, &mut self.d_end_saved);
            std::mem::swap(&mut self.f_start, &mut self.f_end);
        } else {
            Self::assemble(l, m, sh, t, contact, &mut self.d_start, &mut self.f_start);
        }
        Self::assemble(
            l,
            m,
            sh,
            t + 0.5 * h,
            contact,
            &mut self.d_mid,
            &mut self.f_scratch,
        );
        Self::assemble(l, m, sh, t + h, contact, &mut self.d_end, &mut self.f_end);

        self.x.copy_from(&self.d_mid);
        self.x.scale_mut(h);
        self.phi.compute(&self.x);
        let [theta, phi1, phi2] = &self.phi.phi[..] else {
            unreachable!("the workspace holds φ0, φ1, φ2")
        };

        // w = [D(t_n) − D_n] z_n + f_n
        self.d_start -= &self.d_mid;
        self.w.copy_from(&self.f_start);
        self.w.gemv(1.0, &self.d_start, &self.z, 1.0);
        // rhs = Θ z + Γ0 w + Γ1 f_{n+1},  Γ0 = h(φ1 − φ2), Γ1 = h φ2
        self.rhs.gemv(1.0, theta, &self.z, 0.0);
        self.rhs.gemv(h, phi1, &self.w, 1.0);
        self.rhs.gemv(-h, phi2, &self.w, 1.0);
        self.rhs.gemv(h, phi2, &self.f_end, 1.0);
        // (I − Γ1 [D(t_{n+1}) − D_n]) z_{n+1} = rhs. D(t_{n+1}) is kept for the next step.
        self.d_end_saved.copy_from(&self.d_end);
        self.end_at = Some((t + h, contact_key(contact)));
        self.d_end -= &self.d_mid;
        sparse_product(&mut self.system, -h, phi2, &self.d_end);
        for i in 0..self.n {
            self.system[(i, i)] += 1.0;
        }
        if !solve_in_place(&mut self.system, &mut self.rhs, &mut self.pivots) {
            return false;
        }
        std::mem::swap(&mut self.z, &mut self.rhs);
        true
    }

    fn change_contact(&mut self, _t: f64, _before: &[bool], _after: &[bool]) {
        // The state holds v and v̇ themselves: they stay continuous.
    }

    fn sample(&self, t: f64, contact: &[bool], q: &mut [f64], vehicles: &mut [VehicleSample]) {
        let model = self.model;
        let layout = &self.layout;
        for (i, qi) in q.iter_mut().enumerate() {
            let k = layout.mode_base + 2 * i;
            *qi = self.z[k] / layout.scale[k];
        }
        for (k, v) in model.vehicles.iter().enumerate() {
            let x = model.position(k, t);
            let u = if contact[k] {
                model.basis.displacement(x, q)
            } else {
                0.0
            };
            let (acceleration, force) = match layout.vehicle_state[k] {
                Some(s) => {
                    let (rel, rel_v) = (self.z[s] / layout.scale[s], self.z[s + 1]);
                    let a = model.gravity
                        - 2.0 * v.damping_ratio * v.frequency * rel_v
                        - v.frequency * v.frequency * rel;
                    (Some(a), v.stiffness * rel + v.damping * rel_v)
                }
                None => (None, v.weight),
            };
            vehicles[k] = VehicleSample {
                position: x,
                in_contact: contact[k],
                contact_displacement: u,
                acceleration,
                contact_force: if contact[k] { force } else { 0.0 },
            };
        }
    }
}
