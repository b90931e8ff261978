//! Property tests for every parser of untrusted input: typed numbers
//! (`parse_number`, `Controls::with_text`), element attributes and URL queries
//! (`Controls::from_query`, `query_pairs`), preset keys and the exercises'
//! answer boxes (`read_answer`, `Exercise::check`).
//!
//! The inputs come from a small deterministic generator (SplitMix64 with fixed
//! seeds), so a failure names its case and reproduces on every run; no
//! property-testing dependency is needed. Each property runs thousands of
//! cases; the whole file takes a few seconds in a debug build.

use experiment::exercise::{Exercise, Unit, read_answer};
use experiment::{
    CONTROLS, ControlId, Controls, NumberSpec, Preset, SettingId, StateKey, parse_number,
    query_pairs,
};

/// The control a spec of `CONTROLS` describes.
fn control(spec: &NumberSpec) -> ControlId {
    ControlId::from_key(spec.key).expect("a control's spec")
}

/// The setting a spec of `SETTINGS` describes.
fn setting(spec: &NumberSpec) -> SettingId {
    SettingId::from_key(spec.key).expect("a setting's spec")
}

/// How a notice quotes text from outside: its first 24 characters, control characters
/// replaced, so that nothing typed can pass for markup or a separator.
fn as_shown(text: &str) -> String {
    text.chars()
        .take(24)
        .map(|character| {
            if character.is_control() {
                char::REPLACEMENT_CHARACTER
            } else {
                character
            }
        })
        .collect()
}

/// True for the keys the interactions read, which the controls' parser leaves alone.
fn is_manipulation_key(key: &str) -> bool {
    StateKey::from_name(key)
        .is_some_and(|key| ControlId::from_key(key).is_none() && key != StateKey::Preset)
}

// ---------------------------------------------------------------------------
// The generator
// ---------------------------------------------------------------------------

/// SplitMix64: tiny, fast and good enough to spread test cases around.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// A number in `0..bound` (`bound` > 0).
    fn below(&mut self, bound: usize) -> usize {
        (self.next_u64() % bound as u64) as usize
    }

    fn chance(&mut self, percent: usize) -> bool {
        self.below(100) < percent
    }

    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }

    /// A uniformly spread float in `low..high`.
    fn uniform(&mut self, low: f64, high: f64) -> f64 {
        let unit = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        low + (high - low) * unit
    }

    /// Any finite or non-finite f64, from its bits: NaNs, infinities,
    /// subnormals, huge and tiny values all turn up.
    fn any_f64(&mut self) -> f64 {
        match self.below(10) {
            0 => *self.pick(&[
                0.0,
                -0.0,
                f64::MIN_POSITIVE,
                f64::MAX,
                f64::MIN,
                f64::EPSILON,
                5e-324,
                1e15,
                -1e15,
            ]),
            1 | 2 => self.uniform(-1e3, 1e3),
            3 => self.uniform(-3.0, 3.0),
            _ => f64::from_bits(self.next_u64()),
        }
    }

    /// A run of `length` characters drawn from `alphabet`.
    fn string_from(&mut self, alphabet: &[char], length: usize) -> String {
        (0..length).map(|_| *self.pick(alphabet)).collect()
    }
}

/// Characters a person, a paste or an attacker might put in a number field.
const NUMBERISH: &[char] = &[
    '0', '1', '2', '3', '4', '5', '6', '7', '8', '9', '0', '1', '5', '9', '.', '.', ',', '-', '+',
    'e', 'E', '−', ' ', '\t', '\n', '\u{a0}', '\u{2009}', '_', '\'', 'x', 'a', 'f', 'i', 'n', 'N',
    'I', '%', '&', '=', '#', '<', '>', '"', '\\', '/', '\u{0}', '٣', '０', '½', '∞', '–', '—',
    '\u{feff}', '\u{202e}', '🦀', 'é',
];

/// Fragments that exercise the parser's special cases when joined up.
const NUMBER_PARTS: &[&str] = &[
    "", "-", "+", "−", "--", "+-", "-+", "−−", "0", "00", "1", "12", "90", "180", "-180", "0.5",
    ".5", "5.", ".", ",", "0,5", "1,000", "1.000,5", "e", "E", "e5", "e-5", "e+5", "E−5", "e309",
    "e-400", "1e308", "9e999", "inf", "Inf", "infinity", "NaN", "nan", "-inf", "0x10", "1_000",
    " ", "\t", "\u{a0}", "\n", "١٢", "１２", "𝟙", "½", "1/2", "∞", "−∞", "%", "%2D", "&", "=",
    "<b>", "\u{0}", "\u{200b}", "\u{feff}",
];

/// A random string a number parser could be handed.
fn numberish_text(rng: &mut Rng) -> String {
    match rng.below(8) {
        // Any characters at all, sometimes many.
        0 => {
            let length = if rng.chance(5) {
                rng.below(10_000)
            } else {
                rng.below(24)
            };
            rng.string_from(NUMBERISH, length)
        }
        // Joined-up fragments.
        1..=3 => {
            let count = 1 + rng.below(5);
            (0..count).map(|_| *rng.pick(NUMBER_PARTS)).collect()
        }
        // Huge digit strings, with or without a point and exponent.
        4 => {
            // Mostly a few hundred digits (past f64's range), sometimes ten thousand.
            let length = 1 + if rng.chance(5) {
                rng.below(10_000)
            } else {
                rng.below(400)
            };
            let digits = rng.string_from(&['0', '1', '5', '9'], length);
            let mut text = String::new();
            if rng.chance(50) {
                text.push(*rng.pick(&['-', '+', '−']));
            }
            if rng.chance(30) {
                text.push_str("0.");
            }
            text.push_str(&digits);
            if rng.chance(30) {
                text.push_str(rng.pick::<&str>(&["e-400", "e400", "e0", "e-9999999999", "E+20"]));
            }
            text
        }
        // A real number as Rust formats it, maybe decorated.
        5 | 6 => {
            let text = plain(rng.any_f64());
            decorate(rng, &text)
        }
        // Any Unicode scalar values.
        _ => (0..rng.below(16))
            .filter_map(|_| char::from_u32((rng.next_u64() % 0x11_0000) as u32))
            .collect(),
    }
}

/// `value` as `Display` writes it (`{}`, never an exponent) or in `{:e}` form.
fn plain(value: f64) -> String {
    format!("{value}")
}

/// Surrounding space, a leading `+`, a Unicode minus or a decimal comma, at random.
fn decorate(rng: &mut Rng, text: &str) -> String {
    let mut text = text.to_owned();
    if rng.chance(30) && text.starts_with('-') {
        text = text.replacen('-', "−", 1);
    }
    if rng.chance(20) && !text.contains(',') {
        text = text.replacen('.', ",", 1);
    }
    if rng.chance(20) && !text.starts_with(['-', '−', '+']) {
        text.insert(0, '+');
    }
    if rng.chance(30) {
        text = format!(
            "{}{text}{}",
            rng.pick(&[" ", "\t", "  ", "\u{a0}"]),
            rng.pick(&["", " ", "\n"])
        );
    }
    text
}

/// Texts in one of the exact forms `parse_number` documents, with the value it must give.
fn documented_number(rng: &mut Rng) -> (String, f64) {
    let value = match rng.below(4) {
        0 => rng.uniform(-1e6, 1e6),
        1 => rng.uniform(-3.0, 3.0),
        2 => (rng.below(361) as f64) - 180.0,
        _ => {
            let value = f64::from_bits(rng.next_u64());
            if value.is_finite() { value } else { 1.5 }
        }
    };
    let text = match rng.below(3) {
        0 => format!("{value}"),
        1 => format!("{value:e}"),
        _ => format!("{value:E}"),
    };
    (decorate(rng, &text), value)
}

// ---------------------------------------------------------------------------
// parse_number
// ---------------------------------------------------------------------------

#[test]
fn parse_number_never_panics_and_only_returns_finite_values() {
    let mut rng = Rng::new(0x5eed_0001);
    for case in 0..20_000 {
        let text = numberish_text(&mut rng);
        if let Ok(value) = parse_number(&text) {
            assert!(value.is_finite(), "case {case}: {text:?} gave {value}");
        }
    }
}

#[test]
fn parse_number_refuses_words_and_overflow() {
    for text in [
        "", " ", "\t\n", "inf", "-inf", "+inf", "Infinity", "infinity", "NaN", "nan", "-NaN", "∞",
        "−∞", "1e309", "-1e309", "9e999", "0x10", "1_000", "1/2", "½", "١٢", "１２", "e5", ".",
        "-", "+", "−", "--1", "+-1", "1-", "1e", "1e-", "1.2.3", "1,000.5", "1 000", "<b>1</b>",
        "1\u{0}",
    ] {
        assert!(
            parse_number(text).is_err(),
            "{text:?} parsed as {:?}",
            parse_number(text)
        );
    }
    let huge = "9".repeat(400);
    assert!(
        parse_number(&huge).is_err(),
        "400 nines overflow to infinity"
    );
    assert!(parse_number(&format!("-{huge}")).is_err());
    let long = "1".repeat(10_000);
    assert!(
        parse_number(&long).is_err(),
        "10 000 ones overflow to infinity"
    );
}

#[test]
fn parse_number_reads_the_documented_forms_exactly() {
    for (text, expected) in [
        ("0", 0.0),
        ("-0", 0.0),
        ("90", 90.0),
        ("+90", 90.0),
        ("−90", -90.0),
        (" -0.5 ", -0.5),
        ("0,25", 0.25),
        ("−0,750", -0.75),
        (".5", 0.5),
        ("5.", 5.0),
        ("1e-3", 0.001),
        ("1E+2", 100.0),
        ("\u{a0}12\n", 12.0),
        ("0.1", 0.1),
        ("1e-400", 0.0),
    ] {
        assert_eq!(parse_number(text), Ok(expected), "{text:?}");
    }
}

/// A number as a person types it or the page prints it: at most 15
/// significant digits, and a decimal exponent (point position plus any `e`
/// part) within ±22, so its value is one correctly rounded operation away
/// from its digits.
fn typed_number(rng: &mut Rng) -> String {
    match rng.below(4) {
        // As the page prints it: fixed decimals.
        0 => {
            let value = match rng.below(3) {
                0 => rng.uniform(-180.0, 180.0),
                1 => rng.uniform(-2.0, 2.0),
                _ => rng.uniform(-1e6, 1e6),
            };
            kinematics::format::fixed(value, rng.below(10) as u8)
        }
        // As a number field shows a control's value.
        1 => {
            let spec = rng.pick(&CONTROLS);
            spec.format(rng.uniform(spec.min, spec.max))
        }
        // Digits with a point somewhere and maybe an exponent.
        _ => {
            let count = 1 + rng.below(15);
            let digits =
                rng.string_from(&['0', '1', '2', '3', '4', '5', '6', '7', '8', '9'], count);
            let point = rng.below(count + 1);
            let mut text = String::new();
            if rng.chance(40) {
                text.push('-');
            }
            text.push_str(&digits[..point]);
            text.push('.');
            text.push_str(&digits[point..]);
            let fraction = (count - point) as i32;
            if rng.chance(40) {
                let exponent = rng.below(23) as i32 - 22 + fraction;
                let exponent = exponent.clamp(-22 + fraction, 22 - point as i32);
                text.push_str(&format!("{}{exponent}", rng.pick(&["e", "E"])));
            }
            text
        }
    }
}

#[test]
fn parse_number_reads_typed_and_printed_numbers_exactly() {
    let mut rng = Rng::new(0x5eed_0002);
    for case in 0..20_000 {
        let text = typed_number(&mut rng);
        let expected: f64 = text
            .parse()
            .expect("the generator writes Rust-readable numbers");
        let decorated = decorate(&mut rng, &text);
        assert_eq!(
            parse_number(&decorated).map(f64::to_bits),
            Ok(expected.to_bits()),
            "case {case}: {decorated:?} should be {expected:e}"
        );
    }
}

#[test]
fn parse_number_is_within_rounding_of_any_printed_f64() {
    // Rust's shortest round-trip form has up to 17 significant digits; those
    // may be off by a few units in the last place (not visible at the six
    // decimals any readout shows), never more.
    let mut rng = Rng::new(0x5eed_000e);
    for case in 0..20_000 {
        let (text, value) = documented_number(&mut rng);
        if value != 0.0 && !(1e-300..1e300).contains(&value.abs()) {
            continue;
        }
        let parsed = parse_number(&text).unwrap_or_else(|problem| {
            panic!("case {case}: {text:?} ({value:e}) refused: {problem:?}")
        });
        let error = if value == 0.0 {
            parsed.abs()
        } else {
            ((parsed - value) / value).abs()
        };
        assert!(
            error <= 1e-14 && parsed.is_sign_negative() == value.is_sign_negative(),
            "case {case}: {text:?} gave {parsed:e}, expected {value:e}"
        );
    }
}

/// What `parse_number` is documented to accept, written independently of it:
/// optional sign (`+`, `-`, `−`), digits with at most one point (a comma
/// counts as the point when the text has no `.`), at least one digit, an
/// optional exponent with its own sign; the value as the standard library
/// reads it, when finite.
fn reference_parse(text: &str) -> Option<f64> {
    let trimmed = text.trim();
    let comma_is_point = !trimmed.contains('.');
    let mut normal = String::new();
    let mut chars = trimmed.chars().peekable();
    if let Some(sign @ ('+' | '-' | '−')) = chars.peek().copied() {
        chars.next();
        if sign != '+' {
            normal.push('-');
        }
    }
    let (mut digits, mut points) = (0, 0);
    while let Some(&character) = chars.peek() {
        match character {
            '0'..='9' => digits += 1,
            '.' => points += 1,
            ',' if comma_is_point => points += 1,
            _ => break,
        }
        normal.push(if character == ',' { '.' } else { character });
        chars.next();
    }
    if digits == 0 || points > 1 {
        return None;
    }
    if let Some('e' | 'E') = chars.peek() {
        chars.next();
        normal.push('e');
        if let Some(sign @ ('+' | '-' | '−')) = chars.peek().copied() {
            chars.next();
            normal.push(if sign == '+' { '+' } else { '-' });
        }
        let mut exponent_digits = 0;
        while let Some(&character @ '0'..='9') = chars.peek() {
            normal.push(character);
            exponent_digits += 1;
            chars.next();
        }
        if exponent_digits == 0 {
            return None;
        }
    }
    if chars.next().is_some() {
        return None;
    }
    normal.parse::<f64>().ok().filter(|value| value.is_finite())
}

#[test]
fn parse_number_accepts_exactly_the_documented_grammar() {
    let mut rng = Rng::new(0x5eed_000f);
    for case in 0..20_000 {
        let text = if rng.chance(50) {
            numberish_text(&mut rng)
        } else {
            documented_number(&mut rng).0
        };
        let reference = reference_parse(&text);
        let parsed = parse_number(&text).ok();
        match (parsed, reference) {
            (Some(parsed), Some(reference)) => {
                let tolerance = 1e-14 * reference.abs().max(1e-300);
                assert!(
                    (parsed - reference).abs() <= tolerance || reference.abs() < 1e-300,
                    "case {case}: {text:?} gave {parsed:e}, expected {reference:e}"
                );
            }
            (None, None) => {}
            (parsed, reference) => panic!(
                "case {case}: {text:?}: parse_number gave {parsed:?}, the documented grammar {reference:?}"
            ),
        }
    }
}

#[test]
fn parse_number_ignores_surrounding_space_and_honours_signs() {
    let mut rng = Rng::new(0x5eed_0003);
    for case in 0..10_000 {
        let text = numberish_text(&mut rng);
        let core = text.trim();
        let padded = format!(" \t{core}\u{a0}\n");
        assert_eq!(
            parse_number(&padded),
            parse_number(core),
            "case {case}: {text:?}"
        );
        if core.is_empty() || core.starts_with(['-', '+', '−']) {
            continue;
        }
        let Ok(value) = parse_number(core) else {
            for prefix in ["-", "+", "−"] {
                let signed = format!("{prefix}{core}");
                assert!(
                    parse_number(&signed).is_err(),
                    "case {case}: {signed:?} parsed"
                );
            }
            continue;
        };
        assert_eq!(
            parse_number(&format!("+{core}")),
            Ok(value),
            "case {case}: +{core:?}"
        );
        assert_eq!(
            parse_number(&format!("-{core}")),
            Ok(-value),
            "case {case}: -{core:?}"
        );
        assert_eq!(
            parse_number(&format!("−{core}")),
            Ok(-value),
            "case {case}: −{core:?}"
        );
    }
}

// ---------------------------------------------------------------------------
// Controls: typed text, values, queries
// ---------------------------------------------------------------------------

fn assert_in_range(controls: &Controls, context: &str) {
    for spec in &CONTROLS {
        let value = controls.get(control(spec));
        assert!(
            value.is_finite(),
            "{context}: {} = {value}",
            spec.key.name()
        );
        assert!(
            (spec.min..=spec.max).contains(&value),
            "{context}: {} = {value} is outside {}..={}",
            spec.key.name(),
            spec.min,
            spec.max
        );
    }
}

/// A random state within the ranges, with values of any precision.
fn random_controls(rng: &mut Rng) -> Controls {
    let mut controls = Controls::default();
    for spec in &CONTROLS {
        if rng.chance(20) {
            continue;
        }
        let value = match rng.below(4) {
            0 => *rng.pick(&[spec.min, spec.max, spec.default, 0.0]),
            _ => rng.uniform(spec.min, spec.max),
        };
        controls = controls.with(control(spec), value).0;
    }
    controls
}

#[test]
fn with_text_keeps_every_control_finite_in_range_and_explains() {
    let mut rng = Rng::new(0x5eed_0004);
    for case in 0..5_000 {
        let start = random_controls(&mut rng);
        for spec in &CONTROLS {
            let text = if rng.chance(50) {
                numberish_text(&mut rng)
            } else {
                documented_number(&mut rng).0
            };
            let context = format!("case {case}, {} = {text:?}", spec.key.name());
            let (next, notice) = start.with_text(control(spec), &text);
            assert_in_range(&next, &context);
            // Only the control concerned changes.
            for other in CONTROLS
                .iter()
                .filter(|other| control(other) != control(spec))
            {
                assert_eq!(
                    next.get(control(other)).to_bits(),
                    start.get(control(other)).to_bits(),
                    "{context}: {} changed",
                    other.key.name()
                );
            }
            match parse_number(&text) {
                Err(_) => {
                    assert_eq!(next, start, "{context}: unparsable text changed the state");
                    let notice = notice.unwrap_or_else(|| panic!("{context}: no notice"));
                    assert_eq!(notice.key, Some(spec.key), "{context}");
                    assert!(
                        notice.message.contains(spec.label),
                        "{context}: {}",
                        notice.message
                    );
                    if !text.trim().is_empty() {
                        let shown = as_shown(&text);
                        assert!(
                            notice.message.contains(&shown),
                            "{context}: the notice does not name the text: {}",
                            notice.message
                        );
                    }
                }
                Ok(value) if (spec.min..=spec.max).contains(&value) => {
                    assert_eq!(next.get(control(spec)), value, "{context}");
                    assert_eq!(notice, None, "{context}");
                }
                Ok(value) => {
                    let expected = if value < spec.min { spec.min } else { spec.max };
                    assert_eq!(next.get(control(spec)), expected, "{context}: not clamped");
                    let notice = notice.unwrap_or_else(|| panic!("{context}: no notice"));
                    assert_eq!(notice.key, Some(spec.key), "{context}");
                    assert!(
                        notice.message.contains(spec.label),
                        "{context}: {}",
                        notice.message
                    );
                    assert!(
                        notice
                            .message
                            .contains(&kinematics::format::describe_value(value)),
                        "{context}: the notice does not name {value}: {}",
                        notice.message
                    );
                }
            }
        }
    }
}

#[test]
fn with_keeps_every_control_finite_in_range() {
    let mut rng = Rng::new(0x5eed_0005);
    for case in 0..20_000 {
        let start = random_controls(&mut rng);
        let spec = rng.pick(&CONTROLS);
        let value = rng.any_f64();
        let (next, notice) = start.with(control(spec), value);
        let context = format!("case {case}, {} = {value:e}", spec.key.name());
        assert_in_range(&next, &context);
        if !value.is_finite() {
            assert_eq!(next, start, "{context}");
            assert!(notice.is_some(), "{context}: no notice");
        } else if (spec.min..=spec.max).contains(&value) {
            assert_eq!(next.get(control(spec)), value, "{context}");
            assert!(notice.is_none(), "{context}: {notice:?}");
        } else {
            assert!(notice.is_some(), "{context}: clamped without a notice");
        }
    }
}

/// Query keys: the real ones most of the time, junk otherwise.
fn query_key(rng: &mut Rng) -> String {
    let real = ["q1", "q2", "rate1", "rate2", "dt", "preset"];
    match rng.below(10) {
        0..=6 => (*rng.pick(&real)).to_owned(),
        7 => {
            let key = *rng.pick(&real);
            escape_some(rng, key)
        }
        8 if rng.chance(10) => "a".repeat(100),
        _ => (*rng.pick(&[
            "",
            "Q1",
            "q3",
            "rate",
            "dt ",
            " q1",
            "q1[]",
            "__proto__",
            "constructor",
            "%",
            "%zz",
            "%e2%88%92",
            "q%31",
            "x=y",
            "🦀",
            "<script>",
        ]))
        .to_owned(),
    }
}

/// Percent-escapes some bytes of `text`, and sometimes writes a malformed escape.
fn escape_some(rng: &mut Rng, text: &str) -> String {
    let mut out = String::new();
    for byte in text.bytes() {
        if rng.chance(30) {
            let hex = if rng.chance(50) {
                format!("%{byte:02x}")
            } else {
                format!("%{byte:02X}")
            };
            out.push_str(&hex);
        } else {
            out.push(char::from(byte));
        }
    }
    out
}

/// Query values: numbers of every kind, escapes good and bad, junk.
fn query_value(rng: &mut Rng) -> String {
    match rng.below(12) {
        0..=2 => documented_number(rng).0.replace(' ', "+"),
        3 | 4 => numberish_text(rng),
        5 => {
            let text = documented_number(rng).0;
            escape_some(rng, &text)
        }
        6 => format!("%e2%88%92{}", rng.below(400)),
        7 => (*rng.pick(Preset::ALL.map(Preset::key).as_slice())).to_owned(),
        8 => (*rng.pick(&[
            "%",
            "%%",
            "%zz",
            "%2",
            "%g0",
            "%e2%88",
            "%ff%fe",
            "%c0%af",
            "%00",
            "%2B5",
            "%26q1=3",
            "1%",
            "5%2",
            "%E2%88%9290",
            "+",
            "++",
            "&",
            "=",
            "==5",
            "%3Cb%3E",
            "null",
            "undefined",
            "true",
            "[]",
            "{}",
        ]))
        .to_owned(),
        9 => String::new(),
        10 => format!("{}", rng.uniform(-1e20, 1e20)),
        _ => (0..rng.below(12))
            .filter_map(|_| char::from_u32((rng.next_u64() % 0x11_0000) as u32))
            .collect(),
    }
}

/// A random query: pairs joined by `&`, sometimes with a `?`, empty pairs, no `=`.
fn random_query(rng: &mut Rng) -> String {
    let mut query = String::new();
    if rng.chance(30) {
        query.push('?');
    }
    for index in 0..rng.below(9) {
        if index > 0 || rng.chance(10) {
            query.push_str(rng.pick::<&str>(&["&", "&", "&", "&&"]));
        }
        query.push_str(&query_key(rng));
        if !rng.chance(10) {
            query.push('=');
            query.push_str(&query_value(rng));
        }
    }
    query
}

#[test]
fn from_query_never_panics_and_stays_in_range() {
    let mut rng = Rng::new(0x5eed_0006);
    for case in 0..20_000 {
        let query = random_query(&mut rng);
        let (controls, notices) = Controls::from_query(&query);
        assert_in_range(&controls, &format!("case {case}: {query:?}"));
        for notice in &notices {
            assert!(
                !notice.message.is_empty(),
                "case {case}: {query:?}: empty notice"
            );
        }
        // No pair is lost: one notice at most per pair.
        assert!(
            notices.len() <= query_pairs(&query).count(),
            "case {case}: {query:?}"
        );
    }
}

#[test]
fn from_query_agrees_with_with_text_for_each_pair() {
    // Applying the decoded pairs one by one through `with_text` (after any
    // preset) gives the same state and one notice per bad pair.
    let mut rng = Rng::new(0x5eed_0007);
    for case in 0..10_000 {
        let query = random_query(&mut rng);
        let pairs: Vec<(String, String)> = query_pairs(&query).collect();
        let mut expected = Controls::default();
        let mut bad = 0;
        for (_, value) in pairs.iter().filter(|(key, _)| key == "preset") {
            match Preset::from_key(value) {
                Some(preset) => expected = preset.controls(),
                None => bad += 1,
            }
        }
        for (key, value) in pairs.iter().filter(|(key, _)| key != "preset") {
            match StateKey::from_name(key).and_then(ControlId::from_key) {
                Some(id) => {
                    let (next, notice) = expected.with_text(id, value);
                    expected = next;
                    bad += usize::from(notice.is_some());
                }
                None => bad += 1,
            }
        }
        let (controls, notices) = Controls::from_query(&query);
        assert_eq!(controls, expected, "case {case}: {query:?}");
        assert_eq!(notices.len(), bad, "case {case}: {query:?}: {notices:?}");
    }
}

#[test]
fn from_query_notices_name_the_bad_value() {
    let mut rng = Rng::new(0x5eed_0008);
    for case in 0..10_000 {
        let spec = rng.pick(&CONTROLS);
        let raw = query_value(&mut rng);
        if raw.contains('&') {
            continue;
        }
        let query = format!("{}={raw}", spec.key.name());
        let decoded = query_pairs(&query)
            .next()
            .map(|(_, value)| value)
            .unwrap_or_default();
        let (controls, notices) = Controls::from_query(&query);
        let context = format!("case {case}: {query:?} (decoded {decoded:?})");
        assert_in_range(&controls, &context);
        match parse_number(&decoded) {
            Ok(value) if (spec.min..=spec.max).contains(&value) => {
                assert!(notices.is_empty(), "{context}: {notices:?}");
                assert_eq!(controls.get(control(spec)), value, "{context}");
            }
            Ok(value) => {
                assert_eq!(notices.len(), 1, "{context}: {notices:?}");
                let message = &notices[0].message;
                assert!(message.contains(spec.label), "{context}: {message}");
                assert!(
                    message.contains(&kinematics::format::describe_value(value)),
                    "{context}: {message}"
                );
            }
            Err(_) => {
                assert_eq!(notices.len(), 1, "{context}: {notices:?}");
                let message = &notices[0].message;
                assert!(message.contains(spec.label), "{context}: {message}");
                assert_eq!(
                    controls.get(control(spec)),
                    spec.default,
                    "{context}: default not kept"
                );
                if !decoded.trim().is_empty() {
                    let shown = as_shown(&decoded);
                    assert!(message.contains(&shown), "{context}: {message}");
                }
            }
        }
    }
}

#[test]
fn from_query_decodes_percent_escapes() {
    let cases: &[(&str, f64)] = &[
        ("q1=%e2%88%925", -5.0),
        ("q1=%E2%88%9245", -45.0),
        ("q1=%2D30", -30.0),
        ("q1=%2B30", 30.0),
        ("q1=+30", 30.0),
        ("q1=0%2C5", 0.5),
        ("q%31=12", 12.0),
        ("?q1=7", 7.0),
        ("&&q1=8&&", 8.0),
    ];
    for (query, expected) in cases {
        let (controls, notices) = Controls::from_query(query);
        assert_eq!(controls.get(ControlId::ShoulderAngle), *expected, "{query}");
        assert!(notices.is_empty(), "{query}: {notices:?}");
    }
    for (query, named) in [
        ("q1=%", "%"),
        ("q1=%zz", "%zz"),
        ("q1=5%", "5%"),
        ("q1=%2", "%2"),
        // Escapes that would not make UTF-8 leave the value as written.
        ("q1=%e2%88", "%e2%88"),
        ("q1=%26q2%3D3", "&q2=3"),
        ("q1=%3Cb%3E", "<b>"),
    ] {
        let (controls, notices) = Controls::from_query(query);
        assert_eq!(controls, Controls::default(), "{query}");
        assert_eq!(notices.len(), 1, "{query}: {notices:?}");
        assert!(
            notices[0].message.contains(named),
            "{query}: {}",
            notices[0].message
        );
    }
    let (_, notices) = Controls::from_query("bogus%zz=1");
    assert!(notices[0].message.contains("bogus%zz"), "{notices:?}");
}

#[test]
fn to_query_round_trips_exactly_on_the_displayed_grid() {
    // A value with no more decimals than the number field shows (the control's
    // own decimals plus three) comes back bit for bit.
    let mut rng = Rng::new(0x5eed_0009);
    for case in 0..10_000 {
        let mut query = String::new();
        for spec in &CONTROLS {
            let decimals = u32::from(spec.decimals) + rng.below(4) as u32;
            let scale = 10i64.pow(decimals);
            let low = (spec.min * scale as f64) as i64;
            let high = (spec.max * scale as f64) as i64;
            let units = low + (rng.next_u64() % (high - low + 1) as u64) as i64;
            let text = format!(
                "{}{}.{:0width$}",
                if units < 0 { "-" } else { "" },
                units.abs() / scale,
                units.abs() % scale,
                width = decimals as usize
            );
            query.push_str(&format!("{}={text}&", spec.key.name()));
        }
        let (controls, notices) = Controls::from_query(&query);
        assert!(notices.is_empty(), "case {case}: {query}: {notices:?}");
        let written = controls.to_query();
        let (again, notices) = Controls::from_query(&written);
        assert!(notices.is_empty(), "case {case}: {written}: {notices:?}");
        assert_eq!(again, controls, "case {case}: {query} → {written}");
        assert_eq!(again.to_query(), written, "case {case}");
    }
}

#[test]
fn to_query_round_trips_any_state_to_its_displayed_precision() {
    let mut rng = Rng::new(0x5eed_000a);
    for case in 0..10_000 {
        let controls = random_controls(&mut rng);
        let written = controls.to_query();
        let (again, notices) = Controls::from_query(&written);
        assert!(notices.is_empty(), "case {case}: {written}: {notices:?}");
        assert_in_range(&again, &written);
        for spec in &CONTROLS {
            let tolerance = 0.5 * 10f64.powi(-(i32::from(spec.decimals) + 3)) * (1.0 + 1e-9);
            let (was, is) = (controls.get(control(spec)), again.get(control(spec)));
            assert!(
                (was - is).abs() <= tolerance,
                "case {case}: {} {was} came back as {is} via {written}",
                spec.key.name()
            );
        }
        // The state that came back survives further round trips unchanged: a
        // shared link is stable.
        let (third, notices) = Controls::from_query(&again.to_query());
        assert!(notices.is_empty(), "case {case}: {notices:?}");
        assert_eq!(
            third,
            again,
            "case {case}: {written} → {}",
            again.to_query()
        );
        assert_eq!(third.to_query(), again.to_query(), "case {case}");
    }
}

#[test]
fn the_default_state_and_every_preset_round_trip() {
    let mut states = vec![("default", Controls::default())];
    states.extend(Preset::ALL.map(|preset| (preset.key(), preset.controls())));
    for (name, controls) in states {
        let (again, notices) = Controls::from_query(&controls.to_query());
        assert_eq!(again, controls, "{name}: {}", controls.to_query());
        assert!(notices.is_empty(), "{name}: {notices:?}");
    }
    assert_eq!(
        Controls::default().to_query(),
        "q1=0&q2=90&rate1=0.50&rate2=-0.50&dt=0.20"
    );
}

#[test]
fn preset_keys_round_trip() {
    for preset in Preset::ALL {
        let key = preset.key();
        assert_eq!(Preset::from_key(key), Some(preset), "{key}");
        assert_eq!(
            Preset::from_key(&format!(" {key}\t")),
            Some(preset),
            "{key} padded"
        );
        assert_eq!(Preset::matching(&preset.controls()), Some(preset), "{key}");
        assert!(Preset::key_list().contains(key), "{key}");
        for query in [
            format!("preset={key}"),
            format!("?preset={}", escape_all(key)),
            format!("preset={}", key.replace('-', "%2d")),
        ] {
            let (controls, notices) = Controls::from_query(&query);
            assert_eq!(controls, preset.controls(), "{query}");
            assert!(notices.is_empty(), "{query}: {notices:?}");
        }
        // Explicit values override the preset wherever they stand in the query.
        let (controls, _) = Controls::from_query(&format!("q1=45&preset={key}"));
        assert_eq!(controls.get(ControlId::ShoulderAngle), 45.0, "{key}");
        assert_eq!(
            controls.get(ControlId::ElbowAngle),
            preset.controls().get(ControlId::ElbowAngle)
        );
    }
    for bad in [
        "",
        "Straight",
        "STRAIGHT",
        "straight-arms",
        "null motion",
        "nullmotion",
        "🦀",
    ] {
        assert_eq!(Preset::from_key(bad), None, "{bad:?}");
        let (controls, notices) = Controls::from_query(&format!("preset={bad}"));
        assert_eq!(controls, Controls::default(), "{bad:?}");
        assert_eq!(notices.len(), 1, "{bad:?}: {notices:?}");
        assert!(
            notices[0].message.contains(bad),
            "{bad:?}: {}",
            notices[0].message
        );
    }
    let keys: Vec<&str> = Preset::ALL.map(Preset::key).to_vec();
    let mut unique = keys.clone();
    unique.sort_unstable();
    unique.dedup();
    unique.sort_by_key(|key| keys.iter().position(|other| other == key));
    assert_eq!(unique, keys, "preset keys are distinct");
}

fn escape_all(text: &str) -> String {
    text.bytes().map(|byte| format!("%{byte:02X}")).collect()
}

#[test]
fn query_pairs_never_panics_and_decodes_what_it_encodes() {
    let mut rng = Rng::new(0x5eed_000b);
    for case in 0..10_000 {
        let query = random_query(&mut rng);
        for (key, value) in query_pairs(&query) {
            // Keys and values are whole strings with no raw separators left in them
            // unless they came from an escape.
            assert!(
                key.len() <= query.len() && value.len() <= query.len() * 3,
                "case {case}"
            );
        }
        // Any text, escaped byte by byte, decodes back to itself.
        let text = numberish_text(&mut rng);
        let encoded = format!("k={}", escape_all(&text));
        let decoded: Vec<(String, String)> = query_pairs(&encoded).collect();
        assert_eq!(
            decoded,
            vec![("k".to_owned(), text.clone())],
            "case {case}: {text:?}"
        );
    }
}

#[test]
fn every_control_spec_is_consistent() {
    for spec in &CONTROLS {
        let NumberSpec {
            min,
            max,
            default,
            step,
            ..
        } = *spec;
        assert!(
            min < max && (min..=max).contains(&default) && step > 0.0,
            "{}",
            spec.key.name()
        );
        assert_eq!(ControlId::from_key(spec.key), Some(control(spec)));
        assert_eq!(control(spec).spec().key, spec.key);
        for value in [min, max, default] {
            assert_eq!(
                parse_number(&spec.format(value)),
                Ok(value),
                "{} {value}",
                spec.key.name()
            );
        }
    }
}

// ---------------------------------------------------------------------------
// Exercises
// ---------------------------------------------------------------------------

#[test]
fn exercise_check_never_panics_on_any_input() {
    let mut rng = Rng::new(0x5eed_000c);
    for case in 0..20_000 {
        let exercise = if rng.chance(50) {
            Exercise::ArmVelocity
        } else {
            Exercise::Composition
        };
        let answer = exercise.answer();
        let count = rng.below(exercise.fields().len() + 3);
        let texts: Vec<String> = (0..count)
            .map(|index| match rng.below(5) {
                0 => numberish_text(&mut rng),
                1 => documented_number(&mut rng).0,
                // Near the answer, so the close / sign / swap branches are reached.
                2 | 3 => {
                    let base = answer.get(index).copied().unwrap_or(0.0);
                    let value = match rng.below(4) {
                        0 => base,
                        1 => -base,
                        2 => base + rng.uniform(-0.03, 0.03),
                        _ => answer.get(index ^ 1).copied().unwrap_or(base),
                    };
                    decorate(&mut rng, &format!("{value:.4}"))
                }
                // Fractions and units, well formed or not.
                _ => {
                    let numerator = rng.below(41) as i64 - 20;
                    let denominator = rng.below(9) as i64 - 4;
                    let unit = *rng.pick(&["", " m", "m/s", " m s⁻¹", " rad", " kg", "/"]);
                    format!("{numerator}/{denominator}{unit}")
                }
            })
            .collect();
        let refs: Vec<&str> = texts.iter().map(String::as_str).collect();
        let verdict = exercise.check(&refs);
        assert!(
            ["right", "close", "wrong", "unreadable"].contains(&verdict.kind()),
            "case {case}"
        );
        assert!(!verdict.message().is_empty(), "case {case}: {refs:?}");
        let parsed: Vec<_> = (0..exercise.fields().len())
            .map(|index| exercise.read(index, refs.get(index).copied().unwrap_or("")))
            .collect();
        if parsed.iter().any(Result::is_err) {
            assert_eq!(verdict.kind(), "unreadable", "case {case}: {refs:?}");
        } else {
            assert_ne!(verdict.kind(), "unreadable", "case {case}: {refs:?}");
            assert!(
                !verdict.message().contains("NaN"),
                "case {case}: {}",
                verdict.message()
            );
        }
    }
}

#[test]
fn answers_read_as_fractions_agree_with_their_decimals() {
    let mut rng = Rng::new(0x5eed_000e);
    for case in 0..5_000 {
        let (text, value) = documented_number(&mut rng);
        let denominator = (rng.below(7) + 1) as f64;
        let fraction = format!("{text}/{denominator}");
        let unit = *rng.pick(&[
            ("", Unit::None),
            (" m", Unit::Metres),
            (" m/s", Unit::MetresPerSecond),
        ]);
        let read = read_answer(&format!("{fraction}{}", unit.0), unit.1);
        match read {
            Ok(read) => assert!(
                (read - value / denominator).abs() <= 1e-12 * (1.0 + read.abs()),
                "case {case}: {fraction} read as {read}"
            ),
            Err(problem) => assert!(
                !(value / denominator).is_finite(),
                "case {case}: {fraction}{} refused: {problem:?}",
                unit.0
            ),
        }
    }
}

#[test]
fn exercise_numbers_parse_only_the_lessons_two() {
    let mut rng = Rng::new(0x5eed_000d);
    for _ in 0..5_000 {
        let text = numberish_text(&mut rng);
        let expected = match text.trim() {
            "1" => Some(Exercise::ArmVelocity),
            "2" => Some(Exercise::Composition),
            _ => None,
        };
        assert_eq!(Exercise::from_number(&text), expected, "{text:?}");
    }
}

// ---------------------------------------------------------------------------
// Attribute lists and the interaction settings
// ---------------------------------------------------------------------------

/// A random attribute list: known names, `all`, `none`, junk, odd separators.
fn random_list(rng: &mut Rng, known: &[&str]) -> String {
    let mut words: Vec<String> = Vec::new();
    for _ in 0..rng.below(6) {
        let word = match rng.below(6) {
            0..=2 => (*rng.pick(known)).to_owned(),
            3 => (*rng.pick(&[
                "all",
                "none",
                "",
                "ALL",
                "Ellipse",
                "drag",
                "null space",
                "🦀",
            ]))
            .to_owned(),
            4 => format!(" {} ", rng.pick(known)),
            _ => numberish_text(rng),
        };
        words.push(word);
    }
    let separator = *rng.pick(&[" ", ",", ", ", "\t", "\n", "  "]);
    words.join(separator)
}

/// The words of a list as the attribute documents them: separated by spaces or commas.
fn list_words(list: &str) -> Vec<&str> {
    list.split([' ', ',', '\t', '\n'])
        .map(str::trim)
        .filter(|word| !word.is_empty())
        .collect()
}

#[test]
fn overlay_and_interaction_lists_turn_on_exactly_what_they_name() {
    use experiment::{Interaction, Interactions, Overlay, Overlays};
    let overlay_keys: Vec<&str> = Overlay::ALL.map(Overlay::name).to_vec();
    let interaction_keys: Vec<&str> = Interaction::ALL.map(Interaction::name).to_vec();
    let mut rng = Rng::new(0x5eed_0010);
    for case in 0..10_000 {
        check_list(
            &mut rng,
            case,
            &Overlay::ALL,
            Overlay::name,
            |list, overlay| Overlays::from_list(list).contains(overlay),
        );
        // Read the same in both builds; built without them, as the light module is, none
        // of the interactions a list names is on.
        let list = random_list(&mut rng, &interaction_keys);
        let words = list_words(&list);
        let parsed = Interactions::from_list(&list);
        let mut named = Interactions::NONE;
        for interaction in Interaction::ALL {
            let listed = words.contains(&"all") || words.contains(&interaction.name());
            named = named.with(interaction, listed);
            assert_eq!(
                parsed.contains(interaction),
                listed && cfg!(feature = "interactions"),
                "case {case}: {list:?}, {}",
                interaction.name()
            );
        }
        assert_eq!(parsed, named, "case {case}: {list:?}");
    }
    assert_eq!(Overlays::from_list("none"), Overlays::NONE);
    assert_eq!(Overlays::from_list(&overlay_keys.join(",")), Overlays::ALL);
    assert_eq!(Interactions::from_list(""), Interactions::NONE);
    let every = Interactions::from_list(&interaction_keys.join(" "));
    assert_eq!(
        Interaction::ALL.map(|interaction| every.contains(interaction)),
        [cfg!(feature = "interactions"); Interaction::ALL.len()]
    );
}

/// One random list of the names of `items`: each item must be on exactly when the list names
/// it or says `all`.
fn check_list<T: Copy>(
    rng: &mut Rng,
    case: usize,
    items: &[T],
    key: fn(T) -> &'static str,
    on: impl Fn(&str, T) -> bool,
) {
    let keys: Vec<&str> = items.iter().map(|&item| key(item)).collect();
    let list = random_list(rng, &keys);
    let words = list_words(&list);
    for &item in items {
        let named = words.contains(&"all") || words.contains(&key(item));
        assert_eq!(
            on(&list, item),
            named,
            "case {case}: {list:?}, {}",
            key(item)
        );
    }
}

fn assert_manipulation_in_range(state: &experiment::Manipulation, context: &str) {
    use experiment::state::{REQUEST_LIMIT, TARGET_LIMIT};
    for spec in &experiment::SETTINGS {
        let value = state.get(setting(spec));
        assert!(
            value.is_finite() && (spec.min..=spec.max).contains(&value),
            "{context}: {} = {value} is outside {}..={}",
            spec.key.name(),
            spec.min,
            spec.max
        );
    }
    let target = state.target();
    assert!(
        target.is_finite() && target.x.abs() <= TARGET_LIMIT && target.y.abs() <= TARGET_LIMIT,
        "{context}: target {target:?}"
    );
    if let Some(request) = state.request() {
        assert!(
            request.is_finite()
                && request.x.abs() <= REQUEST_LIMIT
                && request.y.abs() <= REQUEST_LIMIT,
            "{context}: request {request:?}"
        );
    }
}

#[test]
fn interaction_settings_from_pairs_stay_finite_in_range_and_explain() {
    use experiment::{Interactions, Manipulation};
    let keys = [
        "l1", "l2", "damping", "tx", "ty", "vx", "vy", "q1", "preset", "L1", "t x", "", "🦀",
    ];
    let mut rng = Rng::new(0x5eed_0011);
    for case in 0..10_000 {
        let pairs: Vec<(String, String)> = (0..rng.below(8))
            .map(|_| ((*rng.pick(&keys)).to_owned(), query_value(&mut rng)))
            .collect();
        let interactions = if rng.chance(70) {
            Interactions::ALL
        } else {
            Interactions::NONE
        };
        let (state, notices) = Manipulation::from_pairs(
            interactions,
            pairs
                .iter()
                .map(|(key, value)| (key.as_str(), value.as_str())),
        );
        let context = format!("case {case}: {pairs:?}");
        assert_manipulation_in_range(&state, &context);
        // One notice at most per pair it reads, and each unreadable value is named.
        let read: Vec<&(String, String)> = pairs
            .iter()
            .filter(|(key, _)| is_manipulation_key(key))
            .collect();
        assert!(notices.len() <= read.len(), "{context}: {notices:?}");
        for (key, value) in read {
            if parse_number(value).is_err() {
                // A setting given nothing but space says so; anything else is quoted.
                let is_setting = matches!(key.as_str(), "l1" | "l2" | "damping");
                let shown = if is_setting && value.trim().is_empty() {
                    "no value given".to_owned()
                } else {
                    as_shown(value)
                };
                assert!(
                    notices.iter().any(|notice| notice.message.contains(&shown)),
                    "{context}: no notice names {key}={value:?}: {notices:?}"
                );
            }
        }
        // The controls' parser leaves these keys alone rather than calling them unknown.
        let query: String = pairs
            .iter()
            .filter(|(key, _)| is_manipulation_key(key))
            .map(|(key, value)| format!("{key}={}&", escape_all(value)))
            .collect();
        let (_, notices) = Controls::from_query(&query);
        assert!(
            notices
                .iter()
                .all(|notice| !notice.message.contains("Unknown setting")),
            "{context}: {notices:?}"
        );
    }
}

#[test]
// Turns interactions on: without the feature they all read as off (see `without_interactions`).
#[cfg(feature = "interactions")]
fn interaction_settings_with_text_for_every_setting() {
    use experiment::{Interactions, Manipulation};
    let mut rng = Rng::new(0x5eed_0012);
    for case in 0..5_000 {
        let start = Manipulation::with_interactions(Interactions::ALL);
        for spec in &experiment::SETTINGS {
            let text = if rng.chance(50) {
                numberish_text(&mut rng)
            } else {
                documented_number(&mut rng).0
            };
            let context = format!("case {case}, {} = {text:?}", spec.key.name());
            let (next, notice) = start.with_text(setting(spec), &text);
            assert_manipulation_in_range(&next, &context);
            match parse_number(&text) {
                Err(_) => {
                    assert_eq!(
                        next.get(setting(spec)),
                        start.get(setting(spec)),
                        "{context}"
                    );
                    let notice = notice.unwrap_or_else(|| panic!("{context}: no notice"));
                    assert!(
                        notice.message.contains(spec.label),
                        "{context}: {}",
                        notice.message
                    );
                }
                Ok(value) if (spec.min..=spec.max).contains(&value) => {
                    assert_eq!(next.get(setting(spec)), value, "{context}");
                    assert_eq!(notice, None, "{context}");
                }
                Ok(_) => {
                    assert!(notice.is_some(), "{context}: clamped without a notice");
                }
            }
        }
    }
}
