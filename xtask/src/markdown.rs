//! Markdown to HTML for the FMU documentation pages (`docs/*.md` and the one-line notes of
//! `docs.rs`), by pulldown-cmark: CommonMark with GitHub's pipe tables, so images, nested
//! lists and `\|` inside a table cell render as a reader of the file on GitHub sees them.

use pulldown_cmark::{Event, HeadingLevel, Options, Parser, Tag, TagEnd};

/// Text as HTML text or attribute value (`&`, `<`, `>`, `"`).
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            _ => out.push(c),
        }
    }
    out
}

/// The Markdown extensions the pages use: pipe tables and ~~strikethrough~~.
fn options() -> Options {
    Options::ENABLE_TABLES | Options::ENABLE_STRIKETHROUGH
}

/// One line of inline markup (`code`, **bold**, *italic*, [links](…), images), without the
/// paragraph around it: for list items and table cells written by `docs.rs`.
pub fn inline(text: &str) -> String {
    let events = Parser::new_ext(text, options())
        .filter(|e| !matches!(e, Event::Start(Tag::Paragraph) | Event::End(TagEnd::Paragraph)));
    let mut out = String::new();
    pulldown_cmark::html::push_html(&mut out, events);
    out.trim_end_matches('\n').to_string()
}

/// `level` moved down by `offset` levels (at most `<h6>`), so that the document's `#`
/// sits below the page's own headings.
fn shifted(level: HeadingLevel, offset: usize) -> HeadingLevel {
    HeadingLevel::try_from((level as usize + offset).min(6)).unwrap_or(HeadingLevel::H6)
}

/// Convert a Markdown document; headings are shifted down by `heading_offset` levels.
pub fn to_html(markdown: &str, heading_offset: usize) -> String {
    let events = Parser::new_ext(markdown, options()).map(|event| match event {
        Event::Start(Tag::Heading { level, id, classes, attrs }) => {
            Event::Start(Tag::Heading { level: shifted(level, heading_offset), id, classes, attrs })
        }
        Event::End(TagEnd::Heading(level)) => Event::End(TagEnd::Heading(shifted(level, heading_offset))),
        other => other,
    });
    let mut out = String::new();
    pulldown_cmark::html::push_html(&mut out, events);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headings_paragraphs_lists() {
        let html = to_html("# Title\n\nSome *text* with `a<b`\nand more.\n\n- one\n- **two**\n\n1. first\n2. second\n", 1);
        assert!(html.contains("<h2>Title</h2>"), "{html}");
        assert!(html.contains("<p>Some <em>text</em> with <code>a&lt;b</code>\nand more.</p>"), "{html}");
        assert!(html.contains("<ul>\n<li>one</li>\n<li><strong>two</strong></li>\n</ul>"), "{html}");
        assert!(html.contains("<ol>\n<li>first</li>\n<li>second</li>\n</ol>"), "{html}");
    }

    #[test]
    fn tables_code_links() {
        let html = to_html("| a | b |\n|---|:--|\n| 1 | [x](http://e/) |\n\n```\nfn x() {}\n```\n", 0);
        assert!(html.contains("<th>a</th><th style=\"text-align: left\">b</th>"), "{html}");
        assert!(html.contains("<td>1</td><td style=\"text-align: left\"><a href=\"http://e/\">x</a></td>"), "{html}");
        assert!(html.contains("<pre><code>fn x() {}\n</code></pre>"), "{html}");
    }

    #[test]
    fn images_nested_lists_and_escaped_pipes() {
        let html = to_html("![the seat](seat.svg \"Seat\")\n\n- outer\n  - inner\n- next\n\n| a | b |\n|---|---|\n| x \\| y | 2 |\n", 0);
        assert!(html.contains("<img src=\"seat.svg\" alt=\"the seat\" title=\"Seat\" />"), "{html}");
        assert!(html.contains("<li>outer\n<ul>\n<li>inner</li>\n</ul>\n</li>\n<li>next</li>"), "{html}");
        assert!(html.contains("<td>x | y</td><td>2</td>"), "{html}");
    }

    #[test]
    fn identifiers_with_underscores_are_not_italic() {
        assert_eq!(inline("seat_Fz and L5S1_Fc"), "seat_Fz and L5S1_Fc");
        assert_eq!(inline("2 * 3 * 4"), "2 * 3 * 4");
        assert_eq!(inline("a *b* `c`"), "a <em>b</em> <code>c</code>");
    }
}
