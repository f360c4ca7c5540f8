//! JSON indented to a depth and compact below it: a record's outline stays readable while its
//! long lists (a journal of 10⁵ commands) take one line per entry instead of ten.
//!
//! ```text
//! {
//!   "format": "tugsim-run-2",
//!   "journal": [
//!     {"step":0,"command":{"type":"set_rudder","vessel":"tanker","deg":2.0}},
//!     …
//!   ]
//! }
//! ```

use std::io;

use serde::Serialize;
use serde_json::ser::{CompactFormatter, Formatter, PrettyFormatter};

/// Indents containers opened at most `levels` deep (the outermost is level 1); deeper ones are
/// written compact.
struct OutlineFormatter {
    levels: usize,
    /// Containers open now.
    depth: usize,
    pretty: PrettyFormatter<'static>,
}

impl OutlineFormatter {
    /// True while the innermost open container is indented.
    fn indented(&self) -> bool {
        self.depth <= self.levels
    }
}

impl Formatter for OutlineFormatter {
    fn begin_array<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.depth += 1;
        if self.indented() { self.pretty.begin_array(w) } else { CompactFormatter.begin_array(w) }
    }

    fn end_array<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        let r = if self.indented() { self.pretty.end_array(w) } else { CompactFormatter.end_array(w) };
        self.depth -= 1;
        r
    }

    fn begin_array_value<W: ?Sized + io::Write>(&mut self, w: &mut W, first: bool) -> io::Result<()> {
        if self.indented() { self.pretty.begin_array_value(w, first) } else { CompactFormatter.begin_array_value(w, first) }
    }

    fn end_array_value<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        if self.indented() { self.pretty.end_array_value(w) } else { CompactFormatter.end_array_value(w) }
    }

    fn begin_object<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.depth += 1;
        if self.indented() { self.pretty.begin_object(w) } else { CompactFormatter.begin_object(w) }
    }

    fn end_object<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        let r = if self.indented() { self.pretty.end_object(w) } else { CompactFormatter.end_object(w) };
        self.depth -= 1;
        r
    }

    fn begin_object_key<W: ?Sized + io::Write>(&mut self, w: &mut W, first: bool) -> io::Result<()> {
        if self.indented() { self.pretty.begin_object_key(w, first) } else { CompactFormatter.begin_object_key(w, first) }
    }

    fn begin_object_value<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        if self.indented() { self.pretty.begin_object_value(w) } else { CompactFormatter.begin_object_value(w) }
    }

    fn end_object_value<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        if self.indented() { self.pretty.end_object_value(w) } else { CompactFormatter.end_object_value(w) }
    }
}

/// `value` as JSON indented two spaces a level for its outer `levels` levels, compact inside.
pub fn to_string_outline<T: Serialize + ?Sized>(value: &T, levels: usize) -> serde_json::Result<String> {
    let mut out = Vec::with_capacity(4096);
    let f = OutlineFormatter { levels, depth: 0, pretty: PrettyFormatter::new() };
    value.serialize(&mut serde_json::Serializer::with_formatter(&mut out, f))?;
    // The serializer writes only valid UTF-8 (its input strings are UTF-8, escapes are ASCII).
    String::from_utf8(out).map_err(|e| serde::ser::Error::custom(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn outer_levels_are_indented_inner_ones_compact() {
        let v = json!({"a": 1, "list": [{"x": [1, 2], "y": {"z": true}}, {"x": []}], "empty": {}});
        let text = to_string_outline(&v, 2).unwrap();
        let want = "{\n  \"a\": 1,\n  \"list\": [\n    {\"x\":[1,2],\"y\":{\"z\":true}},\n    {\"x\":[]}\n  ],\n  \"empty\": {}\n}";
        assert_eq!(text, want);
        // The same value back, and at enough levels the same text as fully pretty printing.
        assert_eq!(serde_json::from_str::<serde_json::Value>(&text).unwrap(), v);
        assert_eq!(to_string_outline(&v, 99).unwrap(), serde_json::to_string_pretty(&v).unwrap());
        assert_eq!(to_string_outline(&v, 0).unwrap(), serde_json::to_string(&v).unwrap());
    }
}
