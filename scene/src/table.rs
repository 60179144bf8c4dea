//! Reading one section of a scene file: typed look-ups that remember which
//! keys were read, so that [`Section::finish`] can reject every key the
//! runner does not know. Every error names the file, the section and the key,
//! e.g. `scene.toml: [flow] rate: expected a number, found "fast"`.

use std::cell::RefCell;
use std::fmt;

use toml::{Table, Value};

/// A scene-file error: where, and what is wrong.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneError(pub String);

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SceneError {}

/// One table of a scene file, named `[name]` (or the top level when `name` is
/// empty).
pub struct Section<'a> {
    file: &'a str,
    name: &'a str,
    table: &'a Table,
    read: RefCell<Vec<&'a str>>,
}

impl<'a> Section<'a> {
    pub fn new(file: &'a str, name: &'a str, table: &'a Table) -> Self {
        Section {
            file,
            name,
            table,
            read: RefCell::new(Vec::new()),
        }
    }

    /// An error about `key` of this section.
    pub fn error(&self, key: &str, what: impl fmt::Display) -> SceneError {
        match self.name {
            "" => SceneError(format!("{}: {key}: {what}", self.file)),
            name => SceneError(format!("{}: [{name}] {key}: {what}", self.file)),
        }
    }

    fn get(&self, key: &'a str) -> Option<&'a Value> {
        self.read.borrow_mut().push(key);
        self.table.get(key)
    }

    fn expected(&self, key: &str, what: &str, found: &Value) -> SceneError {
        self.error(key, format!("expected {what}, found {found}"))
    }

    /// A number (a TOML float or integer), if present.
    pub fn number(&self, key: &'a str) -> Result<Option<f64>, SceneError> {
        match self.get(key) {
            None => Ok(None),
            Some(Value::Float(v)) => Ok(Some(*v)),
            Some(Value::Integer(v)) => Ok(Some(*v as f64)),
            Some(v) => Err(self.expected(key, "a number", v)),
        }
    }

    /// A number that must be present.
    pub fn required_number(&self, key: &'a str) -> Result<f64, SceneError> {
        self.number(key)?
            .ok_or_else(|| self.error(key, "missing (expected a number)"))
    }

    /// Whether `key` is present (without reading it).
    pub fn has(&self, key: &str) -> bool {
        self.table.contains_key(key)
    }

    /// Marks `key` as known without reading it (a sub-table read elsewhere).
    pub fn known(&self, key: &'a str) {
        self.read.borrow_mut().push(key);
    }

    /// A finite number that must be present.
    pub fn required_finite(&self, key: &'a str) -> Result<f64, SceneError> {
        let v = self.required_number(key)?;
        if !v.is_finite() {
            return Err(self.error(key, format!("must be finite, found {v}")));
        }
        Ok(v)
    }

    /// A finite number `> 0`, or `default` when absent.
    pub fn positive(&self, key: &'a str, default: Option<f64>) -> Result<f64, SceneError> {
        let v = match (self.number(key)?, default) {
            (Some(v), _) | (None, Some(v)) => v,
            (None, None) => return Err(self.error(key, "missing (expected a number > 0)")),
        };
        if !(v.is_finite() && v > 0.0) {
            return Err(self.error(key, format!("must be a finite number > 0, found {v}")));
        }
        Ok(v)
    }

    /// A finite number, or `default` when absent.
    pub fn finite(&self, key: &'a str, default: f64) -> Result<f64, SceneError> {
        let v = self.number(key)?.unwrap_or(default);
        if !v.is_finite() {
            return Err(self.error(key, format!("must be finite, found {v}")));
        }
        Ok(v)
    }

    /// A non-negative integer in `min..=max`, or `default` when absent.
    pub fn integer(
        &self,
        key: &'a str,
        default: Option<u64>,
        min: u64,
        max: u64,
    ) -> Result<u64, SceneError> {
        let v = match (self.get(key), default) {
            (Some(Value::Integer(v)), _) => *v,
            (Some(v), _) => return Err(self.expected(key, "an integer", v)),
            (None, Some(d)) => return Ok(d),
            (None, None) => return Err(self.error(key, "missing (expected an integer)")),
        };
        if v < min as i64 || v as u64 > max {
            return Err(self.error(key, format!("must be in {min}..={max}, found {v}")));
        }
        Ok(v as u64)
    }

    /// A boolean, or `default` when absent.
    pub fn boolean(&self, key: &'a str, default: bool) -> Result<bool, SceneError> {
        match self.get(key) {
            None => Ok(default),
            Some(Value::Boolean(v)) => Ok(*v),
            Some(v) => Err(self.expected(key, "true or false", v)),
        }
    }

    /// A string, if present.
    pub fn string(&self, key: &'a str) -> Result<Option<&'a str>, SceneError> {
        match self.get(key) {
            None => Ok(None),
            Some(Value::String(s)) => Ok(Some(s)),
            Some(v) => Err(self.expected(key, "a string", v)),
        }
    }

    /// One of `choices`, or `default` when absent.
    pub fn choice(
        &self,
        key: &'a str,
        choices: &[&'static str],
        default: Option<&'static str>,
    ) -> Result<&'static str, SceneError> {
        let list = choices
            .iter()
            .map(|c| format!("\"{c}\""))
            .collect::<Vec<_>>()
            .join(", ");
        match (self.string(key)?, default) {
            (Some(s), _) => {
                choices.iter().find(|c| **c == s).copied().ok_or_else(|| {
                    self.error(key, format!("expected one of {list}, found \"{s}\""))
                })
            }
            (None, Some(d)) => Ok(d),
            (None, None) => Err(self.error(key, format!("missing (expected one of {list})"))),
        }
    }

    /// An array of finite numbers, if present.
    pub fn numbers(&self, key: &'a str) -> Result<Option<Vec<f64>>, SceneError> {
        let items = match self.get(key) {
            None => return Ok(None),
            Some(Value::Array(items)) => items,
            Some(v) => return Err(self.expected(key, "an array of numbers", v)),
        };
        let mut out = Vec::with_capacity(items.len());
        for (i, item) in items.iter().enumerate() {
            let v = match item {
                Value::Float(v) => *v,
                Value::Integer(v) => *v as f64,
                v => {
                    return Err(self.error(
                        &format!("{key}[{i}]"),
                        format!("expected a number, found {v}"),
                    ))
                }
            };
            if !v.is_finite() {
                return Err(
                    self.error(&format!("{key}[{i}]"), format!("must be finite, found {v}"))
                );
            }
            out.push(v);
        }
        Ok(Some(out))
    }

    /// Rejects the first key that was never read.
    pub fn finish(self) -> Result<(), SceneError> {
        let read = self.read.borrow();
        match self.table.keys().find(|k| !read.contains(&k.as_str())) {
            Some(k) => Err(self.error(k, "unknown key")),
            None => Ok(()),
        }
    }
}
