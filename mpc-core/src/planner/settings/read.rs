//! Reading settings from named values (a task file's table, Python's keyword arguments):
//! a struct of `Option` settings derives serde's `Deserialize`, and each field reads its
//! kind of value here, so that every bad value is the same clear message, whichever
//! front end gave it: `a whole number >= 0, got -3`, `unknown method `x` (...)`.

use std::fmt;
use std::str::FromStr;

use serde::de::{self, DeserializeOwned, Deserializer, IgnoredAny, MapAccess, SeqAccess, Visitor};

use crate::error::Error;

/// A struct of settings read by name: its names, and one setting or many read from
/// values, a bad one refused with a message saying what it must be.
pub trait ReadSettings: DeserializeOwned {
    /// The settings' names, as a task file writes them (kebab-case), in declaration order.
    fn names() -> &'static [&'static str] {
        serde_aux::serde_introspection::serde_introspect::<Self>()
    }

    /// The settings `entries` give, every other one `None`; the first bad value, or a
    /// name that is not one of [`ReadSettings::names`], is the error's message.
    fn read_all(entries: impl IntoIterator<Item = (String, toml::Value)>) -> Result<Self, String> {
        toml::Value::Table(entries.into_iter().collect())
            .try_into()
            .map_err(|e: toml::de::Error| e.message().to_string())
    }
}

/// A value as it was given, for the message that refuses it.
enum Given {
    Whole(i128),
    Number(f64),
    Flag(bool),
    Text(String),
    Other(&'static str),
}

impl fmt::Display for Given {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Given::Whole(i) => write!(f, "{i}"),
            Given::Number(x) => write!(f, "{x}"),
            Given::Flag(b) => write!(f, "{b}"),
            Given::Text(s) => write!(f, "\"{s}\""),
            Given::Other(kind) => write!(f, "a {kind}"),
        }
    }
}

struct GivenVisitor;

impl<'de> Visitor<'de> for GivenVisitor {
    type Value = Given;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a value")
    }
    fn visit_bool<E>(self, b: bool) -> Result<Given, E> {
        Ok(Given::Flag(b))
    }
    fn visit_i64<E>(self, i: i64) -> Result<Given, E> {
        Ok(Given::Whole(i.into()))
    }
    fn visit_u64<E>(self, i: u64) -> Result<Given, E> {
        Ok(Given::Whole(i.into()))
    }
    fn visit_f64<E>(self, x: f64) -> Result<Given, E> {
        Ok(Given::Number(x))
    }
    fn visit_str<E>(self, s: &str) -> Result<Given, E> {
        Ok(Given::Text(s.to_string()))
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Given, A::Error> {
        while seq.next_element::<IgnoredAny>()?.is_some() {}
        Ok(Given::Other("list"))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Given, A::Error> {
        while map.next_entry::<IgnoredAny, IgnoredAny>()?.is_some() {}
        Ok(Given::Other("table"))
    }
}

fn given<'de, D: Deserializer<'de>>(d: D) -> Result<Given, D::Error> {
    d.deserialize_any(GivenVisitor)
}

/// A whole number >= 0.
pub fn count<'de, D: Deserializer<'de>>(d: D) -> Result<Option<usize>, D::Error> {
    match given(d)? {
        Given::Whole(i) if usize::try_from(i).is_ok() => Ok(Some(i as usize)),
        other => Err(de::Error::custom(format!("a whole number >= 0, got {other}"))),
    }
}

/// A number (a whole one reads as one too).
pub fn number<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
    match given(d)? {
        Given::Number(x) => Ok(Some(x)),
        Given::Whole(i) => Ok(Some(i as f64)),
        other => Err(de::Error::custom(format!("a number, got {other}"))),
    }
}

/// A finite number > 0.
pub fn positive<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
    match number(d)? {
        Some(x) if !(x.is_finite() && x > 0.0) => Err(de::Error::custom(format!("a number > 0, got {x}"))),
        x => Ok(x),
    }
}

/// `true` or `false`.
pub fn flag<'de, D: Deserializer<'de>>(d: D) -> Result<Option<bool>, D::Error> {
    match given(d)? {
        Given::Flag(b) => Ok(Some(b)),
        other => Err(de::Error::custom(format!("true or false, got {other}"))),
    }
}

/// One of a setting's names (`T`'s `FromStr`, whose error lists them).
pub fn named<'de, D: Deserializer<'de>, T: FromStr<Err = Error>>(d: D) -> Result<Option<T>, D::Error> {
    match given(d)? {
        Given::Text(s) => s.parse().map(Some).map_err(|e: Error| de::Error::custom(e)),
        other => Err(de::Error::custom(format!("a string, got {other}"))),
    }
}
