//! The diagnosis of a sentence with no analysis: which words to ask about.
//!
//! Words no lexicon entry covers are *unknown*: they are reported, and nothing else.
//! When every word is known, the longest span with an analysis that could stand as an
//! utterance (a command, a statement, a question, a place or a noun phrase) is what
//! was understood, and the words outside it (commas aside) are *not placed*: "bring me
//! a pepsi the" places "bring me a pepsi" and reports "the". The leftmost longest span
//! wins a tie; with no such span at all, every word is reported.

use crate::chart::Chart;
use crate::interpret::Top;
use crate::lexicon::Lexicon;
use crate::token::Tokens;
use crate::utterance::{NotUnderstood, Reason, UnplacedWord};

pub(crate) fn diagnose(chart: &Chart, tokens: &Tokens, lexicon: &Lexicon) -> NotUnderstood {
    let words: Vec<&str> = tokens.words.iter().map(|t| t.text.as_str()).collect();
    let mut covered = vec![false; words.len()];
    for start in 0..words.len() {
        for (len, _) in lexicon.lookup_indices(&words, start) {
            for c in covered.iter_mut().skip(start).take(len) {
                *c = true;
            }
        }
    }
    let unplaced = |i: usize, known: bool| {
        tokens.words.get(i).map(|t| UnplacedWord {
            word: t.text.clone(),
            column: t.column,
            known,
            suggestions: if known {
                Vec::new()
            } else {
                crate::suggest::suggest(&t.text, lexicon)
            },
        })
    };
    if covered.iter().any(|c| !c) {
        return NotUnderstood {
            reason: Reason::UnknownWords,
            words: (0..words.len())
                .filter(|&i| !covered[i])
                .filter_map(|i| unplaced(i, false))
                .collect(),
        };
    }
    let n = words.len();
    let best = (1..=n).rev().find_map(|len| {
        (0..=n - len)
            .find(|&start| {
                chart
                    .cell(start, start + len)
                    .iter()
                    .any(|e| Top::of(&e.sign.category).is_some())
            })
            .map(|start| (start, start + len))
    });
    let (from, to) = best.unwrap_or((0, 0));
    NotUnderstood {
        reason: Reason::NoAnalysis,
        words: (0..n)
            .filter(|&i| i < from || i >= to)
            .filter(|&i| words[i] != ",")
            .filter_map(|i| unplaced(i, true))
            .collect(),
    }
}
