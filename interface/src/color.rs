//! Colour text in the sRGB forms people think in, and its conversion to the linear values
//! every `color` parameter holds. The one rule for the CLI's `--set`, material files'
//! defaults and anything else that reads colour text:
//!
//! - `#rrggbb` or `#rrggbbaa`: 8-bit sRGB, as in CSS and every colour picker;
//! - `srgb(r, g, b)` or `srgb(r, g, b, a)`: sRGB components in [0, 1].
//!
//! The colour components go through the sRGB transfer function (IEC 61966-2-1) to linear;
//! alpha is coverage, never encoded, so it passes through as written.

/// The linear value of one sRGB-encoded component in [0, 1] (IEC 61966-2-1).
pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// The sRGB encoding of one linear component, clamped to [0, 1] first: the inverse of
/// [`srgb_to_linear`].
pub fn linear_to_srgb(c: f32) -> f32 {
    let c = c.clamp(0.0, 1.0);
    if c <= 0.003_130_8 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// Whether `text` is written in one of the sRGB forms (`#...` or `srgb(...)`), so that
/// [`parse_srgb`]'s error, not a number list's, is the one to report.
pub fn is_srgb_form(text: &str) -> bool {
    let t = text.trim();
    t.starts_with('#') || t.to_ascii_lowercase().starts_with("srgb(")
}

/// Linear RGBA from `#rrggbb`, `#rrggbbaa`, `srgb(r, g, b)` or `srgb(r, g, b, a)`.
pub fn parse_srgb(text: &str) -> Result<[f32; 4], String> {
    let t = text.trim();
    if t.len() > 64 {
        return Err(format!(
            "a colour of {} characters is not an sRGB colour: write #rrggbb or srgb(r, g, b)",
            t.len()
        ));
    }
    let srgb = if let Some(hex) = t.strip_prefix('#') {
        hex_components(hex).ok_or_else(|| {
            format!("`{t}` is not a hex colour: write #rrggbb or #rrggbbaa (8-bit sRGB, e.g. #cc3322)")
        })?
    } else {
        function_components(t)?
    };
    let [r, g, b, a] = srgb;
    Ok([srgb_to_linear(r), srgb_to_linear(g), srgb_to_linear(b), a])
}

fn hex_components(hex: &str) -> Option<[f32; 4]> {
    if !(hex.len() == 6 || hex.len() == 8) || !hex.bytes().all(|b| b.is_ascii_hexdigit()) {
        return None;
    }
    let byte = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).ok().map(|v| f32::from(v) / 255.0);
    Some([byte(0)?, byte(2)?, byte(4)?, if hex.len() == 8 { byte(6)? } else { 1.0 }])
}

fn function_components(t: &str) -> Result<[f32; 4], String> {
    let usage = "write srgb(r, g, b) or srgb(r, g, b, a) with components in [0, 1] (for 8-bit values: #rrggbb)";
    let inner = t
        .get(5..)
        .filter(|_| t.len() > 5 && t[..5].eq_ignore_ascii_case("srgb("))
        .and_then(|rest| rest.strip_suffix(')'))
        .ok_or_else(|| format!("`{t}` is not an sRGB colour: {usage}"))?;
    let parts: Vec<f32> = inner
        .split(',')
        .map(|s| s.trim().parse::<f32>().map_err(|_| format!("`{}` in `{t}` is not a number: {usage}", s.trim())))
        .collect::<Result<_, _>>()?;
    if let Some(bad) = parts.iter().find(|c| !(0.0..=1.0).contains(*c)) {
        return Err(format!("{bad} in `{t}` is outside [0, 1]: {usage}"));
    }
    match parts[..] {
        [r, g, b] => Ok([r, g, b, 1.0]),
        [r, g, b, a] => Ok([r, g, b, a]),
        _ => Err(format!("`{t}` has {} components: {usage}", parts.len())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hex_and_function_forms_agree_and_decode_to_linear() {
        let hex = parse_srgb("#cc3322").unwrap();
        let f = parse_srgb("srgb(0.8, 0.2, 0.13333334)").unwrap();
        for (a, b) in hex.iter().zip(f) {
            assert!((a - b).abs() < 1e-6, "{hex:?} vs {f:?}");
        }
        // 0xcc = 0.8 sRGB is 0.6038 linear; mid grey 0x80 is 0.2159.
        assert!((hex[0] - 0.603_827).abs() < 1e-5, "{hex:?}");
        assert!((parse_srgb("#808080").unwrap()[1] - 0.215_861).abs() < 1e-5);
        assert_eq!(parse_srgb("#ffffff80").unwrap()[3], 128.0 / 255.0, "alpha is not encoded");
        assert_eq!(parse_srgb("SRGB(0, 0, 0, 0.5)").unwrap(), [0.0, 0.0, 0.0, 0.5]);
    }

    #[test]
    fn transfer_functions_are_inverse() {
        for i in 0..=255 {
            let c = i as f32 / 255.0;
            assert!((linear_to_srgb(srgb_to_linear(c)) - c).abs() < 1e-5, "{c}");
        }
    }

    #[test]
    fn malformed_forms_say_how_to_write_them() {
        for bad in ["#cc33", "#gg3322", "srgb(1, 2, 3)", "srgb(0.1, 0.2)", "srgb(0.1, x, 0.2)", "srgb(0.1,0.2,0.3"] {
            let e = parse_srgb(bad).unwrap_err();
            assert!(e.contains("write"), "{bad}: {e}");
        }
        assert!(is_srgb_form(" #fff") && is_srgb_form("sRGB(1,1,1)") && !is_srgb_form("0.5,0.5,0.5"));
        let huge = format!("#{}", "f".repeat(100_000));
        assert!(parse_srgb(&huge).unwrap_err().len() < 120, "a huge text is not echoed back");
    }
}
