//! Any bytes into the preset loader: it must return Ok or Err, never panic;
//! what it accepts must validate and survive a TOML round trip.
#![no_main]

use libfuzzer_sys::fuzz_target;
use railvib::model::preset::{parse_scenario, to_toml};

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(scenario) = parse_scenario(text, "fuzz") {
            scenario.validate().expect("accepted scenarios are valid");
            let again = parse_scenario(&to_toml(&scenario), "round trip").expect("round trip");
            assert_eq!(again, scenario);
        }
    }
});
