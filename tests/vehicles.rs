//! Vehicles against independent facts (docs/THEORY.md §4):
//! - a bogie whose axle spacing tends to zero is one oscillator of the same
//!   mass on the summed stiffness and damping (both axles at one point);
//! - on a very stiff track the rail hardly moves, so a vehicle over a sine
//!   irregularity r = A sin(2π x/λ) at speed v is a base-excited system at
//!   Ω = 2π v/λ, whose steady state is the textbook one: the absolute motion
//!   is |H| times the base motion, |H|² = (1 + (2ζβ)²)/((1 − β²)² + (2ζβ)²),
//!   β = Ω/ω (e.g. Thomson, *Theory of Vibration with Applications*, §3.5);
//!   for a bogie the bounce sees the axles' mean and the pitch their
//!   difference over the spacing, each its own single-DOF system;
//! - a profile CSV sampling the same sine gives the same steady state;
//! - the contact force of a vehicle without wheels is m (g − ÿ): past
//!   |ÿ| > g it is negative, the wheel would lift, and the run says so;
//! - a constant acceleration moves every contact by x = v_0 t + a t²/2, and
//!   a train that brakes to a stop on the span stays there;
//! - the moving-force beam is linear: two forces together give the sum of
//!   their separate responses.

use railvib::dynamics::{History, RunResult};
use railvib::model::irregularity::{Irregularity, IrregularityKind};
use railvib::model::vehicle::{ModelKind, VehicleEntry};
use railvib::{Control, Methods, RunOptions, Scenario, Scheme, load_preset, run_scenario};
use std::f64::consts::PI;

fn run_with(s: &Scenario, methods: Methods, scheme: Scheme) -> railvib::dynamics::ScenarioRun {
    let options = RunOptions {
        scheme,
        keep_history: true,
        ..RunOptions::default()
    };
    run_scenario(s, methods, &options, Control::default()).expect("run")
}

fn exact(s: &Scenario) -> RunResult {
    run_with(s, Methods::Exact, Scheme::Fast).exact.unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The uic60-soft rail with only the vehicles of the table.
fn on_soft_rail(vehicles: Vec<VehicleEntry>) -> Scenario {
    let mut s = load_preset("uic60-soft").unwrap();
    s.oscillator = None;
    s.vehicles = vehicles;
    s
}

fn bogie(axle_spacing: f64) -> VehicleEntry {
    VehicleEntry {
        kind: ModelKind::Bogie,
        mass: 2600.0,
        pitch_inertia: 1500.0,
        axle_spacing,
        stiffness: 1.2e6,
        damping: 1.5e4,
        ..VehicleEntry::default()
    }
}

/// A bogie with 1 mm between its axles against one oscillator of mass M,
/// ω = sqrt(2k/M), ζ = 2c/(2ωM): every peak within 1e-3, both schemes and
/// both methods.
#[test]
fn a_bogie_with_vanishing_axle_spacing_is_one_oscillator() {
    let b = bogie(0.001);
    let w = (2.0 * b.stiffness / b.mass).sqrt();
    let oscillator = VehicleEntry {
        kind: ModelKind::Oscillator,
        mass: b.mass,
        frequency: w,
        damping_ratio: 2.0 * b.damping / (2.0 * w * b.mass),
        ..VehicleEntry::default()
    };
    for scheme in [Scheme::Fast, Scheme::Reference] {
        let a = run_with(&on_soft_rail(vec![b]), Methods::Both, scheme);
        let o = run_with(&on_soft_rail(vec![oscillator]), Methods::Both, scheme);
        for (x, y) in [(&a.exact, &o.exact), (&a.mse, &o.mse)] {
            let (x, y) = (x.as_ref().unwrap(), y.as_ref().unwrap());
            let (p, q) = (&x.peaks, &y.peaks);
            let errors = [
                rel(p.beam_displacement_peak, q.beam_displacement_peak),
                rel(p.contact_displacement_peak, q.contact_displacement_peak),
                rel(p.midspan_displacement_peak, q.midspan_displacement_peak),
                rel(
                    p.oscillator_acceleration_peak.unwrap(),
                    q.oscillator_acceleration_peak.unwrap(),
                ),
            ];
            eprintln!("{scheme:?} {:?}: bogie vs oscillator {errors:?}", x.method);
            assert!(errors.iter().all(|e| *e < 1e-3), "{errors:?}");
            // The two axles carry what the one spring does.
            let (fb, fo) = (&x.vehicles[0], &y.vehicles[0]);
            assert!(
                rel(
                    fb.contact_force_max.unwrap() * 2.0,
                    fo.contact_force_max.unwrap()
                ) < 2e-3
            );
        }
    }
}

/// A track so stiff (K_0 = 1e9 N/m²) that the rail's motion under the
/// vehicle is below 1e-3 of the irregularity's, a span long enough for the
/// transient to die out, and the sine under it.
fn stiff_track_over_sine(
    vehicle: VehicleEntry,
    speed: f64,
    amplitude: f64,
    wavelength: f64,
) -> Scenario {
    let mut s = on_soft_rail(vec![vehicle]);
    s.foundation.equilibrium_modulus = 1e9;
    s.foundation.maxwell.clear();
    s.beam.length = 12.0 * speed;
    s.transit.speed = speed;
    s.analysis.modes = 20;
    s.track.irregularity = Irregularity {
        kind: IrregularityKind::Sine,
        amplitude,
        wavelength,
        ..Irregularity::default()
    };
    s
}

/// |H| of a base-excited single-DOF system.
fn transmissibility(beta: f64, zeta: f64) -> f64 {
    let d = 2.0 * zeta * beta;
    ((1.0 + d * d) / ((1.0 - beta * beta).powi(2) + d * d)).sqrt()
}

/// (max − min)/2 of `values` over the instants in [from, to].
fn amplitude(h: &History, values: impl Fn(usize) -> f64, (from, to): (f64, f64)) -> f64 {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for (i, &t) in h.time.iter().enumerate() {
        if (from..=to).contains(&t) {
            lo = lo.min(values(i));
            hi = hi.max(values(i));
        }
    }
    0.5 * (hi - lo)
}

fn oscillator(mass: f64, frequency: f64, damping_ratio: f64) -> VehicleEntry {
    VehicleEntry {
        kind: ModelKind::Oscillator,
        mass,
        frequency,
        damping_ratio,
        ..VehicleEntry::default()
    }
}

/// The paper's 500 kg, 10 rad/s oscillator (ζ = 0.1) at 10 m/s over a 1 mm
/// sine of 5 m: Ω = 12.57 rad/s, β = 1.257. Its absolute acceleration
/// amplitude is Ω² A |H|, and its spring's force amplitude m Ω² A |H|.
#[test]
fn an_oscillator_over_a_sine_on_a_stiff_track_reaches_the_base_excited_steady_state() {
    let (m, w, zeta, v, a, lambda) = (500.0, 10.0, 0.1, 10.0, 1e-3, 5.0);
    let s = stiff_track_over_sine(oscillator(m, w, zeta), v, a, lambda);
    let r = exact(&s);
    let h = r.history.as_ref().unwrap();
    let omega = 2.0 * PI * v / lambda;
    let expected = omega * omega * a * transmissibility(omega / w, zeta);
    let window = (8.0, 11.5);
    let got = amplitude(h, |i| h.acceleration[i], window);
    let force = amplitude(h, |i| h.contact_force[i], window);
    eprintln!(
        "acceleration amplitude {got:.6e} vs {expected:.6e} ({:.2e}); force {force:.6e} vs {:.6e}",
        rel(got, expected),
        m * expected
    );
    assert!(rel(got, expected) < 5e-3, "{got} vs {expected}");
    assert!(
        rel(force, m * expected) < 0.02,
        "{force} vs {}",
        m * expected
    );
    // The rail moves far less than the irregularity.
    assert!(r.peaks.contact_displacement_peak < 0.05 * a);
}

/// A bogie (M 2600 kg, J 1500 kg m², a 2.5 m, k 1.2 MN/m, c 15 kN s/m per
/// axle) at 15 m/s over a 1 mm sine of 7.5 m: the axles are 2π/3 apart in
/// phase, so the bounce sees A cos(π/3) and the pitch 2A sin(π/3)/a.
/// Bounce: ω_b = sqrt(2k/M), ζ_b = c/(ω_b M); pitch: ω_p = sqrt(k a²/(2J)),
/// ζ_p = c a²/(4 ω_p J). The bounce acceleration is the body's; the pitch
/// shows in the axle forces, F_front − F_rear = −2 J θ̈/a.
#[test]
fn a_bogie_over_a_sine_on_a_stiff_track_reaches_the_bounce_and_pitch_steady_states() {
    let (v, a, lambda) = (15.0, 1e-3, 7.5);
    let b = bogie(2.5);
    let s = stiff_track_over_sine(b, v, a, lambda);
    let r = exact(&s);
    let h = r.history.as_ref().unwrap();
    let omega = 2.0 * PI * v / lambda;
    let phase = 2.0 * PI * b.axle_spacing / lambda;
    let (wb, wp) = (
        (2.0 * b.stiffness / b.mass).sqrt(),
        (b.stiffness * b.axle_spacing.powi(2) / (2.0 * b.pitch_inertia)).sqrt(),
    );
    let (zb, zp) = (
        b.damping / (wb * b.mass),
        b.damping * b.axle_spacing.powi(2) / (4.0 * wp * b.pitch_inertia),
    );
    let bounce = omega * omega * a * (0.5 * phase).cos().abs() * transmissibility(omega / wb, zb);
    let pitch = omega * omega * 2.0 * a * (0.5 * phase).sin().abs() / b.axle_spacing
        * transmissibility(omega / wp, zp);
    let window = (7.0, 11.0);
    let got_bounce = amplitude(h, |i| h.body_accelerations[i * h.vehicle_count], window);
    let n = h.contacts;
    let got_pitch = amplitude(
        h,
        |i| h.contact_forces[i * n] - h.contact_forces[i * n + 1],
        window,
    ) * b.axle_spacing
        / (2.0 * b.pitch_inertia);
    eprintln!(
        "bounce {got_bounce:.6e} vs {bounce:.6e} ({:.2e}); pitch {got_pitch:.6e} vs {pitch:.6e} ({:.2e})",
        rel(got_bounce, bounce),
        rel(got_pitch, pitch)
    );
    assert!(rel(got_bounce, bounce) < 5e-3);
    assert!(rel(got_pitch, pitch) < 5e-3);
}

/// The same sine sampled every 0.25 m in a CSV (the natural spline through
/// it) gives the sine's steady state within 0.5 %.
#[test]
fn a_profile_sampling_the_sine_gives_its_steady_state() {
    let (m, w, zeta, v, a, lambda) = (500.0, 10.0, 0.1, 10.0, 1e-3, 5.0);
    let mut s = stiff_track_over_sine(oscillator(m, w, zeta), v, a, lambda);
    let dir = std::env::temp_dir().join(format!("railvib-profile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("sine.csv");
    let mut text = String::from("x_m,r_m\n");
    let mut x = -1.0;
    while x <= s.beam.length + 1.0 {
        text.push_str(&format!("{x},{:e}\n", a * (2.0 * PI * x / lambda).sin()));
        x += 0.25;
    }
    std::fs::write(&path, text).unwrap();
    let sine = exact(&s);
    s.track.irregularity.kind = IrregularityKind::Profile;
    s.track.irregularity.file = path.display().to_string();
    let profile = exact(&s);
    std::fs::remove_dir_all(&dir).unwrap();
    let window = (8.0, 11.5);
    let (hs, hp) = (sine.history.unwrap(), profile.history.unwrap());
    let a_sine = amplitude(&hs, |i| hs.acceleration[i], window);
    let a_profile = amplitude(&hp, |i| hp.acceleration[i], window);
    eprintln!("sine {a_sine:.6e}, profile {a_profile:.6e}");
    assert!(rel(a_profile, a_sine) < 5e-3);
}

/// 5 cm of sine at 10 m/s shakes the 500 kg oscillator by Ω² A |H| > g: its
/// spring pulls on the rail. contact_force_min is m (g − amplitude) and the
/// run warns where the wheel would lift.
#[test]
fn a_wheel_that_would_lift_is_reported() {
    let (m, w, zeta, v, a, lambda) = (500.0, 10.0, 0.1, 10.0, 0.05, 5.0);
    let s = stiff_track_over_sine(oscillator(m, w, zeta), v, a, lambda);
    let run = run_with(&s, Methods::Exact, Scheme::Fast);
    let omega = 2.0 * PI * v / lambda;
    let shaking = omega * omega * a * transmissibility(omega / w, zeta);
    assert!(shaking > 9.81);
    let min = run.report.contact_force_min.exact.unwrap();
    assert!(min < 0.0, "{min}");
    // The transient can dig deeper than the steady state, never less deep.
    assert!(
        min <= m * (9.81 - shaking) * 0.98,
        "{min} vs {}",
        m * (9.81 - shaking)
    );
    assert_eq!(run.report.warnings.len(), 1, "{:?}", run.report.warnings);
    let w = &run.report.warnings[0];
    assert!(
        w.contains("vehicles[0]") && w.contains("lift") && w.contains("linear"),
        "{w}"
    );
    let lift = run.report.vehicles[0].exact.as_ref().unwrap().lift.unwrap();
    assert!(lift.force < 0.0 && lift.time > 0.0);
    // The smooth paper case never lifts.
    let paper = run_with(
        &load_preset("uic60-soft").unwrap(),
        Methods::Both,
        Scheme::Fast,
    );
    assert!(paper.report.warnings.is_empty());
    assert!(paper.report.contact_force_min.exact.unwrap() > 0.0);
}

/// Every contact's recorded position is x = v_0 t + a t²/2 − offset, for a
/// train that speeds up and for one that brakes to a stop on the span (and
/// stays there, which the run notes); a = 0 reproduces constant speed.
#[test]
fn positions_follow_the_constant_acceleration_law() {
    let car = load_preset("car").unwrap().vehicles[0];
    let mut s = on_soft_rail(vec![
        oscillator(500.0, 10.0, 0.0),
        VehicleEntry { offset: 3.0, ..car },
    ]);
    let v0 = s.transit.speed;
    for accel in [1.5, -12.0] {
        s.transit.acceleration = accel;
        // After a stop the run goes on for the tail: the train stays put.
        s.analysis.tail = if accel < 0.0 { 0.3 } else { 0.0 };
        let run = run_with(&s, Methods::Exact, Scheme::Fast);
        let h = run.exact.as_ref().unwrap().history.as_ref().unwrap();
        assert_eq!(h.contacts, 5);
        assert_eq!(h.vehicle_count, 2);
        let offsets = [0.0, 3.0, 5.5, 20.5, 23.0];
        let stop = (accel < 0.0).then(|| -v0 / accel);
        for (i, &t) in h.time.iter().enumerate() {
            let te = stop.map_or(t, |ts| t.min(ts));
            let x = v0 * te + 0.5 * accel * te * te;
            for (c, o) in offsets.iter().enumerate() {
                let got = h.contact_positions[i * h.contacts + c];
                assert!(
                    (got - (x - o)).abs() < 1e-9 * (1.0 + x.abs()),
                    "t {t}: {got} vs {}",
                    x - o
                );
            }
        }
        if let Some(ts) = stop {
            // v0 = 21.8 m/s at −12 m/s² stops after 19.8 m: on the span.
            let x_stop = v0 * v0 / (2.0 * -accel);
            assert!(x_stop < s.beam.length);
            assert!(
                (h.time.last().unwrap() - (ts + 0.3)).abs() < 1e-9,
                "the run ends a tail after the stop"
            );
            assert_eq!(run.report.notes.len(), 1, "{:?}", run.report.notes);
            assert!(run.report.notes[0].contains("stop"));
        } else {
            assert!(run.report.notes.is_empty());
        }
    }
    // a = 0 written out equals the default, and a tiny a tends to it.
    s.analysis.tail = 0.0;
    s.transit.acceleration = 0.0;
    let constant = exact(&s).peaks;
    s.transit.acceleration = 1e-9;
    let tiny = exact(&s).peaks;
    assert!(rel(tiny.beam_displacement_peak, constant.beam_displacement_peak) < 1e-6);
    assert!(
        rel(
            tiny.oscillator_acceleration_peak.unwrap(),
            constant.oscillator_acceleration_peak.unwrap()
        ) < 1e-6
    );
}

/// The two schemes formulate the vehicles differently (relative coordinates
/// with the ẍ_v φ′ term in ü_c, absolute ones without it, docs/THEORY.md
/// §6.1–6.2): under acceleration and braking, with a bogie and an
/// irregularity, they agree.
#[test]
fn both_schemes_agree_under_acceleration_with_a_bogie_on_a_rough_rail() {
    let mut s = on_soft_rail(vec![bogie(2.5)]);
    s.track.irregularity = Irregularity {
        kind: IrregularityKind::Sine,
        amplitude: 0.5e-3,
        wavelength: 4.0,
        ..Irregularity::default()
    };
    for accel in [4.0, -4.0] {
        s.transit.acceleration = accel;
        let f = run_with(&s, Methods::Both, Scheme::Fast);
        let r = run_with(&s, Methods::Both, Scheme::Reference);
        for (x, y) in [(&f.exact, &r.exact), (&f.mse, &r.mse)] {
            let (p, q) = (&x.as_ref().unwrap().peaks, &y.as_ref().unwrap().peaks);
            let errors = [
                rel(p.beam_displacement_peak, q.beam_displacement_peak),
                rel(p.contact_displacement_peak, q.contact_displacement_peak),
                rel(
                    p.oscillator_acceleration_peak.unwrap(),
                    q.oscillator_acceleration_peak.unwrap(),
                ),
            ];
            eprintln!("a = {accel}: fast vs reference {errors:?}");
            assert!(errors.iter().all(|e| *e < 1e-3), "{errors:?}");
        }
    }
}

/// Two moving forces 5 m apart: the midspan history is the sum of the two
/// single-force histories. Their grids differ where the segments break (at
/// each force's entry and exit), so the singles are interpolated linearly
/// in their modal coordinates at the pair's instants; with steps of 0.2 ms
/// that interpolation is within 1e-3 of the peak (ω_1 Δt = 0.06).
#[test]
fn moving_forces_superpose() {
    let force = |mass: f64, offset: f64| VehicleEntry {
        kind: ModelKind::Force,
        mass,
        offset,
        ..VehicleEntry::default()
    };
    let mut pair = on_soft_rail(vec![force(400.0, 0.0), force(700.0, 5.0)]);
    pair.analysis.max_step = Some(2e-4);
    let mut first = pair.clone();
    first.vehicles = vec![force(400.0, 0.0)];
    let mut second = pair.clone();
    second.vehicles = vec![force(700.0, 5.0)];
    let (hp, h1, h2) = (
        exact(&pair).history.unwrap(),
        exact(&first).history.unwrap(),
        exact(&second).history.unwrap(),
    );
    let mut q1 = Vec::new();
    let mut q2 = Vec::new();
    let peak = hp
        .midspan_displacement
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    let mut worst = 0.0f64;
    let basis = railvib::ModalBasis::of(&pair);
    let mid: Vec<f64> = basis
        .modes
        .iter()
        .map(|m| m.shape.eval(0.5 * pair.beam.length).phi)
        .collect();
    for (i, &t) in hp.time.iter().enumerate() {
        if t > h1.time[h1.len() - 1] || t > h2.time[h2.len() - 1] {
            continue;
        }
        h1.modal_at_time(t, &mut q1);
        h2.modal_at_time(t, &mut q2);
        let sum: f64 = mid
            .iter()
            .zip(q1.iter().zip(&q2))
            .map(|(p, (a, b))| p * (a + b))
            .sum();
        worst = worst.max((hp.midspan_displacement[i] - sum).abs() / peak);
    }
    eprintln!("superposition: worst {worst:.2e} of the peak");
    assert!(worst < 1e-3, "{worst}");
}

/// The static deflection behind the dynamic amplification, against the
/// textbook value P L³/(48 EJ) of a force at mid-span of a simply supported
/// span without foundation (the modal series converges as 1/i⁴: 60 modes
/// are within 1e-6).
#[test]
fn the_static_deflection_is_the_textbook_one() {
    let mut s = load_preset("moving-force").unwrap();
    s.foundation.maxwell.clear();
    s.foundation.equilibrium_modulus = 0.0;
    s.analysis.modes = 60;
    let p = s.oscillator.unwrap().mass * s.analysis.gravity;
    let (l, ej) = (s.beam.length, s.beam.flexural_stiffness());
    let textbook = p * l.powi(3) / (48.0 * ej);
    let run = run_with(&s, Methods::Exact, Scheme::Fast);
    let got = run.report.static_displacement_peak.expect("a static peak");
    assert!(
        (got / textbook - 1.0).abs() < 1e-5,
        "{got} against {textbook}"
    );
}

/// A stiff undamped oscillator is a mass riding the rail: at ω_v = 1e4 and
/// 1e5 rad/s the fast scheme runs (its step resolves the spring beating
/// against the rail's mass, ω_c² = k (1/m + max Σ φ_i²), near 1e6 rad/s at
/// 1e5) and the two give the same beam peak within 1e-4 and the same body
/// acceleration within 1 % (the spring's static sag g/ω_v² is all that
/// differs). At 1e6 rad/s its steps exceed the default budget: refused by
/// name, never "exploding".
#[test]
fn a_stiff_oscillator_runs_as_the_mass_it_becomes() {
    let at = |w: f64| {
        let mut s = load_preset("uic60-soft").unwrap();
        s.oscillator.as_mut().unwrap().frequency = w;
        s
    };
    let run = |s: &Scenario| {
        run_scenario(
            s,
            Methods::Exact,
            &RunOptions::default(),
            Control::default(),
        )
        .map(|r| r.exact.unwrap())
    };
    let (a, b) = (run(&at(1e4)).unwrap(), run(&at(1e5)).unwrap());
    let beam = (a.peaks.beam_displacement_peak - b.peaks.beam_displacement_peak).abs()
        / a.peaks.beam_displacement_peak;
    let (aa, ab) = (
        a.peaks.oscillator_acceleration_peak.unwrap(),
        b.peaks.oscillator_acceleration_peak.unwrap(),
    );
    eprintln!("beam peaks apart {beam:.2e}; accelerations {aa:.5} and {ab:.5} m/s²");
    assert!(beam < 1e-4, "beam peaks {beam:e} apart");
    assert!((aa - ab).abs() < 1e-2 * aa, "{aa} against {ab}");
    let refused = run(&at(1e6)).expect_err("beyond the step budget");
    let message = refused.to_string();
    assert!(message.contains("time steps"), "{message}");
    assert!(!message.contains("exploding"), "{message}");
}
