//! Text from outside (the wire, the keyboard, a file) made safe to keep and to print.
//!
//! Two dangers, two functions. A line of ten megabytes held whole costs memory all the
//! way to the terminal, so [`cut`] keeps its first [`MAX_TEXT`] bytes and says how much
//! it dropped; the bridge cuts heard speech and failure reasons on receipt. A control
//! character printed raw is obeyed by the terminal (an escape sequence retitles the
//! window or clears the screen), so [`shown`] writes every one as a visible escape
//! (`\x1b`, `\n`, `\u{202e}`), and every line steward prints of what came from outside
//! goes through it.

use std::borrow::Cow;

/// The most bytes of one text from outside that are kept: a sentence is far shorter,
/// and a line of a few kilobytes still reads on a terminal.
pub const MAX_TEXT: usize = 4096;

/// `text` cut to at most [`MAX_TEXT`] bytes (at a character boundary), with a note of
/// how many bytes were cut; unchanged when it is short enough.
pub fn cut(text: &str) -> Cow<'_, str> {
    cut_to(text, MAX_TEXT)
}

/// `text` cut to at most `max` bytes, with a note of how many were cut.
pub fn cut_to(text: &str, max: usize) -> Cow<'_, str> {
    if text.len() <= max {
        return Cow::Borrowed(text);
    }
    let mut end = max;
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    Cow::Owned(format!("{} {}", &text[..end], cut_note(text.len() - end)))
}

/// The note that ends a text cut short.
pub fn cut_note(bytes: usize) -> String {
    format!("[... {bytes} more bytes cut]")
}

/// `text` as it may be printed: control characters (C0, DEL, C1), and the characters
/// that reorder or hide text (bidirectional overrides, zero-width marks), written as
/// visible escapes, so that nothing in it is obeyed by a terminal; and cut as [`cut`]
/// cuts.
pub fn shown(text: &str) -> Cow<'_, str> {
    let text = cut(text);
    if !text.chars().any(hidden) {
        return text;
    }
    let mut out = String::with_capacity(text.len() + 16);
    for c in text.chars() {
        match c {
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if (c as u32) < 0x100 && hidden(c) => {
                out.push_str(&format!("\\x{:02x}", c as u32));
            }
            c if hidden(c) => out.push_str(&format!("\\u{{{:x}}}", c as u32)),
            c => out.push(c),
        }
    }
    Cow::Owned(out)
}

/// Whether a character would act on a terminal, or change how the text around it is
/// read, rather than show as itself.
fn hidden(c: char) -> bool {
    c.is_control()
        || matches!(c,
            '\u{200b}'..='\u{200f}'   // zero-width spaces and joiners, direction marks
            | '\u{202a}'..='\u{202e}' // bidirectional embeddings and overrides
            | '\u{2066}'..='\u{2069}' // bidirectional isolates
            | '\u{feff}'              // a byte-order mark
        )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escape_sequences_are_written_out() {
        assert_eq!(shown("\u{1b}]0;pwned\u{7}hi"), "\\x1b]0;pwned\\x07hi");
        assert_eq!(shown("a\u{1b}[2Jb\r\n"), "a\\x1b[2Jb\\r\\n");
        assert_eq!(shown("\u{9b}31m"), "\\x9b31m");
        assert_eq!(shown("abc\u{202e}fed"), "abc\\u{202e}fed");
        assert!(matches!(shown("plain words, é and ü"), Cow::Borrowed(_)));
    }

    #[test]
    fn a_long_text_is_cut_at_a_character_with_a_note() {
        let long = "é".repeat(MAX_TEXT);
        let c = cut(&long);
        assert!(c.len() < MAX_TEXT + 40, "{}", c.len());
        assert!(
            c.ends_with(&cut_note(long.len() - MAX_TEXT)),
            "{}",
            &c[c.len() - 40..]
        );
        assert_eq!(cut("short"), "short");
    }
}
