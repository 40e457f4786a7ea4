//! Named data that crosses to JavaScript: a scene's state, its partial updates and its
//! readouts, declared once as Rust structs with [`record!`](crate::record!) and seen in
//! JavaScript as plain objects with the same field names (and in TypeScript as interfaces
//! generated from the same declaration).
//!
//! The core stays free of web types: a record turns into a [`Value`] tree, and only
//! `bindings/js.rs` turns a `Value` into a `JsValue` and back. One generic conversion serves
//! every record, so adding a field adds no code to the `.wasm` beyond its name.
//!
//! Conventions: numbers are f64 (JavaScript numbers), angles radians, quaternions `[w, x, y, z]`.
//!
//! Example:
//! ```
//! quaternion_playground::record! {
//!     /// A point on the plane.
//!     pub struct Point { x: f64 => "x", label: String => "label" }
//! }
//! use quaternion_playground::record::{Field, Record};
//! assert_eq!(Point::DECLARATION, "export interface Point { x: number; label: string; }");
//! let p = Point { x: 1.5, label: "A".into() };
//! assert_eq!(Point::from_value(p.to_value()).unwrap(), p);
//! ```

/// A record's data, as plain values: what a JavaScript object holds.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// `null` (also what `undefined` reads as).
    Null,
    /// `true` or `false`.
    Bool(bool),
    /// A number (any f64, including NaN: the receiving field decides what it accepts).
    Number(f64),
    /// A string.
    Text(String),
    /// An array.
    List(Vec<Value>),
    /// An object with these fields, in this order.
    Record(Vec<(&'static str, Value)>),
}

impl Value {
    /// What kind of value this is, for a message: "a number", "a string", ...
    pub fn kind(&self) -> &'static str {
        match self {
            Value::Null => "nothing",
            Value::Bool(_) => "true or false",
            Value::Number(_) => "a number",
            Value::Text(_) => "a text",
            Value::List(_) => "a list",
            Value::Record(_) => "an object",
        }
    }
}

/// A parameter the scene did not take from a state update: its name (the link's name) and why,
/// in words for a student. The value before stays.
#[derive(Debug, Clone, PartialEq)]
pub struct Refusal {
    /// The parameter's name, as in a link (`start`, `step-angle`, ...).
    pub name: &'static str,
    /// Why it was refused, e.g. "the axis (0, 0, 0) has no direction".
    pub message: String,
}

/// One field type of a record: how it reads in TypeScript and how it converts to and from a
/// [`Value`].
pub trait Field: Sized {
    /// Its TypeScript type, e.g. `number` or `[number, number, number, number]`.
    const TS: &'static str;
    /// The value, for JavaScript.
    fn to_value(&self) -> Value;
    /// The field from a JavaScript value, or why not ("expected a number, got a text").
    fn from_value(value: Value) -> Result<Self, String>;
}

/// A struct declared with [`record!`](crate::record!): its TypeScript name and declaration.
pub trait Record: Field {
    /// The interface's name, the struct's name.
    const NAME: &'static str;
    /// `export interface Name { field: type; ... }`, for the generated `.d.ts`.
    const DECLARATION: &'static str;
    /// `Name[]`, the TypeScript type of a list of them.
    const TS_LIST: &'static str;
}

/// A partial update of a record (every field optional), read field by field from JavaScript.
pub trait Patch: Default {
    /// Reads each field named in the record from `get` (which gives `None` for a field that is
    /// absent or `undefined`). A value of the wrong type is left out and refused by name.
    fn read(get: &mut dyn FnMut(&'static str) -> Option<Value>) -> (Self, Vec<Refusal>);
}

fn wrong(expected: &str, got: &Value) -> String {
    format!("expected {expected}, got {}", got.kind())
}

impl Field for f64 {
    const TS: &'static str = "number";
    fn to_value(&self) -> Value {
        Value::Number(*self)
    }
    fn from_value(value: Value) -> Result<f64, String> {
        match value {
            Value::Number(n) => Ok(n),
            other => Err(wrong("a number", &other)),
        }
    }
}

impl Field for bool {
    const TS: &'static str = "boolean";
    fn to_value(&self) -> Value {
        Value::Bool(*self)
    }
    fn from_value(value: Value) -> Result<bool, String> {
        match value {
            Value::Bool(b) => Ok(b),
            other => Err(wrong("true or false", &other)),
        }
    }
}

impl Field for String {
    const TS: &'static str = "string";
    fn to_value(&self) -> Value {
        Value::Text(self.clone())
    }
    fn from_value(value: Value) -> Result<String, String> {
        match value {
            Value::Text(s) => Ok(s),
            other => Err(wrong("a text", &other)),
        }
    }
}

impl Field for Vec<f64> {
    const TS: &'static str = "number[]";
    fn to_value(&self) -> Value {
        numbers_value(self)
    }
    fn from_value(value: Value) -> Result<Vec<f64>, String> {
        match value {
            Value::List(items) => items.into_iter().map(f64::from_value).collect(),
            other => Err(wrong("a list of numbers", &other)),
        }
    }
}

impl<T: Field + OptionalTs> Field for Option<T> {
    /// A value that may be absent (a readout that is undefined): `T | null` in TypeScript.
    const TS: &'static str = T::TS_OR_NULL;
    fn to_value(&self) -> Value {
        match self {
            Some(v) => v.to_value(),
            None => Value::Null,
        }
    }
    fn from_value(value: Value) -> Result<Option<T>, String> {
        match value {
            Value::Null => Ok(None),
            other => T::from_value(other).map(Some),
        }
    }
}

/// A list of records (`Name[]` in TypeScript), such as the algebra scene's table of 1, i, j, k.
impl<T: Record> Field for Vec<T> {
    const TS: &'static str = T::TS_LIST;
    fn to_value(&self) -> Value {
        Value::List(self.iter().map(Field::to_value).collect())
    }
    fn from_value(value: Value) -> Result<Vec<T>, String> {
        match value {
            Value::List(items) => items.into_iter().map(T::from_value).collect(),
            other => Err(wrong("a list", &other)),
        }
    }
}

/// `[f64; N]` for the lengths the scenes use, typed as TypeScript tuples (through one shared,
/// out-of-line conversion for every length).
macro_rules! number_arrays {
    ($($n:literal => $ts:literal),* $(,)?) => {$(
        impl Field for [f64; $n] {
            const TS: &'static str = $ts;
            fn to_value(&self) -> Value {
                numbers_value(self)
            }
            fn from_value(value: Value) -> Result<[f64; $n], String> {
                let mut out = [0.0; $n];
                numbers_into(value, &mut out)?;
                Ok(out)
            }
        }
    )*};
}

#[inline(never)]
fn numbers_value(values: &[f64]) -> Value {
    Value::List(values.iter().map(|v| Value::Number(*v)).collect())
}

/// Fills `out` from a list of exactly `out.len()` numbers.
#[inline(never)]
fn numbers_into(value: Value, out: &mut [f64]) -> Result<(), String> {
    let list = Vec::<f64>::from_value(value)?;
    if list.len() != out.len() {
        return Err(format!(
            "expected {} numbers, got {}",
            out.len(),
            list.len()
        ));
    }
    out.copy_from_slice(&list);
    Ok(())
}

number_arrays! {
    2 => "[number, number]",
    3 => "[number, number, number]",
    4 => "[number, number, number, number]",
    9 => "number[] /* 9 */",
    16 => "number[] /* 16 */",
}

/// `Option<[f64; N]>` as `T | null` in TypeScript (a readout that may be undefined, such as
/// the axis of the identity rotation).
macro_rules! optional_number_arrays {
    ($($n:literal => $ts:literal),* $(,)?) => {$(
        impl OptionalTs for [f64; $n] {
            const TS_OR_NULL: &'static str = $ts;
        }
    )*};
}

/// The TypeScript type of `Option<Self>` in a record: `Self | null`.
pub trait OptionalTs {
    const TS_OR_NULL: &'static str;
}
impl OptionalTs for f64 {
    const TS_OR_NULL: &'static str = "number | null";
}
impl OptionalTs for String {
    const TS_OR_NULL: &'static str = "string | null";
}
optional_number_arrays! {
    2 => "[number, number] | null",
    3 => "[number, number, number] | null",
    4 => "[number, number, number, number] | null",
}

/// One field of a partial update: the value `get` gives for `name`, if any, as a `T`; a value
/// of the wrong type is refused by name. One copy per field type serves every record (kept out
/// of line, so a record's `read` is a list of calls: the `.wasm` stays small).
#[inline(never)]
pub fn read_field<T: Field>(
    get: &mut dyn FnMut(&'static str) -> Option<Value>,
    name: &'static str,
    refused: &mut Vec<Refusal>,
) -> Option<T> {
    match T::from_value(get(name)?) {
        Ok(v) => Some(v),
        Err(message) => {
            refused.push(Refusal { name, message });
            None
        }
    }
}

/// One field's [`Value`]: one copy per field type for every record (out of line, as
/// [`read_field`]).
#[inline(never)]
pub fn field_value<T: Field>(v: &T) -> Value {
    v.to_value()
}

/// The total length of `parts` (for [`join`] at compile time).
pub const fn joined_len(parts: &[&str]) -> usize {
    let mut n = 0;
    let mut i = 0;
    while i < parts.len() {
        n += parts[i].len();
        i += 1;
    }
    n
}

/// `parts` joined into one array of `N` bytes, at compile time (`N` = [`joined_len`]).
pub const fn join<const N: usize>(parts: &[&str]) -> [u8; N] {
    let mut out = [0u8; N];
    let mut k = 0;
    let mut i = 0;
    while i < parts.len() {
        let bytes = parts[i].as_bytes();
        let mut j = 0;
        while j < bytes.len() {
            out[k] = bytes[j];
            k += 1;
            j += 1;
        }
        i += 1;
    }
    out
}

/// `"\""` if `name` is not a plain TypeScript identifier (a link name such as `step-angle`), so
/// the declaration quotes it (`"step-angle": number`); else `""`.
pub const fn key_quote(name: &str) -> &'static str {
    let bytes = name.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        let b = bytes[i];
        let plain =
            b.is_ascii_alphabetic() || b == b'_' || b == b'$' || (i > 0 && b.is_ascii_digit());
        if !plain {
            return "\"";
        }
        i += 1;
    }
    ""
}

/// UTF-8 bytes made by [`join`] from `&str`s as a `&str` (always valid; checked at compile time).
pub const fn utf8(bytes: &'static [u8]) -> &'static str {
    match core::str::from_utf8(bytes) {
        Ok(s) => s,
        Err(_) => panic!("a record declaration is not UTF-8"),
    }
}

/// Declares a record: a struct whose fields cross to JavaScript by name. Each field is
/// `rust_name: Type => "jsName"`; the JavaScript name is the link's parameter name for a state.
/// Optional fields are written `Option<T>` (TypeScript `T | null`).
///
/// With `patch PatchName` after the struct's name it also declares the partial update: the
/// same fields, each an `Option`, read by [`Patch::read`].
///
/// Example: see the [module documentation](crate::record).
#[macro_export]
macro_rules! record {
    (
        $(#[$meta:meta])*
        $vis:vis struct $name:ident, patch $patch:ident {
            $( $(#[$fmeta:meta])* $field:ident : $fty:ty => $js:literal ),* $(,)?
        }
    ) => {
        $crate::record! {
            $(#[$meta])*
            $vis struct $name { $( $(#[$fmeta])* $field : $fty => $js ),* }
        }
        $crate::record!(@patch $vis $name $patch { $( $field : $fty => $js ),* });
    };
    (
        $(#[$meta:meta])*
        $vis:vis struct $name:ident {
            $( $(#[$fmeta:meta])* $field:ident : $fty:ty => $js:literal ),* $(,)?
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, PartialEq)]
        $vis struct $name {
            $( $(#[$fmeta])* pub $field: $fty, )*
        }

        impl $crate::record::Field for $name {
            const TS: &'static str = stringify!($name);
            fn to_value(&self) -> $crate::record::Value {
                $crate::record::Value::Record(vec![
                    $( ($js, $crate::record::field_value(&self.$field)), )*
                ])
            }
            fn from_value(value: $crate::record::Value) -> Result<$name, String> {
                let $crate::record::Value::Record(mut fields) = value else {
                    return Err(format!("expected an object, got {}", value.kind()));
                };
                let mut take = |name: &str| {
                    fields
                        .iter()
                        .position(|(n, _)| *n == name)
                        .map(|i| fields.swap_remove(i).1)
                        .unwrap_or($crate::record::Value::Null)
                };
                Ok($name {
                    $( $field: $crate::record::Field::from_value(take($js))
                        .map_err(|e| format!("{}: {e}", $js))?, )*
                })
            }
        }

        impl $crate::record::OptionalTs for $name {
            const TS_OR_NULL: &'static str = concat!(stringify!($name), " | null");
        }

        impl $crate::record::Record for $name {
            const NAME: &'static str = stringify!($name);
            const TS_LIST: &'static str = concat!(stringify!($name), "[]");
            const DECLARATION: &'static str = {
                const PARTS: &[&str] = &[
                    "export interface ", stringify!($name), " {",
                    $( " ", $crate::record::key_quote($js), $js, $crate::record::key_quote($js),
                       ": ", <$fty as $crate::record::Field>::TS, ";", )*
                    " }",
                ];
                const BYTES: [u8; $crate::record::joined_len(PARTS)] = $crate::record::join(PARTS);
                $crate::record::utf8(&BYTES)
            };
        }

    };
    (@patch $vis:vis $name:ident $patch:ident { $( $field:ident : $fty:ty => $js:literal ),* }) => {
            #[doc = concat!("A partial [`", stringify!($name), "`]: the fields to change.")]
            #[derive(Debug, Clone, Default, PartialEq)]
            $vis struct $patch {
                $( pub $field: Option<$fty>, )*
            }

            impl $crate::record::Patch for $patch {
                fn read(
                    get: &mut dyn FnMut(&'static str) -> Option<$crate::record::Value>,
                ) -> ($patch, Vec<$crate::record::Refusal>) {
                    let mut refused = Vec::new();
                    let mut patch = $patch::default();
                    $( patch.$field = $crate::record::read_field(get, $js, &mut refused); )*
                    (patch, refused)
                }
            }

            impl From<$name> for $patch {
                fn from(full: $name) -> $patch {
                    $patch { $( $field: Some(full.$field), )* }
                }
            }
    };
}
