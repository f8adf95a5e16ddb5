//! A small read-only XML tree on top of `quick-xml`, enough for SSD and SSV files.
//!
//! Elements are matched by their *local* name (the namespace prefix is dropped): SSP files in the
//! wild use `ssd:`/`ssc:`/`ssv:` prefixes, and FMPy's reader famously looked for
//! `ssd:LinearTransformation` where the SSP 1.0 schema says `ssc:`; matching
//! local names accepts both. Every element keeps its line number so that errors can say where.

use quick_xml::events::{BytesStart, Event};

use crate::error::{Error, Result};

/// One XML element: its qualified and local name, attributes, children and source line.
#[derive(Debug, Clone, PartialEq)]
pub struct Element {
    pub name: String,
    pub local: String,
    pub attrs: Vec<(String, String)>,
    pub children: Vec<Element>,
    /// 1-based line of the start tag.
    pub line: usize,
}

impl Element {
    /// Attribute by local name (`prefix:name` and `name` both match `name`).
    pub fn attr(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| local_name(k) == name)
            .map(|(_, v)| v.as_str())
    }

    /// A required attribute; the error names the file, the element and its line.
    pub fn req_attr(&self, name: &str, file: &str) -> Result<&str> {
        self.attr(name).ok_or_else(|| {
            Error::system(format!(
                "{file} line {}: <{}> has no attribute '{name}'",
                self.line, self.name
            ))
        })
    }

    /// A float attribute, if present; a value that is not a number is an error.
    pub fn f64_attr(&self, name: &str, file: &str) -> Result<Option<f64>> {
        match self.attr(name) {
            None => Ok(None),
            Some(s) => s.trim().parse::<f64>().map(Some).map_err(|_| {
                Error::system(format!(
                    "{file} line {}: <{}> attribute {name}=\"{s}\" is not a number",
                    self.line, self.name
                ))
            }),
        }
    }

    /// Children with the given local name.
    pub fn children_named<'a>(&'a self, local: &'a str) -> impl Iterator<Item = &'a Element> + 'a {
        self.children.iter().filter(move |c| c.local == local)
    }

    /// The first child with the given local name.
    pub fn child(&self, local: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.local == local)
    }
}

fn local_name(qname: &str) -> &str {
    qname.rsplit(':').next().unwrap_or(qname)
}

/// 1-based (line, column) of a byte offset.
fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = &text.as_bytes()[..offset];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let col = offset
        - before
            .iter()
            .rposition(|&b| b == b'\n')
            .map_or(0, |p| p + 1)
        + 1;
    (line, col)
}

/// Line numbers of increasing offsets in one pass: the elements' start lines cost O(n) per document,
/// not O(n) per element (`line_col` from the start of a 50 kB model description for each of its
/// ~1,000 elements made parsing a fifth of the master's start-up).
struct Lines<'a> {
    text: &'a [u8],
    offset: usize,
    line: usize,
}

impl<'a> Lines<'a> {
    fn new(text: &'a str) -> Self {
        Lines {
            text: text.as_bytes(),
            offset: 0,
            line: 1,
        }
    }

    /// The line of `offset`; offsets must not decrease (they are event positions), else this counts
    /// from the start again.
    fn line_at(&mut self, offset: usize) -> usize {
        let offset = offset.min(self.text.len());
        if offset < self.offset {
            (self.offset, self.line) = (0, 1);
        }
        self.line += self.text[self.offset..offset]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        self.offset = offset;
        self.line
    }
}

fn element_from(start: &BytesStart, line: usize, file: &str) -> Result<Element> {
    let name = String::from_utf8_lossy(start.name().as_ref()).into_owned();
    let local = local_name(&name).to_string();
    let mut attrs = Vec::new();
    for a in start.attributes() {
        let a = a.map_err(|e| {
            Error::syntax(format!(
                "{file} line {line}: malformed XML: bad attribute in <{name}>: {e}"
            ))
        })?;
        let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
        let value = a.unescape_value().map_err(|e| {
            Error::syntax(format!(
                "{file} line {line}: malformed XML: attribute {key} of <{name}>: {e}"
            ))
        })?;
        attrs.push((key, value.into_owned()));
    }
    Ok(Element {
        name,
        local,
        attrs,
        children: Vec::new(),
        line,
    })
}

/// Parse a whole document and return its root element. `file` names the document in errors.
pub fn parse(text: &str, file: &str) -> Result<Element> {
    let mut reader = quick_xml::Reader::from_str(text);
    reader.config_mut().trim_text(true);
    let mut stack: Vec<Element> = Vec::new();
    let mut root: Option<Element> = None;
    let mut lines = Lines::new(text);
    loop {
        let pos = reader.buffer_position() as usize;
        let ev = reader.read_event().map_err(|e| {
            let (l, c) = line_col(text, reader.error_position() as usize);
            Error::syntax(format!("{file} line {l} column {c}: malformed XML: {e}"))
        })?;
        // `pos` is where this event's markup started (after the previous event).
        let mut start_line = || {
            let skip = text[pos.min(text.len())..]
                .find('<')
                .map_or(pos, |i| pos + i);
            lines.line_at(skip)
        };
        match ev {
            Event::Start(s) => {
                let el = element_from(&s, start_line(), file)?;
                if root.is_some() && stack.is_empty() {
                    return Err(Error::syntax(format!(
                        "{file} line {}: malformed XML: a second root element <{}>",
                        el.line, el.name
                    )));
                }
                stack.push(el);
            }
            Event::Empty(s) => {
                let el = element_from(&s, start_line(), file)?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None if root.is_none() => root = Some(el),
                    None => {
                        return Err(Error::syntax(format!(
                            "{file} line {}: malformed XML: a second root element <{}>",
                            el.line, el.name
                        )));
                    }
                }
            }
            Event::End(_) => {
                // quick-xml checks that the end tag matches the open one.
                let el = stack.pop().ok_or_else(|| {
                    Error::syntax(format!("{file}: malformed XML: unexpected end tag"))
                })?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None => root = Some(el),
                }
            }
            Event::Text(t) if stack.is_empty() => {
                let s = String::from_utf8_lossy(t.as_ref()).trim().to_string();
                if !s.is_empty() {
                    let (l, c) = line_col(text, pos);
                    return Err(Error::syntax(format!(
                        "{file} line {l} column {c}: malformed XML: text outside the root element"
                    )));
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if let Some(open) = stack.last() {
        return Err(Error::syntax(format!(
            "{file}: malformed XML: unexpected end of file, <{}> opened at line {} is not closed",
            open.name, open.line
        )));
    }
    root.ok_or_else(|| Error::syntax(format!("{file}: malformed XML: no root element")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_tree_with_lines_and_local_names() {
        let doc = "<?xml version=\"1.0\"?>\n<a:Root x=\"1\">\n  <b:Child name=\"c&amp;d\"/>\n  <Other>\n    <Deep/>\n  </Other>\n</a:Root>\n";
        let root = parse(doc, "t.xml").unwrap();
        assert_eq!(root.local, "Root");
        assert_eq!(root.name, "a:Root");
        assert_eq!(root.line, 2);
        assert_eq!(root.attr("x"), Some("1"));
        assert_eq!(root.children.len(), 2);
        assert_eq!(root.children[0].local, "Child");
        assert_eq!(root.children[0].attr("name"), Some("c&d"));
        assert_eq!(root.children[0].line, 3);
        assert_eq!(root.child("Other").unwrap().children[0].line, 5);
    }

    #[test]
    fn mismatched_end_tag_names_file_and_line() {
        let doc = "<Root>\n  <A>\n  </B>\n</Root>\n";
        let e = parse(doc, "bad.ssd").unwrap_err();
        assert_eq!(e.kind, crate::ErrorKind::Syntax);
        assert!(e.message.starts_with("bad.ssd line 3"), "{}", e.message);
        assert!(e.message.contains("malformed XML"), "{}", e.message);
    }

    #[test]
    fn unclosed_element_is_reported() {
        let e = parse("<Root>\n  <A>\n", "x.ssd").unwrap_err();
        assert!(e.message.contains("<A> opened at line 2"), "{}", e.message);
    }

    #[test]
    fn empty_document_is_an_error() {
        let e = parse("   ", "x.ssd").unwrap_err();
        assert!(e.message.contains("no root element"), "{}", e.message);
    }

    #[test]
    fn line_col_counts_from_one() {
        assert_eq!(line_col("ab\ncd", 0), (1, 1));
        assert_eq!(line_col("ab\ncd", 4), (2, 2));
    }

    #[test]
    fn incremental_lines_agree_with_line_col() {
        let text = "a\nbb\n\nccc\nd";
        let mut lines = Lines::new(text);
        for offset in [0, 1, 2, 3, 5, 6, 7, 11, 12, 99] {
            assert_eq!(
                lines.line_at(offset),
                line_col(text, offset).0,
                "offset {offset}"
            );
        }
        assert_eq!(lines.line_at(2), 2, "a smaller offset counts again");
    }
}
