//! Fixed-decimal number formatting for every readout, written by hand so the
//! WebAssembly module carries no general float-formatting machinery.
//!
//! Rules: round half away from zero; a value that rounds to zero prints
//! without a sign (never "-0.000"); NaN prints as "NaN" and infinities as
//! "∞"/"-∞"; magnitudes of 10¹⁵ or more, whose digits an `f64` no longer
//! holds at these precisions, print as "≥1e15"/"≤-1e15".

use glam::DVec2;

/// The largest number of decimals [`fixed`] prints; more are treated as this.
pub const MAX_DECIMALS: u8 = 9;

/// 10⁰ … 10⁹, one per number of decimals up to [`MAX_DECIMALS`].
const POWERS_OF_TEN: [u64; MAX_DECIMALS as usize + 1] = [
    1,
    10,
    100,
    1_000,
    10_000,
    100_000,
    1_000_000,
    10_000_000,
    100_000_000,
    1_000_000_000,
];

/// Beyond this magnitude the fixed-point digits are not meaningful.
const LIMIT: f64 = 1e15;

/// Formats `value` with exactly `decimals` digits after the point.
///
/// ```
/// use kinematics::format::fixed;
/// assert_eq!(fixed(0.0049991670832, 6), "0.004999");
/// assert_eq!(fixed(-0.0001, 3), "0.000");
/// assert_eq!(fixed(-1.0, 0), "-1");
/// ```
pub fn fixed(value: f64, decimals: u8) -> String {
    fixed_text(value, decimals).as_str().to_owned()
}

/// Appends `value` with `decimals` digits after the point to a byte buffer: for a text built from
/// many numbers, such as SVG path data, which is then checked as UTF-8 once rather than once per
/// number. See [`fixed`] for the rules; what it appends is always whole UTF-8.
///
/// ```
/// let mut path = b"M".to_vec();
/// kinematics::format::write_fixed_bytes(&mut path, -1.5, 2);
/// assert_eq!(path, b"M-1.50");
/// ```
pub fn write_fixed_bytes(out: &mut Vec<u8>, value: f64, decimals: u8) {
    let mut buffer = [0; FixedText::CAPACITY];
    match write_digits(value, decimals, &mut buffer) {
        Ok(start) => out.extend_from_slice(&buffer[start..]),
        Err(word) => out.extend_from_slice(word.as_bytes()),
    }
}

/// A number as [`fixed`] writes it, held inline rather than on the heap: the plots format
/// hundreds of coordinates per update, and most of them are kept only to be compared with the
/// last update's and written into the page.
#[derive(Clone, Copy, PartialEq, Eq)]
pub struct FixedText {
    /// The text in `buffer[start..]`, right-aligned.
    buffer: [u8; FixedText::CAPACITY],
    start: u8,
}

impl FixedText {
    /// Room for the longest text: a sign, 15 whole digits, the point and 9 decimals.
    const CAPACITY: usize = 32;

    fn from_str(text: &str) -> FixedText {
        let mut buffer = [0u8; FixedText::CAPACITY];
        let start = FixedText::CAPACITY - text.len();
        buffer[start..].copy_from_slice(text.as_bytes());
        FixedText {
            buffer,
            start: start as u8,
        }
    }

    /// The number's text.
    pub fn as_str(&self) -> &str {
        // Only whole UTF-8 texts are ever written, so this never falls back.
        std::str::from_utf8(&self.buffer[usize::from(self.start)..]).unwrap_or_default()
    }
}

impl std::ops::Deref for FixedText {
    type Target = str;
    fn deref(&self) -> &str {
        self.as_str()
    }
}

impl std::fmt::Display for FixedText {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        formatter.write_str(self.as_str())
    }
}

impl std::fmt::Debug for FixedText {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::Debug::fmt(self.as_str(), formatter)
    }
}

/// `value` with `decimals` digits after the point, inline. See [`fixed`] for the rules.
///
/// ```
/// use kinematics::format::fixed_text;
/// assert_eq!(fixed_text(228.8, 2).as_str(), "228.80");
/// ```
pub fn fixed_text(value: f64, decimals: u8) -> FixedText {
    let mut text = FixedText {
        buffer: [0; FixedText::CAPACITY],
        start: 0,
    };
    match write_digits(value, decimals, &mut text.buffer) {
        Ok(start) => text.start = start as u8,
        Err(word) => return FixedText::from_str(word),
    }
    text
}

/// Writes `value` with `decimals` digits after the point right-aligned into `buffer` and
/// returns where it starts, or returns the word that stands for a value without digits.
fn write_digits(
    value: f64,
    decimals: u8,
    buffer: &mut [u8; FixedText::CAPACITY],
) -> Result<usize, &'static str> {
    if value.is_nan() {
        return Err("NaN");
    }
    if value.is_infinite() {
        return Err(if value > 0.0 { "∞" } else { "-∞" });
    }
    if value.abs() >= LIMIT {
        return Err(if value > 0.0 { "≥1e15" } else { "≤-1e15" });
    }
    let decimals = usize::from(decimals.min(MAX_DECIMALS));
    let scale = POWERS_OF_TEN[decimals];
    // The whole part and the fraction are rounded separately: below 10¹⁵ the
    // whole part fits a u64 and the fraction is exact in f64, whereas
    // |value| · 10⁹ would overflow u64 for values as small as 2·10¹⁰.
    // Conversions rather than `f64::round`, a library call in WebAssembly (and,
    // with `trunc`, on baseline x86-64); below 2⁵³ both ways are exact, and
    // through i64, whose conversions are single instructions where u64's are not.
    // Halves are judged after scaling, so 0.015 prints as 0.02, as a reader who
    // typed it expects, though the nearest f64 lies just below 0.015.
    let magnitude = value.abs();
    let whole_part = magnitude as i64;
    let scaled = (magnitude - whole_part as f64) * scale as i64 as f64;
    let truncated = scaled as i64;
    let mut fraction = truncated as u64 + u64::from(scaled - truncated as f64 >= 0.5);
    let mut whole = whole_part as u64;
    if fraction >= scale {
        whole += 1;
        fraction -= scale;
    }
    let negative = (whole != 0 || fraction != 0) && value < 0.0;
    // Right to left: the decimals (with their leading zeros), the point, the whole part; two
    // digits at a time, which halves the divisions of a typical coordinate.
    let mut start = FixedText::CAPACITY;
    let mut left = decimals;
    while left >= 2 {
        let (rest, pair) = split_last_pair(fraction);
        start -= 2;
        put_pair(buffer, start, pair);
        fraction = rest;
        left -= 2;
    }
    if left == 1 {
        // One digit is left of the fraction.
        start -= 1;
        buffer[start] = b'0' + fraction as u8;
    }
    if decimals > 0 {
        start -= 1;
        buffer[start] = b'.';
    }
    while whole >= 100 {
        let (rest, pair) = split_last_pair(whole);
        start -= 2;
        put_pair(buffer, start, pair);
        whole = rest;
    }
    if whole >= 10 {
        start -= 2;
        put_pair(buffer, start, whole as u8);
    } else {
        start -= 1;
        buffer[start] = b'0' + whole as u8;
    }
    if negative {
        start -= 1;
        buffer[start] = b'-';
    }
    Ok(start)
}

/// "00", "01", … "99", one after another.
const DIGIT_PAIRS: &[u8; 200] = b"\
    0001020304050607080910111213141516171819\
    2021222324252627282930313233343536373839\
    4041424344454647484950515253545556575859\
    6061626364656667686970717273747576777879\
    8081828384858687888990919293949596979899";

/// Writes the two digits of `pair`, below 100, at `start`.
#[inline(always)]
fn put_pair(buffer: &mut [u8; FixedText::CAPACITY], start: usize, pair: u8) {
    // `% 100` changes nothing for a pair, and tells the compiler the index is in the table.
    let at = 2 * usize::from(pair % 100);
    buffer[start] = DIGIT_PAIRS[at];
    buffer[start + 1] = DIGIT_PAIRS[at + 1];
}

/// `number / 100` and its last two decimal digits. Below 2³² by a multiply and a shift, which is
/// exact there (0x51EB_851F / 2³⁷ is 1/100 to within 2⁻³⁷): the module is built for size, and at
/// that setting the compiler keeps a 64-bit division instruction, tens of cycles, per pair.
#[inline(always)]
fn split_last_pair(number: u64) -> (u64, u8) {
    let rest = if number <= u64::from(u32::MAX) {
        (number * 0x51EB_851F) >> 37
    } else {
        number / 100
    };
    (rest, (number - rest * 100) as u8)
}

/// Formats a 2-vector as "(x, y)" with `decimals` digits each.
///
/// ```
/// use kinematics::format::pair;
/// assert_eq!(pair(glam::DVec2::new(-0.5, 0.5), 3), "(-0.500, 0.500)");
/// ```
pub fn pair(value: DVec2, decimals: u8) -> String {
    // Built as bytes and checked as UTF-8 once, not once per number: a readout of a pair is
    // made on every update.
    let mut bytes = Vec::with_capacity(2 * FixedText::CAPACITY + 4);
    bytes.push(b'(');
    write_fixed_bytes(&mut bytes, value.x, decimals);
    bytes.extend_from_slice(b", ");
    write_fixed_bytes(&mut bytes, value.y, decimals);
    bytes.push(b')');
    String::from_utf8(bytes).unwrap_or_default()
}

/// A 2-vector as [`pair`] writes it, held inline: for a pair written into a longer text, which
/// then needs no string of its own.
///
/// ```
/// use kinematics::format::pair_text;
/// let tip = pair_text(glam::DVec2::new(1.0, -0.25), 2);
/// assert_eq!(format!("tip at {tip}"), "tip at (1.00, -0.25)");
/// ```
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct PairText([FixedText; 2]);

/// `value` as "(x, y)" with `decimals` digits each, inline. See [`pair`].
pub fn pair_text(value: DVec2, decimals: u8) -> PairText {
    PairText([fixed_text(value.x, decimals), fixed_text(value.y, decimals)])
}

impl std::fmt::Display for PairText {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let [x, y] = &self.0;
        formatter.write_str("(")?;
        formatter.write_str(x)?;
        formatter.write_str(", ")?;
        formatter.write_str(y)?;
        formatter.write_str(")")
    }
}

/// Writes a value for a message about bad input: short, and exact enough
/// for a reader to recognise what they typed (up to six decimals, trailing
/// zeros removed).
pub fn describe_value(value: f64) -> String {
    // A tiny non-zero value keeps up to nine decimals, so a message about it
    // never claims it was zero.
    let decimals = if value != 0.0 && value.abs() < 5e-7 {
        MAX_DECIMALS
    } else {
        6
    };
    let mut text = fixed(value, decimals);
    if text.contains('.') && value.is_finite() && value.abs() < LIMIT {
        let trimmed = text.trim_end_matches('0').trim_end_matches('.').len();
        text.truncate(trimmed);
    }
    if text == "0" && value != 0.0 {
        text = if value < 0.0 {
            "-0.000000001 or closer to zero"
        } else {
            "0.000000001 or closer to zero"
        }
        .to_owned();
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounds_half_away_from_zero() {
        assert_eq!(fixed(0.5, 0), "1");
        assert_eq!(fixed(-0.5, 0), "-1");
        assert_eq!(fixed(1.25, 1), "1.3");
        assert_eq!(fixed(2.0, 2), "2.00");
        assert_eq!(fixed(0.015, 2), "0.02");
        assert_eq!(fixed(-2.5, 0), "-3");
    }

    #[test]
    fn never_prints_negative_zero() {
        for value in [-0.0, -1e-12, -0.0004, -4.9e-7] {
            assert_eq!(fixed(value, 3), "0.000", "{value}");
        }
        assert_eq!(fixed(-4.9e-7, 6), "0.000000");
        assert_eq!(fixed(-5.1e-7, 6), "-0.000001");
        assert_eq!(fixed(-0.0, 0), "0");
    }

    #[test]
    fn pads_fraction_digits() {
        assert_eq!(fixed(0.004999, 6), "0.004999");
        assert_eq!(fixed(12.05, 3), "12.050");
        assert_eq!(fixed(1e-9, 9), "0.000000001");
        assert_eq!(fixed(123456789.0, 0), "123456789");
    }

    #[test]
    fn unusual_values_have_words_not_digits() {
        assert_eq!(fixed(f64::NAN, 3), "NaN");
        assert_eq!(fixed(f64::INFINITY, 3), "∞");
        assert_eq!(fixed(f64::NEG_INFINITY, 3), "-∞");
        assert_eq!(fixed(1e20, 3), "≥1e15");
        assert_eq!(fixed(-1e300, 3), "≤-1e15");
        assert_eq!(fixed(1e14, 9).len(), "100000000000000.000000000".len());
        assert_eq!(fixed(1.0, 200), "1.000000000");
    }

    /// Numbers either side of 2³², where the split changes from a multiply to a division.
    fn around_the_u32_boundary() -> impl Iterator<Item = u64> {
        (0..100_000u64)
            .chain((u64::from(u32::MAX) - 100_000)..=(u64::from(u32::MAX) + 100_000))
            .chain([999_999_999_999_999, u64::MAX])
    }

    #[test]
    fn last_pair_split_is_exact_across_the_u32_boundary() {
        for number in around_the_u32_boundary() {
            let expected = (number / 100, (number % 100) as u8);
            assert_eq!(split_last_pair(number), expected, "{number}");
        }
        for pair in 0..100u8 {
            let mut buffer = [0; FixedText::CAPACITY];
            put_pair(&mut buffer, 0, pair);
            assert_eq!(&buffer[..2], format!("{pair:02}").as_bytes());
        }
    }

    #[test]
    fn describes_values_briefly() {
        assert_eq!(describe_value(-2.5), "-2.5");
        assert_eq!(describe_value(3.0), "3");
        assert_eq!(describe_value(f64::NAN), "NaN");
        assert_eq!(describe_value(-1e-9), "-0.000000001");
        assert_eq!(describe_value(-1e-12), "-0.000000001 or closer to zero");
        assert_eq!(describe_value(-0.0), "0");
    }
}
