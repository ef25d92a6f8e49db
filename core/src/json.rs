//! Where a JSON error is, as people count: serde_json counts a column in bytes, and
//! reports a line break inside a string at column 0 of the next line; every reader of
//! steward counts columns in characters, and such an error is at the end of its line.

/// The line and column (both from 1, the column in characters) of `e` in `text`, and
/// serde's message without the position it appends (" at line 3 column 105").
pub fn position(text: &str, e: &serde_json::Error) -> (usize, usize, String) {
    let lines: Vec<&str> = text.split('\n').collect();
    let (line, column) = match (e.line(), e.column()) {
        // Just past a line break: the break at the end of the line before.
        (line, 0) if line > 1 => {
            let before = lines.get(line - 2).map_or(0, |l| l.chars().count());
            (line - 1, before + 1)
        }
        (line, bytes) => {
            let column = lines.get(line.saturating_sub(1)).map_or(bytes.max(1), |l| {
                // The column names the byte the error is at; count the characters
                // before the one it belongs to.
                let mut end = bytes.saturating_sub(1).min(l.len());
                while !l.is_char_boundary(end) {
                    end -= 1;
                }
                l[..end].chars().count() + 1
            });
            (line, column)
        }
    };
    let message = e.to_string();
    let message = match message.rfind(" at line ") {
        Some(i) => message[..i].to_string(),
        None => message,
    };
    (line, column, message)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(text: &str) -> (usize, usize) {
        let e = serde_json::from_str::<serde_json::Value>(text).unwrap_err();
        let (line, column, message) = position(text, &e);
        assert!(!message.contains(" at line "), "{message}");
        (line, column)
    }

    /// Guards the columns of JSON errors: serde_json counts bytes, so an error after
    /// an 'é' was shown a column too far, and a line break in a string on the next line.
    #[test]
    fn columns_count_characters_and_a_break_is_at_the_end_of_its_line() {
        assert_eq!(at("{\"a\": é}"), (1, 7));
        assert_eq!(at("{\"a\": \"éࠀ\u{1}\"}"), (1, 10));
        assert_eq!(at("{\n  \"a\": \"tablé\n\"}"), (2, 14));
        assert_eq!(at("{\"a\": 1,,}"), (1, 9));
    }
}
