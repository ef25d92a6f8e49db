//! What the robot learned, on disk: where things are, which planes exist, the symbols
//! it made, the orders it still owes. The executive takes a [`Memory`] of itself after
//! every change and restores one at start; this module is the file: its form, an atomic
//! save, and a load that tells a missing file from a broken or foreign one.
//!
//! A save writes a new file next to the old one, flushes it to the disk, and renames it
//! over the old one, so that a crash at any moment leaves either the old memory or the
//! new one, never half of each.

use serde::{Deserialize, Serialize};
use std::fs::{self, File};
use std::io::Write;
use std::path::{Path, PathBuf};
use steward_core::DataError;

/// The version of the file's form this steward writes. Form 2 added `words`; a file of
/// form 1 (no words) is read as it is.
pub const FORM: u32 = 2;

/// The forms this steward reads.
pub const READS: std::ops::RangeInclusive<u32> = 1..=FORM;

/// A snapshot of what the robot learned.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Memory {
    /// Marks the file as steward's memory, and of which form.
    pub steward_memory: u32,
    /// The home it was learned in: a memory of another home does not apply.
    pub home: String,
    /// The belief state, as facts in the reasoner's ASP (`believeobjloc(pepsi1,endtable1).`,
    /// `-gripperempty.`, `roboloc(alice).`).
    pub beliefs: Vec<String>,
    pub things: Vec<ThingMemory>,
    pub planes: Vec<PlaneMemory>,
    /// The orders not yet served, the one being served first.
    pub orders: Vec<OrderMemory>,
    /// The numbers the next order and action get, so that none is given twice.
    pub next_order: u64,
    pub next_action: u64,
    /// The action the robot was doing, which a steward that starts again cancels: its
    /// result would come to no one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub running: Option<u64>,
    /// That action, as the laws write it (`handover(pepsi1,alice)`): a steward that
    /// starts again, told by the robot that the action was done, knows what it did.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub running_call: Option<String>,
    /// The answer to that action's question, if it was heard before the action ended,
    /// as facts (`believeobjloc(pepsi1,endtable1).`): told again at restore, so that
    /// the question is not asked twice.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub answers: Vec<String>,
    /// The people met in this run whom the arena does not know, in the order met.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub people: Vec<PersonMemory>,
    /// The words people taught the robot ("a florp is a soda"), in the order taught:
    /// the conversation teaches them to its parser again at start. The executive
    /// neither writes nor reads them (it knows no parser).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub words: Vec<WordMemory>,
}

/// A word taught: the name as the parser writes it, and the kind or category it names.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WordMemory {
    pub word: String,
    pub symbol: String,
}

/// A person the arena does not know: their symbol, the name to say, and what the robot
/// heard them as (its track of them).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PersonMemory {
    pub symbol: String,
    pub name: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heard_as: Option<String>,
}

/// A thing symbol and where it was last seen.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThingMemory {
    pub symbol: String,
    pub kind: String,
    /// In the map frame; absent for a thing not seen yet.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub position: Option<[f64; 3]>,
    /// How far off that position may be (metres); absent when not seen.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spread: Option<f64>,
    /// How often it was recognised as its kind.
    #[serde(default)]
    pub votes: u32,
}

/// A plane symbol.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlaneMemory {
    pub symbol: String,
    pub furniture: String,
    pub height: f64,
    pub seen: bool,
}

/// An order still owed: who gave it, what they said, and the goal the parser made of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OrderMemory {
    pub id: u64,
    pub speaker: String,
    pub text: String,
    pub goal: String,
}

impl Memory {
    /// The memory in `path`; `None` when there is no such file. An error that
    /// [`DataError::is_unusable`] is a file there that is broken or not a memory.
    pub fn load(path: &Path) -> Result<Option<Memory>, DataError> {
        let text = match fs::read(path) {
            Ok(bytes) => bytes,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => return Err(DataError::io(&path.display().to_string(), &e)),
        };
        Memory::read(&text, path).map(Some)
    }

    /// Reads a memory from the bytes of the file at `path` (named in errors).
    pub fn read(bytes: &[u8], path: &Path) -> Result<Memory, DataError> {
        let file = path.display().to_string();
        let unreadable = |e: serde_json::Error| match DataError::syntax(
            &String::from_utf8_lossy(bytes),
            &file,
            &e,
        ) {
            DataError::Syntax {
                file,
                line,
                column,
                message,
            } => DataError::Syntax {
                file,
                line,
                column,
                message: format!("not a memory steward can read: {message}"),
            },
            other => other,
        };
        // Whether the file claims to be a memory at all, before its fields are checked,
        // so that another program's JSON is called foreign rather than broken.
        let value: serde_json::Value = serde_json::from_slice(bytes).map_err(unreadable)?;
        match value
            .get("steward_memory")
            .and_then(serde_json::Value::as_u64)
        {
            None => {
                return Err(DataError::version(
                    &file,
                    "not a steward memory (it has no \"steward_memory\" field)",
                ));
            }
            Some(v) if !u32::try_from(v).is_ok_and(|v| READS.contains(&v)) => {
                return Err(DataError::version(
                    &file,
                    format!(
                        "a steward memory of form {v}; this steward reads forms {} to {}",
                        READS.start(),
                        READS.end()
                    ),
                ));
            }
            Some(_) => {}
        }
        serde_json::from_slice(bytes).map_err(unreadable)
    }

    /// The file's text.
    pub fn to_json(&self) -> String {
        // A memory is plain data: numbers, strings and lists, which always serialize.
        let mut s = serde_json::to_string_pretty(self).unwrap_or_default();
        s.push('\n');
        s
    }

    /// Saves the memory to `path` atomically: a new file beside it, flushed, renamed over
    /// the old one, and the directory flushed so that the rename itself survives a crash.
    pub fn save(&self, path: &Path) -> Result<(), DataError> {
        save_atomically(path, self.to_json().as_bytes())
    }
}

/// Writes `bytes` to `path` so that a crash leaves the old file or the new one.
pub fn save_atomically(path: &Path, bytes: &[u8]) -> Result<(), DataError> {
    let io = |e: std::io::Error| DataError::io(&path.display().to_string(), &e);
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    fs::create_dir_all(&dir).map_err(io)?;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "memory".into());
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let written = (|| {
        let mut f = File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        fs::rename(&tmp, path)?;
        // The rename is in the directory: flush it too (where directories can be opened).
        if let Ok(d) = File::open(&dir) {
            let _ = d.sync_all();
        }
        Ok(())
    })();
    if written.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    written.map_err(io)
}

/// Removes the temporary files that saves killed halfway left beside the memory in
/// `path` (`.NAME.PID.tmp`): those of a process no longer alive, or older than the
/// memory itself. Returns how many were removed. A save in progress by a live steward
/// (a newer file of a live pid) is left alone.
pub fn remove_stale_temporaries(path: &Path) -> usize {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let Some(name) = path.file_name().map(|n| n.to_string_lossy().into_owned()) else {
        return 0;
    };
    let prefix = format!(".{name}.");
    let modified = |p: &Path| fs::metadata(p).and_then(|m| m.modified()).ok();
    let memory_time = modified(path);
    let Ok(entries) = fs::read_dir(&dir) else {
        return 0;
    };
    let mut removed = 0;
    for entry in entries.flatten() {
        let file = entry.file_name().to_string_lossy().into_owned();
        let Some(pid) = file
            .strip_prefix(&prefix)
            .and_then(|rest| rest.strip_suffix(".tmp"))
            .and_then(|pid| pid.parse::<u32>().ok())
        else {
            continue;
        };
        let tmp = entry.path();
        let older = matches!((modified(&tmp), memory_time), (Some(t), Some(m)) if t < m);
        let stale = pid != std::process::id() && (!alive(pid) || older);
        if stale && fs::remove_file(&tmp).is_ok() {
            removed += 1;
        }
    }
    removed
}

/// Whether a process of this id runs (where `/proc` says; elsewhere it is taken to).
fn alive(pid: u32) -> bool {
    let proc = Path::new("/proc");
    !proc.is_dir() || proc.join(pid.to_string()).exists()
}

/// Moves an unusable memory file out of the way, to `FILE.bad` (or `FILE.bad.2`, …, so
/// that no earlier one is overwritten), and says where it went.
pub fn keep_aside(path: &Path) -> Result<PathBuf, DataError> {
    let io = |e: std::io::Error| DataError::io(&path.display().to_string(), &e);
    let base = path.as_os_str().to_string_lossy().into_owned();
    let mut aside = PathBuf::from(format!("{base}.bad"));
    let mut n = 1;
    while aside.exists() {
        n += 1;
        aside = PathBuf::from(format!("{base}.bad.{n}"));
    }
    fs::rename(path, &aside).map_err(io)?;
    Ok(aside)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn memory() -> Memory {
        Memory {
            steward_memory: FORM,
            home: "paper".into(),
            beliefs: vec!["believeobjloc(pepsi1,endtable1).".into()],
            things: vec![ThingMemory {
                symbol: "pepsi1".into(),
                kind: "pepsi".into(),
                position: Some([1.0, 2.0, 0.6]),
                spread: Some(0.02),
                votes: 12,
            }],
            people: vec![],
            planes: vec![],
            orders: vec![OrderMemory {
                id: 1,
                speaker: "alice".into(),
                text: "bring me a pepsi".into(),
                goal: "obtained(O,alice), pepsi(O)".into(),
            }],
            next_order: 2,
            next_action: 5,
            running: Some(4),
            running_call: Some("fetch(pepsi1)".into()),
            answers: vec![],
            words: vec![WordMemory {
                word: "florp".into(),
                symbol: "pepsi".into(),
            }],
        }
    }

    fn dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("steward-memory-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn a_saved_memory_loads_as_it_was_and_leaves_no_temporary_file() {
        let d = dir("roundtrip");
        let path = d.join("m.json");
        assert!(Memory::load(&path).unwrap().is_none());
        memory().save(&path).unwrap();
        let mut second = memory();
        second.next_action = 9;
        second.save(&path).unwrap();
        assert_eq!(Memory::load(&path).unwrap(), Some(second));
        let names: Vec<_> = fs::read_dir(&d)
            .unwrap()
            .flatten()
            .map(|e| e.file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("m.json")]);
        fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn broken_and_foreign_files_are_told_apart() {
        let p = Path::new("m.json");
        let broken = Memory::read(b"{\"steward_memory\": 1, \"home\": ", p).unwrap_err();
        assert!(
            matches!(broken, DataError::Syntax { line: 1, .. }),
            "{broken}"
        );
        let foreign = Memory::read(b"{\"name\": \"a home\"}", p).unwrap_err();
        assert!(
            foreign.to_string().contains("not a steward memory"),
            "{foreign}"
        );
        let later = Memory::read(b"{\"steward_memory\": 7}", p).unwrap_err();
        assert!(later.to_string().contains("form 7"), "{later}");
        let mut text = memory().to_json();
        text = text.replace("\"next_order\"", "\"nxt_order\"");
        let wrong = Memory::read(text.as_bytes(), p).unwrap_err();
        assert!(wrong.to_string().contains("nxt_order"), "{wrong}");
        assert!(broken.is_unusable() && foreign.is_unusable());
    }

    /// Guards the memories written before words were kept: form 1, with no `words`,
    /// still reads, as a memory that taught no word.
    #[test]
    fn a_memory_of_form_1_reads_with_no_words() {
        let mut m = memory();
        m.words.clear();
        let text = m
            .to_json()
            .replace("\"steward_memory\": 2", "\"steward_memory\": 1");
        let read = Memory::read(text.as_bytes(), Path::new("m.json")).unwrap();
        assert_eq!(read.steward_memory, 1);
        assert!(read.words.is_empty());
        assert_eq!(read.beliefs, m.beliefs);
    }

    /// Guards the 159 `.mem.json.<pid>.tmp` files 200 kills during saves left behind:
    /// those of dead processes, and those older than the memory, go at start.
    #[test]
    fn stale_temporary_files_of_killed_saves_are_removed_at_start() {
        let d = dir("stale");
        let path = d.join("m.json");
        // No process has this id (above the kernel's pid limit).
        let dead = d.join(".m.json.4194999.tmp");
        fs::write(&dead, "half a memo").unwrap();
        // A live process's, older than the memory: a save that will never finish.
        let old_live = d.join(".m.json.1.tmp");
        fs::write(&old_live, "older").unwrap();
        std::thread::sleep(std::time::Duration::from_millis(20));
        memory().save(&path).unwrap();
        // A live process's, newer than the memory: a save in progress, kept.
        let mine = d.join(format!(".m.json.{}.tmp", std::process::id()));
        fs::write(&mine, "mine").unwrap();
        let other = d.join(".other.json.4194999.tmp");
        fs::write(&other, "another file's").unwrap();
        assert_eq!(remove_stale_temporaries(&path), 2);
        assert!(!dead.exists() && !old_live.exists());
        assert!(mine.exists() && other.exists());
        fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_file_kept_aside_never_overwrites_one_kept_before() {
        let d = dir("aside");
        let path = d.join("m.json");
        fs::write(&path, "first").unwrap();
        assert_eq!(keep_aside(&path).unwrap(), d.join("m.json.bad"));
        fs::write(&path, "second").unwrap();
        assert_eq!(keep_aside(&path).unwrap(), d.join("m.json.bad.2"));
        assert_eq!(fs::read_to_string(d.join("m.json.bad")).unwrap(), "first");
        assert!(!path.exists());
        fs::remove_dir_all(&d).unwrap();
    }
}
