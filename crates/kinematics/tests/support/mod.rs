//! Shared helpers for the kinematics integration tests: approximate equality with
//! explicit tolerances, a deterministic sample generator, finite differences and
//! the lesson's states.

// Each test binary compiles this module and uses only part of it.
#![allow(dead_code, unused_macros, unused_imports)]

use std::f64::consts::{FRAC_PI_2, PI};

use kinematics::compose::Matrix;
use kinematics::{Angles, Arm, DMat2, DVec2, JointRates, tip_position};

/// Values that can be compared within an absolute tolerance: the largest
/// component-wise difference. NaN anywhere gives NaN, which no tolerance admits.
pub(crate) trait Close: std::fmt::Debug {
    fn max_abs_diff(&self, other: &Self) -> f64;
}

impl Close for f64 {
    fn max_abs_diff(&self, other: &f64) -> f64 {
        if self.is_nan() || other.is_nan() {
            f64::NAN
        } else if self == other {
            // Equal infinities compare as no difference.
            0.0
        } else {
            (self - other).abs()
        }
    }
}

impl Close for DVec2 {
    fn max_abs_diff(&self, other: &DVec2) -> f64 {
        worst([self.x.max_abs_diff(&other.x), self.y.max_abs_diff(&other.y)])
    }
}

impl Close for DMat2 {
    fn max_abs_diff(&self, other: &DMat2) -> f64 {
        worst([
            self.x_axis.max_abs_diff(&other.x_axis),
            self.y_axis.max_abs_diff(&other.y_axis),
        ])
    }
}

impl<T: Close, const N: usize> Close for [T; N] {
    fn max_abs_diff(&self, other: &[T; N]) -> f64 {
        worst(std::array::from_fn::<f64, N, _>(|i| {
            self[i].max_abs_diff(&other[i])
        }))
    }
}

impl<const R: usize, const C: usize> Close for Matrix<R, C> {
    fn max_abs_diff(&self, other: &Matrix<R, C>) -> f64 {
        worst(std::array::from_fn::<f64, R, _>(|i| {
            self.rows[i].max_abs_diff(&other.rows[i])
        }))
    }
}

/// The largest difference, NaN if any is NaN.
fn worst<const N: usize>(diffs: [f64; N]) -> f64 {
    diffs.into_iter().fold(0.0, |acc, d| {
        if acc.is_nan() || d.is_nan() {
            f64::NAN
        } else {
            acc.max(d)
        }
    })
}

/// `assert_close!(left, right, tolerance)` and an optional message: every
/// component of `left` within `tolerance` (absolute) of `right`.
macro_rules! assert_close {
    ($left:expr, $right:expr, $tol:expr $(,)?) => {
        $crate::support::assert_close!($left, $right, $tol, "")
    };
    ($left:expr, $right:expr, $tol:expr, $($arg:tt)+) => {{
        let (left, right, tol) = (&$left, &$right, $tol);
        let diff = $crate::support::Close::max_abs_diff(left, right);
        assert!(
            diff <= tol,
            "not within {tol:e}: left = {left:?}, right = {right:?}, difference {diff:e}. {}",
            format_args!($($arg)+)
        );
    }};
}
pub(crate) use assert_close;

/// The 2-D cross product a × b, zero when the vectors are parallel.
pub(crate) fn cross(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// A small deterministic pseudo-random generator (SplitMix64), so property
/// tests draw the same samples on every run.
#[derive(Debug, Clone)]
pub(crate) struct Lcg(u64);

impl Lcg {
    pub(crate) fn new(seed: u64) -> Lcg {
        Lcg(seed)
    }

    pub(crate) fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub(crate) fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub(crate) fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// One of `items`.
    pub(crate) fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[(self.next_u64() % items.len() as u64) as usize]
    }
}

/// Link-length pairs: equal short, unit and long links, and unequal pairs.
pub(crate) const LENGTHS: [(f64, f64); 7] = [
    (1.0, 1.0),
    (0.3, 0.3),
    (2.5, 2.5),
    (1.0, 0.3),
    (0.3, 2.5),
    (2.5, 1.0),
    (1.7, 0.9),
];

/// Every arm of [`LENGTHS`].
pub(crate) fn arms() -> Vec<Arm> {
    LENGTHS
        .iter()
        .map(|&(l1, l2)| Arm::new(l1, l2).expect("positive finite lengths"))
        .collect()
}

/// Elbow angles at and just beside the singular configurations.
pub(crate) const SINGULAR_ELBOWS: [f64; 5] = [0.0, -0.0, PI, -PI, 2.0 * PI];

/// Elbow angles a hair away from singular: full rank, tiny determinant.
pub(crate) const NEAR_SINGULAR_ELBOWS: [f64; 6] =
    [1e-9, -1e-9, PI - 1e-7, -PI + 1e-7, 1e-300, 3e-6];

/// A deterministic sample of joint angles: a dense grid over one turn of each
/// joint (every 15°, exact multiples of 90° included), the singular and
/// near-singular elbows at many shoulders, and pseudo-random angles over
/// several turns.
pub(crate) fn angle_samples() -> Vec<Angles> {
    let mut samples = Vec::new();
    for i in -12..=12 {
        for j in -12..=12 {
            samples.push(Angles::from_degrees(15.0 * f64::from(i), 15.0 * f64::from(j)).unwrap());
        }
    }
    let shoulders = [0.0, 0.3, -1.1, FRAC_PI_2, PI, -2.9, 7.0];
    for &shoulder in &shoulders {
        for &elbow in SINGULAR_ELBOWS.iter().chain(&NEAR_SINGULAR_ELBOWS) {
            samples.push(Angles::new(shoulder, elbow).unwrap());
        }
    }
    let mut rng = Lcg::new(0x5EED_0001);
    for _ in 0..400 {
        samples.push(Angles::new(rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0)).unwrap());
    }
    samples
}

/// Pseudo-random joint rates, in the controls' range and a little beyond,
/// with zero, one-joint and exactly opposite pairs mixed in.
pub(crate) fn rate_samples() -> Vec<JointRates> {
    let mut samples = vec![
        JointRates::new(0.0, 0.0).unwrap(),
        JointRates::new(1.0, 0.0).unwrap(),
        JointRates::new(0.0, 1.0).unwrap(),
        JointRates::new(0.5, -0.5).unwrap(),
        JointRates::new(-2.0, 2.0).unwrap(),
    ];
    let mut rng = Lcg::new(0x5EED_0002);
    for _ in 0..11 {
        samples.push(JointRates::new(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)).unwrap());
    }
    samples
}

/// The Jacobian of `tip_position` by central differences with step `h`.
pub(crate) fn finite_difference_jacobian(arm: &Arm, q: Angles, h: f64) -> DMat2 {
    let column = |delta: DVec2| {
        let ahead = tip_position(arm, q.moved_by(delta).unwrap());
        let behind = tip_position(arm, q.moved_by(-delta).unwrap());
        (ahead - behind) / (2.0 * h)
    };
    DMat2::from_cols(column(DVec2::new(h, 0.0)), column(DVec2::new(0.0, h)))
}

/// The gradient of a scalar function of the angles by central differences.
pub(crate) fn finite_difference_gradient(f: impl Fn(Angles) -> f64, q: Angles, h: f64) -> DVec2 {
    let partial =
        |delta: DVec2| (f(q.moved_by(delta).unwrap()) - f(q.moved_by(-delta).unwrap())) / (2.0 * h);
    DVec2::new(partial(DVec2::new(h, 0.0)), partial(DVec2::new(0.0, h)))
}

/// The lesson's default configuration, q = (0°, 90°).
pub(crate) fn default_angles() -> Angles {
    Angles::from_degrees(0.0, 90.0).unwrap()
}

/// The lesson's default rates, q̇ = (0.5, −0.5) rad/s.
pub(crate) fn default_rates() -> JointRates {
    JointRates::new(0.5, -0.5).unwrap()
}

/// The straight arm, q = (0°, 0°).
pub(crate) fn straight() -> Angles {
    Angles::from_degrees(0.0, 0.0).unwrap()
}

/// The folded arm, q = (0°, 180°).
pub(crate) fn folded() -> Angles {
    Angles::from_degrees(0.0, 180.0).unwrap()
}

/// The extreme `f64` values every public function must survive.
pub(crate) const EXTREMES: [f64; 16] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    f64::MAX,
    f64::MIN,
    f64::MIN_POSITIVE,
    -f64::MIN_POSITIVE,
    1e300,
    -1e300,
    5e-324,
    -5e-324,
    2.2e-310,
    f64::EPSILON,
    -1.0,
];

/// The finite values of [`EXTREMES`].
pub(crate) fn finite_extremes() -> impl Iterator<Item = f64> {
    EXTREMES.into_iter().filter(|v| v.is_finite())
}
