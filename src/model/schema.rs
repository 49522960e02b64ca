//! The schema engine of the parameter files: fields with their type in words, their unit and
//! their allowed range (`Field`, `Kind`), and the check of a parsed TOML tree against them, so
//! that a file with several problems gets all of them at once, in file order, each with its
//! line, the field, the value and what is allowed (and, for a misspelt key, the nearest valid
//! name). The gearbox file's fields are declared with their structs (`model::params`, through
//! `model::declare`); the study and pair files list theirs next to their readers.

use std::collections::{HashMap, HashSet};

/// A physically meaningful range (inclusive) and its unit: far beyond any marine gearbox, but
/// finite, so that no product or ratio of parameters overflows or underflows in the assembly.
#[derive(Debug, Clone, Copy)]
pub struct Range {
    pub min: f64,
    pub max: f64,
    pub unit: &'static str,
}

/// One problem of a parameter file.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    /// Where it is: a line of the file, a `--set` override, or neither (a gearbox built in code).
    pub origin: Origin,
    /// The dotted path of the field (or table) concerned.
    pub path: String,
    /// What is wrong and what is allowed, starting with the path.
    pub message: String,
}

/// Where a problem's value comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Origin {
    /// Line of the parameter file (1-based).
    Line(usize),
    /// An override (`--set path=value`, an FMU parameter).
    Override,
    Unknown,
}

impl std::fmt::Display for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.origin {
            Origin::Line(l) => write!(f, "line {l}: {}", self.message),
            Origin::Override => write!(f, "override: {}", self.message),
            Origin::Unknown => write!(f, "{}", self.message),
        }
    }
}

/// Lower or upper limit of a number.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Bound {
    Inclusive(f64),
    Exclusive(f64),
    Open,
}

/// The type of a field, with what a newcomer needs to fill it in.
pub(crate) enum Kind {
    /// A real number: `words` says what it is ("a number in metres"), `example` a typical value.
    Number {
        lo: Bound,
        hi: Bound,
        unit: &'static str,
        words: &'static str,
        example: &'static str,
    },
    /// A whole number within min..=max.
    Whole {
        min: i64,
        max: i64,
        words: &'static str,
        example: &'static str,
    },
    /// One of the listed strings.
    Choice(&'static [&'static str]),
    Flag,
    /// A design name: letters, digits, '-' and '_', starting with a letter.
    Name,
    /// A free text of at most `MAX_TEXT_LEN` characters (a title).
    Text,
    /// A list of texts (e.g. `path=value` overrides).
    // The study schema's (feature `tools`); unused in the FMU's library.
    #[cfg_attr(not(feature = "tools"), allow(dead_code))]
    Texts,
    /// A list, each item one of the listed strings.
    // The study schema's (feature `tools`); unused in the FMU's library.
    #[cfg_attr(not(feature = "tools"), allow(dead_code))]
    Choices(&'static [&'static str]),
    /// A list of numbers, booleans or texts (the values a parameter takes).
    // The study schema's (feature `tools`); unused in the FMU's library.
    #[cfg_attr(not(feature = "tools"), allow(dead_code))]
    Values,
    /// A table whose keys are free (parameter paths), checked elsewhere.
    // The study schema's (feature `tools`); unused in the FMU's library.
    #[cfg_attr(not(feature = "tools"), allow(dead_code))]
    AnyTable,
    /// A list of numbers, each within [-max, max] (its length is a condition between fields).
    Numbers {
        max: f64,
        unit: &'static str,
        words: &'static str,
        example: &'static str,
    },
    Table(&'static [Field]),
}

pub(crate) struct Field {
    pub key: &'static str,
    pub kind: Kind,
    pub required: bool,
}

pub(crate) const fn req(key: &'static str, kind: Kind) -> Field {
    Field {
        key,
        kind,
        required: true,
    }
}

pub(crate) const fn opt(key: &'static str, kind: Kind) -> Field {
    Field {
        key,
        kind,
        required: false,
    }
}

/// A number field within (lo, hi) bounds, with its unit, its words and an example.
pub(crate) const fn number_field(
    lo: Bound,
    hi: Bound,
    unit: &'static str,
    words: &'static str,
    example: &'static str,
) -> Kind {
    Kind::Number {
        lo,
        hi,
        unit,
        words,
        example,
    }
}

pub(crate) const fn closed(r: Range, words: &'static str, example: &'static str) -> Kind {
    Kind::Number {
        lo: Bound::Inclusive(r.min),
        hi: Bound::Inclusive(r.max),
        unit: r.unit,
        words,
        example,
    }
}

/// Longest design name: with the 27-character prefix of the FMU's model identifier, at most the
/// 64 characters `edgt package --model-identifier` accepts.
pub const MAX_NAME_LEN: usize = 37;
/// Longest free text (a title).
pub const MAX_TEXT_LEN: usize = 200;

/// Where each dotted path of a file is (its key's line), and which paths an override set.
#[derive(Debug, Default)]
pub struct Locator {
    lines: HashMap<String, usize>,
    overridden: HashSet<String>,
}

impl Locator {
    /// Indexes the key lines of a TOML text (empty when it does not parse: the syntax error
    /// is reported on its own).
    pub fn of_text(text: &str) -> Locator {
        let mut lines = HashMap::new();
        if let Ok(table) = toml::de::DeTable::parse(text) {
            let starts: Vec<usize> = std::iter::once(0)
                .chain(text.match_indices('\n').map(|(i, _)| i + 1))
                .collect();
            let line_of = |offset: usize| starts.partition_point(|&s| s <= offset);
            index(table.get_ref(), "", &line_of, &mut lines);
        }
        Locator {
            lines,
            overridden: HashSet::new(),
        }
    }

    pub fn mark_overridden(&mut self, path: &str) {
        self.overridden.insert(path.to_string());
    }

    /// The origin of a path: an override, its own line, or the line of its nearest table.
    pub fn origin(&self, path: &str) -> Origin {
        if self.overridden.contains(path) {
            return Origin::Override;
        }
        let mut p = path;
        loop {
            if let Some(&l) = self.lines.get(p) {
                return Origin::Line(l);
            }
            match p.rsplit_once('.') {
                Some((parent, _)) => p = parent,
                None => return Origin::Unknown,
            }
        }
    }

    pub fn problem(&self, path: &str, message: String) -> Problem {
        Problem {
            origin: self.origin(path),
            path: path.to_string(),
            message,
        }
    }
}

fn index(
    table: &toml::de::DeTable,
    prefix: &str,
    line_of: &dyn Fn(usize) -> usize,
    out: &mut HashMap<String, usize>,
) {
    for (key, value) in table.iter() {
        let path = join(prefix, key.get_ref());
        out.insert(path.clone(), line_of(key.span().start));
        if let toml::de::DeValue::Table(t) = value.get_ref() {
            index(t, &path, line_of, out);
        }
    }
}

fn join(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_string()
    } else {
        format!("{prefix}.{key}")
    }
}

pub use crate::numbers::number;

/// "lo <= value < hi unit", as the messages state a range.
pub(crate) fn range_text(lo: Bound, hi: Bound, unit: &str) -> String {
    let mut s = String::new();
    match lo {
        Bound::Inclusive(v) => s.push_str(&format!("{} <= ", number(v))),
        Bound::Exclusive(v) => s.push_str(&format!("{} < ", number(v))),
        Bound::Open => {}
    }
    s.push_str("value");
    match hi {
        Bound::Inclusive(v) => s.push_str(&format!(" <= {}", number(v))),
        Bound::Exclusive(v) => s.push_str(&format!(" < {}", number(v))),
        Bound::Open => {}
    }
    if matches!((lo, hi), (Bound::Open, Bound::Open)) {
        s = "a finite value".to_string();
    }
    if !unit.is_empty() {
        s.push(' ');
        s.push_str(unit);
    }
    s
}

fn within(v: f64, lo: Bound, hi: Bound) -> bool {
    let above = match lo {
        Bound::Inclusive(l) => v >= l,
        Bound::Exclusive(l) => v > l,
        Bound::Open => true,
    };
    let below = match hi {
        Bound::Inclusive(h) => v <= h,
        Bound::Exclusive(h) => v < h,
        Bound::Open => true,
    };
    v.is_finite() && above && below
}

/// A table's fields in the order they are checked, listed and suggested: its own values first,
/// then its nested tables, each in declared order (a declared struct may interleave them: its
/// field order is its serialized form, which the FMU's GUID hashes).
fn in_order(fields: &[Field]) -> impl Iterator<Item = &Field> {
    let nested = |f: &&Field| matches!(f.kind, Kind::Table(_));
    fields
        .iter()
        .filter(move |f| !nested(f))
        .chain(fields.iter().filter(nested))
}

/// Every problem of the fields of `tree` against `fields` (types, ranges, missing and unknown
/// keys), in schema order; the caller sorts them into file order.
pub(crate) fn check(
    tree: &toml::Value,
    fields: &[Field],
    prefix: &str,
    at: &Locator,
    out: &mut Vec<Problem>,
) {
    let Some(table) = tree.as_table() else {
        out.push(at.problem(
            prefix,
            format!("{prefix} must be a table of fields, e.g. [{prefix}]"),
        ));
        return;
    };
    for key in table.keys() {
        if !fields.iter().any(|f| f.key == key) {
            let path = join(prefix, key);
            let names: Vec<&str> = in_order(fields).map(|f| f.key).collect();
            let message = match nearest(key, &names) {
                Some(best) => format!("unknown field {path}: did you mean {}?", join(prefix, best)),
                None => format!(
                    "unknown field {path}: {} holds {}",
                    if prefix.is_empty() {
                        "the top level".to_string()
                    } else {
                        format!("[{prefix}]")
                    },
                    names.join(", ")
                ),
            };
            out.push(at.problem(&path, message));
        }
    }
    for field in in_order(fields) {
        let path = join(prefix, field.key);
        match table.get(field.key) {
            None if field.required => out.push(at.problem(
                &path,
                match &field.kind {
                    Kind::Table(_) => format!("[{path}] is missing"),
                    kind => format!("{path} is missing: {}", expectation(field.key, kind)),
                },
            )),
            None => {}
            Some(value) => check_value(value, field, &path, at, out),
        }
    }
}

/// The problems of one value of `field` at `path` (its type and range).
pub(crate) fn check_value(
    value: &toml::Value,
    field: &Field,
    path: &str,
    at: &Locator,
    out: &mut Vec<Problem>,
) {
    let shown = || shown_value(value);
    match &field.kind {
        Kind::Table(fields) => check(value, fields, path, at, out),
        Kind::Number { lo, hi, unit, .. } => {
            let v = match value {
                toml::Value::Float(f) => *f,
                toml::Value::Integer(i) => *i as f64,
                _ => {
                    out.push(at.problem(
                        path,
                        format!(
                            "{path} = {} is not a number: {} (units go in the comment, not the value)",
                            shown(),
                            expectation(field.key, &field.kind)
                        ),
                    ));
                    return;
                }
            };
            if !within(v, *lo, *hi) {
                out.push(at.problem(
                    path,
                    format!(
                        "{path} = {} is outside the allowed range {}",
                        number(v),
                        range_text(*lo, *hi, unit)
                    ),
                ));
            }
        }
        Kind::Whole { min, max, .. } => match value {
            toml::Value::Integer(i) if (*min..=*max).contains(i) => {}
            toml::Value::Integer(i) => out.push(at.problem(
                path,
                format!("{path} = {i} is outside the allowed range {min} to {max}"),
            )),
            // A whole number written as a float: say how to write it.
            toml::Value::Float(f) if f.fract() == 0.0 && f.is_finite() => out.push(at.problem(
                path,
                format!(
                    "{path} = {} is not a whole number: write it as an integer, {} = {}",
                    shown(),
                    field.key,
                    *f as i64
                ),
            )),
            _ => out.push(at.problem(
                path,
                format!(
                    "{path} = {} is not a whole number: {}",
                    shown(),
                    expectation(field.key, &field.kind)
                ),
            )),
        },
        Kind::Choice(options) => {
            if !value.as_str().is_some_and(|s| options.contains(&s)) {
                out.push(at.problem(
                    path,
                    format!(
                        "{path} = {} is not one of the allowed values {}",
                        shown(),
                        quoted(options)
                    ),
                ));
            }
        }
        Kind::Flag => {
            if !value.is_bool() {
                out.push(at.problem(path, format!("{path} = {} is not true or false", shown())));
            }
        }
        Kind::Numbers { max, unit, .. } => {
            let Some(items) = value.as_array() else {
                out.push(at.problem(
                    path,
                    format!(
                        "{path} = {} is not a list: {}",
                        shown(),
                        expectation(field.key, &field.kind)
                    ),
                ));
                return;
            };
            for (i, item) in items.iter().enumerate() {
                let v = item
                    .as_float()
                    .or_else(|| item.as_integer().map(|n| n as f64));
                match v {
                    Some(v) if v.is_finite() && v.abs() <= *max => {}
                    Some(v) => out.push(at.problem(
                        path,
                        format!(
                            "{path}[{}] = {} is outside the allowed range -{} <= value <= {} {unit}",
                            i + 1,
                            number(v),
                            number(*max),
                            number(*max)
                        ),
                    )),
                    None => out.push(at.problem(
                        path,
                        format!(
                            "{path}[{}] = {} is not a number: {}",
                            i + 1,
                            shown_value(item),
                            expectation(field.key, &field.kind)
                        ),
                    )),
                }
            }
        }
        Kind::Texts | Kind::Choices(_) | Kind::Values => {
            let Some(items) = value.as_array() else {
                out.push(at.problem(
                    path,
                    format!(
                        "{path} = {} is not a list: {}",
                        shown(),
                        expectation(field.key, &field.kind)
                    ),
                ));
                return;
            };
            for (i, item) in items.iter().enumerate() {
                let fits = match &field.kind {
                    Kind::Texts => item.is_str(),
                    Kind::Choices(options) => item.as_str().is_some_and(|s| options.contains(&s)),
                    _ => {
                        item.is_str()
                            || item.is_bool()
                            || item.is_integer()
                            || item.as_float().is_some_and(f64::is_finite)
                    }
                };
                if !fits {
                    let wanted = match &field.kind {
                        Kind::Texts => "a quoted text".to_string(),
                        Kind::Choices(options) => format!("one of {}", quoted(options)),
                        _ => "a finite number, a boolean or a quoted text".to_string(),
                    };
                    out.push(at.problem(
                        path,
                        format!("{path}[{}] = {} is not {wanted}", i + 1, shown_value(item)),
                    ));
                }
            }
        }
        Kind::AnyTable => {
            if !value.is_table() {
                out.push(at.problem(path, format!("{path} must be a table, e.g. [{path}]")));
            }
        }
        Kind::Text => {
            if value
                .as_str()
                .is_none_or(|t| t.chars().count() > MAX_TEXT_LEN)
            {
                out.push(at.problem(
                    path,
                    format!(
                        "{path} = {} is not a title: a quoted text of at most {MAX_TEXT_LEN} characters",
                        shown()
                    ),
                ));
            }
        }
        Kind::Name => {
            let ok = value.as_str().is_some_and(valid_name);
            if !ok {
                out.push(at.problem(
                    path,
                    format!(
                        "{path} = {} is not a design name: a quoted text of letters, digits, '-' and '_', \
                         starting with a letter, at most {MAX_NAME_LEN} characters, e.g. name = \"Marine2MW\"",
                        shown()
                    ),
                ));
            }
        }
    }
}

/// A design name usable in a C identifier once '-' becomes '_'.
pub fn valid_name(s: &str) -> bool {
    s.len() <= MAX_NAME_LEN
        && s.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
}

fn shown_value(v: &toml::Value) -> String {
    match v {
        // Debug keeps the decimal point of a whole float (5.0), which is the point of a message.
        toml::Value::Float(f) => format!("{f:?}"),
        toml::Value::Table(_) => "a table".to_string(),
        toml::Value::Array(_) => "a list".to_string(),
        other => other.to_string(),
    }
}

fn quoted(options: &[&str]) -> String {
    options
        .iter()
        .map(|o| format!("\"{o}\""))
        .collect::<Vec<_>>()
        .join(" or ")
}

/// What a field takes, in words, with an example line.
fn expectation(key: &str, kind: &Kind) -> String {
    match kind {
        Kind::Number { words, example, .. } | Kind::Whole { words, example, .. } => {
            format!("give {words}, e.g. {key} = {example}")
        }
        Kind::Choice(options) => format!("give one of {}", quoted(options)),
        Kind::Flag => format!("give true or false, e.g. {key} = false"),
        Kind::Name => format!("give a quoted design name, e.g. {key} = \"Marine2MW\""),
        Kind::Text => format!("give a quoted text, e.g. {key} = \"Pinion and wheel\""),
        Kind::Texts => format!("give a list of quoted texts, e.g. {key} = [\"a.b=1\"]"),
        Kind::Choices(options) => format!("give a list of {}", quoted(options)),
        Kind::Values => format!("give a list of values, e.g. {key} = [0.001, 0.002]"),
        Kind::AnyTable => format!("give a table [{key}]"),
        Kind::Numbers { words, example, .. } => format!("give {words}, e.g. {key} = {example}"),
        Kind::Table(_) => format!("give a table [{key}]"),
    }
}

/// The valid name closest to a misspelt key, if one is close enough to be meant.
fn nearest<'a>(key: &str, names: &[&'a str]) -> Option<&'a str> {
    names
        .iter()
        .map(|n| (strsim::damerau_levenshtein(key, n), *n))
        // Close enough to be a slip of the keyboard: a third of the name (one edit for short
        // ones), so that `vary` is not "name" and `colour` not "solver".
        .filter(|(d, n)| *d <= 1.max(n.len() / 3))
        .min_by_key(|(d, _)| *d)
        .map(|(_, n)| n)
}

/// The known field paths of a file with `fields` (tables excluded), for `--set` suggestions.
pub(crate) fn field_paths(fields: &[Field]) -> Vec<String> {
    fn walk(fields: &[Field], prefix: &str, out: &mut Vec<String>) {
        for f in in_order(fields) {
            let path = join(prefix, f.key);
            match &f.kind {
                Kind::Table(inner) => walk(inner, &path, out),
                _ => out.push(path),
            }
        }
    }
    let mut out = vec![];
    walk(fields, "", &mut out);
    out
}

/// The known path nearest to a misspelt one.
pub(crate) fn nearest_path(fields: &[Field], path: &str) -> Option<String> {
    let paths = field_paths(fields);
    let names: Vec<&str> = paths.iter().map(String::as_str).collect();
    nearest(path, &names).map(str::to_string)
}

/// The field at `keys` from the top level of a file with `fields`.
pub(crate) fn field_at<'a>(fields: &'a [Field], keys: &[&str]) -> Option<&'a Field> {
    let (last, tables) = keys.split_last()?;
    let mut fields = fields;
    for key in tables {
        match fields.iter().find(|f| f.key == *key).map(|f| &f.kind) {
            Some(Kind::Table(inner)) => fields = inner,
            _ => return None,
        }
    }
    fields.iter().find(|f| f.key == *last)
}
