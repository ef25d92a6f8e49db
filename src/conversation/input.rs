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
use std::borrow::Cow;
use std::io::BufRead;
use std::path::PathBuf;
use std::sync::mpsc::{Receiver, Sender, channel, sync_channel};
use std::sync::{Arc, Mutex};
use steward_core::text::{MAX_TEXT, cut_note, shown};

/// A line, one that could not be read (and why, for the log), or the end of input.
pub enum Line {
    Text(String),
    Unreadable(String),
    End,
}

/// Prints above the prompt when a prompt is shown, else to stdout.
pub type Printer = Arc<Mutex<Option<Box<dyn ExternalPrinter + Send>>>>;

/// `text` as it may reach a terminal: each of its lines shown with its control
/// characters written out and cut at [`steward_core::text::MAX_TEXT`] bytes (the line
/// breaks of a text of several lines are kept; a break inside something from outside
/// was written out where it was put in the line).
pub fn safe(text: &str) -> Cow<'_, str> {
    let any = text.split('\n').any(|l| matches!(shown(l), Cow::Owned(_)));
    if !any {
        return Cow::Borrowed(text);
    }
    Cow::Owned(
        text.split('\n')
            .map(|l| shown(l).into_owned())
            .collect::<Vec<_>>()
            .join("\n"),
    )
}

/// Prints a line of the conversation, made [`safe`], above the prompt when a prompt is
/// shown, else to stdout.
pub fn print(printer: &Printer, text: &str) {
    let text = safe(text);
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
    let text = safe(text);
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

/// Reads lines from stdin (a script) on a thread of its own, a line or two ahead of
/// the conversation (so that it sees a `:quit` coming while the robot still works). A
/// line is kept to [`steward_core::text::MAX_TEXT`] bytes, the rest of it read and
/// dropped with a note, so a line of megabytes costs no memory; a line that is not
/// UTF-8 is [`Line::Unreadable`], and the lines after it are read on.
pub fn script() -> Receiver<Line> {
    let (tx, rx) = sync_channel(1);
    std::thread::Builder::new()
        .name("steward-script".into())
        .spawn(move || {
            let stdin = std::io::stdin();
            let mut input = stdin.lock();
            for number in 1.. {
                let line = match read_line(&mut input, MAX_TEXT) {
                    Ok(Some(bytes)) => decode(bytes, number),
                    Ok(None) => Line::End,
                    Err(e) => {
                        eprintln!("steward: cannot read stdin: {e}");
                        Line::End
                    }
                };
                let end = matches!(line, Line::End);
                if tx.send(line).is_err() || end {
                    return;
                }
            }
        })
        .expect("the script thread starts");
    rx
}

/// A line read: its first bytes (at most the most kept), and how many more were dropped.
struct Read {
    kept: Vec<u8>,
    dropped: usize,
}

/// Reads up to the next line break, keeping at most `max` bytes; `None` at the end.
fn read_line(input: &mut impl BufRead, max: usize) -> std::io::Result<Option<Read>> {
    let mut line = Read {
        kept: Vec::new(),
        dropped: 0,
    };
    let mut any = false;
    loop {
        let buf = input.fill_buf()?;
        if buf.is_empty() {
            return Ok(any.then_some(line));
        }
        any = true;
        let (part, done) = match buf.iter().position(|b| *b == b'\n') {
            Some(i) => (&buf[..i], Some(i + 1)),
            None => (buf, None),
        };
        let room = max.saturating_sub(line.kept.len()).min(part.len());
        line.kept.extend_from_slice(&part[..room]);
        line.dropped += part.len() - room;
        let used = done.unwrap_or(part.len());
        input.consume(used);
        if done.is_some() {
            if line.kept.last() == Some(&b'\r') {
                line.kept.pop();
            }
            return Ok(Some(line));
        }
    }
}

/// A line's bytes as text: cut ones end with a note of how much was cut; bytes that are
/// not UTF-8 make the line unreadable, with where.
fn decode(mut line: Read, number: usize) -> Line {
    if line.dropped > 0
        && let Err(e) = std::str::from_utf8(&line.kept)
        && e.error_len().is_none()
    {
        // Cut inside a character: the character goes with the rest.
        line.dropped += line.kept.len() - e.valid_up_to();
        line.kept.truncate(e.valid_up_to());
    }
    match String::from_utf8(line.kept) {
        Ok(text) if line.dropped == 0 => Line::Text(text),
        Ok(text) => Line::Text(format!("{text} {}", cut_note(line.dropped))),
        Err(e) => Line::Unreadable(format!(
            "line {number} of the input is not UTF-8 (at byte {}); it is skipped",
            e.utf8_error().valid_up_to() + 1
        )),
    }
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
