fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mut s = railvib::load_preset(&args[1]).unwrap();
    for a in &args[3..] { railvib::model::set::apply_set(&mut s, a).unwrap(); }
    let scheme = if args[2] == "ref" { railvib::Scheme::Reference } else { railvib::Scheme::Fast };
    let opts = railvib::RunOptions { scheme, ..Default::default() };
    let r = railvib::run_scenario(&s, railvib::Methods::Both, &opts, Default::default()).unwrap();
    let e = r.report.exact.unwrap(); let m = r.report.mse.unwrap();
    println!("{} steps={} beam={:.10e} contact={:.10e} mid={:.10e} acc={:.10e} | mse beam={:.10e} acc={:.10e} ms={:.2}/{:.2}", args[2], e.steps, e.beam_displacement_peak, e.contact_displacement_peak, e.midspan_displacement_peak, e.oscillator_acceleration_peak.unwrap(), m.beam_displacement_peak, m.oscillator_acceleration_peak.unwrap(), e.elapsed_ms, m.elapsed_ms);
}
