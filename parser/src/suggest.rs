//! What an unknown word may have been meant as: the nearest word or name of the
//! lexicon by edit distance (letters inserted, deleted, replaced or swapped), so that
//! the robot can ask "did you mean pepsi?" rather than "what is a peppsi?".

use crate::lexicon::Lexicon;
use crate::utterance::Suggestion;

/// How far a word may be from what it is taken for: one edit in a short word, more
/// in a long one, so that "cake" is not taken for "coke" nor "florp" for "floor".
fn allowed(len: usize) -> usize {
    match len {
        0..=3 => 0,
        4..=5 => 1,
        6..=9 => 2,
        _ => 3,
    }
}

/// At most this many suggestions: "did you mean the dining table, the end table or
/// the side table?" is as much as a person takes in.
const AT_MOST: usize = 3;

/// What `word` may have been meant as, best first: the home's names that have it as
/// one of their words ("table": "dining table", "side table"); else the home's names
/// nearest to it by edits ("peppsi": "pepsi"); else the lexicon's other words nearest
/// to it ("brign": "bring"). Of each, the ones equally near, in alphabetical order, so
/// that the same word gets the same suggestions every time.
pub(crate) fn suggest(word: &str, lexicon: &Lexicon) -> Vec<Suggestion> {
    let mut within: Vec<Suggestion> = Vec::new();
    let mut near: Vec<(usize, Suggestion)> = Vec::new();
    let mut other: Vec<(usize, Suggestion)> = Vec::new();
    let limit = allowed(word.chars().count());
    for e in lexicon.entries() {
        let phrase = e.words.join(" ");
        let named = e.source.symbol.clone();
        if named.is_some() && e.words.len() > 1 && e.words.iter().any(|w| w == word) {
            within.push(Suggestion {
                phrase: phrase.clone(),
                symbol: named.clone(),
            });
        }
        if limit == 0 {
            continue;
        }
        // Each word of a phrase, and a name whole ("diningtable" for "dining table").
        let mut candidates: Vec<&str> = e.words.iter().map(String::as_str).collect();
        if named.is_some() && e.words.len() > 1 {
            candidates.push(&phrase);
        }
        for candidate in candidates {
            if candidate == word || candidate == "," {
                continue;
            }
            let Some(d) = distance(word, candidate, limit) else {
                continue;
            };
            match &named {
                // A name is suggested whole, whichever of its words was near.
                Some(symbol) => near.push((
                    d,
                    Suggestion {
                        phrase: phrase.clone(),
                        symbol: Some(symbol.clone()),
                    },
                )),
                None => other.push((
                    d,
                    Suggestion {
                        phrase: candidate.to_string(),
                        symbol: None,
                    },
                )),
            }
        }
    }
    let nearest = |mut all: Vec<(usize, Suggestion)>| {
        let best = all.iter().map(|(d, _)| *d).min();
        all.retain(|(d, _)| Some(*d) == best);
        all.into_iter().map(|(_, s)| s).collect::<Vec<_>>()
    };
    let mut out = if !within.is_empty() {
        within
    } else {
        let n = nearest(near);
        if n.is_empty() { nearest(other) } else { n }
    };
    out.sort_by(|a, b| a.phrase.cmp(&b.phrase));
    out.dedup_by(|a, b| a.phrase == b.phrase);
    out.truncate(AT_MOST);
    out
}

/// The optimal string alignment distance of two words (Damerau-Levenshtein with each
/// letter edited once), or `None` past `limit`.
pub(crate) fn distance(a: &str, b: &str, limit: usize) -> Option<usize> {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    if a.len().abs_diff(b.len()) > limit {
        return None;
    }
    let w = b.len() + 1;
    let mut d = vec![0usize; (a.len() + 1) * w];
    for i in 0..=a.len() {
        d[i * w] = i;
    }
    for (j, cell) in d.iter_mut().enumerate().take(w) {
        *cell = j;
    }
    for i in 1..=a.len() {
        let mut row_min = usize::MAX;
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut v = (d[(i - 1) * w + j] + 1)
                .min(d[i * w + j - 1] + 1)
                .min(d[(i - 1) * w + j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                v = v.min(d[(i - 2) * w + j - 2] + 1);
            }
            d[i * w + j] = v;
            row_min = row_min.min(v);
        }
        if row_min > limit {
            return None;
        }
    }
    let v = d[a.len() * w + b.len()];
    (v <= limit).then_some(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edits_are_counted_once_each_and_cut_at_the_limit() {
        for (a, b, d) in [
            ("pepsi", "pepsi", Some(0)),
            ("peppsi", "pepsi", Some(1)),
            ("psepi", "pepsi", Some(2)),
            ("kitchn", "kitchen", Some(1)),
            ("ktichen", "kitchen", Some(1)),
            ("florp", "pepsi", None),
        ] {
            assert_eq!(distance(a, b, 2), d, "{a} {b}");
        }
    }
}
