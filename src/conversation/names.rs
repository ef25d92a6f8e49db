//! Asking a speaker's name. A robot whose speech recogniser names nobody hears speech
//! with no speaker; when steward was not told whose such speech is (`steward serve`
//! without `--speaker`), it asks the speaker's name before it acts on what they said,
//! keeps what they said meanwhile, and once it has the name (an arena's person, or a
//! stranger who becomes a person of this run) carries it out as theirs. From then on
//! speech with no speaker is theirs, as at the REPL after `:as NAME`.

use super::Conversation;

/// What the robot asks a speaker it cannot name.
const WHAT_NAME: &str = "Hello. I do not know you yet: what is your name?";
const AGAIN: &str = "I did not catch your name. What is your name?";

/// The words that introduce a name beyond doubt: "my name is Erin", "call me Erin".
const INTRODUCTIONS: &[&str] = &["my name is ", "my name's ", "call me ", "they call me "];

/// Words that introduce a name in answer to "what is your name?" ("I am Erin", "it's
/// Erin"), which otherwise say other things ("I am hungry").
const ANSWERS: &[&str] = &["i am ", "i'm ", "im ", "it is ", "it's ", "this is "];

/// The name in what a person said: after words that introduce one, or, when `asked`
/// (in answer to "what is your name?"), after words that answer with one or the whole
/// of it: one to three words of letters, at most 40 letters in all.
pub(super) fn name_in(text: &str, asked: bool) -> Option<String> {
    let t = text
        .trim()
        .trim_end_matches(['.', '!', ',', '?'])
        .trim()
        .to_lowercase();
    let rest = INTRODUCTIONS
        .iter()
        .chain(ANSWERS.iter().filter(|_| asked))
        .find_map(|i| t.strip_prefix(i))
        .or(asked.then_some(t.as_str()))?;
    let words: Vec<&str> = rest.split_whitespace().collect();
    let letters = words.iter().map(|w| w.chars().count()).sum::<usize>();
    let fits = (1..=3).contains(&words.len())
        && letters <= 40
        && words.iter().all(|w| w.chars().all(char::is_alphabetic));
    fits.then(|| words.join(" "))
}

impl Conversation {
    /// Speech heard with no speaker while steward knows nobody to take it for.
    pub(super) fn unnamed(&mut self, text: &str) {
        self.say(&format!("someone (heard): {text}"));
        let held = self.nameless.take();
        let Some(name) = name_in(text, held.is_some()) else {
            // What they said waits for their name (the first thing said, if they were
            // asked already and did not give it).
            self.nameless = Some(held.unwrap_or_else(|| text.to_string()));
            let ask = if self.asked_name { AGAIN } else { WHAT_NAME };
            self.asked_name = true;
            self.speak(None, ask);
            return;
        };
        self.welcomed = None;
        let Ok(person) = self.known_as(&name) else {
            self.nameless = held;
            self.speak(None, AGAIN);
            return;
        };
        self.asked_name = false;
        *self.speaker.lock().unwrap_or_else(|e| e.into_inner()) = person.clone();
        if !self.spoke_to_new(&person) {
            let line = format!(
                "Hello, {}.",
                super::English::of(&self.exec).names.person(&person)
            );
            self.speak(Some(&person), &line);
        }
        if let Some(held) = held {
            self.utterance(&person, &held);
        }
    }

    /// Whether the last thing the robot said was its welcome to `person` (a stranger
    /// just met), so that they are not greeted twice.
    fn spoke_to_new(&self, person: &str) -> bool {
        self.welcomed.as_deref() == Some(person)
    }
}

#[cfg(test)]
mod tests {
    use super::name_in;

    #[test]
    fn a_name_is_what_follows_the_words_that_introduce_it() {
        assert_eq!(name_in("My name is Erin.", false).as_deref(), Some("erin"));
        assert_eq!(
            name_in("call me Mary Ann", false).as_deref(),
            Some("mary ann")
        );
        assert_eq!(name_in("I'm Mary Ann", true).as_deref(), Some("mary ann"));
        assert_eq!(name_in("Erin", true).as_deref(), Some("erin"));
        assert_eq!(name_in("Erin", false), None);
        // Unasked, "I am ..." says other things than a name.
        assert_eq!(name_in("I am hungry", false), None);
        assert_eq!(name_in("bring me a coke", true), None);
        assert_eq!(name_in("my name is 42", false), None);
        assert_eq!(name_in("", true), None);
    }
}
