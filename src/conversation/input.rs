//! Where the conversation's lines come from: a terminal, through rustyline (a prompt
//! with the speaker's name, history in a file, tab completion of the words steward
//! knows), or a script on stdin, read one line at a time when the robot is ready for it.

use rustyline::completion::{Completer, Pair};
use rustyline::error::ReadlineError;
use rustyline::highlight::Highlighter;
use rustyline::hint::Hinter;
use rustyline::history::DefaultHistory;
use rustyline::validate::Validator;
use rustyline::{Config, Context, Editor, ExternalPrinter, Helper};
use std::io::BufRead;
use std::path::PathBuf;
use std::sync::mpsc::{Receiver, Sender, channel};
use std::sync::{Arc, Mutex};

/// A line, or the end of input.
pub enum Line {
    Text(String),
    End,
}

/// Prints above the prompt when a prompt is shown, else to stdout.
pub type Printer = Arc<Mutex<Option<Box<dyn ExternalPrinter + Send>>>>;

pub fn print(printer: &Printer, text: &str) {
    let mut guard = printer.lock().unwrap_or_else(|e| e.into_inner());
    match guard.as_mut() {
        Some(p) => {
            if p.print(format!("{text}\n")).is_err() {
                println!("{text}");
            }
        }
        None => println!("{text}"),
    }
}

/// Writes a line to the log, stderr. When the prompt is on the same terminal, the line
/// goes above the prompt, as the conversation's do, so as not to break the line being
/// typed.
pub fn log(printer: &Printer, text: &str) {
    let mut guard = printer.lock().unwrap_or_else(|e| e.into_inner());
    match guard.as_mut() {
        Some(p) if std::io::IsTerminal::is_terminal(&std::io::stderr()) => {
            if p.print(format!("{text}\n")).is_err() {
                eprintln!("{text}");
            }
        }
        _ => eprintln!("{text}"),
    }
}

/// The words tab completion offers.
struct Words {
    words: Vec<String>,
}

impl Completer for Words {
    type Candidate = Pair;

    fn complete(
        &self,
        line: &str,
        pos: usize,
        _: &Context<'_>,
    ) -> rustyline::Result<(usize, Vec<Pair>)> {
        let start = line[..pos]
            .rfind(|c: char| c.is_whitespace())
            .map_or(0, |i| i + 1);
        let prefix = line[start..pos].to_lowercase();
        if prefix.is_empty() {
            return Ok((start, vec![]));
        }
        let found = self
            .words
            .iter()
            .filter(|w| w.starts_with(&prefix))
            .map(|w| Pair {
                display: w.clone(),
                replacement: w.clone(),
            })
            .collect();
        Ok((start, found))
    }
}

impl Hinter for Words {
    type Hint = String;
}
impl Highlighter for Words {}
impl Validator for Words {}
impl Helper for Words {}

/// Reads lines from a terminal on a thread of its own, with the speaker's name as the
/// prompt. Returns the lines, the printer that writes above the prompt, and the sender
/// the conversation tells on when it has taken a line: only then does the next prompt
/// show, so that after `:as bob` it says `bob>`.
pub fn terminal(
    speaker: Arc<Mutex<String>>,
    words: Vec<String>,
    history: Option<PathBuf>,
) -> anyhow::Result<(Receiver<Line>, Printer, Sender<()>)> {
    let config = Config::builder()
        .auto_add_history(true)
        .max_history_size(2000)?
        .build();
    let mut editor: Editor<Words, DefaultHistory> = Editor::with_config(config)?;
    editor.set_helper(Some(Words { words }));
    if let Some(h) = &history {
        let _ = editor.load_history(h);
    }
    let printer: Printer = Arc::new(Mutex::new(
        editor
            .create_external_printer()
            .ok()
            .map(|p| Box::new(p) as Box<dyn ExternalPrinter + Send>),
    ));
    let (tx, rx) = channel();
    let (taken_tx, taken) = channel::<()>();
    std::thread::Builder::new()
        .name("steward-input".into())
        .spawn(move || {
            loop {
                let prompt = format!("{}> ", speaker.lock().unwrap_or_else(|e| e.into_inner()));
                match editor.readline(&prompt) {
                    Ok(line) => {
                        if tx.send(Line::Text(line)).is_err() || taken.recv().is_err() {
                            break;
                        }
                    }
                    // Ctrl-C clears the line, as in a shell; Ctrl-D (or :quit) leaves.
                    Err(ReadlineError::Interrupted) => {
                        println!("(Ctrl-D or :quit to leave)");
                    }
                    Err(ReadlineError::Eof) => {
                        let _ = tx.send(Line::End);
                        break;
                    }
                    Err(e) => {
                        eprintln!("steward: cannot read the terminal: {e}");
                        let _ = tx.send(Line::End);
                        break;
                    }
                }
            }
            if let Some(h) = &history {
                if let Some(dir) = h.parent() {
                    let _ = std::fs::create_dir_all(dir);
                }
                let _ = editor.save_history(h);
            }
        })?;
    Ok((rx, printer, taken_tx))
}

/// Reads lines from stdin (a script) on a thread of its own, one each time `ready` says
/// the conversation can take the next.
pub fn script() -> (Receiver<Line>, Sender<()>) {
    let (tx, rx) = channel();
    let (ready_tx, ready_rx) = channel::<()>();
    std::thread::Builder::new()
        .name("steward-script".into())
        .spawn(move || {
            let stdin = std::io::stdin();
            let mut lines = stdin.lock().lines();
            while ready_rx.recv().is_ok() {
                match lines.next() {
                    Some(Ok(l)) => {
                        if tx.send(Line::Text(l)).is_err() {
                            return;
                        }
                    }
                    Some(Err(e)) => {
                        eprintln!("steward: cannot read stdin: {e}");
                        let _ = tx.send(Line::End);
                        return;
                    }
                    None => {
                        let _ = tx.send(Line::End);
                        return;
                    }
                }
            }
        })
        .expect("the script thread starts");
    (rx, ready_tx)
}

/// Where the history is kept: `$STEWARD_HISTORY`, else `~/.local/share/steward/history`.
pub fn history_file() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("STEWARD_HISTORY") {
        return Some(PathBuf::from(p));
    }
    let base = std::env::var_os("XDG_DATA_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".local/share")))?;
    Some(base.join("steward/history"))
}
