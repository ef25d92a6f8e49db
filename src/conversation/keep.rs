//! Keeping the executive's memory in a file: restored at start, saved after every
//! change. A file that cannot be used is moved aside (never overwritten) and the robot
//! starts afresh; a save that fails is said once, and tried again on the next change.
//! The memory holds the executive's beliefs and orders and the words people taught the
//! parser, which are taught to it again at start.

use std::path::{Path, PathBuf};
use steward_executive::Executive;
use steward_executive::memory::{
    Memory, WordMemory, keep_aside, remove_stale_temporaries, save_atomically,
};
use steward_parser::Parser;

pub struct Keeper {
    path: PathBuf,
    /// The text last saved, so that only a change is written.
    saved: String,
    /// The last save failed (and the person was told).
    failing: bool,
}

impl Keeper {
    /// Restores the memory in `path` into `exec` and its words into `parser`, and
    /// returns the keeper with what to tell the person. A file that is broken, foreign,
    /// or does not fit this home is moved aside; one that cannot be read at all is an
    /// error, so that nothing is lost. A word the parser will not take again (its
    /// lexicon has the word now) is said and left out.
    pub fn open(
        path: &Path,
        exec: &mut Executive,
        parser: &mut Parser,
    ) -> anyhow::Result<(Keeper, Vec<String>)> {
        let mut told = Vec::new();
        let shown = path.display();
        let unusable = |why: String, told: &mut Vec<String>| -> anyhow::Result<()> {
            let aside = keep_aside(path)?;
            told.push(format!(
                "steward: {why}\nsteward: I kept it as {} and start with an empty memory.",
                aside.display()
            ));
            Ok(())
        };
        let stale = remove_stale_temporaries(path);
        if stale > 0 {
            told.push(format!(
                "steward: removed {stale} temporary file(s) that saves cut short left beside {shown}."
            ));
        }
        match Memory::load(path) {
            Ok(None) => told.push(format!("steward: remembering in {shown} (a new memory).")),
            Ok(Some(m)) => {
                match exec.restore(&m) {
                    Ok(r) => {
                        told.push(format!(
                        "steward: remembering in {shown}: {} beliefs, {} symbols made, {} open {}.",
                        r.beliefs,
                        r.symbols,
                        r.orders.len(),
                        if r.orders.len() == 1 { "order" } else { "orders" }
                    ));
                        for (id, speaker, text) in &r.orders {
                            told.push(format!("steward: resuming order {id} ({speaker}): {text}"));
                        }
                        told.extend(teach(parser, &m.words));
                    }
                    Err(e) => unusable(format!("{shown}: {e}"), &mut told)?,
                }
            }
            Err(e) if e.is_unusable() => unusable(e.to_string(), &mut told)?,
            Err(e) => {
                anyhow::bail!(
                    "{e}\n(steward will not run over a memory it cannot read; fix it, or run with --no-memory)"
                )
            }
        }
        let mut keeper = Keeper {
            path: path.to_path_buf(),
            saved: String::new(),
            failing: false,
        };
        if let Some(line) = keeper.keep(exec, parser) {
            told.push(line);
        }
        Ok((keeper, told))
    }

    /// Saves the memory if it changed; returns what to tell the person, if anything.
    pub fn keep(&mut self, exec: &Executive, parser: &Parser) -> Option<String> {
        let mut memory = exec.memory();
        memory.words = parser
            .learned()
            .iter()
            .map(|l| WordMemory {
                word: l.word.clone(),
                symbol: l.symbol.clone(),
            })
            .collect();
        let text = memory.to_json();
        if text == self.saved {
            return None;
        }
        match save_atomically(&self.path, text.as_bytes()) {
            Ok(()) => {
                self.saved = text;
                std::mem::take(&mut self.failing).then(|| {
                    format!(
                        "steward: the memory is saved again in {}.",
                        self.path.display()
                    )
                })
            }
            Err(e) if !self.failing => {
                self.failing = true;
                Some(format!(
                    "steward: I could not save what I learned ({e}); I go on, and try again at the next change."
                ))
            }
            Err(_) => None,
        }
    }
}

/// Teaches `parser` the words of a memory again; returns what to tell of it.
fn teach(parser: &mut Parser, words: &[WordMemory]) -> Vec<String> {
    let mut told = Vec::new();
    for w in words {
        if let Err(e) = parser.learn(&w.word, &w.symbol) {
            told.push(format!(
                "steward: the word '{}' taught before is not taught again: {e}",
                w.word
            ));
        }
    }
    if !parser.learned().is_empty() {
        let list: Vec<String> = parser
            .learned()
            .iter()
            .map(|l| format!("{} ({})", l.word, l.symbol))
            .collect();
        told.push(format!("steward: words I was taught: {}.", list.join(", ")));
    }
    told
}
