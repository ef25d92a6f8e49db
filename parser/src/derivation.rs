//! A derivation from the chart, printed as an indented tree: each line a sign and the
//! rule that built it, down to the lexical entries with the words they cover and the
//! lexicon file and line they come from.
//!
//! ```text
//! S[imp] : bring(a(pepsi), me)  >
//!   S[imp]/NP : \x. bring(x, me)  >
//!     (S[imp]/NP)/NP : \r x. bring(x, r)  "bring"  verbs.lex:8
//!     NP[sg] : me  "me"  closed.lex:13
//!   NP[sg] : a(pepsi)  >
//!     NP[sg]/N[sg] : \n. a(n)  "a"  closed.lex:6
//!     N[sg] : pepsi  "pepsi"  nouns.lex:8 (pepsi)
//! ```

use crate::chart::{Chart, EdgeId, Origin};
use crate::lexicon::Lexicon;

/// The derivation of an edge, one line a node.
pub fn derivation(chart: &Chart, lexicon: &Lexicon, words: &[&str], id: EdgeId) -> Vec<String> {
    let mut out = Vec::new();
    walk(chart, lexicon, words, id, 0, &mut out);
    out
}

fn walk(
    chart: &Chart,
    lexicon: &Lexicon,
    words: &[&str],
    id: EdgeId,
    depth: usize,
    out: &mut Vec<String>,
) {
    let Some(edge) = chart.edge(id) else {
        return;
    };
    // A chart is a DAG of bounded depth (spans shrink downwards, a raised edge points
    // to an unraised one of its span); the guard is for a corrupt chart only.
    if depth > 4 * words.len() + 4 {
        return;
    }
    let indent = "  ".repeat(depth);
    let sign = format!("{}{} : {}", indent, edge.sign.category, edge.sign.semantics);
    match &edge.origin {
        Origin::Lexical { entry } => {
            let covered = words.get(id.start..id.end).unwrap_or(&[]).join(" ");
            let source = lexicon.entries().get(*entry).map_or(String::new(), |e| {
                let symbol = e
                    .source
                    .symbol
                    .as_ref()
                    .map_or(String::new(), |s| format!(" ({s})"));
                format!("{}:{}{symbol}", e.source.file, e.source.line)
            });
            out.push(format!("{sign}  \"{covered}\"  {source}"));
        }
        Origin::Binary { rule, left, right } => {
            out.push(format!("{sign}  {rule}"));
            walk(chart, lexicon, words, *left, depth + 1, out);
            walk(chart, lexicon, words, *right, depth + 1, out);
        }
        Origin::Coordination { left, conj, right } => {
            out.push(format!("{sign}  <&>"));
            for part in [left, conj, right] {
                walk(chart, lexicon, words, *part, depth + 1, out);
            }
        }
        Origin::Raised { rule, from } => {
            out.push(format!("{sign}  {rule}"));
            walk(chart, lexicon, words, *from, depth + 1, out);
        }
        Origin::Changed { from } => {
            out.push(format!("{sign}  *"));
            walk(chart, lexicon, words, *from, depth + 1, out);
        }
    }
}
