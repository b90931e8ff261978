//! The state as one record for the element's programming interface: read whole as
//! [`StateRecord`] (serialised with serde for scripts), set strictly from fields a script gives,
//! where any wrong field refuses the whole change and names its key.

use kinematics::DVec2;

use super::controls::{ControlId, Controls};
use super::manipulation::{Manipulation, REQUEST_LIMIT, SettingId, TARGET_LIMIT};
use crate::spec::{Interaction, StateKey, shorten};

/// The state as a script reads it: angles in degrees, rates in rad/s, the step in s, and the
/// interactions' keys only while their interaction is on. The fields are in the registry's
/// order ([`StateKey::ALL`]), which is the order of the keys of the object a script gets.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct StateRecord {
    /// Shoulder angle, degrees.
    pub q1: f64,
    /// Elbow angle, degrees.
    pub q2: f64,
    /// Shoulder rate, rad/s.
    pub rate1: f64,
    /// Elbow rate, rad/s.
    pub rate2: f64,
    /// Step duration, s.
    pub dt: f64,
    /// Upper link length, m, with `link-lengths`.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub l1: Option<f64>,
    /// Forearm length, m, with `link-lengths`.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub l2: Option<f64>,
    /// Damping λ, m/rad, with `request-velocity`.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub damping: Option<f64>,
    /// The loss target, m, with `gradient`.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub tx: Option<f64>,
    /// See [`StateRecord::tx`].
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub ty: Option<f64>,
    /// The requested tip velocity, m/s, while there is one.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub vx: Option<f64>,
    /// See [`StateRecord::vx`].
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub vy: Option<f64>,
}

impl StateRecord {
    /// The record of a state.
    pub fn of(controls: &Controls, manipulation: &Manipulation) -> StateRecord {
        let on = |interaction| manipulation.interactions.contains(interaction);
        let lengths = on(Interaction::LinkLengths);
        let request = on(Interaction::RequestVelocity);
        let gradient = on(Interaction::Gradient);
        let requested = manipulation.request().filter(|_| request);
        StateRecord {
            q1: controls.get(ControlId::ShoulderAngle),
            q2: controls.get(ControlId::ElbowAngle),
            rate1: controls.get(ControlId::ShoulderRate),
            rate2: controls.get(ControlId::ElbowRate),
            dt: controls.get(ControlId::Duration),
            l1: lengths.then(|| manipulation.get(SettingId::UpperLength)),
            l2: lengths.then(|| manipulation.get(SettingId::ForeLength)),
            damping: request.then(|| manipulation.get(SettingId::Damping)),
            tx: gradient.then(|| manipulation.target().x),
            ty: gradient.then(|| manipulation.target().y),
            vx: requested.map(|velocity| velocity.x),
            vy: requested.map(|velocity| velocity.y),
        }
    }

    /// The value the record holds for a key of the registry, if any: the preset is not part of
    /// a state, and the interactions' keys only while their interaction is on.
    pub fn get(&self, key: StateKey) -> Option<f64> {
        match key {
            StateKey::Preset => None,
            StateKey::ShoulderAngle => Some(self.q1),
            StateKey::ElbowAngle => Some(self.q2),
            StateKey::ShoulderRate => Some(self.rate1),
            StateKey::ElbowRate => Some(self.rate2),
            StateKey::Duration => Some(self.dt),
            StateKey::UpperLength => self.l1,
            StateKey::ForeLength => self.l2,
            StateKey::Damping => self.damping,
            StateKey::TargetX => self.tx,
            StateKey::TargetY => self.ty,
            StateKey::RequestX => self.vx,
            StateKey::RequestY => self.vy,
        }
    }

    /// The record as (key, value) pairs, named and ordered by the registry ([`StateKey::ALL`]).
    pub fn entries(&self) -> Vec<(&'static str, f64)> {
        StateKey::ALL
            .into_iter()
            .filter_map(|key| Some((key.name(), self.get(key)?)))
            .collect()
    }
}

/// One field of a state object a script sets, by its JavaScript type.
#[derive(Clone, Debug, PartialEq)]
pub enum Field {
    /// A number, NaN and infinities included.
    Number(f64),
    /// A string.
    Text(String),
    /// `true` or `false`.
    Bool(bool),
    /// An object or an array.
    Structured,
}

impl Field {
    fn type_name(&self) -> &'static str {
        match self {
            Field::Number(_) => "a number",
            Field::Text(_) => "a string",
            Field::Bool(_) => "a boolean",
            Field::Structured => "an object",
        }
    }
}

/// Which JavaScript error a refused state is thrown as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StateErrorKind {
    /// A key that is not part of the state, or a value that is not a number: `TypeError`.
    Type,
    /// A number that is not finite or lies outside its range: `RangeError`.
    Range,
}

/// Why a state object was refused; nothing of it was applied.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StateError {
    /// `TypeError` or `RangeError`.
    pub kind: StateErrorKind,
    /// The key at fault, as given.
    pub key: String,
    /// A sentence naming the key and what it accepts.
    pub message: String,
}

impl StateError {
    /// The refusal of a value that is not an object of keys (a number, a string, an array).
    pub fn not_an_object() -> StateError {
        StateError {
            kind: StateErrorKind::Type,
            key: String::new(),
            message: "state must be an object such as { q1: 0, q2: 90 }; nothing changed."
                .to_owned(),
        }
    }
}

/// The next state with every field applied, or the first refusal. Missing keys keep their
/// values; a `vx` or `vy` alone starts or changes a request with the other component kept (zero
/// when there was none), and likewise `tx` and `ty`.
pub fn apply_fields(
    controls: &Controls,
    manipulation: &Manipulation,
    fields: &[(String, Field)],
) -> Result<(Controls, Manipulation), StateError> {
    let mut controls = *controls;
    let mut next = *manipulation;
    let mut target: [Option<f64>; 2] = [None, None];
    let mut request: [Option<f64>; 2] = [None, None];
    for (name, field) in fields {
        let key = state_key(name, manipulation)?;
        let refuse = |kind, message: String| StateError {
            kind,
            key: name.clone(),
            message,
        };
        let Field::Number(value) = *field else {
            return Err(refuse(
                StateErrorKind::Type,
                format!("state.{name} must be a number, not {}.", field.type_name()),
            ));
        };
        let (min, max, range) = range_of(key);
        if !value.is_finite() || value < min || value > max {
            let given = if value.is_nan() {
                "NaN".to_owned()
            } else if value.is_infinite() {
                "infinite".to_owned()
            } else {
                kinematics::format::fixed(value, 6)
            };
            return Err(refuse(
                StateErrorKind::Range,
                format!("state.{name} must be a number from {range}, not {given}."),
            ));
        }
        if let Some(id) = ControlId::from_key(key) {
            controls = controls.with(id, value).0;
        } else if !cfg!(feature = "interactions") {
            // `state_key` refuses every other key while no interaction can be on.
            continue;
        } else if let Some(id) = SettingId::from_key(key) {
            next = next.with(id, value).0;
        } else {
            match key {
                StateKey::TargetX => target[0] = Some(value),
                StateKey::TargetY => target[1] = Some(value),
                StateKey::RequestX => request[0] = Some(value),
                _ => request[1] = Some(value),
            }
        }
    }
    if target.iter().any(Option::is_some) {
        let current = next.target();
        next = next.with_target(DVec2::new(
            target[0].unwrap_or(current.x),
            target[1].unwrap_or(current.y),
        ));
    }
    if request.iter().any(Option::is_some) {
        let current = next.request().unwrap_or(DVec2::ZERO);
        next = next.with_request(DVec2::new(
            request[0].unwrap_or(current.x),
            request[1].unwrap_or(current.y),
        ));
    }
    Ok((controls, next))
}

/// The state key a field names, if it is part of this element's state now.
fn state_key(name: &str, manipulation: &Manipulation) -> Result<StateKey, StateError> {
    let refuse = |message: String| StateError {
        kind: StateErrorKind::Type,
        key: name.to_owned(),
        message,
    };
    let key = StateKey::from_name(name)
        .filter(|key| *key != StateKey::Preset)
        .ok_or_else(|| {
            refuse(format!(
                "state has no key “{}”: it takes q1, q2, rate1, rate2 and dt, and with \
                 interactions on l1, l2, damping, vx, vy, tx and ty.",
                shorten(name)
            ))
        })?;
    let needs = match key {
        StateKey::UpperLength | StateKey::ForeLength => Some(Interaction::LinkLengths),
        StateKey::Damping | StateKey::RequestX | StateKey::RequestY => {
            Some(Interaction::RequestVelocity)
        }
        StateKey::TargetX | StateKey::TargetY => Some(Interaction::Gradient),
        _ => None,
    };
    match needs {
        Some(interaction) if !manipulation.interactions.contains(interaction) => {
            Err(refuse(format!(
                "state.{name} needs interactions=\"{}\" on this element.",
                interaction.name()
            )))
        }
        _ => Ok(key),
    }
}

/// The accepted range of a state key's value, and the range in words for messages.
fn range_of(key: StateKey) -> (f64, f64, String) {
    let spec = ControlId::from_key(key)
        .map(ControlId::spec)
        .or_else(|| SettingId::from_key(key).map(SettingId::spec));
    if let Some(spec) = spec {
        return (spec.min, spec.max, spec.range_text());
    }
    let (limit, unit) = if matches!(key, StateKey::TargetX | StateKey::TargetY) {
        (TARGET_LIMIT, "m")
    } else {
        (REQUEST_LIMIT, "m/s")
    };
    let text = format!(
        "{} to {} {unit}",
        kinematics::format::fixed(-limit, 0),
        kinematics::format::fixed(limit, 0)
    );
    (-limit, limit, text)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fields(list: &[(&str, Field)]) -> Vec<(String, Field)> {
        list.iter()
            .map(|(key, field)| ((*key).to_owned(), field.clone()))
            .collect()
    }

    fn refusal(list: &[(&str, Field)], manipulation: &Manipulation) -> StateError {
        apply_fields(&Controls::default(), manipulation, &fields(list)).expect_err("refused")
    }

    #[test]
    fn good_fields_set_what_they_name_and_keep_the_rest() {
        let (controls, _) = apply_fields(
            &Controls::default(),
            &Manipulation::default(),
            &fields(&[("q2", Field::Number(0.0)), ("dt", Field::Number(0.025))]),
        )
        .expect("accepted");
        let record = StateRecord::of(&controls, &Manipulation::default());
        assert_eq!(
            record.entries(),
            [
                ("q1", 0.0),
                ("q2", 0.0),
                ("rate1", 0.5),
                ("rate2", -0.5),
                ("dt", 0.025)
            ]
        );
    }

    #[test]
    fn each_wrong_field_is_named_with_the_right_kind_of_error() {
        let plain = Manipulation::default();
        type Case<'a> = (&'a [(&'a str, Field)], StateErrorKind, &'a str, &'a str);
        let cases: [Case<'_>; 7] = [
            (
                &[("q1", Field::Text("45".into()))],
                StateErrorKind::Type,
                "q1",
                "a string",
            ),
            (
                &[("dt", Field::Bool(true))],
                StateErrorKind::Type,
                "dt",
                "a boolean",
            ),
            (
                &[("rate1", Field::Structured)],
                StateErrorKind::Type,
                "rate1",
                "an object",
            ),
            (
                &[("bogus", Field::Number(1.0))],
                StateErrorKind::Type,
                "bogus",
                "no key",
            ),
            (
                &[("q2", Field::Number(f64::NAN))],
                StateErrorKind::Range,
                "q2",
                "not NaN",
            ),
            (
                &[("dt", Field::Number(2.0))],
                StateErrorKind::Range,
                "dt",
                "from 0.00 to 1.00 s",
            ),
            (
                &[("l1", Field::Number(1.0))],
                StateErrorKind::Type,
                "l1",
                "link-lengths",
            ),
        ];
        for (list, kind, key, words) in cases {
            let error = refusal(list, &plain);
            assert_eq!(error.kind, kind, "{list:?}");
            assert_eq!(error.key, key);
            assert!(error.message.contains(key), "{}", error.message);
            assert!(error.message.contains(words), "{}", error.message);
        }
    }

    #[test]
    fn one_wrong_field_refuses_the_whole_object() {
        let error = refusal(
            &[("q1", Field::Number(30.0)), ("rate2", Field::Number(9.0))],
            &Manipulation::default(),
        );
        assert_eq!(error.key, "rate2");
        assert!(
            error.message.contains("from -2.00 to 2.00"),
            "{}",
            error.message
        );
    }

    #[test]
    #[cfg(feature = "interactions")]
    fn the_interactions_keys_belong_to_the_state_while_they_are_on() {
        let mut manipulation = Manipulation::default();
        manipulation.interactions = crate::spec::Interactions::from_list("all");
        let (controls, next) = apply_fields(
            &Controls::default(),
            &manipulation,
            &fields(&[("l2", Field::Number(0.5)), ("vx", Field::Number(1.0))]),
        )
        .expect("accepted");
        let record = StateRecord::of(&controls, &next);
        assert_eq!(record.l2, Some(0.5));
        assert_eq!(record.vx, Some(1.0));
        assert_eq!(record.vy, Some(0.0));
        assert!(record.tx.is_some());
    }

    #[test]
    #[cfg(not(feature = "interactions"))]
    fn without_the_interactions_their_keys_are_refused_even_when_asked_for() {
        let mut manipulation = Manipulation::default();
        manipulation.interactions = crate::spec::Interactions::from_list("all");
        for key in ["l1", "damping", "tx", "vy"] {
            let refused = apply_fields(
                &Controls::default(),
                &manipulation,
                &fields(&[(key, Field::Number(0.5))]),
            )
            .expect_err("refused");
            assert_eq!(refused.kind, StateErrorKind::Type, "{key}");
            assert!(
                refused.message.contains("needs interactions="),
                "{}",
                refused.message
            );
        }
    }
}
