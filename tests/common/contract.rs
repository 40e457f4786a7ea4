//! The generic checks of the scene contract (`crate/scenes/mod.rs`), for every scene's tests.
#![allow(dead_code)]

use std::fmt::Debug;

use quaternion_playground::record::{Record, Refusal, Value};
use quaternion_playground::scenes::Scene;

/// The generic half of the contract for scene `S`, with `given` a state that differs from the
/// defaults in every field (values as a student would type them: unnormalized, unwrapped).
pub fn contract_holds<S: Scene>(given: S::State)
where
    S::State: Debug,
{
    let fresh = S::default();
    assert_eq!(
        S::defaults(),
        fresh.state(),
        "defaults() is a new scene's state"
    );
    let mut s = S::default();
    let refused = s.set_state(s.state().into());
    assert_eq!(
        refused,
        Vec::<Refusal>::new(),
        "a scene takes its own state"
    );
    assert_eq!(s.state(), fresh.state(), "and applying it changes nothing");

    let mut s = S::default();
    let refused = s.set_state(given.clone().into());
    assert_eq!(
        refused,
        Vec::<Refusal>::new(),
        "every field of the given state is taken"
    );
    assert_eq!(s.state(), given, "the state comes back exactly as given");
    // The values as JS sees them, and back.
    let value = quaternion_playground::record::Field::to_value(&given);
    assert_eq!(
        <S::State as quaternion_playground::record::Field>::from_value(value).expect("reads back"),
        given
    );
}

/// A refusal of `name` with a message containing `words`, and the state before kept.
pub fn refuses<S: Scene>(s: &mut S, patch: S::Patch, name: &str, words: &str)
where
    S::State: Debug,
{
    let before = s.state();
    let refused = s.set_state(patch);
    assert_eq!(refused.len(), 1, "one refusal: {refused:?}");
    assert_eq!(refused[0].name, name);
    assert!(
        refused[0].message.contains(words),
        "the message {:?} says {words:?}",
        refused[0].message
    );
    assert_eq!(s.state(), before, "the value before stays");
}

/// The declaration's fields as `name: type` pairs, in order.
pub fn declared_fields<R: Record>() -> Vec<String> {
    let d = R::DECLARATION;
    let body = d
        .strip_prefix(&format!("export interface {} {{", R::NAME))
        .and_then(|b| b.strip_suffix(" }"))
        .unwrap_or_else(|| panic!("not an interface declaration: {d}"));
    body.split(';')
        .map(str::trim)
        .filter(|f| !f.is_empty())
        .map(String::from)
        .collect()
}

/// The names a record's value carries, in order.
pub fn value_names(v: &Value) -> Vec<&'static str> {
    match v {
        Value::Record(fields) => fields.iter().map(|(n, _)| *n).collect(),
        other => panic!("not a record: {other:?}"),
    }
}
