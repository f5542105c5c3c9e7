//! TOML errors as one line: where (line, column, table), which key, and what.

/// Turns a TOML error into one line: where (line, column and the enclosing
/// table), the dotted key when the error is about a value, and what (the
/// parser's message, which names an unknown or missing key and lists the
/// expected ones).
///
/// The table is the last `[header]` at or before the error's line, so a
/// missing key, which the parser reports at the start of its table, is
/// blamed on that table and not on the one before it.
pub fn describe(text: &str, e: &toml::de::Error) -> String {
    let message = plain(e.message());
    let Some(span) = e.span() else {
        return message;
    };
    let start = floor_char_boundary(text, span.start);
    let before = &text[..start];
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
    let line = before.matches('\n').count() + 1;
    let column = before[line_start..].chars().count() + 1;
    let table = text[..line_end]
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('['))
        .and_then(|l| l.split(']').next())
        .map(|l| l.trim_start_matches('[').trim().to_owned());
    // A value error: the span lies after `key =` on its line.
    let this_line = &text[line_start..line_end];
    let key = this_line
        .split_once('=')
        .filter(|(k, _)| line_start + k.len() < start && !k.trim_start().starts_with('['))
        .map(|(k, _)| k.trim().trim_matches('"').to_owned())
        .filter(|k| !k.is_empty() && !k.contains(char::is_whitespace));
    // A key given twice: the parser names neither it nor the first place.
    let key = key.or_else(|| {
        message
            .starts_with("duplicate key")
            .then(|| {
                this_line
                    .split('=')
                    .next()
                    .unwrap_or("")
                    .trim()
                    .trim_matches('"')
            })
            .filter(|k| !k.is_empty() && !k.starts_with('[') && !k.contains(char::is_whitespace))
            .map(|k| k.to_owned())
    });
    let message = if message.starts_with("duplicate key") {
        format!("{message}: given twice")
    } else {
        message
    };
    let about_key = message.starts_with("missing field") || message.starts_with("unknown field");
    let what = match (&key, &table, about_key) {
        (Some(k), Some(t), false) => format!("{t}.{k}: {message}"),
        (Some(k), None, false) => format!("{k}: {message}"),
        _ => message,
    };
    // A message that names its own field (a table read by hand, whose
    // span is the whole table's: `aero.deck.cm[1][2]: ...`) is blamed on
    // the line that gives that field.
    if key.is_none()
        && let Some(t) = &table
        && let Some((field, _)) = what.split_once(": ")
        && field.starts_with(&format!("{t}."))
        && !field.contains(char::is_whitespace)
        && let Some(l) = line_of(text, field)
    {
        return format!("line {}, in [{t}]: {what}", row_line(text, field, l));
    }
    match table {
        Some(t) => format!("line {line}, column {column}, in [{t}]: {what}"),
        None => format!("line {line}, column {column}: {what}"),
    }
}

/// A parser's message in the file's terms: on one line, extreme numbers
/// short, and no Rust type names (`expected struct InitialSection` is
/// `expected a table`, `expected enum Method` is `expected a string`).
pub fn plain(message: &str) -> String {
    let mut text = shorten_numbers(&message.trim().replace('\n', " "));
    for (word, instead) in [
        ("expected struct ", "expected a table"),
        ("expected enum ", "expected a string"),
    ] {
        while let Some(i) = text.find(word) {
            let name_start = i + word.len();
            let name_end = text[name_start..]
                .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                .map_or(text.len(), |j| name_start + j);
            text.replace_range(i..name_end, instead);
        }
    }
    text
}

/// The line (from 1) where `text` gives the dotted `field`
/// (`vehicle.ix`; an element `aero.alpha_table.cm[3]` is on its array's
/// line), under its `[table]` header, or as `table.key =` or `key = { ...
/// }` above it; `None` where the file does not give it (a missing field, a
/// quantity derived from several).
pub(crate) fn line_of(text: &str, field: &str) -> Option<usize> {
    let field = field.split('[').next()?;
    let table = field.rsplit_once('.').map_or("", |(t, _)| t);
    let mut current = String::new();
    for (i, line) in text.lines().enumerate() {
        let t = line.split('#').next().unwrap_or("").trim();
        if let Some(h) = t.strip_prefix('[') {
            let name = h.trim_matches(|c| c == '[' || c == ']').trim();
            // A header names a table; a row of a multi-line array (`[0.0,
            // 1.5],`) starts with `[` too.
            if t.ends_with(']')
                && !name.is_empty()
                && name
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || "_-.\" ".contains(c))
            {
                current = name.to_owned();
                continue;
            }
        }
        let Some((k, _)) = t.split_once('=') else {
            continue;
        };
        let k: String = k
            .split('.')
            .map(|p| p.trim().trim_matches('"'))
            .collect::<Vec<_>>()
            .join(".");
        let full = if current.is_empty() {
            k
        } else {
            format!("{current}.{k}")
        };
        if full == field || (full == table && !table.is_empty()) {
            return Some(i + 1);
        }
    }
    None
}

/// The line of row `r` of the field `name[r]...` given at line `at` as an
/// array of arrays written one row a line (`cm = [` then `[...],` lines),
/// else `at`.
fn row_line(text: &str, field: &str, at: usize) -> usize {
    let Some(r) = field
        .split_once('[')
        .and_then(|(_, rest)| rest.split(']').next())
        .and_then(|r| r.parse::<usize>().ok())
    else {
        return at;
    };
    let mut lines = text.lines().enumerate().skip(at);
    let mut row = 0;
    for (i, line) in lines.by_ref() {
        let t = line.split('#').next().unwrap_or("").trim();
        if t.starts_with('[') {
            if row == r {
                return i + 1;
            }
            row += 1;
        } else if !t.is_empty() {
            // The array ended (`]`) or was written on one line.
            break;
        }
    }
    at
}

/// The largest index <= `i` that is a char boundary of `s`.
fn floor_char_boundary(s: &str, i: usize) -> usize {
    let mut i = i.min(s.len());
    while !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// `text` with every number written in more than 20 digits (as serde and
/// toml print an extreme float, 1e300 as 301 digits) in its short form
/// instead ([`flight::Num`]: exponent form far from 1).
pub fn shorten_numbers(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < bytes.len() {
        if !bytes[i].is_ascii_digit() {
            // Copy one whole character.
            let ch = text[i..].chars().next().unwrap_or(' ');
            out.push(ch);
            i += ch.len_utf8();
            continue;
        }
        let start = i;
        while i < bytes.len() && (bytes[i].is_ascii_digit() || bytes[i] == b'.') {
            i += 1;
        }
        let number = &text[start..i];
        let digits = number.bytes().filter(u8::is_ascii_digit).count();
        match number.parse::<f64>() {
            Ok(x) if digits > 20 => out.push_str(&flight::Num(x).to_string()),
            _ => out.push_str(number),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extreme_numbers_in_messages_are_shortened() {
        let long = format!(
            "invalid type: floating point `1{}`, expected u32",
            "0".repeat(300)
        );
        assert_eq!(
            shorten_numbers(&long),
            "invalid type: floating point `1e300`, expected u32"
        );
        let small = format!("got 0.{}5 here", "0".repeat(323));
        assert_eq!(shorten_numbers(&small), "got 5e-324 here");
        // Ordinary numbers, and text around them, are left as they are.
        let plain = "line 42, column 13: got 1.5 and 12345678901234567890 (ünïcode)";
        assert_eq!(shorten_numbers(plain), plain);
    }

    #[test]
    fn the_line_of_a_field() {
        let text = "name = \"x\"\n[vehicle]\nix = 3.0 # slug ft^2\n\n[aero.alpha_table]\n\
                    alpha_deg = [0.0, 1.0]\ncm = [0.0, -1.0]\n[flight]\ngravity = true\n";
        assert_eq!(super::line_of(text, "name"), Some(1));
        assert_eq!(super::line_of(text, "vehicle.ix"), Some(3));
        assert_eq!(super::line_of(text, "aero.alpha_table.cm[1]"), Some(7));
        assert_eq!(super::line_of(text, "flight.gravity"), Some(9));
        assert_eq!(super::line_of(text, "vehicle.i"), None);
        assert_eq!(super::line_of(text, "flight.speed"), None);
    }

    #[test]
    fn rust_type_names_are_not_in_messages() {
        assert_eq!(
            super::plain("invalid type: integer `5`, expected struct InitialSection"),
            "invalid type: integer `5`, expected a table"
        );
        assert_eq!(
            super::plain("invalid type: map, expected enum Method\n"),
            "invalid type: map, expected a string"
        );
    }
}
