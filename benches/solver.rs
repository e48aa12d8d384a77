//! Criterion benchmarks (not run in CI): the §6.4 case per scheme, scaling
//! with modes and with steps, the seven studies end to end, and the TUI's
//! recompute after an edit. `cargo bench`; `railvib bench` prints a table of
//! the same measurements without criterion.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use railvib::dynamics::{Control, Methods, RunOptions, Scheme, run_scenario};
use railvib::model::set::apply_key;
use railvib::study::{Figure, workload};
use railvib::{Scenario, load_preset};

fn base() -> Scenario {
    load_preset("uic60-soft").expect("embedded preset")
}

fn run(s: &Scenario, scheme: Scheme, methods: Methods) {
    let opts = RunOptions {
        scheme,
        ..RunOptions::default()
    };
    run_scenario(s, methods, &opts, Control::default()).expect("run");
}

fn paper_case(c: &mut Criterion) {
    let s = base();
    let mut g = c.benchmark_group("paper_case_exact");
    g.sample_size(20);
    for scheme in [Scheme::Reference, Scheme::Fast] {
        g.bench_function(scheme.name(), |b| {
            b.iter(|| run(&s, scheme, Methods::Exact))
        });
    }
    g.finish();
}

fn modes_scaling(c: &mut Criterion) {
    let mut g = c.benchmark_group("fast_modes");
    g.sample_size(10);
    for m in [4usize, 12, 24, 40, 60] {
        let mut s = base();
        s.analysis.modes = m;
        g.bench_with_input(BenchmarkId::from_parameter(m), &s, |b, s| {
            b.iter(|| run(s, Scheme::Fast, Methods::Exact))
        });
    }
    g.finish();
}

fn steps_scaling(c: &mut Criterion) {
    let mut g = c.benchmark_group("fast_steps");
    g.sample_size(10);
    for n in [1_000usize, 10_000, 100_000] {
        let mut s = base();
        s.analysis.max_step = Some(s.travel_time() / n as f64);
        g.bench_with_input(BenchmarkId::from_parameter(n), &s, |b, s| {
            b.iter(|| run(s, Scheme::Fast, Methods::Exact))
        });
    }
    g.finish();
}

fn studies(c: &mut Criterion) {
    let mut g = c.benchmark_group("studies");
    g.sample_size(10);
    g.bench_function("all_seven", |b| {
        b.iter(|| {
            for f in Figure::ALL {
                workload::figure(f).expect("study");
            }
        })
    });
    g.finish();
}

fn tui_recompute(c: &mut Criterion) {
    let mut s = base();
    apply_key(&mut s, "pi3", "0.2").expect("edit");
    let mut g = c.benchmark_group("tui_recompute");
    g.sample_size(10);
    g.bench_function("modes", |b| b.iter(|| workload::modes_tab(&s)));
    g.bench_function("frequencies", |b| {
        b.iter(|| workload::frequencies_tab(&s).expect("panels"))
    });
    g.bench_function("response", |b| {
        b.iter(|| workload::response_tab(&s).expect("run"))
    });
    g.bench_function("peaks_pi3", |b| {
        b.iter(|| workload::peaks_tab(&s).expect("peaks"))
    });
    g.finish();
}

criterion_group!(
    benches,
    paper_case,
    modes_scaling,
    steps_scaling,
    studies,
    tui_recompute
);
criterion_main!(benches);
