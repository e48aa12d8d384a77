//! `railvib bench`: medians of the solver on the §6.4 case per scheme, its
//! scaling with modes and steps, the seven studies, and the recomputes the
//! TUI does after an edit. Prints a table; the machine is named at the top.

use std::time::Instant;

use super::args::BenchArgs;
use super::table;
use crate::dynamics::{Control, Methods, RunOptions, Scheme, run_scenario};
use crate::error::Result;
use crate::model::Scenario;
use crate::model::preset::{DEFAULT_PRESET, load_preset};
use crate::model::set::apply_key;
use crate::study::{Figure, workload};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn time_ms(repeat: usize, mut f: impl FnMut() -> Result<()>) -> Result<f64> {
    let mut samples = Vec::with_capacity(repeat);
    for _ in 0..repeat.max(1) {
        let t = Instant::now();
        f()?;
        samples.push(t.elapsed().as_secs_f64() * 1e3);
    }
    Ok(median(samples))
}

/// The solver's own elapsed_ms (median) and steps of one method.
fn solver_ms(
    s: &Scenario,
    scheme: Scheme,
    methods: Methods,
    repeat: usize,
) -> Result<(f64, usize)> {
    // Benchmarks measure; they are not refused by the step budget.
    let opts = RunOptions {
        scheme,
        max_steps: usize::MAX,
        ..RunOptions::default()
    };
    let mut samples = Vec::new();
    let mut steps = 0;
    for _ in 0..repeat.max(1) {
        let r = run_scenario(s, methods, &opts, Control::default())?;
        let e = r.report.exact.or(r.report.mse).expect("a method ran");
        steps = e.steps;
        samples.push(e.elapsed_ms);
    }
    Ok((median(samples), steps))
}

/// The machine, from /proc/cpuinfo where there is one.
pub fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    format!("{cpu}, {cores} cores")
}

/// Measure and tabulate.
pub fn bench(args: &BenchArgs) -> Result<String> {
    let r = args.repeat;
    let base = load_preset(DEFAULT_PRESET)?;
    let mut rows: Vec<Vec<String>> = Vec::new();
    let mut row = |name: String, ms: f64, steps: Option<usize>| {
        let per = steps.map_or(String::new(), |n| format!("{:.2}", ms * 1e3 / n as f64));
        rows.push(vec![
            name,
            format!("{ms:.2}"),
            steps.map_or(String::new(), |n| n.to_string()),
            per,
        ]);
    };

    for scheme in [Scheme::Reference, Scheme::Fast] {
        let (ms, steps) = solver_ms(&base, scheme, Methods::Exact, r)?;
        row(
            format!(
                "§6.4 case, exact, {} scheme (solver elapsed_ms)",
                scheme.name()
            ),
            ms,
            Some(steps),
        );
        let (ms, steps) = solver_ms(&base, scheme, Methods::Mse, r)?;
        row(
            format!("§6.4 case, MSE, {} scheme", scheme.name()),
            ms,
            Some(steps),
        );
    }
    let modes: &[usize] = if args.quick {
        &[4, 12, 24]
    } else {
        &[4, 8, 12, 24, 40, 60]
    };
    for &m in modes {
        let mut s = base.clone();
        s.analysis.modes = m;
        let (ms, steps) = solver_ms(&s, Scheme::Fast, Methods::Exact, r)?;
        row(
            format!("modes m = {m}, exact, fast (full transit)"),
            ms,
            Some(steps),
        );
        if m <= 24 || !args.quick {
            // The reference scheme over a short window of ~400 steps (speed raised),
            // for its cost per step at this size.
            let mut short = s.clone();
            let steps_full = steps as f64;
            apply_key(
                &mut short,
                "transit.speed",
                &format!("{:?}", s.transit.speed * (steps_full / 400.0).max(1.0)),
            )?;
            let (ms, steps) = solver_ms(&short, Scheme::Reference, Methods::Exact, r.min(3))?;
            row(
                format!("modes m = {m}, exact, reference (~400 steps)"),
                ms,
                Some(steps),
            );
        }
    }
    for target in [1_000usize, 10_000, 100_000] {
        let mut s = base.clone();
        s.analysis.max_step = Some(s.travel_time() / target as f64);
        let (ms, steps) = solver_ms(&s, Scheme::Fast, Methods::Exact, r)?;
        row(
            format!("Δt cap T_tr/{target}, exact, fast"),
            ms,
            Some(steps),
        );
    }
    let mut total = 0.0;
    for f in Figure::ALL {
        let ms = time_ms(r.min(3), || workload::figure(f))?;
        total += ms;
        row(format!("study {} (end to end)", f.name()), ms, None);
    }
    row("all seven studies".into(), total, None);

    // What the TUI recomputes after an edit, tab by tab.
    let mut edited = base.clone();
    apply_key(&mut edited, "pi3", "0.2")?;
    let tabs: [(&str, &dyn Fn() -> Result<()>); 4] = [
        ("Modes tab", &|| {
            workload::modes_tab(&edited);
            Ok(())
        }),
        ("Frequencies tab", &|| workload::frequencies_tab(&edited)),
        ("Response tab (both methods, histories)", &|| {
            workload::response_tab(&edited).map(|_| ())
        }),
        ("Peaks tab (Π3, 9 points, both methods)", &|| {
            workload::peaks_tab(&edited)
        }),
    ];
    for (name, f) in tabs {
        row(format!("TUI recompute: {name}"), time_ms(r, f)?, None);
    }
    Ok(format!(
        "railvib bench: medians of {r} runs on {}; release build\n{}",
        machine(),
        table::render(&["measurement", "median ms", "steps", "µs/step"], &rows)
    ))
}
