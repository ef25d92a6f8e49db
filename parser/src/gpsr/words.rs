//! The checker's words: the generator's (`generator.txt`) and the arena's names, and
//! the scan of a clause into them, longest phrase first. It shares nothing with the
//! parser's lexicon, so that what it expects is not what the parser says.

use crate::token::tokenize;
use crate::vocabulary::{Class, Vocabulary};

/// The generator's words with what they mean, as the checker reads them.
const GENERATOR: &str = include_str!("generator.txt");

/// A word or phrase of a command that names something.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Slot {
    Kind(String),
    Category(String),
    /// "object": any thing.
    Object,
    Room(String),
    Location(String),
    Person(String),
    Gesture(String),
    Posture(String),
    Colour(String),
    Garment(String),
    Topic(String),
    Superlative(String),
    Info(String),
    Question,
    Verb(String),
}

/// A piece of a scanned clause: a word that names nothing, or a slot.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Item {
    Word(String),
    Slot(Slot),
}

/// The phrases the checker knows, each with its slot.
pub(crate) struct Words {
    phrases: Vec<(Vec<String>, Slot)>,
    /// The room of each place to go that holds nothing (a door, a bin): where a search
    /// right after going there looks.
    pub(crate) waypoint_rooms: std::collections::BTreeMap<String, String>,
}

fn words_of(text: &str) -> Vec<String> {
    tokenize(text).words.into_iter().map(|t| t.text).collect()
}

impl Words {
    /// The generator's words and the arena's names.
    pub(crate) fn new(vocab: &Vocabulary) -> Words {
        let mut phrases = Vec::new();
        let mut waypoint_rooms = std::collections::BTreeMap::new();
        for line in GENERATOR.lines() {
            let line = line.split('#').next().unwrap_or("").trim();
            let Some((head, list)) = line.split_once(':') else {
                continue;
            };
            let (class, symbol) = head.split_once(' ').unwrap_or((head, ""));
            let symbol = symbol.trim().to_string();
            let slot = match class {
                "gesture" => Slot::Gesture(symbol),
                "posture" => Slot::Posture(symbol),
                "colour" => Slot::Colour(symbol),
                "garment" => Slot::Garment(symbol),
                "topic" => Slot::Topic(symbol),
                "superlative" => Slot::Superlative(symbol),
                "info" => Slot::Info(symbol),
                "question" => Slot::Question,
                "object" => Slot::Object,
                "verb" => Slot::Verb(symbol),
                _ => continue,
            };
            for phrase in list.split('|') {
                phrases.push((words_of(phrase), slot.clone()));
            }
        }
        for named in vocab.symbols() {
            let id = named.id.clone();
            if let Class::Waypoint { room: Some(room) } = &named.class {
                waypoint_rooms.insert(id.clone(), room.clone());
            }
            let slot = match named.class {
                Class::Kind { .. } => Slot::Kind(id),
                Class::Category => Slot::Category(id),
                Class::Room => Slot::Room(id),
                Class::Furniture { .. } | Class::Waypoint { .. } => Slot::Location(id),
                Class::Person => Slot::Person(id),
            };
            for name in named.names.iter().chain(&named.plurals) {
                phrases.push((words_of(name), slot.clone()));
            }
        }
        phrases.retain(|(w, _)| !w.is_empty());
        // Longest first, so that "kitchen cabinet" is not "kitchen".
        phrases.sort_by_key(|(w, _)| std::cmp::Reverse(w.len()));
        Words {
            phrases,
            waypoint_rooms,
        }
    }

    /// The slots of this many words at `at`: every phrase that matches there.
    fn matches<'a>(
        &'a self,
        words: &'a [String],
        at: usize,
    ) -> impl Iterator<Item = (usize, &'a Slot)> + 'a {
        self.phrases.iter().filter_map(move |(p, slot)| {
            let span = words.get(at..at + p.len())?;
            (span == p.as_slice()).then_some((p.len(), slot))
        })
    }

    /// The verb a clause starts with, and how many words it has.
    pub(crate) fn verb(&self, words: &[String]) -> Option<(String, usize)> {
        self.matches(words, 0).find_map(|(n, slot)| match slot {
            Slot::Verb(v) => Some((v.clone(), n)),
            _ => None,
        })
    }

    /// The clause's words as slots and plain words, longest phrase first. A colour
    /// before a garment is the colour ("an orange blouse"), a kind elsewhere.
    pub(crate) fn scan(&self, words: &[String]) -> Vec<Item> {
        let mut out = Vec::new();
        let mut at = 0;
        while at < words.len() {
            let found: Vec<(usize, &Slot)> = self
                .matches(words, at)
                .filter(|(_, s)| !matches!(s, Slot::Verb(_)))
                .collect();
            let Some(&(len, _)) = found.first() else {
                out.push(Item::Word(words[at].clone()));
                at += 1;
                continue;
            };
            let garment_next = self
                .matches(words, at + len)
                .any(|(_, s)| matches!(s, Slot::Garment(_)));
            let pick = found
                .iter()
                .filter(|(n, _)| *n == len)
                .map(|(_, s)| *s)
                .find(|s| matches!(s, Slot::Colour(_)) == garment_next)
                .or_else(|| found.first().map(|(_, s)| *s));
            if let Some(slot) = pick {
                out.push(Item::Slot(slot.clone()));
            }
            at += len;
        }
        out
    }
}

/// A command's words, lower case, as the tokenizer makes them.
pub(crate) fn command_words(text: &str) -> Vec<String> {
    words_of(text).into_iter().filter(|w| w != ",").collect()
}
