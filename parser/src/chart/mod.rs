//! The CKY chart: every analysis of every span of the words, built bottom-up with the
//! grammar's enabled combinators, each analysis scored (see [`rule_cost`]), equal
//! analyses of a span merged, and each span's analyses cut to a beam.
//!
//! An analysis of a span is an [`Edge`]: a sign (category and beta-normal meaning), its
//! score and how it was made, so that the derivation can be shown.

mod cell;
mod key;

pub use key::merge_key;

use cell::Cell;

use crate::lexicon::Lexicon;
use steward_grammar::{Category, Rules, Sign, Term};

/// How many analyses a span keeps: the best by score. Bounds the work on any input.
pub const BEAM: usize = 48;

/// The cost of each rule in an analysis's score. Every lexical entry costs 1 plus its
/// own cost, so a multi-word entry beats the same words taken one by one; composition
/// and type raising cost 1 each, so the plainest derivation of a meaning wins.
/// Coordination costs the arity of what it coordinates (see [`coordination_cost`]).
pub fn rule_cost(rule: &str) -> u32 {
    match rule {
        ">" | "<" | "<&>" => 0,
        // An article the person did not say: dearer than a bare name or kind of the
        // lexicon ("dining table" as an answer), so that those keep their meaning.
        "*" => 2,
        _ => 1,
    }
}

/// Coordination of complete constituents is free; of functors, it costs one for each
/// argument they share, so "fetch a pepsi and deliver it to Alice" coordinates two
/// commands rather than two verbs waiting for "to Alice".
pub fn coordination_cost(result: &Category) -> u32 {
    u32::try_from(result.arity()).unwrap_or(u32::MAX)
}

/// Whether a category is a modifier, `X/X` or `X\X`.
pub fn is_modifier(c: &Category) -> bool {
    matches!(c, Category::Functor { result, arg, .. } if result == arg)
}

/// Whether an edge may be a conjunct. Not a conjunction; not a modifier (the
/// lexicon's modifiers, "please", "robot", a comma, mean nothing, and "robot, could
/// you" coordinated would say the command twice); not a noun phrase raised on its own
/// (coordinating "Alice" raised and "Bob" raised means what coordinating the noun
/// phrases means, and multiplies the chart). A raised place phrase may be: "go to the
/// kitchen and then to the dining room" is two goings. Coordinations are not raised
/// either: raising serves argument clusters ("Alice a coke and Bob a pepsi"), which are
/// composed.
fn coordinable(e: &Edge) -> bool {
    let raised_noun_phrase =
        matches!(e.origin, Origin::Raised { .. }) && raised_from(&e.sign.category) == Some("NP");
    !(e.sign.category.is_conj() || is_modifier(&e.sign.category) || raised_noun_phrase)
}

/// Eisner's normal form (1996): the result of a forward composition is never the
/// functor of a forward application or composition, nor that of a backward
/// composition the functor of a backward one. What such a derivation means, another
/// derivation of the same span means too (composition is associative), so the chart
/// keeps the same meanings with far fewer derivations of each: in a chain of GPSR
/// commands most of its work was making the same meaning again.
fn normal_form(rule: &str, left: &Edge, right: &Edge) -> bool {
    let made_by =
        |e: &Edge, by: &str| matches!(&e.origin, Origin::Binary { rule, .. } if *rule == by);
    match rule {
        ">" | ">B" => !made_by(left, ">B"),
        "<" | "<B" => !made_by(right, "<B"),
        _ => true,
    }
}

/// The base of `X` in a raised category `T\(T/X)` or `T/(T\X)`.
fn raised_from(c: &Category) -> Option<&str> {
    match c {
        Category::Functor { arg, .. } => match &**arg {
            Category::Functor { arg: x, .. } => x.base(),
            Category::Atom { .. } => None,
        },
        Category::Atom { .. } => None,
    }
}

/// How many combinations a parse may try: past it, the chart stops growing and the
/// sentence is refused as too complex, so that no input takes long. The longest
/// corpus sentence needs a few percent of it.
pub const WORK_LIMIT: usize = 400_000;

/// Where an edge is in the chart.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EdgeId {
    pub start: usize,
    pub end: usize,
    pub index: usize,
}

/// How an edge was made.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Origin {
    /// From the lexicon entry with this index.
    Lexical {
        entry: usize,
    },
    Binary {
        rule: &'static str,
        left: EdgeId,
        right: EdgeId,
    },
    Coordination {
        left: EdgeId,
        conj: EdgeId,
        right: EdgeId,
    },
    Raised {
        rule: &'static str,
        from: EdgeId,
    },
    /// A unary type change of an edge of the same span.
    Changed {
        from: EdgeId,
    },
}

/// One analysis of a span.
#[derive(Clone, Debug)]
pub struct Edge {
    pub sign: Sign<Term>,
    /// The meaning up to renaming of bound variables: analyses with the same category
    /// and key are one analysis.
    pub key: String,
    /// Lower is better.
    pub score: u32,
    pub origin: Origin,
}

/// The analyses of every span.
#[derive(Clone, Debug)]
pub struct Chart {
    len: usize,
    cells: Vec<Vec<Edge>>,
    /// Combinations tried.
    work: usize,
}

/// The type changes of a cell's edges (not of those a change made).
fn chart_changes(rules: &Rules<Term>, start: usize, end: usize, cell: &mut Cell) {
    if rules.changes.is_empty() {
        return;
    }
    let changed: Vec<(Sign<Term>, u32, Origin)> = cell
        .edges
        .iter()
        .enumerate()
        .filter(|(_, e)| !matches!(e.origin, Origin::Changed { .. }))
        .flat_map(|(index, e)| {
            rules.changes.iter().filter_map(move |c| {
                let sign = c.change(&e.sign)?;
                let from = EdgeId { start, end, index };
                Some((
                    sign,
                    e.score + rule_cost(c.name()),
                    Origin::Changed { from },
                ))
            })
        })
        .collect();
    for (sign, score, origin) in changed {
        cell.add(sign, score, origin);
    }
}

impl Chart {
    /// Parses the words. Spans are filled shortest first; in each, lexical entries,
    /// then binary rules over every split, then coordination, then (after the beam
    /// cut) the enabled type raisings.
    ///
    /// Type raising is tried only in a sentence with a conjunction: a raised argument
    /// that is not coordinated meets its functor by composition or application and
    /// means what plain application means, so without a conjunction it only doubles
    /// the work (the corpus test holds either way).
    pub fn parse(lexicon: &Lexicon, rules: &Rules<Term>, words: &[&str], beam: usize) -> Chart {
        // Each word's entries, looked up once: a span asks for those of its length.
        let entries: Vec<Vec<(usize, usize)>> = (0..words.len())
            .map(|start| lexicon.lookup_indices(words, start).collect())
            .collect();
        let has_conj = entries.iter().flatten().any(|&(_, i)| {
            lexicon
                .entries()
                .get(i)
                .is_some_and(|e| e.sign.category.is_conj())
        });
        let len = words.len();
        let mut chart = Chart {
            len,
            cells: vec![Vec::new(); len * (len + 1) / 2 + 1],
            work: 0,
        };
        for span in 1..=len {
            if chart.exhausted() {
                break;
            }
            for start in 0..=len - span {
                let end = start + span;
                let mut cell = Cell::new();
                for &(n, entry_index) in entries.get(start).into_iter().flatten() {
                    if n == span
                        && let Some(e) = lexicon.entries().get(entry_index)
                    {
                        cell.add(
                            e.sign.clone(),
                            1 + e.cost,
                            Origin::Lexical { entry: entry_index },
                        );
                    }
                }
                chart.binary(rules, start, end, &mut cell);
                if rules.coordination.is_some() {
                    chart.coordinate(rules, start, end, &mut cell);
                }
                cell.prune(beam);
                chart_changes(rules, start, end, &mut cell);
                let raise_from = if has_conj { cell.edges.len() } else { 0 };
                let raised: Vec<(Sign<Term>, u32, Origin)> = cell
                    .edges
                    .iter()
                    .take(raise_from)
                    .enumerate()
                    .filter(|(_, e)| !matches!(e.origin, Origin::Coordination { .. }))
                    .flat_map(|(index, e)| {
                        rules.raise(&e.sign).into_iter().map(move |(rule, sign)| {
                            let from = EdgeId { start, end, index };
                            (
                                sign,
                                e.score + rule_cost(rule),
                                Origin::Raised { rule, from },
                            )
                        })
                    })
                    .collect();
                for (sign, score, origin) in raised {
                    cell.add(sign, score, origin);
                }
                let i = chart.index(start, end);
                if let Some(slot) = chart.cells.get_mut(i) {
                    *slot = cell.edges;
                }
            }
        }
        chart
    }

    fn binary(&mut self, rules: &Rules<Term>, start: usize, end: usize, cell: &mut Cell) {
        for mid in start + 1..end {
            let pairs = self.cell(start, mid).len() * self.cell(mid, end).len();
            self.work += pairs;
            if self.exhausted() {
                return;
            }
            let (left, right) = (self.cell(start, mid), self.cell(mid, end));
            for (li, l) in left.iter().enumerate() {
                for (ri, r) in right.iter().enumerate() {
                    for binary in &rules.binary {
                        let rule = binary.name();
                        if !normal_form(rule, l, r) {
                            continue;
                        }
                        let Some(sign) = binary.combine(&l.sign, &r.sign) else {
                            continue;
                        };
                        let origin = Origin::Binary {
                            rule,
                            left: EdgeId {
                                start,
                                end: mid,
                                index: li,
                            },
                            right: EdgeId {
                                start: mid,
                                end,
                                index: ri,
                            },
                        };
                        cell.add(sign, l.score + r.score + rule_cost(rule), origin);
                    }
                }
            }
        }
    }

    fn coordinate(&mut self, rules: &Rules<Term>, start: usize, end: usize, cell: &mut Cell) {
        let Some(coordination) = rules.coordination else {
            return;
        };
        for k1 in start + 1..end {
            for k2 in k1 + 1..end {
                let conjs = self
                    .cell(k1, k2)
                    .iter()
                    .filter(|c| c.sign.category.is_conj())
                    .count();
                self.work += conjs * self.cell(start, k1).len() * self.cell(k2, end).len();
                if self.exhausted() {
                    return;
                }
                for (ci, c) in self.cell(k1, k2).iter().enumerate() {
                    if !c.sign.category.is_conj() {
                        continue;
                    }
                    for (li, l) in self.cell(start, k1).iter().enumerate() {
                        if !coordinable(l) {
                            continue;
                        }
                        for (ri, r) in self.cell(k2, end).iter().enumerate() {
                            if !coordinable(r) {
                                continue;
                            }
                            if let Some(sign) = coordination.combine(&l.sign, &c.sign, &r.sign) {
                                let origin = Origin::Coordination {
                                    left: EdgeId {
                                        start,
                                        end: k1,
                                        index: li,
                                    },
                                    conj: EdgeId {
                                        start: k1,
                                        end: k2,
                                        index: ci,
                                    },
                                    right: EdgeId {
                                        start: k2,
                                        end,
                                        index: ri,
                                    },
                                };
                                let score =
                                    l.score + c.score + r.score + coordination_cost(&sign.category);
                                cell.add(sign, score, origin);
                            }
                        }
                    }
                }
            }
        }
    }

    /// Whether the parse hit [`WORK_LIMIT`] and stopped: spans after that point have no
    /// analyses.
    pub fn exhausted(&self) -> bool {
        self.work > WORK_LIMIT
    }

    /// How many combinations the parse tried.
    pub fn work(&self) -> usize {
        self.work
    }

    /// The number of words.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there are no words.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Spans (start, end) with start < end <= len, laid out by start then end.
    fn index(&self, start: usize, end: usize) -> usize {
        // Row `s` holds the spans (s, s+1..=len): len - s of them; the rows before
        // `start` hold len + (len - 1) + ... + (len - start + 1) together. In closed
        // form, since the chart asks for a cell in its innermost loops.
        let before = start * self.len - start * start.saturating_sub(1) / 2;
        before + (end - start - 1)
    }

    /// The analyses of the span `start..end` (empty for a span that does not exist).
    pub fn cell(&self, start: usize, end: usize) -> &[Edge] {
        if start >= end || end > self.len {
            return &[];
        }
        self.cells
            .get(self.index(start, end))
            .map_or(&[], Vec::as_slice)
    }

    /// The edge with this id.
    pub fn edge(&self, id: EdgeId) -> Option<&Edge> {
        self.cell(id.start, id.end).get(id.index)
    }

    /// Every edge with its id, spans in order.
    pub fn edges(&self) -> impl Iterator<Item = (EdgeId, &Edge)> {
        (0..self.len).flat_map(move |start| {
            (start + 1..=self.len).flat_map(move |end| {
                self.cell(start, end)
                    .iter()
                    .enumerate()
                    .map(move |(index, e)| (EdgeId { start, end, index }, e))
            })
        })
    }
}
