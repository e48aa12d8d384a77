//! Any text as a `--set KEY=VALUE` on the default preset: Ok or Err, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use railvib::model::set::apply_set;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let mut s = railvib::load_preset("uic60-soft").expect("embedded preset");
        if apply_set(&mut s, text).is_ok() {
            let _ = s.validate();
        }
    }
});
