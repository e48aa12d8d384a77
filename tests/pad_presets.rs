//! The shipped pad materials against the values quoted with the HEIG-VD Rail
//! Track Modelling Toolbox's parameters (issue 12): EVA E′ ≈ 116 MPa and
//! tan δ ≈ 0.064 at 10 Hz; hard polyurethane E′ ≈ 50.6 MPa, tan δ ≈ 0.017 at
//! 200 Hz and 0.074 at 1 kHz. Also a closed-form check of E* = 9K*G*/(3K*+G*)
//! at ω → 0, where it is the real 9k0μ0/(3k0+μ0).

use railvib::model::pad::PadMaterial;
use std::f64::consts::PI;

fn eva() -> &'static PadMaterial {
    PadMaterial::named("eva").expect("the EVA pad ships")
}

fn pu() -> &'static PadMaterial {
    PadMaterial::named("pu").expect("the PU pad ships")
}

fn at(m: &PadMaterial, f: f64) -> (f64, f64) {
    let (re, im) = m.young_modulus(2.0 * PI * f);
    (re / 1e6, im / re)
}

#[test]
fn eva_at_10_hz() {
    let (e, tan) = at(eva(), 10.0);
    eprintln!("EVA at 10 Hz: E′ = {e:.4} MPa, tan δ = {tan:.4}");
    assert!((e - 116.0).abs() < 0.5, "{e}");
    assert!((tan - 0.064).abs() < 0.001, "{tan}");
}

#[test]
fn hard_pu_at_200_hz_and_1_khz() {
    let (e, tan) = at(pu(), 200.0);
    let (_, tan_k) = at(pu(), 1000.0);
    eprintln!("PU at 200 Hz: E′ = {e:.4} MPa, tan δ = {tan:.4}; at 1 kHz tan δ = {tan_k:.4}");
    assert!((e - 50.6).abs() < 0.2, "{e}");
    assert!((tan - 0.017).abs() < 0.001, "{tan}");
    assert!((tan_k - 0.074).abs() < 0.001, "{tan_k}");
}

#[test]
fn static_limit_is_the_elastic_young_modulus() {
    for m in [eva(), pu()] {
        let (mu, k) = (m.shear_equilibrium, m.bulk_equilibrium);
        let e0 = 9.0 * k * mu / (3.0 * k + mu);
        let (re, im) = m.young_modulus(1e-12);
        let re = re / 1e6;
        assert!(
            (re - e0).abs() < 1e-6 * e0,
            "{}: E′ {re} MPa vs {e0}",
            m.name
        );
        assert!(im.abs() < 1e-6 * re * 1e6, "{}: E″ {im} Pa", m.name);
    }
}

/// (re, im) arithmetic written here, apart from the crate's.
fn mul(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}
fn div(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let d = b.0 * b.0 + b.1 * b.1;
    ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
}

/// E*(ω) in Pa from the Toolbox's numbers typed in again (issue 12), with
/// each Prony term split into its real and imaginary parts.
fn toolbox_e(eva: bool, f: f64) -> (f64, f64) {
    let (mu0, mu, k0, k, tau): (f64, [f64; 4], f64, [f64; 4], [f64; 4]) = if eva {
        (
            15.836,
            [4.582, 3.774, 5.054, 10.478],
            489.58,
            [141.67, 116.67, 156.25, 323.96],
            [5.42e5, 777.0, 5.92, 0.0636],
        )
    } else {
        (
            17.016,
            [2.449, 4.627, 7.279, 9.549],
            36.866,
            [5.308, 10.024, 15.771, 20.690],
            [0.159, 5.53e-5, 7.65e-7, 1.33e-8],
        )
    };
    let w = 2.0 * PI * f;
    let prony = |m0: f64, m: [f64; 4]| {
        m.iter().zip(tau).fold((m0, 0.0), |acc, (mi, t)| {
            let x = w * t;
            (
                acc.0 + mi * x * x / (1.0 + x * x),
                acc.1 + mi * x / (1.0 + x * x),
            )
        })
    };
    let (g, kk) = (prony(mu0, mu), prony(k0, k));
    let num = mul((9.0, 0.0), mul(kk, g));
    let den = (3.0 * kk.0 + g.0, 3.0 * kk.1 + g.1);
    let e = div(num, den);
    (e.0 * 1e6, e.1 * 1e6)
}

/// Each pad preset's K*(ω) against the Toolbox's E*(ω) · 0.15·0.18/(0.01·0.6)
/// over 1 … 2000 Hz (between the fitted data points as well): within 1e-6
/// (the refined fits the presets state are within 1e-9 at the data). The
/// fit finds the Toolbox's own relaxation times inside the band: EVA's
/// 0.0636 s, PU's 0.159 s and 5.53e-5 s.
#[test]
fn pad_presets_reproduce_the_toolbox_modulus_over_the_band() {
    for (name, eva, k_tol, eta_tol) in [
        ("uic60-eva-pad", true, 1e-6, 1e-6),
        ("uic60-pu-pad", false, 1e-6, 1e-6),
    ] {
        let s = railvib::load_preset(name).expect("preset");
        let law = &s.foundation;
        let (mut ek, mut ee) = (0.0f64, 0.0f64);
        for j in 0..=400 {
            let f = 2000f64.powf(j as f64 / 400.0);
            let (re, im) = toolbox_e(eva, f);
            let (k, eta) = (re * 4.5, im / re);
            let w = 2.0 * PI * f;
            ek = ek.max((law.storage_modulus(w) - k).abs() / k);
            ee = ee.max((law.loss_factor(w) - eta).abs() / eta);
        }
        eprintln!("{name}: worst relative error over 401 frequencies, K′ {ek:.2e}, η {ee:.2e}");
        assert!(ek < k_tol && ee < eta_tol, "{name}: K′ {ek}, η {ee}");
        assert!(s.description.contains("HEIG-VD"));
        let taus: &[f64] = if eva { &[0.0636] } else { &[0.159, 5.53e-5] };
        for tau in taus {
            assert!(
                law.maxwell
                    .iter()
                    .any(|b| (b.relaxation_time / tau - 1.0).abs() < 1e-3),
                "{name}: no branch at τ = {tau} s"
            );
        }
    }
}

/// The shipped data files are what their header says made them.
#[test]
fn shipped_data_files_are_the_toolbox_modulus_sampled() {
    for (file, eva) in [("data/eva-pad.csv", true), ("data/pu-pad.csv", false)] {
        let text = std::fs::read_to_string(file).expect("data file");
        assert!(text.contains("made by: railvib foundation material"));
        let rows: Vec<Vec<f64>> = text
            .lines()
            .filter(|l| !l.starts_with('#') && !l.starts_with("frequency"))
            .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
            .collect();
        assert_eq!(rows.len(), 60);
        assert_eq!(rows[0][0], 1.0);
        assert!((rows[59][0] - 2000.0).abs() < 1e-9);
        for r in rows {
            let (re, im) = toolbox_e(eva, r[0]);
            assert!(
                (r[1] - re).abs() < 1e-9 * re && (r[2] - im / re).abs() < 1e-9 * r[2],
                "{file}: {r:?}"
            );
        }
    }
}
