//! A structured scheme whose per-step work grows linearly with the modes.
//!
//! Absolute formulation of the vehicle (after Muscolino, Palmeri & Sofi 2009):
//! each oscillator carries its mass's absolute displacement w_k = v_k + Υ_k u(x_k)
//! and velocity ẇ_k. The system then reads
//!   y' = A y + f + Σ_k β_k(t) F_k(t),
//! where A is block-diagonal and constant — a free mass [[0,1],[0,0]] per
//! oscillator and one (2+N)×(2+N) block per mode (q_i, q̇_i, λ_i1…λ_iN) — f puts g
//! on each ẇ_k, β_k = −e_{ẇ_k}/m_k + Υ_k Σ_i φ_i(x_k) e_{q̇_i}, and the only
//! coupling is the scalar contact force of each vehicle,
//!   F_k = k_k (w_k − Υ_k u(x_k)) + c_k (ẇ_k − Υ_k du/dt(x_k)),  du/dt = Σ φ_i q̇_i + φ'_i ẋ q_i,
//! (or F_k = m_k g for a moving force).
//!
//! Step: variation of constants with G(s) = Σ_k β_k F_k interpolated by a
//! quadratic through s = 0, h/2, h (exponential Lobatto IIIA collocation,
//! order 4; the block-diagonal part is integrated exactly):
//!   y(s_j) = e^{A s_j} y_n + s_j φ1(A s_j) f + Σ_l W_jl G(s_l),
//!   W_2l = h{φ1 − 3φ2 + 4φ3, 4φ2 − 8φ3, −φ2 + 4φ3}(Ah),
//!   W_1l = h{φ1/2 − 3φ2/4 + φ3/2, φ2 − φ3, −φ2/4 + φ3/2}(Ah/2).
//! The unknowns are the contact forces F_k(h/2), F_k(h): a 2K×2K solve for K
//! oscillators. The block exponentials are computed once per step length.
//!
//! Where a vehicle enters or leaves, w_k is re-based so that v_k and v̇_k stay
//! continuous, as in the paper's relative formulation.

use nalgebra::{DMatrix, DVector};

use super::lu::solve_in_place;
use super::model::DynamicModel;
use super::phi::PhiWorkspace;
use super::response::VehicleSample;
use super::stepper::Stepper;
use crate::modal::ShapeValues;

/// Precomputed block operators for one step length.
#[derive(Debug, Clone, Default)]
struct BlockOperators {
    /// Step length they are for.
    h: f64,
    /// e^{A_i h}, row-major b×b per mode.
    e_full: Vec<f64>,
    /// Rows q, q̇ of e^{A_i h/2}, row-major 2×b per mode.
    e_half: Vec<f64>,
    /// q̇-column of W_2l, b entries per (mode, l).
    w_end: Vec<f64>,
    /// Rows q, q̇ of the q̇-column of W_1l, 2 entries per (mode, l).
    w_mid: Vec<f64>,
    /// ẇ-column of W_jl for the free mass: [j][l] → (w, ẇ) entries.
    w_mass: [[[f64; 2]; 3]; 3],
}

/// The structured exponential collocation scheme.
pub struct FastStepper<'a> {
    model: &'a DynamicModel,
    /// Block size 2 + N.
    b: usize,
    /// Oscillator index (0..K) of each vehicle, None for forces.
    oscillator: Vec<Option<usize>>,
    /// (w, ẇ) per oscillator.
    mass_state: Vec<[f64; 2]>,
    /// Mode blocks, b per mode.
    modes: Vec<f64>,
    next_modes: Vec<f64>,
    ops: BlockOperators,
    /// φ, φ' at the three nodes: index (vehicle·3 + node)·m + mode.
    shapes: Vec<ShapeValues>,
    /// Time the node-2 shapes are for.
    shapes_time: f64,
    /// Unknown contact forces and their system.
    system: DMatrix<f64>,
    rhs: DVector<f64>,
    pivots: Vec<usize>,
    /// F_k at the three nodes, per vehicle.
    forces: Vec<[f64; 3]>,
    /// Known parts at nodes 1 and 2 of (w, ẇ) per oscillator.
    mass_known: Vec<[[f64; 2]; 2]>,
    /// Known (q, q̇) at node 1 per mode.
    mode_mid: Vec<[f64; 2]>,
}

/// Row-major copy of a small matrix with the similarity S⁻¹ X̃ S undone.
fn unscale_into(m: &DMatrix<f64>, scale: &[f64], out: &mut [f64]) {
    let b = m.nrows();
    for r in 0..b {
        for c in 0..b {
            out[r * b + c] = m[(r, c)] * scale[c] / scale[r];
        }
    }
}

impl<'a> FastStepper<'a> {
    /// The scheme at t = 0: every oscillator in static equilibrium, beam at rest.
    pub fn new(model: &'a DynamicModel) -> FastStepper<'a> {
        let m = model.basis.len();
        let b = 2 + model.branches.len();
        let mut oscillator = Vec::new();
        let mut mass_state = Vec::new();
        for v in &model.vehicles {
            if v.is_oscillator() {
                oscillator.push(Some(mass_state.len()));
                // Static equilibrium v = g/ω², and w = v since the beam is at rest.
                mass_state.push([model.gravity / (v.frequency * v.frequency), 0.0]);
            } else {
                oscillator.push(None);
            }
        }
        let k = mass_state.len();
        let nv = model.vehicles.len();
        let mut s = FastStepper {
            model,
            b,
            oscillator,
            mass_state,
            modes: vec![0.0; m * b],
            next_modes: vec![0.0; m * b],
            ops: BlockOperators::default(),
            shapes: vec![ShapeValues::default(); nv * 3 * m],
            shapes_time: f64::NAN,
            system: DMatrix::zeros(2 * k, 2 * k),
            rhs: DVector::zeros(2 * k),
            pivots: vec![0; 2 * k],
            forces: vec![[0.0; 3]; nv],
            mass_known: vec![[[0.0; 2]; 2]; k],
            mode_mid: vec![[0.0; 2]; m],
        };
        s.eval_shapes(0.0, 2);
        s
    }

    fn eval_shapes(&mut self, t: f64, node: usize) {
        let m = self.model.basis.len();
        for k in 0..self.model.vehicles.len() {
            let x = self.model.position(k, t);
            let start = (k * 3 + node) * m;
            self.model.basis.eval_into(x, &mut self.shapes[start..start + m]);
        }
        if node == 2 {
            self.shapes_time = t;
        }
    }

    fn shape(&self, vehicle: usize, node: usize, mode: usize) -> ShapeValues {
        let m = self.model.basis.len();
        self.shapes[(vehicle * 3 + node) * m + mode]
    }

    /// Compute the block operators for step length `h`.
    fn prepare(&mut self, h: f64) {
        let model = self.model;
        let b = self.b;
        let m = model.basis.len();
        let mut ops = BlockOperators {
            h,
            e_full: vec![0.0; m * b * b],
            e_half: vec![0.0; m * 2 * b],
            w_end: vec![0.0; m * 3 * b],
            w_mid: vec![0.0; m * 3 * 2],
            w_mass: [[[0.0; 2]; 3]; 3],
        };
        let mut work = PhiWorkspace::new(b, 3);
        let mut block = DMatrix::zeros(b, b);
        let mut scale = vec![1.0; b];
        let mut tmp = vec![0.0; b * b];
        // W combinations: rows = l, entries = coefficients of (φ1, φ2, φ3).
        const END: [[f64; 3]; 3] = [[1.0, -3.0, 4.0], [0.0, 4.0, -8.0], [0.0, -1.0, 4.0]];
        const MID: [[f64; 3]; 3] = [[0.5, -0.75, 0.5], [0.0, 1.0, -1.0], [0.0, -0.25, 0.5]];
        for (i, md) in model.modes.iter().enumerate() {
            let w = if md.omega > 0.0 { md.omega } else { 1.0 };
            scale[0] = w;
            scale[1] = 1.0;
            for s in scale.iter_mut().skip(2) {
                *s = w;
            }
            // Scaled block: q̃ = ωq, q̇, λ̃ = ωλ.
            block.fill(0.0);
            block[(0, 1)] = w;
            block[(1, 0)] = -md.omega * md.omega / w;
            block[(1, 1)] = -2.0 * md.damping_ratio * md.omega;
            for (bi, br) in model.branches.iter().enumerate() {
                block[(1, 2 + bi)] = -br.kappa / w;
                block[(2 + bi, 1)] = w;
                block[(2 + bi, 2 + bi)] = -1.0 / br.tau;
            }
            for (node, step) in [(2usize, h), (1usize, 0.5 * h)] {
                work.compute(&(&block * step));
                unscale_into(&work.phi[0], &scale, &mut tmp);
                if node == 2 {
                    ops.e_full[i * b * b..(i + 1) * b * b].copy_from_slice(&tmp);
                } else {
                    ops.e_half[i * 2 * b..(i + 1) * 2 * b].copy_from_slice(&tmp[..2 * b]);
                }
                let coeffs = if node == 2 { &END } else { &MID };
                for (l, c) in coeffs.iter().enumerate() {
                    // q̇-column (index 1) of h Σ c_k φ_k, unscaled: entry r = φ̃(r,1)·s_1/s_r.
                    for r in 0..b {
                        let v = h * (c[0] * work.phi[1][(r, 1)]
                            + c[1] * work.phi[2][(r, 1)]
                            + c[2] * work.phi[3][(r, 1)])
                            * scale[1]
                            / scale[r];
                        if node == 2 {
                            ops.w_end[(i * 3 + l) * b + r] = v;
                        } else if r < 2 {
                            ops.w_mid[(i * 3 + l) * 2 + r] = v;
                        }
                    }
                }
            }
        }
        // Free mass A = [[0,1],[0,0]]: φ_k(As) = I/k! + As/(k+1)!, so the ẇ-column
        // of W_jl is s_j-weighted sums of (s/(k+1)!, 1/k!).
        let fact = [1.0, 1.0, 2.0, 6.0, 24.0];
        for (j, (coeffs, s)) in [(&MID, 0.5 * h), (&END, h)].into_iter().enumerate() {
            for (l, c) in coeffs.iter().enumerate() {
                let mut col = [0.0; 2];
                for (kk, ck) in c.iter().enumerate() {
                    let k = kk + 1;
                    col[0] += ck * s / fact[k + 1];
                    col[1] += ck / fact[k];
                }
                ops.w_mass[j + 1][l] = [h * col[0], h * col[1]];
            }
        }
        self.ops = ops;
    }

    /// F_k from the current state at node 0 with the step's flags.
    fn contact_force_now(&self, k: usize, contact: bool) -> f64 {
        let v = &self.model.vehicles[k];
        let Some(o) = self.oscillator[k] else {
            return v.weight;
        };
        let [w, wd] = self.mass_state[o];
        if !contact {
            return v.stiffness * w + v.damping * wd;
        }
        let (u, ud) = self.contact_kinematics(k, 0, &self.modes);
        v.stiffness * (w - u) + v.damping * (wd - ud)
    }

    /// u and du/dt under vehicle k at `node` for mode blocks `y`.
    fn contact_kinematics(&self, k: usize, node: usize, y: &[f64]) -> (f64, f64) {
        let b = self.b;
        let speed = self.model.speed;
        let (mut u, mut ud) = (0.0, 0.0);
        for i in 0..self.model.basis.len() {
            let sh = self.shape(k, node, i);
            let (q, qd) = (y[i * b], y[i * b + 1]);
            u += sh.phi * q;
            ud += sh.phi * qd + sh.slope * speed * q;
        }
        (u, ud)
    }

    /// a(k,j; k',l) = c_k(s_j)ᵀ W_jl β_k'(s_l): the force at node j of vehicle k
    /// produced by a unit force of vehicle k' at node l.
    fn influence(&self, k: usize, j: usize, kp: usize, l: usize, contact: &[bool]) -> f64 {
        let model = self.model;
        let vk = &model.vehicles[k];
        let mut a = 0.0;
        if k == kp {
            let wm = self.ops.w_mass[j][l];
            a -= (vk.stiffness * wm[0] + vk.damping * wm[1]) / vk.mass;
        }
        if contact[k] && contact[kp] {
            let speed = model.speed;
            let mut sum = 0.0;
            for i in 0..model.basis.len() {
                let shk = self.shape(k, j, i);
                let phip = self.shape(kp, l, i).phi;
                let cq = vk.stiffness * shk.phi + vk.damping * speed * shk.slope;
                let cqd = vk.damping * shk.phi;
                let (wq, wqd) = if j == 2 {
                    let base = (i * 3 + l) * self.b;
                    (self.ops.w_end[base], self.ops.w_end[base + 1])
                } else {
                    let base = (i * 3 + l) * 2;
                    (self.ops.w_mid[base], self.ops.w_mid[base + 1])
                };
                sum += phip * (cq * wq + cqd * wqd);
            }
            a -= sum;
        }
        a
    }
}

impl Stepper for FastStepper<'_> {
    fn step(&mut self, t: f64, h: f64, contact: &[bool]) -> bool {
        if (self.ops.h - h).abs() > 1e-14 * h {
            self.prepare(h);
        }
        let model = self.model;
        let m = model.basis.len();
        let b = self.b;
        let nv = model.vehicles.len();
        let g = model.gravity;

        // Shapes at the nodes: node 0 is the last step's node 2.
        if self.shapes_time != t {
            self.eval_shapes(t, 2);
        }
        self.step_shapes_to_node0();
        self.eval_shapes(t + 0.5 * h, 1);
        self.eval_shapes(t + h, 2);

        // Forces at node 0, and known parts at nodes 1, 2.
        for k in 0..nv {
            self.forces[k][0] = self.contact_force_now(k, contact[k]);
            if self.oscillator[k].is_none() {
                self.forces[k][1] = model.vehicles[k].weight;
                self.forces[k][2] = model.vehicles[k].weight;
            }
        }
        for (o, st) in self.mass_state.iter().enumerate() {
            let [w, wd] = *st;
            let hh = 0.5 * h;
            self.mass_known[o] = [
                [w + hh * wd + 0.5 * g * hh * hh, wd + g * hh],
                [w + h * wd + 0.5 * g * h * h, wd + g * h],
            ];
        }
        for i in 0..m {
            let y = &self.modes[i * b..(i + 1) * b];
            let eh = &self.ops.e_half[i * 2 * b..(i + 1) * 2 * b];
            let ef = &self.ops.e_full[i * b * b..(i + 1) * b * b];
            self.mode_mid[i] = [
                eh[..b].iter().zip(y).map(|(a, c)| a * c).sum(),
                eh[b..].iter().zip(y).map(|(a, c)| a * c).sum(),
            ];
            for r in 0..b {
                self.next_modes[i * b + r] =
                    ef[r * b..(r + 1) * b].iter().zip(y).map(|(a, c)| a * c).sum();
            }
        }

        // The 2K×2K system for F_k(s_1), F_k(s_2) of the oscillators.
        if !self.mass_state.is_empty() {
            let speed = model.speed;
            for k in 0..nv {
                let Some(o) = self.oscillator[k] else { continue };
                let vk = &model.vehicles[k];
                for j in 1..=2 {
                    let row = 2 * o + (j - 1);
                    // c_k(s_j)ᵀ (known part of y(s_j)).
                    let [kw, kwd] = self.mass_known[o][j - 1];
                    let mut known = vk.stiffness * kw + vk.damping * kwd;
                    if contact[k] {
                        for i in 0..m {
                            let sh = self.shape(k, j, i);
                            let (q, qd) = if j == 2 {
                                (self.next_modes[i * b], self.next_modes[i * b + 1])
                            } else {
                                (self.mode_mid[i][0], self.mode_mid[i][1])
                            };
                            known -= (vk.stiffness * sh.phi + vk.damping * speed * sh.slope) * q
                                + vk.damping * sh.phi * qd;
                        }
                    }
                    for kp in 0..nv {
                        known += self.influence(k, j, kp, 0, contact) * self.forces[kp][0];
                        for l in 1..=2 {
                            let a = self.influence(k, j, kp, l, contact);
                            match self.oscillator[kp] {
                                Some(op) => self.system[(row, 2 * op + (l - 1))] = -a,
                                None => known += a * self.forces[kp][l],
                            }
                        }
                    }
                    self.system[(row, row)] += 1.0;
                    self.rhs[row] = known;
                }
            }
            if !solve_in_place(&mut self.system, &mut self.rhs, &mut self.pivots) {
                return false;
            }
            for k in 0..nv {
                if let Some(o) = self.oscillator[k] {
                    self.forces[k][1] = self.rhs[2 * o];
                    self.forces[k][2] = self.rhs[2 * o + 1];
                }
            }
        }

        // y(h) = known + Σ_l W_2l G(s_l).
        for i in 0..m {
            for l in 0..3 {
                let mut gil = 0.0;
                for k in 0..nv {
                    if contact[k] {
                        gil += self.shape(k, l, i).phi * self.forces[k][l];
                    }
                }
                if gil != 0.0 {
                    let w = &self.ops.w_end[(i * 3 + l) * b..(i * 3 + l + 1) * b];
                    for r in 0..b {
                        self.next_modes[i * b + r] += gil * w[r];
                    }
                }
            }
        }
        std::mem::swap(&mut self.modes, &mut self.next_modes);
        for k in 0..nv {
            let Some(o) = self.oscillator[k] else { continue };
            let mass = model.vehicles[k].mass;
            let mut next = self.mass_known[o][1];
            for l in 0..3 {
                let wm = self.ops.w_mass[2][l];
                next[0] -= self.forces[k][l] / mass * wm[0];
                next[1] -= self.forces[k][l] / mass * wm[1];
            }
            self.mass_state[o] = next;
        }
        self.modes.iter().all(|v| v.is_finite())
    }

    fn change_contact(&mut self, t: f64, before: &[bool], after: &[bool]) {
        if self.shapes_time != t {
            self.eval_shapes(t, 2);
        }
        for k in 0..self.model.vehicles.len() {
            let Some(o) = self.oscillator[k] else { continue };
            if before[k] == after[k] {
                continue;
            }
            let (u, ud) = self.contact_kinematics(k, 2, &self.modes);
            let sign = if after[k] { 1.0 } else { -1.0 };
            self.mass_state[o][0] += sign * u;
            self.mass_state[o][1] += sign * ud;
        }
    }

    fn sample(&self, t: f64, contact: &[bool], q: &mut [f64], vehicles: &mut [VehicleSample]) {
        let model = self.model;
        for (i, qi) in q.iter_mut().enumerate() {
            *qi = self.modes[i * self.b];
        }
        for (k, v) in model.vehicles.iter().enumerate() {
            let (u, ud) = if contact[k] {
                self.contact_kinematics(k, 2, &self.modes)
            } else {
                (0.0, 0.0)
            };
            let (acceleration, force) = match self.oscillator[k] {
                Some(o) => {
                    let [w, wd] = self.mass_state[o];
                    let f = v.stiffness * (w - u) + v.damping * (wd - ud);
                    (Some(model.gravity - f / v.mass), f)
                }
                None => (None, v.weight),
            };
            vehicles[k] = VehicleSample {
                position: model.position(k, t),
                in_contact: contact[k],
                contact_displacement: u,
                acceleration,
                contact_force: if contact[k] { force } else { 0.0 },
            };
        }
    }
}

impl FastStepper<'_> {
    fn step_shapes_to_node0(&mut self) {
        let m = self.model.basis.len();
        for k in 0..self.model.vehicles.len() {
            let (from, to) = ((k * 3 + 2) * m, (k * 3) * m);
            self.shapes.copy_within(from..from + m, to);
        }
    }
}
