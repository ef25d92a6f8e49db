//! Words the robot does not know, asked about as a person would: "What is a florp?" or
//! "Did you mean pepsi?", with the sentence held until the answer comes. An answer that
//! names a kind or a category of the home ("a florp is a soda", "it is a soda", "soda")
//! teaches the parser the word (`Parser::learn`; the memory keeps it) and the sentence
//! held is taken again; "yes" (or the name suggested) takes the suggestion in the
//! misheard word's place, and learns nothing; "no" lets the sentence go. Anything else
//! is read as itself, and the question is dropped.

use super::Conversation;
use steward_executive::speech::sentence;
use steward_parser::token::tokenize;
use steward_parser::{LearnError, Meaning, NotUnderstood, Suggestion, Utterance};

/// A question about a word, waiting for its answer.
pub(super) struct Pending {
    /// Who was asked.
    speaker: String,
    /// The sentence not understood, as said.
    text: String,
    /// The word asked about, as the parser writes it, and as it was written in the
    /// sentence, at its column (1-based, in characters).
    word: String,
    source: String,
    column: usize,
    /// What the robot suggested, best first; none for "what is a florp?".
    suggestions: Vec<Suggestion>,
    /// What it asked.
    question: String,
}

impl Conversation {
    /// Asks about the first unknown word of a sentence not understood, and holds the
    /// sentence; false when no word of it is unknown (every word known, but no
    /// analysis fits them).
    pub(super) fn ask_about(&mut self, speaker: &str, text: &str, nu: &NotUnderstood) -> bool {
        let (Some(question), Some(w)) = (nu.question(), nu.words.iter().find(|w| !w.known)) else {
            return false;
        };
        let source = tokenize(text)
            .words
            .into_iter()
            .find(|t| t.column == w.column)
            .map_or_else(|| w.word.clone(), |t| t.source);
        let question = sentence(&question);
        self.unknown = Some(Pending {
            speaker: speaker.to_string(),
            text: text.to_string(),
            word: w.word.clone(),
            source,
            column: w.column,
            suggestions: w.suggestions.clone(),
            question: question.clone(),
        });
        self.speak(Some(speaker), &question);
        true
    }

    /// Reads `text` as the answer to the question about a word that `speaker` was
    /// asked, if they were; true when it was one (and was acted on).
    pub(super) fn answer_word(&mut self, speaker: &str, text: &str) -> bool {
        let Some(p) = self.unknown.take_if(|p| p.speaker == speaker) else {
            return false;
        };
        let ctx = super::context(&self.exec, speaker);
        let said = self.parser.parse(text, &ctx).utterance;
        // "The side table" after "did you mean dining table or side table?".
        let name = self.parser.meaning_in(text, "").map(|m| m.name);
        let words: Vec<String> = tokenize(text).words.into_iter().map(|t| t.text).collect();
        let words = words.join(" ");
        let named = p
            .suggestions
            .iter()
            .find(|s| name.as_ref() == Some(&s.phrase) || words == s.phrase)
            .cloned();
        match (said, named) {
            (_, Some(s)) => self.take_suggestion(speaker, &p, &s),
            (Utterance::Affirm, None) => match p.suggestions.as_slice() {
                [one] => {
                    let one = one.clone();
                    self.take_suggestion(speaker, &p, &one);
                }
                [] => self.ask_again(p, "Please tell me what it is."),
                _ => self.ask_again(p, "Which one?"),
            },
            (Utterance::Deny | Utterance::Stop, None) => {
                let line = if p.suggestions.is_empty() {
                    "All right, never mind."
                } else {
                    "All right. Please say it again in other words."
                };
                self.speak(Some(speaker), line);
            }
            (_, None) => match self.parser.meaning_in(text, &p.word) {
                Some(m) => self.teach(speaker, p, &m),
                None => return false,
            },
        }
        true
    }

    /// "Yes" to "did you mean pepsi?": the sentence held, with the suggestion in the
    /// place of the misheard word, is taken as said. The misheard word is not learned:
    /// a mishearing is no word of the home, and kept it would turn the next time it is
    /// heard for another name silently into this one.
    fn take_suggestion(&mut self, speaker: &str, p: &Pending, s: &Suggestion) {
        let text = replaced(&p.text, p.column, &p.source, &s.phrase);
        self.speak(
            Some(speaker),
            &format!("OK: {}.", text.trim_end_matches(['.', '!', '?'])),
        );
        self.utterance(speaker, &text);
    }

    /// "A florp is a soda": the word learned, said back, and the sentence held taken
    /// again. A word the parser refuses is said in plain words, and the question stays.
    fn teach(&mut self, speaker: &str, p: Pending, m: &Meaning) {
        match self.parser.learn(&p.word, &m.symbol) {
            Ok(()) => {
                let name = self.canonical(m);
                let line = format!(
                    "OK, {}{} is {}{name}.",
                    article(&p.word),
                    p.word,
                    article(&name)
                );
                self.speak(Some(speaker), &line);
                self.keep();
                self.utterance(speaker, &p.text);
            }
            Err(e) => {
                let why = refusal(&e, m);
                self.ask_again(p, &why);
            }
        }
    }

    /// Says `why`, asks the question again, and waits for its answer still.
    fn ask_again(&mut self, p: Pending, why: &str) {
        let line = format!("{why} {}", p.question);
        let speaker = p.speaker.clone();
        self.unknown = Some(p);
        self.speak(Some(&speaker), &line);
    }

    /// The name said for a meaning, in the singular: "sodas" is said back as "soda".
    fn canonical(&self, m: &Meaning) -> String {
        match self.parser.vocabulary().get(&m.symbol) {
            Some(n) if !n.names.contains(&m.name) => n.name().to_lowercase(),
            _ => m.name.clone(),
        }
    }
}

/// Why a word was not learned, in plain words, with no symbol in it.
fn refusal(e: &LearnError, m: &Meaning) -> String {
    match e {
        LearnError::NotAThing { section, .. } => format!(
            "I learn words only for things, and {} is one of the {section}.",
            m.name
        ),
        LearnError::Taken { word, .. } => format!("I know {word} as something else already."),
        LearnError::TooLong { limit, .. } => {
            format!("That is too long for a name: at most {limit} words.")
        }
        _ => format!("I cannot learn that: {e}."),
    }
}

/// "a" or "an" before a word, as the parser's question has it.
fn article(word: &str) -> &'static str {
    match word.chars().next() {
        Some('a' | 'e' | 'i' | 'o' | 'u') => "an ",
        Some(c) if c.is_ascii_digit() => "",
        _ => "a ",
    }
}

/// `text` with the word written `source` at `column` (1-based, in characters) replaced
/// by `phrase`; the first whole word `source` when the column does not hold it.
fn replaced(text: &str, column: usize, source: &str, phrase: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let start = column.saturating_sub(1);
    let end = start + source.chars().count();
    if chars
        .get(start..end)
        .is_some_and(|w| w.iter().collect::<String>() == source)
    {
        let before: String = chars[..start].iter().collect();
        let after: String = chars[end..].iter().collect();
        return format!("{before}{phrase}{after}");
    }
    text.split(' ')
        .map(|w| if w == source { phrase } else { w })
        .collect::<Vec<_>>()
        .join(" ")
}

#[cfg(test)]
mod tests {
    use super::replaced;

    #[test]
    fn the_misheard_word_is_replaced_where_it_was_said() {
        assert_eq!(
            replaced("bring me a Peppsi!", 12, "Peppsi", "pepsi"),
            "bring me a pepsi!"
        );
        // A column that does not hold the word: its first whole occurrence.
        assert_eq!(replaced("a peppsi", 9, "peppsi", "pepsi"), "a pepsi");
    }
}
