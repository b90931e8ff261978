//! The lesson's two exercises: their answers, computed by the core; the reading
//! of a typed answer (decimals, simple fractions, a trailing unit); and the
//! judgement of each part of it as right, close (rounding, a sign, swapped
//! entries) or wrong, naming the misconceptions the lesson warns about.

use std::ops::Range;

use kinematics::compose::exercise::{SquarePlusProduct, SquarePlusTwice, WeightedSum};
use kinematics::compose::{DifferentiableMap, compose};
use kinematics::format::{fixed, pair};
use kinematics::{Angles, Arm, DVec2, FiniteStep, JointRates, finite_step, tip_velocity};

use crate::spec::{ParseProblem, parse_number};

/// Which exercise an answer is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Exercise {
    /// Velocity and linear prediction at q = (0, π/2), q̇ = (0.25, 0.5), Δt = 0.1 s.
    ArmVelocity,
    /// The 1 × 2 Jacobians of g ∘ f and h ∘ f at (1, 2), with g linear and h not.
    Composition,
}

/// How a typed answer compares with the computed one.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// Every entry matches to three decimals.
    Right(String),
    /// Near misses: rounding, a sign or swapped entries.
    Close(String),
    /// Not it, possibly with the misconception that explains it.
    Wrong(String),
    /// Some entry was empty or could not be read; a part that was filled in
    /// completely is still judged in the message.
    Unreadable(String),
}

impl Verdict {
    /// `right`, `close`, `wrong` or `unreadable`, for styling and tests.
    pub fn kind(&self) -> &'static str {
        match self {
            Verdict::Right(_) => "right",
            Verdict::Close(_) => "close",
            Verdict::Wrong(_) => "wrong",
            Verdict::Unreadable(_) => "unreadable",
        }
    }

    /// The sentence shown to the learner.
    pub fn message(&self) -> &str {
        match self {
            Verdict::Right(text)
            | Verdict::Close(text)
            | Verdict::Wrong(text)
            | Verdict::Unreadable(text) => text,
        }
    }
}

/// What an answer field is measured in; a typed answer may end with this unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unit {
    /// A velocity, m/s.
    MetresPerSecond,
    /// A position, m.
    Metres,
    /// A plain number, such as an entry of the exercise's abstract Jacobians.
    None,
}

/// Why a typed answer could not be read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum AnswerProblem {
    /// Nothing but white space.
    Empty,
    /// Neither a decimal number nor a fraction of two.
    NotANumber,
    /// A fraction whose denominator is zero.
    DivisionByZero,
    /// A number followed by a unit this field is not measured in.
    WrongUnit {
        /// The unit as typed, trimmed.
        typed: String,
    },
}

/// Reads a typed answer: a decimal (`-0.75`, `−0,75`, `1e-3`) or a simple
/// fraction (`-3/4`), optionally followed by `unit` (`0.25 m/s`).
///
/// ```
/// use experiment::exercise::{AnswerProblem, Unit, read_answer};
/// assert_eq!(read_answer("-3/4 m/s", Unit::MetresPerSecond), Ok(-0.75));
/// assert_eq!(read_answer("1.025m", Unit::Metres), Ok(1.025));
/// assert_eq!(read_answer("1/0", Unit::None), Err(AnswerProblem::DivisionByZero));
/// ```
pub fn read_answer(text: &str, unit: Unit) -> Result<f64, AnswerProblem> {
    let trimmed = text.trim();
    if trimmed.is_empty() {
        return Err(AnswerProblem::Empty);
    }
    // Every unit the exercises accept starts with a letter other than the
    // exponent's `e`, so the number ends where such a letter begins.
    let unit_start = trimmed
        .char_indices()
        .find(|&(_, character)| character.is_alphabetic() && !matches!(character, 'e' | 'E'))
        .map_or(trimmed.len(), |(index, _)| index);
    let (number, typed_unit) = trimmed.split_at(unit_start);
    let (number, typed_unit) = (number.trim(), typed_unit.trim());
    if number.is_empty() {
        return Err(AnswerProblem::NotANumber);
    }
    if !typed_unit.is_empty() && !unit_matches(unit, typed_unit) {
        // A unit of the wrong kind deserves its own message; other letters are
        // simply not part of a number.
        return Err(if is_known_unit(typed_unit) {
            AnswerProblem::WrongUnit {
                typed: typed_unit.to_owned(),
            }
        } else {
            AnswerProblem::NotANumber
        });
    }
    let value = match number.split_once('/') {
        Some((numerator, denominator)) => {
            let numerator = read_decimal(numerator)?;
            let denominator = read_decimal(denominator)?;
            if denominator == 0.0 {
                return Err(AnswerProblem::DivisionByZero);
            }
            numerator / denominator
        }
        None => read_decimal(number)?,
    };
    if value.is_finite() {
        Ok(value)
    } else {
        Err(AnswerProblem::NotANumber)
    }
}

fn read_decimal(text: &str) -> Result<f64, AnswerProblem> {
    parse_number(text).map_err(|problem| match problem {
        ParseProblem::Empty | ParseProblem::NotANumber => AnswerProblem::NotANumber,
    })
}

/// `typed` without spaces and multiplication dots, so `m · s⁻¹` reads as `ms⁻¹`.
fn compact_unit(typed: &str) -> String {
    typed
        .chars()
        .filter(|character| !character.is_whitespace() && !matches!(character, '·' | '⋅' | '*'))
        .collect()
}

/// Whether `typed` is a unit a learner might give in this lesson, right or not here.
fn is_known_unit(typed: &str) -> bool {
    unit_matches(Unit::MetresPerSecond, typed)
        || unit_matches(Unit::Metres, typed)
        || ["rad", "rad/s", "s", "mm", "cm", "m/rad", "deg"].contains(&compact_unit(typed).as_str())
}

/// Whether `typed` spells `unit`, ignoring spaces and the multiplication dot.
fn unit_matches(unit: Unit, typed: &str) -> bool {
    let compact = compact_unit(typed);
    match unit {
        Unit::MetresPerSecond => ["m/s", "ms^-1", "ms⁻¹", "m/sec"].contains(&compact.as_str()),
        Unit::Metres => ["m", "metre", "metres", "meter", "meters"].contains(&compact.as_str()),
        Unit::None => false,
    }
}

/// What a part of an exercise asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Question {
    /// Exercise 1: the tip velocity J q̇.
    Velocity,
    /// Exercise 1: the linear prediction f(q) + J Δq.
    Prediction,
    /// Exercise 2: the Jacobian of g ∘ f, g linear.
    LinearOuter,
    /// Exercise 2: the Jacobian of h ∘ f, h not linear.
    NonlinearOuter,
}

/// One part of an exercise: a pair of answer fields judged together.
#[derive(Debug)]
struct Part {
    question: Question,
    /// The fields' indices in [`Exercise::fields`].
    fields: Range<usize>,
    /// What the part asks for, as a learner would name it.
    name: &'static str,
    unit: Unit,
}

const ARM_PARTS: [Part; 2] = [
    Part {
        question: Question::Velocity,
        fields: 0..2,
        name: "velocity",
        unit: Unit::MetresPerSecond,
    },
    Part {
        question: Question::Prediction,
        fields: 2..4,
        name: "prediction",
        unit: Unit::Metres,
    },
];

const COMPOSITION_PARTS: [Part; 2] = [
    Part {
        question: Question::LinearOuter,
        fields: 0..2,
        name: "Jacobian of g∘f",
        unit: Unit::None,
    },
    Part {
        question: Question::NonlinearOuter,
        fields: 2..4,
        name: "Jacobian of h∘f",
        unit: Unit::None,
    },
];

/// Exercise 1 as the core computes it: the tip velocity and the finite step.
fn arm_exercise() -> Option<([f64; 2], FiniteStep)> {
    let arm = Arm::UNIT;
    let q = Angles::from_degrees(0.0, 90.0).ok()?;
    let rates = JointRates::new(0.25, 0.5).ok()?;
    let step = finite_step(&arm, q, rates, ARM_STEP_SECONDS).ok()?;
    Some((tip_velocity(&arm, q, rates).to_array(), step))
}

/// The step duration of exercise 1, s.
const ARM_STEP_SECONDS: f64 = 0.1;

/// Exercise 2's point (u, v).
const COMPOSITION_POINT: [f64; 2] = [1.0, 2.0];

impl Exercise {
    /// The exercise with this number in the lesson (`"1"` or `"2"`).
    pub fn from_number(number: &str) -> Option<Exercise> {
        match number.trim() {
            "1" => Some(Exercise::ArmVelocity),
            "2" => Some(Exercise::Composition),
            _ => None,
        }
    }

    /// The answer fields' names, in order, and what each one is.
    pub fn fields(self) -> &'static [(&'static str, &'static str)] {
        match self {
            Exercise::ArmVelocity => &[
                ("vx", "the x velocity"),
                ("vy", "the y velocity"),
                ("px", "the predicted x"),
                ("py", "the predicted y"),
            ],
            Exercise::Composition => &[
                ("j1", "the first entry for g∘f"),
                ("j2", "the second entry for g∘f"),
                ("h1", "the first entry for h∘f"),
                ("h2", "the second entry for h∘f"),
            ],
        }
    }

    fn parts(self) -> &'static [Part; 2] {
        match self {
            Exercise::ArmVelocity => &ARM_PARTS,
            Exercise::Composition => &COMPOSITION_PARTS,
        }
    }

    /// The unit field `index` is measured in; [`Unit::None`] past the last field.
    pub fn unit(self, index: usize) -> Unit {
        self.parts()
            .iter()
            .find(|part| part.fields.contains(&index))
            .map_or(Unit::None, |part| part.unit)
    }

    /// Reads the text typed into field `index` with [`read_answer`].
    pub fn read(self, index: usize, text: &str) -> Result<f64, AnswerProblem> {
        read_answer(text, self.unit(index))
    }

    /// The answer computed by the core, in field order.
    pub fn answer(self) -> Vec<f64> {
        match self {
            Exercise::ArmVelocity => arm_exercise()
                .map(|(velocity, step)| {
                    vec![velocity[0], velocity[1], step.linear.x, step.linear.y]
                })
                .unwrap_or_default(),
            Exercise::Composition => {
                let g_after_f = compose(WeightedSum, SquarePlusProduct);
                let h_after_f = compose(SquarePlusTwice, SquarePlusProduct);
                let [g_row] = g_after_f.jacobian(COMPOSITION_POINT).rows;
                let [h_row] = h_after_f.jacobian(COMPOSITION_POINT).rows;
                g_row.into_iter().chain(h_row).collect()
            }
        }
    }

    /// Judges the typed `texts` (in field order). Each part is judged on its
    /// own, and the message says which parts are right.
    pub fn check(self, texts: &[&str]) -> Verdict {
        let fields = self.fields();
        let mut values = Vec::with_capacity(fields.len());
        for (index, ((_, what), text)) in fields
            .iter()
            .zip(texts.iter().chain(std::iter::repeat(&"")))
            .enumerate()
        {
            match self.read(index, text) {
                Ok(value) => values.push(Some(value)),
                Err(AnswerProblem::Empty) => values.push(None),
                Err(problem) => {
                    return Verdict::Unreadable(describe_problem(
                        &problem,
                        text.trim(),
                        what,
                        self.unit(index),
                    ));
                }
            }
        }
        let expected = self.answer();
        if expected.len() != fields.len() {
            // The core refused the exercise's own figures; say so rather than judge.
            return Verdict::Unreadable(
                "This exercise cannot be checked here; compare with the solution instead."
                    .to_owned(),
            );
        }
        let mut judged = Vec::new();
        let mut empty_parts = Vec::new();
        for part in self.parts() {
            let given = &values[part.fields.clone()];
            match (given[0], given[1]) {
                (Some(first), Some(second)) => {
                    let wanted = [expected[part.fields.start], expected[part.fields.start + 1]];
                    judged.push(self.judge_part(part, [first, second], wanted, &values));
                }
                (None, None) => empty_parts.push(part.name),
                _ => {
                    let missing = part
                        .fields
                        .clone()
                        .find(|&index| values[index].is_none())
                        .unwrap_or(part.fields.start);
                    return Verdict::Unreadable(format!(
                        "Enter {} too, then check again.",
                        fields[missing].1
                    ));
                }
            }
        }
        if judged.is_empty() {
            return Verdict::Unreadable(
                "Type your answers into the boxes, then check them.".to_owned(),
            );
        }
        let message = self.combine(&judged);
        if !empty_parts.is_empty() {
            return Verdict::Unreadable(format!(
                "{message} Fill in the {} as well to have it checked.",
                empty_parts.join(" and the ")
            ));
        }
        match judged.iter().map(|judgement| judgement.standing).max() {
            Some(Standing::Right) | None => Verdict::Right(message),
            Some(Standing::Close) => Verdict::Close(message),
            Some(Standing::Wrong) => Verdict::Wrong(message),
        }
    }

    /// The message for the judged parts, or the exercise's own summary when
    /// every part is right.
    fn combine(self, judged: &[Judgement]) -> String {
        if judged.len() == self.parts().len()
            && judged
                .iter()
                .all(|judgement| judgement.standing == Standing::Right)
        {
            return self.all_right();
        }
        let texts: Vec<&str> = judged
            .iter()
            .map(|judgement| judgement.message.as_str())
            .collect();
        texts.join(" ")
    }

    fn all_right(self) -> String {
        let answer = self.answer();
        match self {
            Exercise::ArmVelocity => format!(
                "Both parts are right. The tip moves at {} m/s, and the linear prediction puts it \
                 at {} m after {} s. Is that exactly where the tip ends up? Open the solution and \
                 compare.",
                pair_text(answer[0], answer[1]),
                pair_text(answer[2], answer[3]),
                number_text(ARM_STEP_SECONDS),
            ),
            Exercise::Composition => format!(
                "Both parts are right: {} for g∘f and {} for h∘f. Each time the outer row is \
                 taken at f(1, 2) = {}; that choice only shows with h, whose row changes from \
                 point to point.",
                row_text(answer[0], answer[1]),
                row_text(answer[2], answer[3]),
                point_text(SquarePlusProduct.value(COMPOSITION_POINT)),
            ),
        }
    }

    fn judge_part(
        self,
        part: &Part,
        given: [f64; 2],
        expected: [f64; 2],
        all_values: &[Option<f64>],
    ) -> Judgement {
        if pair_matches(given, expected, RIGHT) {
            return Judgement::right(part_right(part, expected));
        }
        if let Some(recognised) = recognised(part.question, all_values)
            .into_iter()
            .find(|recognised| pair_matches(given, recognised.values, RIGHT))
        {
            return recognised.judgement;
        }
        if pair_matches(given, expected, NEAR) {
            return Judgement::close(format!(
                "Your {} is near but not right to three decimals: keep more digits until the \
                 last step.",
                part.name
            ));
        }
        let flipped: Vec<usize> = (0..2)
            .filter(|&index| {
                expected[index].abs() > RIGHT && matches(given[index], -expected[index], RIGHT)
            })
            .collect();
        let others_right = (0..2)
            .all(|index| flipped.contains(&index) || matches(given[index], expected[index], RIGHT));
        if !flipped.is_empty() && others_right {
            let whats: Vec<&str> = flipped
                .iter()
                .map(|&index| self.fields()[part.fields.start + index].1)
                .collect();
            return Judgement::close(format!("Check the sign of {}.", whats.join(" and ")));
        }
        let swapped = !matches(expected[0], expected[1], RIGHT)
            && matches(given[0], expected[1], RIGHT)
            && matches(given[1], expected[0], RIGHT);
        if swapped {
            return Judgement::close(match part.question {
                Question::Velocity | Question::Prediction => format!(
                    "Your {} has the right numbers in the wrong places: give x first, then y.",
                    part.name
                ),
                Question::LinearOuter | Question::NonlinearOuter => format!(
                    "Your {} has its entries swapped. Column j belongs to input j: first ∂/∂u, \
                     then ∂/∂v.",
                    part.name
                ),
            });
        }
        Judgement::wrong(part_hint(part.question))
    }
}

fn part_right(part: &Part, expected: [f64; 2]) -> String {
    match part.question {
        Question::Velocity => format!(
            "Your velocity, {} m/s, is right.",
            pair_text(expected[0], expected[1])
        ),
        Question::Prediction => format!(
            "Your prediction, {} m, is right.",
            pair_text(expected[0], expected[1])
        ),
        Question::LinearOuter | Question::NonlinearOuter => format!(
            "Your {}, {}, is right.",
            part.name,
            row_text(expected[0], expected[1])
        ),
    }
}

fn part_hint(question: Question) -> String {
    let inner = SquarePlusProduct.value(COMPOSITION_POINT);
    match question {
        Question::Velocity => "The velocity is not right yet. Multiply \
                J = [[−1, −1], [1, 0]] by the rates (0.25, 0.5): a quarter of the first column \
                plus half of the second."
            .to_owned(),
        Question::Prediction => format!(
            "The prediction is not right yet. Start from the tip at (1, 1) and move it along \
                 the velocity for {} s.",
            number_text(ARM_STEP_SECONDS)
        ),
        Question::LinearOuter => {
            let [g_row] = WeightedSum.jacobian(inner).rows;
            format!(
                "The Jacobian of g∘f is not right yet. Take f's Jacobian at (1, 2), then \
                     multiply g's row {} by it. To check, write out g(f(u, v)) = u² + v + 2uv and \
                     differentiate it directly.",
                row_text(g_row[0], g_row[1])
            )
        }
        Question::NonlinearOuter => format!(
            "The Jacobian of h∘f is not right yet. Find f(1, 2) = {}, take h's row [2x, 2] \
                 there, and multiply it by f's Jacobian. To check, differentiate h(f(u, v)) = \
                 (u² + v)² + 2uv directly and put in u = 1, v = 2.",
            point_text(inner)
        ),
    }
}

/// Answers to `question` that come from a known mistake, with what to say.
fn recognised(question: Question, all_values: &[Option<f64>]) -> Vec<Recognised> {
    match question {
        Question::Velocity => Vec::new(),
        Question::Prediction => arm_prediction_mistakes(all_values),
        Question::LinearOuter => {
            let [g_row] = WeightedSum
                .jacobian(SquarePlusProduct.value(COMPOSITION_POINT))
                .rows;
            vec![Recognised {
                values: g_row,
                judgement: Judgement::wrong(format!(
                    "For g∘f, {} is g's row on its own. The chain rule multiplies it by \
                         f's Jacobian at (1, 2).",
                    row_text(g_row[0], g_row[1])
                )),
            }]
        }
        Question::NonlinearOuter => composition_mistakes(),
    }
}

/// Exercise 1's prediction: the exact position (the key misconception), a
/// whole second of velocity, the displacement alone, and a prediction that
/// follows correctly from a wrong velocity.
fn arm_prediction_mistakes(all_values: &[Option<f64>]) -> Vec<Recognised> {
    let Some((velocity, step)) = arm_exercise() else {
        return Vec::new();
    };
    let start = step.start.to_array();
    let millimetres = step.error * 1000.0;
    let mut mistakes = vec![Recognised {
        values: step.exact.to_array(),
        judgement: Judgement::wrong(format!(
            "Your prediction is the exact position, f(q + Δq): you turned the joints by Δq \
             and evaluated the arm there. That is where the tip really goes, but the question \
             asks for the linear prediction, f(q) + J(q) Δq, which keeps the start's Jacobian \
             and moves the tip in a straight line from {} along the velocity. The two differ \
             by about {} mm; that gap is the error of the first-order model, not a rounding \
             slip.",
            point_text(start),
            fixed(millimetres, 1),
        )),
    }];
    // A velocity typed for the first part decides what its prediction would be.
    let typed_velocity = match all_values {
        [Some(vx), Some(vy), ..] => [*vx, *vy],
        _ => velocity,
    };
    let seconds = ARM_STEP_SECONDS;
    let moved = |duration: f64| {
        [
            start[0] + typed_velocity[0] * duration,
            start[1] + typed_velocity[1] * duration,
        ]
    };
    mistakes.push(Recognised {
        values: moved(1.0),
        judgement: Judgement::wrong(format!(
            "Your prediction moves the tip along the velocity for a whole second. The step \
             lasts {} s, so add {} s times the velocity to the start at {}.",
            number_text(seconds),
            number_text(seconds),
            pair_text(start[0], start[1]),
        )),
    });
    mistakes.push(Recognised {
        values: [typed_velocity[0] * seconds, typed_velocity[1] * seconds],
        judgement: Judgement::wrong(format!(
            "That is how far the tip moves in {} s, not where it ends up: add it to the start \
             at {}.",
            number_text(seconds),
            pair_text(start[0], start[1]),
        )),
    });
    if !pair_matches(typed_velocity, velocity, RIGHT) {
        mistakes.push(Recognised {
            values: moved(seconds),
            judgement: Judgement::wrong(
                "Your prediction follows correctly from your velocity, so the method is right; \
                 put the right velocity in and the prediction will follow."
                    .to_owned(),
            ),
        });
    }
    mistakes
}

/// Exercise 2's second part: the outer Jacobian at the wrong point (the key
/// misconception), g's answer again, and the outer row without J_f.
fn composition_mistakes() -> Vec<Recognised> {
    let inner_value = SquarePlusProduct.value(COMPOSITION_POINT);
    let inner_jacobian = SquarePlusProduct.jacobian(COMPOSITION_POINT);
    let [right_point_row] = SquarePlusTwice.jacobian(inner_value).rows;
    let [wrong_point_row] = SquarePlusTwice.jacobian(COMPOSITION_POINT).rows;
    let [wrong_point] = (SquarePlusTwice.jacobian(COMPOSITION_POINT) * inner_jacobian).rows;
    let [g_answer] = compose(WeightedSum, SquarePlusProduct)
        .jacobian(COMPOSITION_POINT)
        .rows;
    let inner_text = point_text(inner_value);
    vec![
        Recognised {
            values: wrong_point,
            judgement: Judgement::wrong(format!(
                "For h∘f you took h's Jacobian at (1, 2), the point f receives. But h receives \
                 f(1, 2) = {inner_text}, so the chain rule takes its row [2x, 2] there: {}, not \
                 {}. With g the slip did no harm, because g's row is the same at every point.",
                row_text(right_point_row[0], right_point_row[1]),
                row_text(wrong_point_row[0], wrong_point_row[1]),
            )),
        },
        Recognised {
            values: g_answer,
            judgement: Judgement::wrong(format!(
                "{} is the answer for g∘f. h is not g: its row [2x, 2] changes from point to \
                 point, so take it at f(1, 2) = {inner_text} and multiply by f's Jacobian.",
                row_text(g_answer[0], g_answer[1]),
            )),
        },
        Recognised {
            values: right_point_row,
            judgement: Judgement::wrong(format!(
                "{} is h's row at the right point, f(1, 2) = {inner_text}. Multiply it by f's \
                 Jacobian to finish.",
                row_text(right_point_row[0], right_point_row[1]),
            )),
        },
        Recognised {
            values: wrong_point_row,
            judgement: Judgement::wrong(format!(
                "{} is h's row at (1, 2) on its own. Take it at f(1, 2) = {inner_text} instead, \
                 then multiply by f's Jacobian.",
                row_text(wrong_point_row[0], wrong_point_row[1]),
            )),
        },
    ]
}

/// How one part of an answer stands, from best to worst.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Standing {
    Right,
    Close,
    Wrong,
}

#[derive(Debug)]
struct Judgement {
    standing: Standing,
    message: String,
}

impl Judgement {
    fn right(message: String) -> Judgement {
        Judgement {
            standing: Standing::Right,
            message,
        }
    }

    fn close(message: String) -> Judgement {
        Judgement {
            standing: Standing::Close,
            message,
        }
    }

    fn wrong(message: String) -> Judgement {
        Judgement {
            standing: Standing::Wrong,
            message,
        }
    }
}

/// An answer a known mistake produces, and the judgement to give it.
#[derive(Debug)]
struct Recognised {
    values: [f64; 2],
    judgement: Judgement,
}

/// Typed answers count as right to three decimals, as the lesson rounds.
const RIGHT: f64 = 5.1e-4;
/// Beyond rounding, a result within this is a slip in the last digits.
const NEAR: f64 = 0.02;

fn matches(a: f64, b: f64, tolerance: f64) -> bool {
    (a - b).abs() <= tolerance
}

fn pair_matches(given: [f64; 2], expected: [f64; 2], tolerance: f64) -> bool {
    given
        .iter()
        .zip(expected)
        .all(|(given, expected)| matches(*given, expected, tolerance))
}

fn describe_problem(problem: &AnswerProblem, text: &str, what: &str, unit: Unit) -> String {
    match problem {
        AnswerProblem::Empty => format!("Enter {what} too, then check again."),
        AnswerProblem::NotANumber => format!(
            "“{text}” for {what} is not a number: type a decimal such as -0.75 or a fraction \
             such as -3/4."
        ),
        AnswerProblem::DivisionByZero => {
            format!("“{text}” for {what} divides by zero; check the fraction.")
        }
        AnswerProblem::WrongUnit { typed } => {
            let wanted = match unit {
                Unit::MetresPerSecond => "a velocity, measured in m/s",
                Unit::Metres => "a position, measured in m",
                Unit::None => {
                    return format!("“{text}”: {what} is a plain number; leave out the {typed}.");
                }
            };
            format!("“{text}”: {what} is {wanted}, not {typed}.")
        }
    }
}

/// A number as the lesson writes it: at most three decimals, no trailing
/// zeros, and a true minus sign.
fn number_text(value: f64) -> String {
    let text = fixed(value, 3);
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        &text
    };
    text.replace('-', "−")
}

/// A point to three decimals, as the readouts show it: `(−0.750, 0.250)`.
fn pair_text(x: f64, y: f64) -> String {
    pair(DVec2::new(x, y), 3).replace('-', "−")
}

/// A point with whole numbers written plainly: `(3, 2)`.
fn point_text(point: [f64; 2]) -> String {
    format!("({}, {})", number_text(point[0]), number_text(point[1]))
}

/// A one-row matrix: `[6, 3]`.
fn row_text(first: f64, second: f64) -> String {
    format!("[{}, {}]", number_text(first), number_text(second))
}

/// SCORM 1.2 keeps a learner's response in at most this many characters.
pub const RESPONSE_LIMIT: usize = 255;

/// What a learning platform is told about one judged answer: SCORM 1.2's interaction record.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Attempt {
    /// `exercise-1`: stable across versions, so a platform's reports group the attempts.
    pub id: String,
    /// SCORM's interaction type: every field is typed text, so `fill-in`.
    pub kind: &'static str,
    /// The typed texts as `name=text` pairs joined by `;`, cut to [`RESPONSE_LIMIT`] characters.
    pub response: String,
    /// Only a fully right answer is `correct`; a near miss is still `wrong`.
    pub correct: bool,
}

impl Exercise {
    /// Every exercise the lesson can check, in the lesson's order.
    pub const ALL: [Exercise; 2] = [Exercise::ArmVelocity, Exercise::Composition];

    /// The exercise's number in the lesson, as [`Exercise::from_number`] reads it.
    pub fn number(self) -> &'static str {
        match self {
            Exercise::ArmVelocity => "1",
            Exercise::Composition => "2",
        }
    }

    /// The record of a check of `texts` that got `verdict`, or `None` when nothing was judged
    /// (an empty or unreadable answer is a typing matter, not an attempt).
    pub fn attempt(self, texts: &[&str], verdict: &Verdict) -> Option<Attempt> {
        if matches!(verdict, Verdict::Unreadable(_)) {
            return None;
        }
        let pairs: Vec<String> = self
            .fields()
            .iter()
            .zip(texts.iter().chain(std::iter::repeat(&"")))
            .map(|((name, _), text)| format!("{name}={}", text.trim()))
            .collect();
        let response: String = pairs.join(";").chars().take(RESPONSE_LIMIT).collect();
        Some(Attempt {
            id: format!("exercise-{}", self.number()),
            kind: "fill-in",
            response,
            correct: matches!(verdict, Verdict::Right(_)),
        })
    }
}

/// Which exercises the learner has last answered right, the source of the lesson's score.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Progress {
    right: [bool; Exercise::ALL.len()],
}

impl Progress {
    /// Notes the outcome of the latest judged check of `exercise`.
    pub fn record(&mut self, exercise: Exercise, correct: bool) {
        if let Some(index) = Exercise::ALL.iter().position(|&each| each == exercise) {
            self.right[index] = correct;
        }
    }

    /// How many exercises are right now.
    pub fn score(&self) -> usize {
        self.right.iter().filter(|&&right| right).count()
    }

    /// The most [`Progress::score`] can be.
    pub fn max_score(&self) -> usize {
        self.right.len()
    }

    /// Whether every exercise is right: the lesson is passed.
    pub fn is_complete(&self) -> bool {
        self.score() == self.max_score()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(exercise: Exercise, texts: &[&str]) -> Verdict {
        exercise.check(texts)
    }

    fn assert_verdict(verdict: &Verdict, kind: &str, phrases: &[&str]) {
        assert_eq!(verdict.kind(), kind, "{}", verdict.message());
        for phrase in phrases {
            assert!(
                verdict.message().contains(phrase),
                "expected “{phrase}” in: {}",
                verdict.message()
            );
        }
        assert!(!verdict.message().contains("NaN"), "{}", verdict.message());
    }

    #[test]
    fn answers_come_from_the_core() {
        let answer = Exercise::ArmVelocity.answer();
        let expected = [-0.75, 0.25, 0.925, 1.025];
        assert!(
            answer
                .iter()
                .zip(expected)
                .all(|(a, e)| (a - e).abs() < 1e-12),
            "{answer:?}"
        );
        assert_eq!(Exercise::Composition.answer(), vec![6.0, 3.0, 16.0, 8.0]);
        let (_, step) = arm_exercise().unwrap();
        assert!((step.exact.x - 0.924758).abs() < 5e-7, "{:?}", step.exact);
        assert!((step.exact.y - 1.022186).abs() < 5e-7, "{:?}", step.exact);
    }

    #[test]
    fn answers_read_decimals_fractions_and_units() {
        let velocity = Unit::MetresPerSecond;
        assert_eq!(read_answer(" -0.75 ", velocity), Ok(-0.75));
        assert_eq!(read_answer("−0,75", velocity), Ok(-0.75));
        assert_eq!(read_answer("-3/4", velocity), Ok(-0.75));
        assert_eq!(read_answer("−3 / 4", velocity), Ok(-0.75));
        assert_eq!(read_answer("3/-4", velocity), Ok(-0.75));
        assert_eq!(read_answer("1/4 m/s", velocity), Ok(0.25));
        assert_eq!(read_answer("0.25m/s", velocity), Ok(0.25));
        assert_eq!(read_answer("0.25 m s⁻¹", velocity), Ok(0.25));
        assert_eq!(read_answer("0.25 m·s^-1", velocity), Ok(0.25));
        assert_eq!(read_answer("2.5e-1 m/s", velocity), Ok(0.25));
        assert_eq!(read_answer("1.025 m", Unit::Metres), Ok(1.025));
        assert_eq!(read_answer("41/40 metres", Unit::Metres), Ok(1.025));
        assert_eq!(read_answer("6", Unit::None), Ok(6.0));
        assert_eq!(read_answer("   ", velocity), Err(AnswerProblem::Empty));
        assert_eq!(read_answer("abc", velocity), Err(AnswerProblem::NotANumber));
        assert_eq!(
            read_answer("0.25 abc", velocity),
            Err(AnswerProblem::NotANumber)
        );
        assert_eq!(read_answer("-", velocity), Err(AnswerProblem::NotANumber));
        assert_eq!(
            read_answer("1/2/3", velocity),
            Err(AnswerProblem::NotANumber)
        );
        assert_eq!(read_answer("/4", velocity), Err(AnswerProblem::NotANumber));
        assert_eq!(read_answer("3/", velocity), Err(AnswerProblem::NotANumber));
        assert_eq!(
            read_answer("1e308/1e-308", velocity),
            Err(AnswerProblem::NotANumber)
        );
        assert_eq!(
            read_answer("-3/0", velocity),
            Err(AnswerProblem::DivisionByZero)
        );
        assert_eq!(
            read_answer("0.25 m", velocity),
            Err(AnswerProblem::WrongUnit {
                typed: "m".to_owned()
            })
        );
        assert_eq!(
            read_answer("1.025 m/s", Unit::Metres),
            Err(AnswerProblem::WrongUnit {
                typed: "m/s".to_owned()
            })
        );
        assert_eq!(
            read_answer("6 m", Unit::None),
            Err(AnswerProblem::WrongUnit {
                typed: "m".to_owned()
            })
        );
    }

    #[test]
    fn exercise_one_right_answers_in_any_spelling() {
        let one = Exercise::ArmVelocity;
        assert_verdict(
            &check(one, &["-0.75", "0.25", "0.925", "1.025"]),
            "right",
            &["(−0.750, 0.250) m/s", "(0.925, 1.025) m", "exactly"],
        );
        assert_verdict(
            &check(one, &["−0,750", " 0.250", "0.925", "1.025"]),
            "right",
            &[],
        );
        assert_verdict(
            &check(one, &["-3/4 m/s", "1/4 m/s", "37/40 m", "41/40 m"]),
            "right",
            &[],
        );
    }

    #[test]
    fn exercise_one_exact_position_is_the_key_misconception() {
        let one = Exercise::ArmVelocity;
        for prediction in [
            ["0.924758", "1.022186"],
            ["0.925", "1.022"],
            ["0.9248 m", "1.0222 m"],
        ] {
            let verdict = check(one, &["-0.75", "0.25", prediction[0], prediction[1]]);
            assert_verdict(
                &verdict,
                "wrong",
                &[
                    "Your velocity, (−0.750, 0.250) m/s, is right.",
                    "the exact position, f(q + Δq)",
                    "f(q) + J(q) Δq",
                    "from (1, 1)",
                    "about 2.8 mm",
                    "not a rounding",
                ],
            );
            assert!(
                !verdict.message().contains("three decimals"),
                "not a rounding slip"
            );
        }
    }

    #[test]
    fn exercise_one_judges_velocity_and_prediction_separately() {
        let one = Exercise::ArmVelocity;
        assert_verdict(
            &check(one, &["-0.75", "0.25", "0.9", "1.1"]),
            "wrong",
            &[
                "Your velocity, (−0.750, 0.250) m/s, is right.",
                "prediction is not right yet",
            ],
        );
        assert_verdict(
            &check(one, &["-0.5", "0.5", "0.925", "1.025"]),
            "wrong",
            &[
                "velocity is not right yet",
                "Your prediction, (0.925, 1.025) m, is right.",
            ],
        );
        // A wrong velocity carried correctly into the prediction.
        assert_verdict(
            &check(one, &["-0.5", "0.5", "0.95", "1.05"]),
            "wrong",
            &[
                "velocity is not right yet",
                "follows correctly from your velocity",
            ],
        );
        assert_verdict(
            &check(one, &["-0.75", "0.25", "0.25", "1.25"]),
            "wrong",
            &["is right.", "whole second", "0.1 s"],
        );
        assert_verdict(
            &check(one, &["-0.75", "0.25", "-0.075", "0.025"]),
            "wrong",
            &["how far the tip moves", "add it to the start"],
        );
    }

    #[test]
    fn exercise_one_near_misses() {
        let one = Exercise::ArmVelocity;
        assert_verdict(
            &check(one, &["-0.76", "0.25", "0.925", "1.025"]),
            "close",
            &["velocity is near", "prediction, (0.925, 1.025) m, is right"],
        );
        assert_verdict(
            &check(one, &["0.75", "0.25", "0.925", "1.025"]),
            "close",
            &["sign of the x velocity"],
        );
        assert_verdict(
            &check(one, &["0.75", "-0.25", "0.925", "1.025"]),
            "close",
            &["sign of the x velocity and the y velocity"],
        );
        assert_verdict(
            &check(one, &["0.25", "-0.75", "0.925", "1.025"]),
            "close",
            &["wrong places"],
        );
        assert_verdict(&check(one, &["1", "2", "3", "4"]), "wrong", &[]);
    }

    #[test]
    fn exercise_one_unreadable_entries_say_what_to_do() {
        let one = Exercise::ArmVelocity;
        assert_verdict(
            &check(one, &["-0.75", "", "0.925", "1.025"]),
            "unreadable",
            &["Enter the y velocity too"],
        );
        assert_verdict(
            &check(one, &["-0.75", "abc", "0.925", "1.025"]),
            "unreadable",
            &["“abc”", "y velocity"],
        );
        assert_verdict(
            &check(one, &["-0.75", "1/0", "0.925", "1.025"]),
            "unreadable",
            &["divides by zero"],
        );
        assert_verdict(
            &check(one, &["-0.75 m", "0.25", "0.925", "1.025"]),
            "unreadable",
            &["a velocity, measured in m/s, not m."],
        );
        assert_verdict(
            &check(one, &["-0.75", "0.25 m/s", "0.925 m/s", "1.025"]),
            "unreadable",
            &["a position, measured in m, not m/s."],
        );
        assert_verdict(&check(one, &[]), "unreadable", &["Type your answers"]);
        // One part at a time: the velocity is judged, the prediction awaited.
        assert_verdict(
            &check(one, &["-0.75", "0.25", "", ""]),
            "unreadable",
            &[
                "Your velocity, (−0.750, 0.250) m/s, is right.",
                "Fill in the prediction",
            ],
        );
        assert_verdict(
            &check(one, &["", "", "0.924758", "1.022186"]),
            "unreadable",
            &["the exact position", "Fill in the velocity"],
        );
    }

    #[test]
    fn exercise_two_both_parts() {
        let two = Exercise::Composition;
        assert_verdict(
            &check(two, &["6", "3", "16", "8"]),
            "right",
            &["[6, 3] for g∘f", "[16, 8] for h∘f", "f(1, 2) = (3, 2)"],
        );
        assert_verdict(&check(two, &["12/2", "3", "32/2", "8.0"]), "right", &[]);
        assert_verdict(
            &check(two, &["3", "6", "16", "8"]),
            "close",
            &[
                "swapped",
                "first ∂/∂u",
                "Jacobian of h∘f, [16, 8], is right",
            ],
        );
        assert_verdict(
            &check(two, &["-6", "3", "16", "8"]),
            "close",
            &["sign of the first entry for g∘f"],
        );
        assert_verdict(
            &check(two, &["6", "4", "16", "8"]),
            "wrong",
            &[
                "g∘f is not right yet",
                "g's row [1, 2]",
                "u² + v + 2uv",
                "directly",
            ],
        );
        assert_verdict(
            &check(two, &["1", "2", "16", "8"]),
            "wrong",
            &["[1, 2] is g's row on its own"],
        );
    }

    #[test]
    fn exercise_two_outer_jacobian_at_the_wrong_point() {
        let two = Exercise::Composition;
        assert_verdict(
            &check(two, &["6", "3", "8", "4"]),
            "wrong",
            &[
                "Jacobian of g∘f, [6, 3], is right.",
                "at (1, 2), the point f receives",
                "f(1, 2) = (3, 2)",
                "[6, 2], not [2, 2]",
            ],
        );
        assert_verdict(
            &check(two, &["6", "3", "6", "3"]),
            "wrong",
            &["[6, 3] is the answer for g∘f", "[2x, 2]"],
        );
        assert_verdict(
            &check(two, &["6", "3", "6", "2"]),
            "wrong",
            &["right point", "Multiply it by f's"],
        );
        assert_verdict(
            &check(two, &["6", "3", "2", "2"]),
            "wrong",
            &["h's row at (1, 2) on its own"],
        );
        assert_verdict(
            &check(two, &["6", "3", "1", "1"]),
            "wrong",
            &["h∘f is not right yet", "(u² + v)² + 2uv", "directly"],
        );
    }

    #[test]
    fn exercise_two_one_part_at_a_time() {
        let two = Exercise::Composition;
        assert_verdict(
            &check(two, &["6", "3"]),
            "unreadable",
            &["[6, 3], is right", "Fill in the Jacobian of h∘f"],
        );
        assert_verdict(
            &check(two, &["6"]),
            "unreadable",
            &["Enter the second entry for g∘f too"],
        );
        assert_verdict(
            &check(two, &["", "", "8", "4"]),
            "unreadable",
            &["the point f receives", "Fill in the Jacobian of g∘f"],
        );
        assert_verdict(
            &check(two, &["6 m/s", "3", "16", "8"]),
            "unreadable",
            &["a plain number; leave out the m/s."],
        );
    }

    #[test]
    fn numbers_in_messages_read_as_the_lesson_writes_them() {
        assert_eq!(number_text(0.1), "0.1");
        assert_eq!(number_text(3.0), "3");
        assert_eq!(number_text(-0.75), "−0.75");
        assert_eq!(number_text(-0.0001), "0");
        assert_eq!(pair_text(-0.75, 0.25), "(−0.750, 0.250)");
        assert_eq!(row_text(16.0, 8.0), "[16, 8]");
    }

    #[test]
    fn a_judged_check_becomes_one_interaction_record() {
        let exercise = Exercise::ArmVelocity;
        let texts = ["-0.75", " 0.25 ", "0.925", "1.025"];
        let verdict = exercise.check(&texts);
        let attempt = exercise.attempt(&texts, &verdict).expect("a judged answer");
        assert_eq!(attempt.id, "exercise-1");
        assert_eq!(attempt.kind, "fill-in");
        assert_eq!(attempt.response, "vx=-0.75;vy=0.25;px=0.925;py=1.025");
        assert!(attempt.correct);

        let wrong = ["0.75", "0.25", "0.925", "1.025"];
        let attempt = exercise.attempt(&wrong, &exercise.check(&wrong));
        assert!(!attempt.expect("a judged answer").correct);

        let empty = ["", "", "", ""];
        assert_eq!(exercise.attempt(&empty, &exercise.check(&empty)), None);
    }

    #[test]
    fn a_response_keeps_to_the_platforms_limit() {
        let long = "1".repeat(400);
        let texts = [long.as_str(), "ü", "0", "0"];
        let attempt = Exercise::Composition
            .attempt(&texts, &Verdict::Wrong(String::new()))
            .unwrap();
        assert_eq!(attempt.response.chars().count(), RESPONSE_LIMIT);
        assert!(attempt.response.starts_with("j1=111"));
    }

    #[test]
    fn progress_counts_the_latest_outcome_of_each_exercise() {
        let mut progress = Progress::default();
        assert_eq!((progress.score(), progress.max_score()), (0, 2));
        progress.record(Exercise::Composition, true);
        progress.record(Exercise::ArmVelocity, false);
        assert_eq!(progress.score(), 1);
        assert!(!progress.is_complete());
        progress.record(Exercise::ArmVelocity, true);
        assert!(progress.is_complete());
        progress.record(Exercise::Composition, false);
        assert_eq!(progress.score(), 1);
        for exercise in Exercise::ALL {
            assert_eq!(Exercise::from_number(exercise.number()), Some(exercise));
        }
    }
}
