//! Numbers as the UI shows them: four significant digits, an exponent only
//! when the magnitude needs one, and the full value when editing.

/// Four significant digits: `7850`, `21.78`, `0.005007`, `2e11`, `3.06e-5`.
pub fn num(v: f64) -> String {
    sig(v, 4)
}

/// `digits` significant digits, trailing zeros dropped.
pub fn sig(v: f64, digits: usize) -> String {
    if !v.is_finite() {
        return if v.is_nan() {
            "NaN".into()
        } else if v > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        };
    }
    if v == 0.0 {
        return "0".into();
    }
    let digits = digits.max(1);
    let exponent = v.abs().log10().floor() as i32;
    if (-3..5).contains(&exponent) {
        let decimals = (digits as i32 - 1 - exponent).max(0) as usize;
        let text = format!("{v:.decimals$}");
        // Rounding may carry into a new digit (9999.6 → 10000): still fine.
        trim_zeros(&text)
    } else {
        let text = format!("{v:.prec$e}", prec = digits - 1);
        match text.split_once('e') {
            Some((mantissa, exp)) => format!("{}e{exp}", trim_zeros(mantissa)),
            None => text,
        }
    }
}

fn trim_zeros(text: &str) -> String {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text.to_string()
    }
}

/// The value in full, as an edit starts from (round-trips exactly).
pub fn full(v: f64) -> String {
    format!("{v}")
}

/// A signed percentage with one decimal: `-15.6 %`.
pub fn percent(v: f64) -> String {
    if v.is_finite() {
        format!("{v:+.1} %")
    } else {
        "–".into()
    }
}

/// MSE error relative to exact, in percent: (mse − exact)/exact·100.
pub fn relative_error(exact: f64, mse: f64) -> f64 {
    if exact == 0.0 {
        f64::NAN
    } else {
        (mse - exact) / exact * 100.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_significant_digits() {
        assert_eq!(num(7850.0), "7850");
        assert_eq!(num(21.781_885_6), "21.78");
        assert_eq!(num(0.005_006_71), "0.005007");
        assert_eq!(num(2.0e11), "2e11");
        assert_eq!(num(3.06e-5), "3.06e-5");
        assert_eq!(num(5_192_815.57), "5.193e6");
        assert_eq!(num(-0.25), "-0.25");
        assert_eq!(num(0.0), "0");
        assert_eq!(num(12.0), "12");
    }

    #[test]
    fn error_is_relative_to_exact() {
        assert!((relative_error(2.0, 1.7) + 15.0).abs() < 1e-12);
        assert_eq!(percent(-15.04), "-15.0 %");
    }
}
