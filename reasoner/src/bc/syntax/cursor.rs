//! Where the parser stands: the rest of a file's text, with the file it is in, the
//! byte offset of that rest in the file, and how many parentheses, argument lists and
//! `~` the parser has opened around it.
//!
//! Every parser of the grammar takes and returns a [`Cursor`], so a node's span is the
//! difference of two cursors' offsets: nothing is kept aside on the thread, and two
//! files (or a file and a goal) can be read at once, one inside another.

use nom::error::{ErrorKind, ParseError};
use nom::{Compare, CompareResult, IResult, Input, Needed, Offset};
use std::ops::Deref;
use std::str::{CharIndices, Chars};

/// The rest of a text being parsed, and where it stands in its file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Cursor<'a> {
    rest: &'a str,
    offset: usize,
    file: u32,
    depth: usize,
}

impl<'a> Cursor<'a> {
    /// The start of `text`, the whole of file `file`.
    pub fn new(text: &'a str, file: u32) -> Cursor<'a> {
        Cursor {
            rest: text,
            offset: 0,
            file,
            depth: 0,
        }
    }

    /// The text from here to the end.
    pub fn as_str(&self) -> &'a str {
        self.rest
    }

    /// The byte offset of here in the file.
    pub fn offset(&self) -> usize {
        self.offset
    }

    /// The id of the file.
    pub fn file(&self) -> u32 {
        self.file
    }

    /// How many levels of nesting the parser has opened around here.
    pub fn depth(&self) -> usize {
        self.depth
    }

    /// The same place, `depth` levels deep.
    pub fn at_depth(self, depth: usize) -> Cursor<'a> {
        Cursor { depth, ..self }
    }

    /// `n` bytes further on (`n` on a character boundary, at most the rest's length).
    pub fn advance(self, n: usize) -> Cursor<'a> {
        Cursor {
            rest: &self.rest[n..],
            offset: self.offset + n,
            ..self
        }
    }

    /// Past `prefix` (a string or a character), if the rest starts with it.
    pub fn strip_prefix(self, prefix: impl Prefix) -> Option<Cursor<'a>> {
        prefix.length_at(self.rest).map(|n| self.advance(n))
    }

    /// Past leading whitespace.
    pub fn trim_start(self) -> Cursor<'a> {
        let trimmed = self.rest.trim_start();
        self.advance(self.rest.len() - trimmed.len())
    }

    /// The text from here up to `end` (a cursor further on in the same file).
    pub fn up_to(&self, end: Cursor<'a>) -> &'a str {
        let n = end.offset.saturating_sub(self.offset).min(self.rest.len());
        &self.rest[..n]
    }
}

/// What [`Cursor::strip_prefix`] takes, as [`str::strip_prefix`] takes it.
pub trait Prefix {
    /// The prefix's length in bytes, if `text` starts with it.
    fn length_at(&self, text: &str) -> Option<usize>;
}

impl Prefix for str {
    fn length_at(&self, text: &str) -> Option<usize> {
        text.starts_with(self).then_some(self.len())
    }
}

impl<P: Prefix + ?Sized> Prefix for &P {
    fn length_at(&self, text: &str) -> Option<usize> {
        (**self).length_at(text)
    }
}

impl Prefix for char {
    fn length_at(&self, text: &str) -> Option<usize> {
        text.starts_with(*self).then_some(self.len_utf8())
    }
}

impl Deref for Cursor<'_> {
    type Target = str;

    fn deref(&self) -> &str {
        self.rest
    }
}

impl<'a> Input for Cursor<'a> {
    type Item = char;
    type Iter = Chars<'a>;
    type IterIndices = CharIndices<'a>;

    fn input_len(&self) -> usize {
        self.rest.len()
    }

    fn take(&self, index: usize) -> Self {
        Cursor {
            rest: &self.rest[..index],
            ..*self
        }
    }

    fn take_from(&self, index: usize) -> Self {
        self.advance(index)
    }

    fn take_split(&self, index: usize) -> (Self, Self) {
        (self.take_from(index), self.take(index))
    }

    fn position<P>(&self, predicate: P) -> Option<usize>
    where
        P: Fn(Self::Item) -> bool,
    {
        self.rest.find(predicate)
    }

    fn iter_elements(&self) -> Self::Iter {
        self.rest.chars()
    }

    fn iter_indices(&self) -> Self::IterIndices {
        self.rest.char_indices()
    }

    fn slice_index(&self, count: usize) -> Result<usize, Needed> {
        self.rest.slice_index(count)
    }

    fn split_at_position<P, E: ParseError<Self>>(&self, predicate: P) -> IResult<Self, Self, E>
    where
        P: Fn(Self::Item) -> bool,
    {
        match self.rest.find(predicate) {
            Some(n) => Ok(self.take_split(n)),
            None => Err(nom::Err::Incomplete(Needed::new(1))),
        }
    }

    fn split_at_position1<P, E: ParseError<Self>>(
        &self,
        predicate: P,
        e: ErrorKind,
    ) -> IResult<Self, Self, E>
    where
        P: Fn(Self::Item) -> bool,
    {
        match self.rest.find(predicate) {
            Some(0) => Err(nom::Err::Error(E::from_error_kind(*self, e))),
            Some(n) => Ok(self.take_split(n)),
            None => Err(nom::Err::Incomplete(Needed::new(1))),
        }
    }
}

impl<'b> Compare<&'b str> for Cursor<'_> {
    fn compare(&self, t: &'b str) -> CompareResult {
        self.rest.compare(t)
    }

    fn compare_no_case(&self, t: &'b str) -> CompareResult {
        self.rest.compare_no_case(t)
    }
}

impl Offset for Cursor<'_> {
    fn offset(&self, second: &Self) -> usize {
        second.offset - self.offset
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cursor_counts_its_offset_as_it_goes() {
        let c = Cursor::new("  ab(c)", 3);
        let c = c.trim_start();
        assert_eq!((c.offset(), c.file(), c.as_str()), (2, 3, "ab(c)"));
        let d = c
            .strip_prefix("ab")
            .and_then(|d| d.strip_prefix('('))
            .unwrap();
        assert_eq!((d.offset(), d.as_str()), (5, "c)"));
        assert_eq!(c.up_to(d), "ab(");
        assert!(c.strip_prefix("x").is_none());
    }
}
