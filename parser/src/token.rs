//! The tokenizer: text to lower-case words, with contractions expanded ("don't" ->
//! "do not", "where's" -> "where is"), hyphens split ("coca-cola" -> "coca cola"),
//! commas kept as words (a comma can join commands) and other punctuation dropped.
//!
//! Each token remembers the column of the word it came from, so a diagnostic can point
//! at the word the person said.

/// A word of the input.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Token {
    /// Lower case, as the lexicon has it.
    pub text: String,
    /// The word of the input it came from, as written ("Don't" for "do" and "not").
    pub source: String,
    /// 1-based column (in characters) of that word in the input.
    pub column: usize,
}

/// The words of one utterance.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Tokens {
    pub words: Vec<Token>,
    /// Whether the text had a question mark.
    pub question_mark: bool,
}

impl Tokens {
    /// The lower-case words.
    pub fn texts(&self) -> Vec<&str> {
        self.words.iter().map(|t| t.text.as_str()).collect()
    }
}

/// Whole-word contractions and fused forms, and what they stand for.
const WHOLE: &[(&str, &str)] = &[
    ("can't", "can not"),
    ("cannot", "can not"),
    ("won't", "will not"),
    ("shan't", "shall not"),
    ("ain't", "is not"),
    ("i'm", "i am"),
    ("it's", "it is"),
    ("that's", "that is"),
    ("what's", "what is"),
    ("where's", "where is"),
    ("who's", "who is"),
    ("there's", "there is"),
    ("here's", "here is"),
    ("he's", "he is"),
    ("she's", "she is"),
    ("let's", "let us"),
    ("name's", "name is"),
    ("how's", "how is"),
    ("gimme", "give me"),
    ("lemme", "let me"),
    ("wanna", "want to"),
    ("gonna", "going to"),
    ("dunno", "do not know"),
    ("y'know", "you know"),
    ("ok", "okay"),
];

/// Suffix contractions, tried after the whole words.
const SUFFIXES: &[(&str, &str)] = &[
    ("n't", " not"),
    ("'re", " are"),
    ("'ll", " will"),
    ("'ve", " have"),
    ("'m", " am"),
    ("'d", " would"),
];

fn expand(word: &str) -> String {
    if let Some((_, full)) = WHOLE.iter().find(|(w, _)| *w == word) {
        return (*full).to_string();
    }
    for (suffix, full) in SUFFIXES {
        // "don't" -> "do not", "couldn't" -> "could not".
        if let Some(stem) = word.strip_suffix(suffix)
            && !stem.is_empty()
        {
            return format!("{stem}{full}");
        }
    }
    // Possessive or "is": the lexicon decides.
    if let Some(stem) = word.strip_suffix("'s")
        && !stem.is_empty()
    {
        return format!("{stem} 's");
    }
    word.to_string()
}

/// Characters that end a word and mean a pause: kept as a comma.
fn is_pause(c: char) -> bool {
    matches!(c, ',' | ';' | ':' | '.' | '!' | '?')
}

fn is_word_char(c: char) -> bool {
    c.is_alphanumeric() || c == '\''
}

/// Splits text into tokens. A comma, semicolon or colon becomes the word `,`; so does a
/// full stop, question or exclamation mark between two sentences; at the end they are
/// dropped. Other punctuation separates words and is dropped.
pub fn tokenize(text: &str) -> Tokens {
    let mut tokens = Tokens::default();
    let mut word = String::new();
    let mut word_col = 0;
    let mut pending_pause: Option<usize> = None;
    let chars: Vec<char> = text.chars().collect();
    let push_word = |word: &mut String, col: usize, pause: &mut Option<usize>, out: &mut Tokens| {
        if word.is_empty() {
            return;
        }
        if let Some(pc) = pause.take()
            && out.words.last().is_some_and(|t| t.text != ",")
        {
            out.words.push(Token {
                text: ",".into(),
                source: ",".into(),
                column: pc,
            });
        }
        let source = std::mem::take(word);
        let lower = source
            .to_lowercase()
            .replace(['\u{2019}', '\u{2018}', '`'], "'");
        let trimmed = lower.trim_matches('\'');
        if trimmed.is_empty() {
            return;
        }
        for part in expand(trimmed).split(' ') {
            if !part.is_empty() {
                out.words.push(Token {
                    text: part.to_string(),
                    source: source.clone(),
                    column: col,
                });
            }
        }
    };
    for (i, &c) in chars.iter().enumerate() {
        let c = if matches!(c, '\u{2019}' | '\u{2018}' | '`') {
            '\''
        } else {
            c
        };
        if is_word_char(c) {
            if word.is_empty() {
                word_col = i + 1;
            }
            word.push(c);
            continue;
        }
        push_word(&mut word, word_col, &mut pending_pause, &mut tokens);
        if c == '?' {
            tokens.question_mark = true;
        }
        if is_pause(c) && !tokens.words.is_empty() {
            pending_pause.get_or_insert(i + 1);
        }
    }
    push_word(&mut word, word_col, &mut pending_pause, &mut tokens);
    tokens
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Input and the words it must give, as data.
    const CASES: &[(&str, &str)] = &[
        ("Bring me a Pepsi.", "bring me a pepsi"),
        ("I don't know", "i do not know"),
        ("I'm Alice", "i am alice"),
        ("Where's the coke?", "where is the coke"),
        ("It’s on the table", "it is on the table"),
        ("couldn't you", "could not you"),
        (
            "Go to the kitchen, find the coke, and bring it to me.",
            "go to the kitchen , find the coke , and bring it to me",
        ),
        ("Hello. I am Bob!", "hello , i am bob"),
        ("coca-cola", "coca cola"),
        ("  ", ""),
        ("?!", ""),
        ("robot,, bring it", "robot , bring it"),
        ("Bob's", "bob 's"),
        ("'quoted'", "quoted"),
        ("you'd better", "you would better"),
        ("Ça va", "ça va"),
    ];

    #[test]
    fn every_tokenizer_case_holds() {
        for (input, words) in CASES {
            let got = tokenize(input).texts().join(" ");
            assert_eq!(&got, words, "{input:?}");
        }
    }

    #[test]
    fn tokens_point_at_their_words() {
        let t = tokenize("Please don't go");
        let cols: Vec<(&str, usize)> = t
            .words
            .iter()
            .map(|w| (w.text.as_str(), w.column))
            .collect();
        assert_eq!(cols, [("please", 1), ("do", 8), ("not", 8), ("go", 14)]);
        assert_eq!(t.words[1].source, "don't");
        assert!(tokenize("where is it?").question_mark);
        assert!(!tokenize("where is it").question_mark);
    }
}
