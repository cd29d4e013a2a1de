//! A small Markdown-subset to HTML converter for `docs/model.md` in the FMU documentation:
//! ATX headings, paragraphs, bullet and numbered lists, pipe tables, fenced code blocks,
//! and inline code, bold, italic and links. Anything else passes through as escaped text.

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

/// Inline markup: `code`, **bold**, *italic* / _italic_, [text](url).
pub fn inline(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::new();
    let mut i = 0;
    let find = |from: usize, pat: &[char]| -> Option<usize> {
        (from..chars.len().saturating_sub(pat.len() - 1)).find(|&j| chars[j..j + pat.len()] == *pat)
    };
    let s = |a: usize, b: usize| chars[a..b].iter().collect::<String>();
    while i < chars.len() {
        let c = chars[i];
        if c == '`' {
            if let Some(end) = find(i + 1, &['`']) {
                out.push_str(&format!("<code>{}</code>", escape(&s(i + 1, end))));
                i = end + 1;
                continue;
            }
        } else if c == '*' && chars.get(i + 1) == Some(&'*') {
            if let Some(end) = find(i + 2, &['*', '*']) {
                out.push_str(&format!("<strong>{}</strong>", inline(&s(i + 2, end))));
                i = end + 2;
                continue;
            }
        } else if (c == '*' || c == '_')
            && chars.get(i + 1).is_some_and(|n| !n.is_whitespace())
            && (i == 0 || !chars[i - 1].is_alphanumeric())
        {
            if let Some(end) = find(i + 1, &[c]) {
                let after_ok = chars.get(end + 1).is_none_or(|n| !n.is_alphanumeric());
                if end > i + 1 && after_ok {
                    out.push_str(&format!("<em>{}</em>", inline(&s(i + 1, end))));
                    i = end + 1;
                    continue;
                }
            }
        } else if c == '[' {
            if let Some(close) = find(i + 1, &[']']) {
                if chars.get(close + 1) == Some(&'(') {
                    if let Some(paren) = find(close + 2, &[')']) {
                        out.push_str(&format!(
                            "<a href=\"{}\">{}</a>",
                            escape(&s(close + 2, paren)),
                            inline(&s(i + 1, close))
                        ));
                        i = paren + 1;
                        continue;
                    }
                }
            }
        }
        out.push_str(&escape(&c.to_string()));
        i += 1;
    }
    out
}

fn table_cells(line: &str) -> Vec<String> {
    let t = line.trim();
    let t = t.strip_prefix('|').unwrap_or(t);
    let t = t.strip_suffix('|').unwrap_or(t);
    t.split('|').map(|c| c.trim().to_string()).collect()
}

fn is_table_separator(line: &str) -> bool {
    let t = line.trim();
    t.starts_with('|') && t.contains('-') && t.chars().all(|c| matches!(c, '|' | '-' | ':' | ' '))
}

fn list_item(line: &str) -> Option<(bool, &str)> {
    let t = line.trim_start();
    for bullet in ["- ", "* ", "+ "] {
        if let Some(rest) = t.strip_prefix(bullet) {
            return Some((false, rest));
        }
    }
    let digits = t.chars().take_while(|c| c.is_ascii_digit()).count();
    if digits > 0 {
        if let Some(rest) = t[digits..].strip_prefix(". ") {
            return Some((true, rest));
        }
    }
    None
}

/// Convert a Markdown document; headings are shifted down by `heading_offset` levels.
pub fn to_html(markdown: &str, heading_offset: usize) -> String {
    let lines: Vec<&str> = markdown.lines().collect();
    let mut out = String::new();
    let mut i = 0;
    while i < lines.len() {
        let line = lines[i];
        let t = line.trim();
        if t.is_empty() {
            i += 1;
        } else if t.starts_with("```") {
            let mut code = Vec::new();
            i += 1;
            while i < lines.len() && !lines[i].trim().starts_with("```") {
                code.push(lines[i]);
                i += 1;
            }
            i += 1;
            out.push_str(&format!("<pre><code>{}</code></pre>\n", escape(&code.join("\n"))));
        } else if t.starts_with('#') {
            let level = t.chars().take_while(|&c| c == '#').count();
            let text = t[level..].trim().trim_end_matches('#').trim();
            let h = (level + heading_offset).min(6);
            out.push_str(&format!("<h{h}>{}</h{h}>\n", inline(text)));
            i += 1;
        } else if t.starts_with('|') && i + 1 < lines.len() && is_table_separator(lines[i + 1]) {
            out.push_str("<table>\n<thead><tr>");
            for cell in table_cells(t) {
                out.push_str(&format!("<th>{}</th>", inline(&cell)));
            }
            out.push_str("</tr></thead>\n<tbody>\n");
            i += 2;
            while i < lines.len() && lines[i].trim().starts_with('|') {
                out.push_str("<tr>");
                for cell in table_cells(lines[i]) {
                    out.push_str(&format!("<td>{}</td>", inline(&cell)));
                }
                out.push_str("</tr>\n");
                i += 1;
            }
            out.push_str("</tbody>\n</table>\n");
        } else if let Some((ordered, _)) = list_item(line) {
            let tag = if ordered { "ol" } else { "ul" };
            out.push_str(&format!("<{tag}>\n"));
            let mut items: Vec<String> = Vec::new();
            while i < lines.len() {
                let l = lines[i];
                if l.trim().is_empty() {
                    break;
                }
                if let Some((o, text)) = list_item(l) {
                    if o != ordered {
                        break;
                    }
                    items.push(text.trim().to_string());
                } else if let Some(last) = items.last_mut() {
                    // continuation line of the previous item
                    last.push(' ');
                    last.push_str(l.trim());
                } else {
                    break;
                }
                i += 1;
            }
            for item in items {
                out.push_str(&format!("<li>{}</li>\n", inline(&item)));
            }
            out.push_str(&format!("</{tag}>\n"));
        } else {
            let mut para = Vec::new();
            while i < lines.len() {
                let l = lines[i].trim();
                if l.is_empty() || l.starts_with('#') || l.starts_with("```") || list_item(lines[i]).is_some()
                    || (l.starts_with('|') && i + 1 < lines.len() && is_table_separator(lines[i + 1]))
                {
                    break;
                }
                para.push(l);
                i += 1;
            }
            out.push_str(&format!("<p>{}</p>\n", inline(&para.join(" "))));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headings_paragraphs_lists() {
        let html = to_html("# Title\n\nSome *text* with `a<b`\nand more.\n\n- one\n- **two**\n\n1. first\n2. second\n", 1);
        assert!(html.contains("<h2>Title</h2>"));
        assert!(html.contains("<p>Some <em>text</em> with <code>a&lt;b</code> and more.</p>"));
        assert!(html.contains("<ul>\n<li>one</li>\n<li><strong>two</strong></li>\n</ul>"));
        assert!(html.contains("<ol>\n<li>first</li>\n<li>second</li>\n</ol>"));
    }

    #[test]
    fn tables_code_links() {
        let html = to_html("| a | b |\n|---|:--|\n| 1 | [x](http://e/) |\n\n```\nfn x() {}\n```\n", 0);
        assert!(html.contains("<th>a</th><th>b</th>"));
        assert!(html.contains("<td>1</td><td><a href=\"http://e/\">x</a></td>"));
        assert!(html.contains("<pre><code>fn x() {}</code></pre>"));
    }

    #[test]
    fn identifiers_with_underscores_are_not_italic() {
        assert_eq!(inline("seat_Fz and L5S1_Fc"), "seat_Fz and L5S1_Fc");
        assert_eq!(inline("2 * 3 * 4"), "2 * 3 * 4");
    }
}
