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
use super::model::{DynamicModel, modal_scale};
use super::phi::PhiWorkspace;
use super::response::VehicleSample;
use super::stepper::Stepper;
use crate::modal::ShapeValues;

/// W combinations of (φ1, φ2, φ3) for the end node: l = 0, 1, 2 (× h, at Ah).
const END: [[f64; 3]; 3] = [[1.0, -3.0, 4.0], [0.0, 4.0, -8.0], [0.0, -1.0, 4.0]];
/// … and for the midpoint (× h, at Ah/2).
const MID: [[f64; 3]; 3] = [[0.5, -0.75, 0.5], [0.0, 1.0, -1.0], [0.0, -0.25, 0.5]];

/// Precomputed block operators for one step length.
#[derive(Debug, Clone, Default)]
struct BlockOperators {
    /// Step length they are for.
    h: f64,
    /// e^{A_i h}, row-major b×b per mode.
    e_full: Vec<f64>,
    /// Rows q, q̇ of e^{A_i h/2}, row-major 2×b per mode.
    e_half: Vec<f64>,
    /// q̇-column of W_2l: index (l·m + i)·b + row.
    w_end: Vec<f64>,
    /// q-row and q̇-row entries of the q̇-column of W_jl, per mode: [j][l][i].
    w_q: [[Vec<f64>; 3]; 3],
    w_qd: [[Vec<f64>; 3]; 3],
    /// ẇ-column of W_jl for the free mass: [j][l] → (w, ẇ) entries.
    w_mass: [[[f64; 2]; 3]; 3],
}

/// The structured exponential collocation scheme.
pub struct FastStepper<'a> {
    model: &'a DynamicModel,
    m: usize,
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
    /// Unmasked shapes at the last step's end, per vehicle, and their time.
    shape_end: Vec<ShapeValues>,
    shape_end_time: f64,
    scratch: Vec<ShapeValues>,
    /// Υ_k φ_i(x_k(s_l)) and Υ_k ẋ φ'_i(x_k(s_l)): index (k·3 + l)·m + i.
    phi: Vec<f64>,
    dphi: Vec<f64>,
    /// Known (q, q̇) at nodes 1 and 2: [node-1][i].
    known_q: [Vec<f64>; 2],
    known_qd: [Vec<f64>; 2],
    /// Known (w, ẇ) at nodes 1, 2 per oscillator.
    mass_known: Vec<[[f64; 2]; 2]>,
    /// F_k at the three nodes, per vehicle.
    forces: Vec<[f64; 3]>,
    system: DMatrix<f64>,
    rhs: DVector<f64>,
    pivots: Vec<usize>,
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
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
            m,
            b,
            oscillator,
            mass_state,
            modes: vec![0.0; m * b],
            next_modes: vec![0.0; m * b],
            ops: BlockOperators::default(),
            shape_end: vec![ShapeValues::default(); nv * m],
            shape_end_time: f64::NAN,
            scratch: vec![ShapeValues::default(); m],
            phi: vec![0.0; nv * 3 * m],
            dphi: vec![0.0; nv * 3 * m],
            known_q: [vec![0.0; m], vec![0.0; m]],
            known_qd: [vec![0.0; m], vec![0.0; m]],
            mass_known: vec![[[0.0; 2]; 2]; k],
            forces: vec![[0.0; 3]; nv],
            system: DMatrix::zeros(2 * k, 2 * k),
            rhs: DVector::zeros(2 * k),
            pivots: vec![0; 2 * k],
        };
        s.eval_end_shapes(0.0);
        s
    }

    /// Unmasked shapes of every vehicle at `t` into `shape_end`.
    fn eval_end_shapes(&mut self, t: f64) {
        let m = self.m;
        for k in 0..self.model.vehicles.len() {
            let x = self.model.position(k, t);
            self.model
                .basis
                .eval_into(x, &mut self.shape_end[k * m..(k + 1) * m]);
        }
        self.shape_end_time = t;
    }

    /// Write Υ_k φ and Υ_k ẋ φ' of node `node` from `shapes` (or zeros off the span).
    fn mask_into(
        phi: &mut [f64],
        dphi: &mut [f64],
        shapes: &[ShapeValues],
        contact: bool,
        speed: f64,
    ) {
        if contact {
            for ((p, d), s) in phi.iter_mut().zip(dphi.iter_mut()).zip(shapes) {
                *p = s.phi;
                *d = speed * s.slope;
            }
        } else {
            phi.fill(0.0);
            dphi.fill(0.0);
        }
    }

    /// Fill `phi`/`dphi` for the three nodes of the step from t to t + h.
    fn node_shapes(&mut self, t: f64, h: f64, contact: &[bool]) {
        let (m, speed) = (self.m, self.model.speed);
        if !super::stepper::same_time(self.shape_end_time, t) {
            self.eval_end_shapes(t);
        }
        for (k, &on) in contact.iter().enumerate() {
            let at = |l: usize| (k * 3 + l) * m..(k * 3 + l + 1) * m;
            let end = &self.shape_end[k * m..(k + 1) * m];
            Self::mask_into(&mut self.phi[at(0)], &mut self.dphi[at(0)], end, on, speed);
            // Off the span the node is masked to zero: no shapes to evaluate.
            if on {
                self.model
                    .basis
                    .eval_into(self.model.position(k, t + 0.5 * h), &mut self.scratch);
            }
            Self::mask_into(
                &mut self.phi[at(1)],
                &mut self.dphi[at(1)],
                &self.scratch,
                on,
                speed,
            );
        }
        self.eval_end_shapes(t + h);
        for (k, &on) in contact.iter().enumerate() {
            let at = (k * 3 + 2) * m..(k * 3 + 3) * m;
            let end = &self.shape_end[k * m..(k + 1) * m];
            Self::mask_into(
                &mut self.phi[at.clone()],
                &mut self.dphi[at],
                end,
                on,
                speed,
            );
        }
    }

    fn node(&self, k: usize, l: usize) -> std::ops::Range<usize> {
        (k * 3 + l) * self.m..(k * 3 + l + 1) * self.m
    }

    /// Compute the block operators for step length `h`.
    fn prepare(&mut self, h: f64) {
        let model = self.model;
        let (b, m) = (self.b, self.m);
        let zeros = || [vec![0.0; m], vec![0.0; m], vec![0.0; m]];
        let mut ops = BlockOperators {
            h,
            e_full: vec![0.0; m * b * b],
            e_half: vec![0.0; m * 2 * b],
            w_end: vec![0.0; 3 * m * b],
            w_q: [zeros(), zeros(), zeros()],
            w_qd: [zeros(), zeros(), zeros()],
            w_mass: [[[0.0; 2]; 3]; 3],
        };
        let mut work = PhiWorkspace::new(b, 3);
        let mut block = DMatrix::zeros(b, b);
        let mut scale = vec![1.0; b];
        for (i, md) in model.modes.iter().enumerate() {
            // Scaled block (q̃ = ωq, q̇, λ̃ = ωλ) so the norm is ~ωh, not ω²h.
            let w = modal_scale(md.omega, model);
            scale.fill(w);
            scale[1] = 1.0;
            block.fill(0.0);
            block[(0, 1)] = w;
            block[(1, 0)] = -md.omega * md.omega / w;
            block[(1, 1)] = -2.0 * md.damping_ratio * md.omega;
            for (bi, br) in model.branches.iter().enumerate() {
                block[(1, 2 + bi)] = -br.kappa / w;
                block[(2 + bi, 1)] = w;
                block[(2 + bi, 2 + bi)] = -1.0 / br.tau;
            }
            // Unscaled entry (r, c) of φ_k(X) is φ_k(X̃)(r, c)·s_c/s_r.
            let unscaled =
                |mat: &DMatrix<f64>, r: usize, c: usize| mat[(r, c)] * scale[c] / scale[r];
            for (j, step, coeffs) in [(2usize, h, &END), (1usize, 0.5 * h, &MID)] {
                work.compute(&(&block * step));
                for r in 0..b {
                    for c in 0..b {
                        let e = unscaled(&work.phi[0], r, c);
                        if j == 2 {
                            ops.e_full[(i * b + r) * b + c] = e;
                        } else if r < 2 {
                            ops.e_half[(i * 2 + r) * b + c] = e;
                        }
                    }
                }
                for (l, cf) in coeffs.iter().enumerate() {
                    let column = |r: usize| {
                        h * (cf[0] * unscaled(&work.phi[1], r, 1)
                            + cf[1] * unscaled(&work.phi[2], r, 1)
                            + cf[2] * unscaled(&work.phi[3], r, 1))
                    };
                    ops.w_q[j][l][i] = column(0);
                    ops.w_qd[j][l][i] = column(1);
                    if j == 2 {
                        for r in 0..b {
                            ops.w_end[(l * m + i) * b + r] = column(r);
                        }
                    }
                }
            }
        }
        // Free mass A = [[0,1],[0,0]]: φ_k(As) = I/k! + As/(k+1)!, so the ẇ-column
        // of φ_k(As) is (s/(k+1)!, 1/k!).
        let fact = [1.0, 1.0, 2.0, 6.0, 24.0];
        for (j, s, coeffs) in [(1usize, 0.5 * h, &MID), (2usize, h, &END)] {
            for (l, cf) in coeffs.iter().enumerate() {
                let mut col = [0.0; 2];
                for (kk, ck) in cf.iter().enumerate() {
                    col[0] += ck * s / fact[kk + 2];
                    col[1] += ck / fact[kk + 1];
                }
                ops.w_mass[j][l] = [h * col[0], h * col[1]];
            }
        }
        self.ops = ops;
    }

    /// u and du/dt under vehicle k at `node` (masked by the step's Υ).
    fn contact_kinematics(&self, k: usize, node: usize) -> (f64, f64) {
        let r = self.node(k, node);
        let (phi, dphi) = (&self.phi[r.clone()], &self.dphi[r]);
        let b = self.b;
        let (mut u, mut ud) = (0.0, 0.0);
        for ((p, d), y) in phi.iter().zip(dphi).zip(self.modes.chunks_exact(b)) {
            u += p * y[0];
            ud += p * y[1] + d * y[0];
        }
        (u, ud)
    }

    /// F_k at node 0 from the current state.
    fn force_now(&self, k: usize) -> f64 {
        let v = &self.model.vehicles[k];
        let Some(o) = self.oscillator[k] else {
            return v.weight;
        };
        let [w, wd] = self.mass_state[o];
        let (u, ud) = self.contact_kinematics(k, 0);
        v.stiffness * (w - u) + v.damping * (wd - ud)
    }

    /// a(k,j; k',l) = c_k(s_j)ᵀ W_jl β_k'(s_l): the force at node j of
    /// oscillator k produced by a unit force of vehicle k' at node l.
    fn influence(&self, k: usize, j: usize, kp: usize, l: usize) -> f64 {
        let vk = &self.model.vehicles[k];
        let mut a = 0.0;
        if k == kp {
            let wm = self.ops.w_mass[j][l];
            a -= (vk.stiffness * wm[0] + vk.damping * wm[1]) / vk.mass;
        }
        let (rj, rl) = (self.node(k, j), self.node(kp, l));
        let (phi_j, dphi_j, phi_l) = (&self.phi[rj.clone()], &self.dphi[rj], &self.phi[rl]);
        let (wq, wqd) = (&self.ops.w_q[j][l], &self.ops.w_qd[j][l]);
        let mut sum = 0.0;
        for ((((pj, dj), pl), q), qd) in phi_j.iter().zip(dphi_j).zip(phi_l).zip(wq).zip(wqd) {
            sum += pl * ((vk.stiffness * pj + vk.damping * dj) * q + vk.damping * pj * qd);
        }
        a - sum
    }

    /// c_k(s_j)ᵀ times the known part of y(s_j).
    fn known_force(&self, k: usize, o: usize, j: usize) -> f64 {
        let vk = &self.model.vehicles[k];
        let [kw, kwd] = self.mass_known[o][j - 1];
        let r = self.node(k, j);
        let (phi, dphi) = (&self.phi[r.clone()], &self.dphi[r]);
        let (q, qd) = (&self.known_q[j - 1], &self.known_qd[j - 1]);
        let coupled: f64 = phi
            .iter()
            .zip(dphi)
            .zip(q.iter().zip(qd))
            .map(|((p, d), (q, qd))| (vk.stiffness * p + vk.damping * d) * q + vk.damping * p * qd)
            .sum();
        vk.stiffness * kw + vk.damping * kwd - coupled
    }
}

impl Stepper for FastStepper<'_> {
    fn step(&mut self, t: f64, h: f64, contact: &[bool]) -> bool {
        if (self.ops.h - h).abs() > 1e-14 * h {
            self.prepare(h);
        }
        let (m, b) = (self.m, self.b);
        let nv = self.model.vehicles.len();
        let g = self.model.gravity;
        self.node_shapes(t, h, contact);

        // Forces at node 0; known parts at nodes 1 and 2.
        for k in 0..nv {
            let f0 = self.force_now(k);
            self.forces[k] = [f0, f0, f0];
        }
        for (o, st) in self.mass_state.iter().enumerate() {
            let [w, wd] = *st;
            let hh = 0.5 * h;
            self.mass_known[o] = [
                [w + hh * wd + 0.5 * g * hh * hh, wd + g * hh],
                [w + h * wd + 0.5 * g * h * h, wd + g * h],
            ];
        }
        for (i, y) in self.modes.chunks_exact(b).enumerate() {
            let eh = &self.ops.e_half[i * 2 * b..(i + 1) * 2 * b];
            self.known_q[0][i] = dot(&eh[..b], y);
            self.known_qd[0][i] = dot(&eh[b..], y);
            let ef = &self.ops.e_full[i * b * b..(i + 1) * b * b];
            let next = &mut self.next_modes[i * b..(i + 1) * b];
            for (n, row) in next.iter_mut().zip(ef.chunks_exact(b)) {
                *n = dot(row, y);
            }
            self.known_q[1][i] = next[0];
            self.known_qd[1][i] = next[1];
        }

        // The 2K×2K system for F_k(s_1), F_k(s_2) of the oscillators.
        if !self.mass_state.is_empty() {
            for k in 0..nv {
                let Some(o) = self.oscillator[k] else {
                    continue;
                };
                for j in 1..=2 {
                    let row = 2 * o + (j - 1);
                    let mut known = self.known_force(k, o, j);
                    for kp in 0..nv {
                        known += self.influence(k, j, kp, 0) * self.forces[kp][0];
                        for l in 1..=2 {
                            let a = self.influence(k, j, kp, l);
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
            for (k, o) in self.oscillator.iter().enumerate() {
                if let Some(o) = *o {
                    self.forces[k][1] = self.rhs[2 * o];
                    self.forces[k][2] = self.rhs[2 * o + 1];
                }
            }
        }

        // y(h) = known + Σ_l W_2l G(s_l), G's q̇_i entry = Σ_k Υ_k φ_i(x_k(s_l)) F_k(s_l).
        for l in 0..3 {
            for k in 0..nv {
                let f = self.forces[k][l];
                let phi = &self.phi[(k * 3 + l) * m..(k * 3 + l + 1) * m];
                let w = &self.ops.w_end[l * m * b..(l + 1) * m * b];
                for ((next, w), p) in self
                    .next_modes
                    .chunks_exact_mut(b)
                    .zip(w.chunks_exact(b))
                    .zip(phi)
                {
                    let gil = p * f;
                    for (n, wr) in next.iter_mut().zip(w) {
                        *n += gil * wr;
                    }
                }
            }
        }
        std::mem::swap(&mut self.modes, &mut self.next_modes);
        for (k, o) in self.oscillator.iter().enumerate() {
            let Some(o) = *o else { continue };
            let mass = self.model.vehicles[k].mass;
            let mut next = self.mass_known[o][1];
            for l in 0..3 {
                let wm = self.ops.w_mass[2][l];
                next[0] -= self.forces[k][l] / mass * wm[0];
                next[1] -= self.forces[k][l] / mass * wm[1];
            }
            self.mass_state[o] = next;
        }
        true
    }

    fn change_contact(&mut self, t: f64, before: &[bool], after: &[bool]) {
        if !super::stepper::same_time(self.shape_end_time, t) {
            self.eval_end_shapes(t);
        }
        let (m, b, speed) = (self.m, self.b, self.model.speed);
        for k in 0..self.model.vehicles.len() {
            let Some(o) = self.oscillator[k] else {
                continue;
            };
            if before[k] == after[k] {
                continue;
            }
            let shapes = &self.shape_end[k * m..(k + 1) * m];
            let (mut u, mut ud) = (0.0, 0.0);
            for (s, y) in shapes.iter().zip(self.modes.chunks_exact(b)) {
                u += s.phi * y[0];
                ud += s.phi * y[1] + speed * s.slope * y[0];
            }
            // v = w − Υu stays: w gains (Υ_after − Υ_before)·u.
            let sign = if after[k] { 1.0 } else { -1.0 };
            self.mass_state[o][0] += sign * u;
            self.mass_state[o][1] += sign * ud;
        }
    }

    fn sample_midpoint(
        &self,
        t: f64,
        contact: &[bool],
        q: &mut [f64],
        vehicles: &mut [VehicleSample],
    ) -> bool {
        // q(s_1) = known + Σ_l W_1l G(s_l): only the q-row of W_1l is needed.
        let (m, nv) = (self.m, self.model.vehicles.len());
        for (i, qi) in q.iter_mut().enumerate().take(m) {
            let mut v = self.known_q[0][i];
            for l in 0..3 {
                let g: f64 = (0..nv)
                    .map(|k| self.phi[(k * 3 + l) * m + i] * self.forces[k][l])
                    .sum();
                v += self.ops.w_q[1][l][i] * g;
            }
            *qi = v;
        }
        for (k, v) in self.model.vehicles.iter().enumerate() {
            let r = self.node(k, 1);
            let u: f64 = self.phi[r].iter().zip(q.iter()).map(|(p, qi)| p * qi).sum();
            let f = self.forces[k][1];
            vehicles[k] = VehicleSample {
                position: self.model.position(k, t),
                in_contact: contact[k],
                contact_displacement: u,
                acceleration: v.is_oscillator().then(|| self.model.gravity - f / v.mass),
                contact_force: if contact[k] { f } else { 0.0 },
            };
        }
        true
    }

    fn sample(&self, t: f64, contact: &[bool], q: &mut [f64], vehicles: &mut [VehicleSample]) {
        let model = self.model;
        for (qi, y) in q.iter_mut().zip(self.modes.chunks_exact(self.b)) {
            *qi = y[0];
        }
        for (k, v) in model.vehicles.iter().enumerate() {
            // Before the first step the node buffers are empty: use the (resting) beam.
            let (u, ud) = if contact[k] && self.ops.h > 0.0 {
                self.contact_kinematics(k, 2)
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
