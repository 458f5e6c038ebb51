//! Serde rows as CSV columns, so a report's CSV comes from the same row types as its JSON.
//!
//! The csv crate's own serde support writes a header only for a flat struct: it refuses maps
//! (and so `#[serde(flatten)]`), and a nested struct's fields get no header names. A report
//! row keys its GPU spans by name (data, not fields), so rows go through [`columns`] instead:
//! every scalar becomes a column named by its path of field names and map keys joined with
//! `.` (`gpu_ms.scene`), and the csv crate writes the records and does the quoting.
//!
//! Values are written as Rust prints them — numbers in the shortest form that reads back
//! exactly, enum variants by their serde name — and `None` as an empty field, never zero.

use std::fmt::Display;

use serde::Serialize;
use serde::ser::{self, Impossible, SerializeMap, SerializeStruct, Serializer};

use super::order::merge_in_order;

/// A row that would not make CSV columns (a list or a non-string key in it), or a failed write.
#[derive(Debug, thiserror::Error)]
pub enum CsvError {
    #[error("{0}")]
    Shape(String),
    #[error(transparent)]
    Write(#[from] ::csv::Error),
    #[error("the CSV is not UTF-8: {0}")]
    Utf8(#[from] std::string::FromUtf8Error),
}

impl ser::Error for CsvError {
    fn custom<T: Display>(msg: T) -> Self {
        CsvError::Shape(msg.to_string())
    }
}

/// `value`'s scalars as (column name, text), in serialisation order.
pub fn columns<T: Serialize + ?Sized>(value: &T) -> Result<Vec<(String, String)>, CsvError> {
    let mut out = Vec::new();
    value.serialize(Column {
        path: String::new(),
        out: &mut out,
    })?;
    Ok(out)
}

/// `rows` as CSV: a header of every row's columns (a column only some rows have keeps its
/// place after the columns before it), then a record per row, empty where a row lacks a
/// column. No rows: no text at all (there is nothing to name the columns by).
pub fn to_csv<T: Serialize>(rows: impl IntoIterator<Item = T>) -> Result<String, CsvError> {
    let rows: Vec<Vec<(String, String)>> = rows
        .into_iter()
        .map(|row| columns(&row))
        .collect::<Result<_, _>>()?;
    let mut header: Vec<&str> = Vec::new();
    for row in &rows {
        merge_in_order(&mut header, row.iter().map(|(name, _)| name.as_str()));
    }
    let mut writer = ::csv::Writer::from_writer(Vec::new());
    if !header.is_empty() {
        writer.write_record(&header)?;
    }
    for row in &rows {
        writer.write_record(header.iter().map(|column| {
            row.iter()
                .find(|(name, _)| name == column)
                .map_or("", |(_, value)| value.as_str())
        }))?;
    }
    let bytes = writer
        .into_inner()
        .map_err(|e| CsvError::Write(e.into_error().into()))?;
    Ok(String::from_utf8(bytes)?)
}

/// Serialises one value at `path` into `out`.
struct Column<'a> {
    path: String,
    out: &'a mut Vec<(String, String)>,
}

impl Column<'_> {
    fn push(self, text: impl Display) -> Result<(), CsvError> {
        self.out.push((self.path, text.to_string()));
        Ok(())
    }

    fn unsupported(&self, what: &str) -> CsvError {
        CsvError::Shape(format!("{what} at `{}` has no CSV column names", self.path))
    }
}

/// The entries of a struct or map at `path`.
struct Entries<'a> {
    path: String,
    out: &'a mut Vec<(String, String)>,
    key: Option<String>,
}

impl Entries<'_> {
    fn child(&mut self, key: &str) -> Column<'_> {
        let path = if self.path.is_empty() {
            key.to_owned()
        } else {
            format!("{}.{key}", self.path)
        };
        Column {
            path,
            out: self.out,
        }
    }
}

macro_rules! scalars {
    ($($method:ident: $ty:ty),*) => {
        $(fn $method(self, v: $ty) -> Result<(), CsvError> {
            self.push(v)
        })*
    };
}

impl<'a> Serializer for Column<'a> {
    type Ok = ();
    type Error = CsvError;
    type SerializeSeq = Impossible<(), CsvError>;
    type SerializeTuple = Impossible<(), CsvError>;
    type SerializeTupleStruct = Impossible<(), CsvError>;
    type SerializeTupleVariant = Impossible<(), CsvError>;
    type SerializeMap = Entries<'a>;
    type SerializeStruct = Entries<'a>;
    type SerializeStructVariant = Impossible<(), CsvError>;

    scalars!(
        serialize_bool: bool, serialize_i8: i8, serialize_i16: i16, serialize_i32: i32,
        serialize_i64: i64, serialize_i128: i128, serialize_u8: u8, serialize_u16: u16,
        serialize_u32: u32, serialize_u64: u64, serialize_u128: u128, serialize_f32: f32,
        serialize_f64: f64, serialize_char: char, serialize_str: &str
    );

    fn serialize_bytes(self, _: &[u8]) -> Result<(), CsvError> {
        Err(self.unsupported("bytes"))
    }

    fn serialize_none(self) -> Result<(), CsvError> {
        self.push("")
    }

    fn serialize_some<T: ?Sized + Serialize>(self, value: &T) -> Result<(), CsvError> {
        value.serialize(self)
    }

    fn serialize_unit(self) -> Result<(), CsvError> {
        self.push("")
    }

    fn serialize_unit_struct(self, _: &'static str) -> Result<(), CsvError> {
        self.push("")
    }

    fn serialize_unit_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
    ) -> Result<(), CsvError> {
        self.push(variant)
    }

    fn serialize_newtype_struct<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        value: &T,
    ) -> Result<(), CsvError> {
        value.serialize(self)
    }

    fn serialize_newtype_variant<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<(), CsvError> {
        Err(self.unsupported("an enum with data"))
    }

    fn serialize_seq(self, _: Option<usize>) -> Result<Self::SerializeSeq, CsvError> {
        Err(self.unsupported("a list"))
    }

    fn serialize_tuple(self, _: usize) -> Result<Self::SerializeTuple, CsvError> {
        Err(self.unsupported("a tuple"))
    }

    fn serialize_tuple_struct(
        self,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleStruct, CsvError> {
        Err(self.unsupported("a tuple struct"))
    }

    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleVariant, CsvError> {
        Err(self.unsupported("an enum with data"))
    }

    fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, CsvError> {
        Ok(Entries {
            path: self.path,
            out: self.out,
            key: None,
        })
    }

    fn serialize_struct(
        self,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStruct, CsvError> {
        self.serialize_map(None)
    }

    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStructVariant, CsvError> {
        Err(self.unsupported("an enum with data"))
    }
}

impl SerializeStruct for Entries<'_> {
    type Ok = ();
    type Error = CsvError;

    fn serialize_field<T: ?Sized + Serialize>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), CsvError> {
        value.serialize(self.child(key))
    }

    fn end(self) -> Result<(), CsvError> {
        Ok(())
    }
}

impl SerializeMap for Entries<'_> {
    type Ok = ();
    type Error = CsvError;

    fn serialize_key<T: ?Sized + Serialize>(&mut self, key: &T) -> Result<(), CsvError> {
        // A key names a column, so it must be text (a span's name).
        match serde_json::to_value(key) {
            Ok(serde_json::Value::String(key)) => {
                self.key = Some(key);
                Ok(())
            }
            _ => Err(CsvError::Shape(format!(
                "a key that is not text at `{}` names no CSV column",
                self.path
            ))),
        }
    }

    fn serialize_value<T: ?Sized + Serialize>(&mut self, value: &T) -> Result<(), CsvError> {
        let key = self.key.take().unwrap_or_default();
        value.serialize(self.child(&key))
    }

    fn end(self) -> Result<(), CsvError> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use super::*;

    #[derive(Serialize)]
    #[serde(rename_all = "kebab-case")]
    enum Kind {
        UnitVariant,
    }

    #[derive(Serialize)]
    struct Inner {
        median: Option<f64>,
        passes: u32,
    }

    #[derive(Serialize)]
    struct Row {
        name: &'static str,
        kind: Kind,
        inner: Inner,
        #[serde(flatten)]
        by_name: BTreeMap<&'static str, f32>,
        missing: Option<u8>,
    }

    fn row(name: &'static str, by_name: &[(&'static str, f32)]) -> Row {
        Row {
            name,
            kind: Kind::UnitVariant,
            inner: Inner {
                median: Some(0.25),
                passes: 6,
            },
            by_name: by_name.iter().copied().collect(),
            missing: None,
        }
    }

    #[test]
    fn nested_fields_and_map_keys_name_the_columns() {
        let got = columns(&row("a, \"b\"", &[("x", 1.5)])).expect("columns");
        let expected = [
            ("name", "a, \"b\""),
            ("kind", "unit-variant"),
            ("inner.median", "0.25"),
            ("inner.passes", "6"),
            ("x", "1.5"),
            ("missing", ""),
        ];
        let got: Vec<(&str, &str)> = got.iter().map(|(n, v)| (n.as_str(), v.as_str())).collect();
        assert_eq!(got, expected);
    }

    #[test]
    fn rows_share_one_header_and_a_column_some_lack_is_empty_in_them() {
        let text = to_csv([
            row("first", &[("b", 2.0)]),
            row("second", &[("a", 1.0), ("b", 3.0)]),
        ])
        .expect("CSV");
        assert_eq!(
            text,
            "name,kind,inner.median,inner.passes,a,b,missing\n\
             first,unit-variant,0.25,6,,2,\n\
             second,unit-variant,0.25,6,1,3,\n"
        );
        let quoted = to_csv([row("a, \"b\"", &[])]).expect("CSV");
        assert_eq!(
            quoted.lines().nth(1),
            Some("\"a, \"\"b\"\"\",unit-variant,0.25,6,")
        );
        assert_eq!(to_csv(Vec::<Row>::new()).expect("CSV"), "");
    }

    #[test]
    fn a_list_in_a_row_is_an_error_not_a_wrong_column() {
        #[derive(Serialize)]
        struct Listed {
            values: Vec<u32>,
        }
        let err = columns(&Listed { values: vec![1] }).expect_err("a list has no names");
        assert!(err.to_string().contains("`values`"), "{err}");
    }
}
