//! Each table of a parameter file declared once: `declare_table!` takes a struct's fields, each
//! with its type, its rule (required, optional, ...) and its schema kind (type in words, unit,
//! range, example), and yields
//!
//! - the struct itself, with its serde derives and the field attributes given;
//! - its schema entry (`FIELDS`), the list the schema engine (`model::schema::check`) validates
//!   a parsed file against: every problem with its line, "did you mean" for a misspelt key;
//! - a typed path per field (a `…Paths` struct of `FieldPath`s, one level per table): the
//!   stage-generic paths of the two stages' identical tables are the same struct under a
//!   different prefix (`Gearbox::PATHS.differential.planet_bearing.eccentricity`);
//! - a `Table` view by key, through which `Gearbox::set` writes a value (`model::load`).
//!
//! The rules of a field: `required(KIND)`; `optional(KIND)` (an `Option`, absent: none);
//! `derived(KIND)` (absent: derived from the geometry before the file is read, `model::derive`);
//! `defaulted(KIND)` (absent: the serde default the field's attribute names); `table(Paths)` and
//! `optional_table(Type, Paths)` for a nested table.

use super::schema::Kind;

/// Deepest field of the gearbox file: stage, table, field.
const MAX_DEPTH: usize = 3;

/// A field of a parameter file by its keys from the top level. The declarations make them
/// (`Gearbox::PATHS`), so a path names a field that exists; a misspelt one does not compile.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct FieldPath {
    keys: [&'static str; MAX_DEPTH],
    depth: usize,
}

impl FieldPath {
    /// The top level of the file.
    pub(crate) const ROOT: FieldPath = FieldPath {
        keys: [""; MAX_DEPTH],
        depth: 0,
    };

    /// The field or table `key` of this table.
    pub(crate) const fn child(self, key: &'static str) -> FieldPath {
        let mut keys = self.keys;
        keys[self.depth] = key;
        FieldPath {
            keys,
            depth: self.depth + 1,
        }
    }

    /// The keys from the top level, e.g. ["differential", "planet_bearing", "eccentricity"].
    pub fn keys(&self) -> &[&'static str] {
        &self.keys[..self.depth]
    }

    /// The dotted path, as the file's messages name it.
    pub fn dotted(&self) -> String {
        self.keys().join(".")
    }
}

impl std::fmt::Display for FieldPath {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.dotted())
    }
}

/// A value for a field set by path (`Gearbox::set`).
#[derive(Debug, Clone, PartialEq)]
pub enum FieldValue {
    Real(f64),
    /// A whole list (one value per planet).
    Reals(Vec<f64>),
}

impl FieldValue {
    /// The value as the parsed file would hold it, for the schema's checks.
    pub(crate) fn to_toml(&self) -> toml::Value {
        match self {
            FieldValue::Real(v) => toml::Value::Float(*v),
            FieldValue::Reals(v) => {
                toml::Value::Array(v.iter().map(|&x| toml::Value::Float(x)).collect())
            }
        }
    }
}

/// One field of a declared table, to be written.
pub(crate) enum Slot<'a> {
    Table(&'a mut dyn Table),
    Real(&'a mut f64),
    OptionalReal(&'a mut Option<f64>),
    Reals(&'a mut Option<Vec<f64>>),
    /// A whole number, flag, choice or text: not set by a `FieldValue`.
    Other,
}

/// A declared table's fields by key.
pub(crate) trait Table {
    fn slot(&mut self, key: &str) -> Option<Slot<'_>>;
}

/// How a field's type is written through a `Slot`.
pub(crate) trait AsSlot {
    fn as_slot(&mut self) -> Slot<'_>;
}

impl AsSlot for f64 {
    fn as_slot(&mut self) -> Slot<'_> {
        Slot::Real(self)
    }
}

impl AsSlot for Option<f64> {
    fn as_slot(&mut self) -> Slot<'_> {
        Slot::OptionalReal(self)
    }
}

impl AsSlot for Option<Vec<f64>> {
    fn as_slot(&mut self) -> Slot<'_> {
        Slot::Reals(self)
    }
}

/// Types a `FieldValue` does not set (whole numbers, flags, choices, texts).
macro_rules! not_set_by_value {
    ($($t:ty),*) => {
        $(impl $crate::model::declare::AsSlot for $t {
            fn as_slot(&mut self) -> $crate::model::declare::Slot<'_> {
                $crate::model::declare::Slot::Other
            }
        })*
    };
}
pub(crate) use not_set_by_value;
not_set_by_value!(u32, usize, bool, Option<String>);

/// The schema kind of a nested table (a helper of `declare_table!`).
pub(crate) const fn table_kind(fields: &'static [super::schema::Field]) -> Kind {
    Kind::Table(fields)
}

/// Declares one table of a parameter file: the struct, its schema entry, its field paths and
/// its `Table` view (see the module's header for the rules).
macro_rules! declare_table {
    (
        $(#[$attr:meta])*
        pub struct $name:ident, paths $paths:ident {
            $(
                $(#[$fattr:meta])*
                $key:ident : $ty:ty => $rule:ident ( $($arg:tt)* )
            ),* $(,)?
        }
        $(
            not declared {
                $( $(#[$xattr:meta])* $xkey:ident : $xty:ty ),* $(,)?
            }
        )?
    ) => {
        $(#[$attr])*
        #[derive(serde::Serialize, serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct $name {
            $( $(#[$fattr])* pub $key: $ty, )*
            $($( $(#[$xattr])* pub $xkey: $xty, )*)?
        }

        impl $name {
            /// The table's schema: each field's type, unit, range and example.
            pub(crate) const FIELDS: &'static [$crate::model::schema::Field] = &[
                $( $crate::model::declare::declare_table!(@field $key, $ty, $rule ($($arg)*)) ),*
            ];
        }

        #[doc = concat!("The path of every field of a [`", stringify!($name), "`].")]
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub struct $paths {
            $( pub $key: $crate::model::declare::declare_table!(@path_type $rule ($($arg)*)), )*
        }

        impl $paths {
            /// The paths of the table at `at`.
            pub(crate) const fn at(at: $crate::model::declare::FieldPath) -> $paths {
                $paths {
                    $( $key: $crate::model::declare::declare_table!(@path at, $key, $rule ($($arg)*)), )*
                }
            }
        }

        impl $crate::model::declare::Table for $name {
            fn slot(&mut self, key: &str) -> Option<$crate::model::declare::Slot<'_>> {
                $(
                    if key == stringify!($key) {
                        return Some($crate::model::declare::declare_table!(@slot self, $key, $rule ($($arg)*)));
                    }
                )*
                None
            }
        }
    };

    // The schema entry of one field.
    (@field $key:ident, $ty:ty, required ($kind:expr)) => {
        $crate::model::schema::req(stringify!($key), $kind)
    };
    (@field $key:ident, $ty:ty, optional ($kind:expr)) => {
        $crate::model::schema::opt(stringify!($key), $kind)
    };
    (@field $key:ident, $ty:ty, derived ($kind:expr)) => {
        $crate::model::schema::opt(stringify!($key), $kind)
    };
    (@field $key:ident, $ty:ty, defaulted ($kind:expr)) => {
        $crate::model::schema::opt(stringify!($key), $kind)
    };
    (@field $key:ident, $ty:ty, table ($paths:ident)) => {
        $crate::model::schema::req(
            stringify!($key),
            $crate::model::declare::table_kind(<$ty>::FIELDS),
        )
    };
    (@field $key:ident, $ty:ty, optional_table ($inner:ty, $paths:ident)) => {
        $crate::model::schema::opt(
            stringify!($key),
            $crate::model::declare::table_kind(<$inner>::FIELDS),
        )
    };

    // The type of a field's path: a leaf's `FieldPath`, a table's paths.
    (@path_type table ($paths:ident)) => { $paths };
    (@path_type optional_table ($inner:ty, $paths:ident)) => { $paths };
    (@path_type $rule:ident ($kind:expr)) => { $crate::model::declare::FieldPath };

    (@path $at:ident, $key:ident, table ($paths:ident)) => {
        $paths::at($at.child(stringify!($key)))
    };
    (@path $at:ident, $key:ident, optional_table ($inner:ty, $paths:ident)) => {
        $paths::at($at.child(stringify!($key)))
    };
    (@path $at:ident, $key:ident, $rule:ident ($kind:expr)) => {
        $at.child(stringify!($key))
    };

    // The field as a `Slot`; an optional table is created with its defaults when set into.
    (@slot $self:ident, $key:ident, table ($paths:ident)) => {
        $crate::model::declare::Slot::Table(&mut $self.$key)
    };
    (@slot $self:ident, $key:ident, optional_table ($inner:ty, $paths:ident)) => {
        $crate::model::declare::Slot::Table($self.$key.get_or_insert_with(Default::default))
    };
    (@slot $self:ident, $key:ident, $rule:ident ($kind:expr)) => {
        $crate::model::declare::AsSlot::as_slot(&mut $self.$key)
    };
}

pub(crate) use declare_table;
