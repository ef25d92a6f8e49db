//! Mutations of real inputs: a seed with a few edits (a span deleted, duplicated or
//! swapped with a line, a token of the format inserted once or many times over, a
//! character replaced, the text cut short, a piece of another seed spliced in). Most of
//! the seed survives, so a case gets past the first byte and deep into its parser; the
//! repeated tokens make the nestings and the long runs that threaten a recursive parser.

use proptest::prelude::*;
use proptest::sample::Index;
use std::sync::Arc;

/// One edit; positions are drawn as [`Index`]es and scaled to the text at hand.
#[derive(Debug, Clone)]
enum Edit {
    Delete(Index, u8),
    Duplicate(Index, u8),
    Insert(Index, Index),
    /// A token many times over, as `((((` or `~~~~`.
    Repeat(Index, Index, u16),
    Replace(Index, char),
    Truncate(Index),
    SwapLines(Index, Index),
    Splice(Index, Index, Index, u8),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        3 => (any::<Index>(), 1..32u8).prop_map(|(a, n)| Edit::Delete(a, n)),
        2 => (any::<Index>(), 1..32u8).prop_map(|(a, n)| Edit::Duplicate(a, n)),
        4 => (any::<Index>(), any::<Index>()).prop_map(|(a, t)| Edit::Insert(a, t)),
        1 => (any::<Index>(), any::<Index>(), 2..3000u16).prop_map(|(a, t, n)| Edit::Repeat(a, t, n)),
        2 => (any::<Index>(), any::<char>()).prop_map(|(a, c)| Edit::Replace(a, c)),
        1 => any::<Index>().prop_map(Edit::Truncate),
        1 => (any::<Index>(), any::<Index>()).prop_map(|(a, b)| Edit::SwapLines(a, b)),
        1 => (any::<Index>(), any::<Index>(), any::<Index>(), 1..64u8)
            .prop_map(|(a, s, f, n)| Edit::Splice(a, s, f, n)),
    ]
}

/// A position in `0..=len`.
fn at(i: &Index, len: usize) -> usize {
    i.index(len + 1)
}

fn apply(seed: &str, edits: &[Edit], tokens: &[&str], seeds: &[String]) -> String {
    let mut text: Vec<char> = seed.chars().collect();
    for e in edits {
        let len = text.len();
        match e {
            Edit::Delete(a, n) => {
                let start = at(a, len);
                let end = (start + usize::from(*n)).min(len);
                text.drain(start..end);
            }
            Edit::Duplicate(a, n) => {
                let start = at(a, len);
                let end = (start + usize::from(*n)).min(len);
                let piece: Vec<char> = text[start..end].to_vec();
                text.splice(end..end, piece);
            }
            Edit::Insert(a, t) if !tokens.is_empty() => {
                let pos = at(a, len);
                text.splice(pos..pos, tokens[t.index(tokens.len())].chars());
            }
            Edit::Repeat(a, t, n) if !tokens.is_empty() => {
                let pos = at(a, len);
                let piece = tokens[t.index(tokens.len())].repeat(usize::from(*n));
                text.splice(pos..pos, piece.chars());
            }
            Edit::Insert(..) | Edit::Repeat(..) => {}
            Edit::Replace(a, c) => {
                if len > 0 {
                    let pos = a.index(len);
                    text[pos] = *c;
                }
            }
            Edit::Truncate(a) => text.truncate(at(a, len)),
            Edit::SwapLines(a, b) => {
                let s: String = text.iter().collect();
                let mut lines: Vec<&str> = s.split('\n').collect();
                let (i, j) = (a.index(lines.len()), b.index(lines.len()));
                lines.swap(i, j);
                text = lines.join("\n").chars().collect();
            }
            Edit::Splice(a, s, f, n) => {
                let other: Vec<char> = seeds[s.index(seeds.len())].chars().collect();
                let from = at(f, other.len());
                let to = (from + usize::from(*n)).min(other.len());
                let pos = at(a, len);
                text.splice(pos..pos, other[from..to].iter().copied());
            }
        }
    }
    text.into_iter().collect()
}

/// A seed with one to four edits. `tokens` are pieces of the format (`(`, `:-`, `"v"`)
/// to insert; the seeds are also spliced into each other.
pub fn mutated(
    seeds: Vec<String>,
    tokens: &'static [&'static str],
) -> impl Strategy<Value = String> {
    assert!(!seeds.is_empty(), "mutations need a seed");
    let seeds = Arc::new(seeds);
    (any::<Index>(), prop::collection::vec(edit(), 1..=4)).prop_map(move |(s, edits)| {
        let seed = &seeds[s.index(seeds.len())];
        apply(seed, &edits, tokens, &seeds)
    })
}

/// Tokens of a format in any order, joined by blanks: up to `max` of them.
pub fn token_soup(tokens: &'static [&'static str], max: usize) -> impl Strategy<Value = String> {
    prop::collection::vec(prop::sample::select(tokens), 0..max).prop_map(|t| t.join(" "))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::strategy::ValueTree;

    #[test]
    fn edits_keep_to_char_boundaries() {
        let seeds = vec!["héllo wörld\nsecond line".to_string(), "ü".to_string()];
        let mut runner = proptest::test_runner::TestRunner::deterministic();
        for _ in 0..500 {
            let s = mutated(seeds.clone(), &["(", "ß"])
                .new_tree(&mut runner)
                .expect("a value")
                .current();
            // Valid UTF-8 by construction; the point is that no edit panicked.
            assert!(s.len() < 10_000);
        }
    }
}
