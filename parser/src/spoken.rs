//! Words as speech recognition hears them: fillers ("uh", "um", "please", "robot",
//! the lexicon's category `Filler`) and a word said twice ("the the") are dropped
//! before parsing, wherever they stand, unless a phrase of the lexicon of more than
//! one word holds them ("could you please", "hey robot", "bye bye"). Each word keeps
//! its column, so that what is not understood is still pointed at.

use crate::lexicon::Lexicon;
use crate::token::Tokens;

/// The category of fillers in the lexicon.
pub const FILLER: &str = "Filler";

/// The tokens with fillers and repeated words dropped; as they were when nothing
/// would be left.
pub(crate) fn clean(tokens: Tokens, lexicon: &Lexicon) -> Tokens {
    let words: Vec<&str> = tokens.texts();
    let held = held(&words, lexicon);
    let filler = |i: usize| {
        lexicon.lookup_indices(&words, i).any(|(n, e)| {
            n == 1
                && lexicon
                    .entries()
                    .get(e)
                    .is_some_and(|e| e.sign.category.base() == Some(FILLER))
        })
    };
    let mut keep: Vec<bool> = (0..words.len()).map(|i| held[i] || !filler(i)).collect();
    // A word said again right after itself, fillers between them aside.
    let mut last: Option<usize> = None;
    for i in 0..words.len() {
        if !keep[i] {
            continue;
        }
        if let Some(j) = last
            && words[j] == words[i]
            && words[i] != ","
        {
            // Drop the one no longer phrase holds: "the the time" keeps "the time".
            if !held[i] {
                keep[i] = false;
                continue;
            }
            if !held[j] {
                keep[j] = false;
            }
        }
        last = Some(i);
    }
    if !keep.iter().any(|k| *k) {
        return tokens;
    }
    let Tokens {
        words: all,
        question_mark,
    } = tokens;
    Tokens {
        words: all
            .into_iter()
            .zip(keep)
            .filter_map(|(t, k)| k.then_some(t))
            .collect(),
        question_mark,
    }
}

/// Which words a lexicon phrase of two or more words covers.
fn held(words: &[&str], lexicon: &Lexicon) -> Vec<bool> {
    let mut held = vec![false; words.len()];
    for start in 0..words.len() {
        for (n, _) in lexicon.lookup_indices(words, start) {
            if n > 1 {
                for h in held.iter_mut().skip(start).take(n) {
                    *h = true;
                }
            }
        }
    }
    held
}
