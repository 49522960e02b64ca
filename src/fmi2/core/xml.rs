//! A small typed XML writer over quick-xml for the files an FMU carries (modelDescription.xml,
//! the OSP interface description): elements with escaped attributes, two-space indentation, one
//! element per line, a final newline. Attribute order is the order they are added in, so the
//! same description always gives the same bytes.

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};

/// One element's start tag: its name and attributes.
pub struct Tag(BytesStart<'static>);

impl Tag {
    pub fn new(name: &str) -> Tag {
        Tag(BytesStart::new(name.to_string()))
    }

    /// An attribute; the value is escaped (`&`, `<`, `>`, `"`, `'`).
    pub fn attr(mut self, key: &str, value: &str) -> Tag {
        self.0.push_attribute((key, value));
        self
    }

    /// An attribute written only when there is a value.
    pub fn attr_if(self, key: &str, value: Option<&str>) -> Tag {
        match value {
            Some(v) => self.attr(key, v),
            None => self,
        }
    }
}

/// An XML document being written, from its declaration on.
pub struct Document {
    writer: Writer<Vec<u8>>,
    /// Names of the open elements, innermost last.
    open: Vec<String>,
}

impl Default for Document {
    fn default() -> Document {
        Document::new()
    }
}

impl Document {
    /// A document that starts with `<?xml version="1.0" encoding="UTF-8"?>`.
    pub fn new() -> Document {
        let mut d = Document {
            writer: Writer::new_with_indent(Vec::new(), b' ', 2),
            open: Vec::new(),
        };
        d.write(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));
        d
    }

    // Writing into a Vec<u8> cannot fail.
    fn write(&mut self, event: Event<'_>) {
        let _ = self.writer.write_event(event);
    }

    /// Opens an element; `close` ends it.
    pub fn open(&mut self, tag: Tag) {
        let name = tag.0.name().into_inner().to_string();
        self.write(Event::Start(tag.0));
        self.open.push(name);
    }

    /// Ends the innermost open element.
    pub fn close(&mut self) {
        if let Some(name) = self.open.pop() {
            self.write(Event::End(BytesEnd::new(name)));
        }
    }

    /// An element without content (`<name .../>`).
    pub fn empty(&mut self, tag: Tag) {
        self.write(Event::Empty(tag.0));
    }

    /// `<!--text-->`; the text must not contain `--`.
    pub fn comment(&mut self, text: &str) {
        self.write(Event::Comment(BytesText::from_escaped(text)));
    }

    /// The text, every element closed, with a final newline.
    pub fn finish(mut self) -> String {
        while !self.open.is_empty() {
            self.close();
        }
        let mut bytes = self.writer.into_inner();
        bytes.push(b'\n');
        // Only &str went in.
        String::from_utf8(bytes).unwrap_or_default()
    }
}

/// XML attribute/text escaping, for text written outside a `Document` (HTML pages).
pub fn escape(text: &str) -> String {
    quick_xml::escape::escape(text).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nested_elements_are_indented_and_attributes_escaped() {
        let mut d = Document::new();
        d.open(Tag::new("a").attr("x", "1 < 2 & \"q\" 'p'"));
        d.comment(" c ");
        d.empty(Tag::new("b").attr_if("y", None).attr_if("z", Some(">")));
        assert_eq!(
            d.finish(),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
             <a x=\"1 &lt; 2 &amp; &quot;q&quot; &apos;p&apos;\">\n  <!-- c -->\n  <b z=\"&gt;\"/>\n</a>\n"
        );
    }
}
