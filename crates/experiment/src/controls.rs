//! The experiment's five controls: their ranges, the current values, and the
//! parsing of untrusted text (typed numbers, element attributes, URL queries).

use kinematics::format::{describe_value, fixed};

/// Which control a value belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ControlId {
    /// Shoulder angle q₁, degrees.
    ShoulderAngle,
    /// Elbow angle q₂, degrees.
    ElbowAngle,
    /// Shoulder rate q̇₁, rad/s.
    ShoulderRate,
    /// Elbow rate q̇₂, rad/s.
    ElbowRate,
    /// Step duration Δt, s.
    Duration,
}

/// The fixed description of one control: what it is called and what it accepts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlSpec {
    /// Which control this is.
    pub id: ControlId,
    /// The key in URLs, attributes and the state object: `q1`, `q2`, `rate1`, `rate2`, `dt`.
    pub key: &'static str,
    /// The label a reader sees, naming the quantity.
    pub label: &'static str,
    /// The unit as shown beside the number.
    pub unit: &'static str,
    /// The unit spelled out for assistive technology.
    pub unit_spoken: &'static str,
    /// Smallest accepted value.
    pub min: f64,
    /// Largest accepted value.
    pub max: f64,
    /// Slider step.
    pub step: f64,
    /// The lesson's default value.
    pub default: f64,
    /// Decimals shown in the number field.
    pub decimals: u8,
}

/// All controls, in the order they are shown.
pub static CONTROLS: [ControlSpec; 5] = [
    ControlSpec {
        id: ControlId::ShoulderAngle,
        key: "q1",
        label: "Shoulder angle q₁",
        unit: "°",
        unit_spoken: "degrees",
        min: -180.0,
        max: 180.0,
        step: 1.0,
        default: 0.0,
        decimals: 0,
    },
    ControlSpec {
        id: ControlId::ElbowAngle,
        key: "q2",
        label: "Elbow angle q₂",
        unit: "°",
        unit_spoken: "degrees",
        min: -180.0,
        max: 180.0,
        step: 1.0,
        default: 90.0,
        decimals: 0,
    },
    ControlSpec {
        id: ControlId::ShoulderRate,
        key: "rate1",
        label: "Shoulder rate q̇₁",
        unit: "rad/s",
        unit_spoken: "radians per second",
        min: -2.0,
        max: 2.0,
        step: 0.05,
        default: 0.5,
        decimals: 2,
    },
    ControlSpec {
        id: ControlId::ElbowRate,
        key: "rate2",
        label: "Elbow rate q̇₂",
        unit: "rad/s",
        unit_spoken: "radians per second",
        min: -2.0,
        max: 2.0,
        step: 0.05,
        default: -0.5,
        decimals: 2,
    },
    ControlSpec {
        id: ControlId::Duration,
        key: "dt",
        label: "Step duration Δt",
        unit: "s",
        unit_spoken: "seconds",
        min: 0.0,
        max: 1.0,
        step: 0.01,
        default: 0.2,
        decimals: 2,
    },
];

impl ControlId {
    /// All controls in display order.
    pub const ALL: [ControlId; 5] = [
        ControlId::ShoulderAngle,
        ControlId::ElbowAngle,
        ControlId::ShoulderRate,
        ControlId::ElbowRate,
        ControlId::Duration,
    ];

    /// This control's position in [`CONTROLS`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// This control's description.
    pub fn spec(self) -> &'static ControlSpec {
        &CONTROLS[self.index()]
    }

    /// The control whose key is `key` (`q1`, `q2`, `rate1`, `rate2`, `dt`).
    pub fn from_key(key: &str) -> Option<ControlId> {
        CONTROLS
            .iter()
            .find(|spec| spec.key == key)
            .map(|spec| spec.id)
    }
}

impl ControlSpec {
    /// `value` formatted as the number field shows it.
    pub fn format(&self, value: f64) -> String {
        // A typed value finer than the step keeps its digits (an exercise's 0.125 rad/s
        // stays 0.125), up to three more decimals.
        let mut decimals = self.decimals;
        while decimals < self.decimals + 3 && !is_whole(value * 10f64.powi(i32::from(decimals))) {
            decimals += 1;
        }
        fixed(value, decimals)
    }

    /// The range as a reader sees it, e.g. "−2.00 to 2.00 rad/s".
    pub fn range_text(&self) -> String {
        format!(
            "{} to {} {}",
            fixed(self.min, self.decimals),
            fixed(self.max, self.decimals),
            self.unit
        )
    }
}

fn is_whole(value: f64) -> bool {
    (value - value.round()).abs() < 1e-9
}

/// The values of all five controls, always finite and within their ranges.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Controls {
    values: [f64; 5],
}

impl Default for Controls {
    fn default() -> Controls {
        Controls {
            values: CONTROLS.map(|spec| spec.default),
        }
    }
}

/// Something about an input the experiment could not use as given.
#[derive(Clone, Debug, PartialEq)]
pub struct Notice {
    /// The control concerned, if the input named one.
    pub control: Option<ControlId>,
    /// A sentence saying what was given and what is used instead.
    pub message: String,
}

impl Controls {
    /// The value of one control, in its display unit (degrees, rad/s, s).
    pub fn get(&self, id: ControlId) -> f64 {
        self.values[id.index()]
    }

    /// These controls with one value set, clamped into its range.
    ///
    /// Returns a notice when the value had to be clamped or was not a number
    /// (then the current value is kept).
    pub fn with(self, id: ControlId, value: f64) -> (Controls, Option<Notice>) {
        let spec = id.spec();
        if !value.is_finite() {
            let message = format!(
                "{}: {} is not a number; keeping {} {}.",
                spec.label,
                describe_value(value),
                spec.format(self.get(id)),
                spec.unit
            );
            return (
                self,
                Some(Notice {
                    control: Some(id),
                    message,
                }),
            );
        }
        // Not `f64::clamp`: its panic message would pull float formatting into the module.
        let clamped = value.max(spec.min).min(spec.max);
        let mut next = self;
        next.values[id.index()] = clamped;
        let notice = (clamped != value).then(|| Notice {
            control: Some(id),
            message: format!(
                "{}: {} is outside {}; using {} {}.",
                spec.label,
                describe_value(value),
                spec.range_text(),
                spec.format(clamped),
                spec.unit
            ),
        });
        (next, notice)
    }

    /// These controls with text typed or given for one control: parsed, then
    /// clamped. Unparsable text keeps the current value and explains why.
    pub fn with_text(self, id: ControlId, text: &str) -> (Controls, Option<Notice>) {
        match parse_number(text) {
            Ok(value) => self.with(id, value),
            Err(problem) => {
                let spec = id.spec();
                let message = format!(
                    "{}: {}; keeping {} {}.",
                    spec.label,
                    problem.describe(text),
                    spec.format(self.get(id)),
                    spec.unit
                );
                (
                    self,
                    Some(Notice {
                        control: Some(id),
                        message,
                    }),
                )
            }
        }
    }

    /// Controls from `key=value` pairs joined by `&` (a URL query, with or without
    /// its leading `?`). Unknown keys and bad values are reported and skipped;
    /// every value not given keeps its default. A `preset` key applies a preset
    /// first, so explicit values override it.
    pub fn from_query(query: &str) -> (Controls, Vec<Notice>) {
        let mut notices = Vec::new();
        let pairs: Vec<(String, String)> = query_pairs(query).collect();
        let mut controls = Controls::default();
        for (_, value) in pairs.iter().filter(|(key, _)| key == "preset") {
            match crate::Preset::from_key(value) {
                Some(preset) => controls = preset.controls(),
                None => notices.push(Notice {
                    control: None,
                    message: format!(
                        "Unknown preset “{}”; the choices are {}.",
                        shorten(value),
                        crate::Preset::key_list()
                    ),
                }),
            }
        }
        for (key, value) in pairs.iter().filter(|(key, _)| key != "preset") {
            match ControlId::from_key(key) {
                Some(id) => {
                    let (next, notice) = controls.with_text(id, value);
                    controls = next;
                    notices.extend(notice);
                }
                // Link lengths, the target and a request are read by `Manipulation::from_pairs`.
                None if crate::manipulation::is_manipulation_key(key) => {}
                None => notices.push(Notice {
                    control: None,
                    message: format!("Unknown setting “{}” ignored.", shorten(key)),
                }),
            }
        }
        (controls, notices)
    }

    /// The controls as a URL query, `q1=0&q2=90&rate1=0.50&rate2=-0.50&dt=0.20`.
    pub fn to_query(&self) -> String {
        let mut query = String::new();
        for spec in &CONTROLS {
            if !query.is_empty() {
                query.push('&');
            }
            query.push_str(spec.key);
            query.push('=');
            query.push_str(&spec.format(self.get(spec.id)));
        }
        query
    }
}

/// Why a piece of text is not a usable number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParseProblem {
    /// Nothing but white space.
    Empty,
    /// Not a decimal number.
    NotANumber,
}

impl ParseProblem {
    fn describe(self, text: &str) -> String {
        match self {
            ParseProblem::Empty => "no value given".to_owned(),
            ParseProblem::NotANumber => format!("“{}” is not a number", shorten(text)),
        }
    }
}

/// Parses a decimal number as a person might type it: surrounding space,
/// a leading `+`, the Unicode minus `−`, and a decimal comma are accepted;
/// words such as `inf` or `NaN`, and anything else, are not.
pub fn parse_number(text: &str) -> Result<f64, ParseProblem> {
    // Written out rather than `str::parse::<f64>`, whose general algorithm
    // would be most of the module's number code; for the up to 18 significant
    // digits a person types, one correctly rounded multiplication or division
    // by an exact power of ten gives the same value.
    let trimmed = text.trim();
    if trimmed.is_empty() {
        return Err(ParseProblem::Empty);
    }
    let decimal_comma = !trimmed.contains('.');
    let mut chars = trimmed.chars().peekable();
    let negative = match chars.peek() {
        Some('-' | '−') => {
            chars.next();
            true
        }
        Some('+') => {
            chars.next();
            false
        }
        _ => false,
    };
    let mut mantissa: u64 = 0;
    let mut exponent: i32 = 0;
    let mut seen_digit = false;
    let mut seen_point = false;
    while let Some(&character) = chars.peek() {
        match character {
            '0'..='9' => {
                seen_digit = true;
                let digit = u64::from(character) - u64::from('0');
                if mantissa < 100_000_000_000_000_000 {
                    mantissa = mantissa * 10 + digit;
                    exponent -= i32::from(seen_point);
                } else {
                    // Digits beyond the 18th only scale the number.
                    exponent += i32::from(!seen_point);
                }
            }
            '.' if !seen_point => seen_point = true,
            ',' if decimal_comma && !seen_point => seen_point = true,
            _ => break,
        }
        chars.next();
    }
    if !seen_digit {
        return Err(ParseProblem::NotANumber);
    }
    if matches!(chars.peek(), Some('e' | 'E')) {
        chars.next();
        let sign = match chars.peek() {
            Some('-' | '−') => {
                chars.next();
                -1
            }
            Some('+') => {
                chars.next();
                1
            }
            _ => 1,
        };
        let mut written: i32 = 0;
        let mut any = false;
        while let Some(digit) = chars.peek().and_then(|character| character.to_digit(10)) {
            any = true;
            written = (written * 10 + digit as i32).min(100_000);
            chars.next();
        }
        if !any {
            return Err(ParseProblem::NotANumber);
        }
        exponent = exponent.saturating_add(sign * written);
    }
    if chars.next().is_some() {
        return Err(ParseProblem::NotANumber);
    }
    let magnitude = scale_by_power_of_ten(mantissa as f64, exponent);
    if !magnitude.is_finite() {
        return Err(ParseProblem::NotANumber);
    }
    Ok(if negative { -magnitude } else { magnitude })
}

/// `value × 10^exponent`; exact powers of ten up to 10²² keep one rounding.
fn scale_by_power_of_ten(mut value: f64, mut exponent: i32) -> f64 {
    const EXACT: i32 = 22;
    if value == 0.0 {
        // Zero stays zero whatever the exponent; 0 × 10³⁰⁹ must not become 0 × ∞.
        return 0.0;
    }
    let power = |count: i32| (0..count).fold(1.0_f64, |power, _| power * 10.0);
    while exponent > EXACT && value.is_finite() && value != 0.0 {
        value *= power(EXACT);
        exponent -= EXACT;
    }
    while exponent < -EXACT && value != 0.0 {
        value /= power(EXACT);
        exponent += EXACT;
    }
    if exponent >= 0 {
        value * power(exponent)
    } else {
        value / power(-exponent)
    }
}

/// Splits `a=1&b=2` into decoded pairs; a pair without `=` has an empty value.
pub fn query_pairs(query: &str) -> impl Iterator<Item = (String, String)> + '_ {
    query
        .trim_start_matches('?')
        .split('&')
        .filter(|pair| !pair.is_empty())
        .map(|pair| {
            let (key, value) = pair.split_once('=').unwrap_or((pair, ""));
            (percent_decode(key), percent_decode(value))
        })
}

/// Decodes `%XX` escapes and `+` as space; malformed escapes stay as written.
fn percent_decode(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut index = 0;
    while index < bytes.len() {
        match bytes[index] {
            b'+' => out.push(b' '),
            b'%' => {
                let hex_at = |at: usize| {
                    bytes
                        .get(at)
                        .and_then(|&byte| char::from(byte).to_digit(16))
                };
                match (hex_at(index + 1), hex_at(index + 2)) {
                    (Some(high), Some(low)) => {
                        out.push((high * 16 + low) as u8);
                        index += 2;
                    }
                    _ => out.push(b'%'),
                }
            }
            byte => out.push(byte),
        }
        index += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Text from outside, cut to a length that fits in a notice.
fn shorten(text: &str) -> String {
    const LIMIT: usize = 24;
    if text.chars().count() <= LIMIT {
        text.to_owned()
    } else {
        text.chars()
            .take(LIMIT)
            .chain(std::iter::once('…'))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_like_the_standard_library_for_typed_numbers() {
        for text in [
            "0",
            "-0",
            "0.1",
            "0.25",
            "-0.75",
            "1.025",
            "0.925",
            "1e-1",
            "2.5E+2",
            "123456.789",
            ".5",
            "5.",
            "180",
            "-180",
            "0.004999",
            "1.0000000000000002",
            "123456789012345678901",
        ] {
            assert_eq!(
                parse_number(text),
                Ok(text.parse::<f64>().unwrap()),
                "{text}"
            );
        }
    }

    #[test]
    fn accepts_what_people_type() {
        assert_eq!(parse_number(" +45 "), Ok(45.0));
        assert_eq!(parse_number("−1,5"), Ok(-1.5));
        assert_eq!(parse_number("1e−3"), Ok(0.001));
    }

    #[test]
    fn refuses_words_and_debris() {
        for text in [
            "inf", "NaN", "infinity", "1.2.3", "1,000.5", "e5", "1e", "--1", "0x10", "1 2", "½",
        ] {
            assert_eq!(parse_number(text), Err(ParseProblem::NotANumber), "{text}");
        }
        assert_eq!(parse_number("1e999"), Err(ParseProblem::NotANumber));
        assert_eq!(parse_number("1e-999"), Ok(0.0));
        assert_eq!(parse_number("0e309"), Ok(0.0));
        assert_eq!(parse_number("   "), Err(ParseProblem::Empty));
    }
}
