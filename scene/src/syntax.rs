//! Where a TOML syntax error is: `file:LINE:COLUMN: [section] key: message`,
//! the line and column (from 1, columns in characters) of the first byte the
//! parser could not take, the section of the last table header above it and
//! the key of its line when that line is a `key = value` pair; section and
//! key are left out where there is none (an error at the top level, in a
//! header, or on a line that continues an array).

/// The error `e` of parsing `text` (the file `file`; empty: the text
/// itself, `LINE:COLUMN: ...`), located.
pub fn located(file: &str, text: &str, e: &toml::de::Error) -> String {
    let message = e.message().trim_end().replace('\n', ", ");
    let file = match file {
        "" => String::new(),
        file => format!("{file}:"),
    };
    let Some(span) = e.span() else {
        return format!("{file} {message}").trim_start().to_owned();
    };
    let at = floor_char_boundary(text, span.start.min(text.len()));
    let line_start = text[..at].rfind('\n').map_or(0, |k| k + 1);
    let line_no = text[..line_start].matches('\n').count() + 1;
    let column = text[line_start..at].chars().count() + 1;
    let line = text[line_start..].lines().next().unwrap_or("");
    let above = &text[..line_start];
    let section = above.lines().rev().find_map(header);
    // a line that continues a value (an array over several lines, a
    // multi-line string) belongs to the key of the line that began it: the
    // text above it does not parse on its own then
    let key = match above.parse::<toml::Table>() {
        Ok(_) => key_of(line).or_else(|| line.split_whitespace().next().filter(|k| is_key(k))),
        Err(_) => above
            .lines()
            .rev()
            .take_while(|l| header(l).is_none())
            .find_map(key_of),
    };
    let place = match (section, key) {
        (Some(s), Some(k)) => format!(" [{s}] {k}:"),
        (None, Some(k)) => format!(" {k}:"),
        (Some(s), None) => format!(" [{s}]:"),
        (None, None) => String::new(),
    };
    format!("{file}{line_no}:{column}:{place} {message}")
}

/// The largest char boundary of `text` at or below `at`.
fn floor_char_boundary(text: &str, mut at: usize) -> usize {
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    at
}

/// The table name of a header line `[name]` or `[[name]]`.
fn header(line: &str) -> Option<&str> {
    let inner = line.trim().strip_prefix('[')?;
    let inner = inner.strip_prefix('[').unwrap_or(inner);
    let (name, _) = inner.split_once(']')?;
    let name = name.trim();
    is_key(name).then_some(name)
}

/// The key of a line `key = value` (bare or dotted keys, as written).
fn key_of(line: &str) -> Option<&str> {
    let (key, _) = line.split_once('=')?;
    let key = key.trim();
    is_key(key).then_some(key)
}

/// Whether `key` is a bare or dotted key.
fn is_key(key: &str) -> bool {
    let bare = |c: char| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.' | ' ');
    !key.is_empty() && key.chars().all(bare)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn error(text: &str) -> String {
        let e = text.parse::<toml::Table>().unwrap_err();
        located("scene.toml", text, &e)
    }

    #[test]
    fn header_and_key_lines() {
        assert_eq!(header("[run]"), Some("run"));
        assert_eq!(header(" [[a.b]] # c"), Some("a.b"));
        assert_eq!(header("[run"), None);
        assert_eq!(header("x = [1]"), None);
        assert_eq!(key_of("rate = 1e"), Some("rate"));
        assert_eq!(key_of("a.b = 1"), Some("a.b"));
        assert_eq!(key_of("  1.5, 2]"), None);
        assert_eq!(key_of("\"q\" = 1"), None);
    }

    #[test]
    fn a_column_counts_characters() {
        let e = error("name = \"Ünï\" x\n");
        assert!(e.starts_with("scene.toml:1:14: name: "), "{e}");
        let e = "[state]\nx = [1,\n".parse::<toml::Table>().unwrap_err();
        let e = located("", "[state]\nx = [1,\n", &e);
        assert_eq!(e, "3:1: [state] x: invalid array, expected `]`");
    }
}
