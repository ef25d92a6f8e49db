//! Taking orders and being told things: a goal from the parser becomes an order, with
//! the thing and person symbols it needs, and facts a person tells become beliefs.

use super::*;

impl Executive {
    /// Takes an order: the goal as the parser gives it (typed rules in the roles' own
    /// words), who gave it, and what they said. It is served now, or after the orders
    /// before it.
    pub fn order(
        &mut self,
        goal: &[asp::Rule],
        speaker: &str,
        text: &str,
    ) -> Result<u64, ExecError> {
        let rename = |n: &str| self.roles.rename(n);
        let parsed = Goal::from_rules(goal, &self.description, &rename).map_err(ExecError::Goal)?;
        self.take_order(parsed, speaker, text)
    }

    /// Takes an order whose goal is ASP text: one written by hand, or read back from the
    /// memory file.
    pub fn order_text(
        &mut self,
        goal_asp: &str,
        speaker: &str,
        text: &str,
    ) -> Result<u64, ExecError> {
        let rename = |n: &str| self.roles.rename(n);
        let parsed =
            Goal::parse_named(goal_asp, &self.description, &rename).map_err(ExecError::Goal)?;
        self.take_order(parsed, speaker, text)
    }

    fn take_order(&mut self, goal: Goal, speaker: &str, text: &str) -> Result<u64, ExecError> {
        self.locate_speaker(speaker);
        let id = self.next_order;
        let order = self.make_order(id, goal, speaker, text)?;
        self.next_order += 1;
        let ahead = self.orders.len() + usize::from(self.current.is_some());
        self.orders.push_back(order);
        if ahead > 0 {
            self.notes.push(Note::Queued {
                order: id,
                speaker: speaker.to_string(),
                ahead,
            });
        }
        self.advance();
        Ok(id)
    }

    /// The person giving an order is where the robot hears them, if the robot knows of
    /// nowhere else they are: so it can come back to them ("bring it to me").
    fn locate_speaker(&mut self, speaker: &str) {
        let Some(believed) = self.roles.fluent(FluentRole::BelievedPersonAt) else {
            return;
        };
        if self.home.person(speaker).is_none() {
            return;
        }
        let known = self.state.values().any(|(c, v)| {
            c.name() == Some(believed)
                && v.name() == Some("true")
                && c.args().first().is_some_and(|p| p.to_string() == speaker)
        });
        let here = self
            .state
            .get(&self.roles.robot_at())
            .map(ToString::to_string)
            .filter(|p| self.home.room(p).is_some() || self.home.location(p).is_some())
            .unwrap_or_else(|| self.home.robot.start.clone());
        if known {
            return;
        }
        let mut facts = State::new();
        if let Some(c) = self
            .roles
            .term(FluentRole::BelievedPersonAt, &[speaker, &here])
        {
            facts.set(c, asp::Term::sym("true"));
        }
        let line = format!("{speaker} is at {here}");
        self.learn(&facts, vec![line]);
    }

    /// The order `id` for a goal, with what the executive adds to every order, and the
    /// things it needs.
    pub(crate) fn make_order(
        &mut self,
        id: u64,
        asked: Goal,
        speaker: &str,
        text: &str,
    ) -> Result<Order, ExecError> {
        let asked_for = asked.text.clone();
        let mut goal = asked;
        // As in the paper, the robot asks the person it serves where things are; when
        // they do not know, it searches.
        if let Some(ask) = self.roles.action(ActionRole::AskWhere)
            && self.home.person(speaker).is_some()
        {
            let (o, p, t) = (
                asp::Term::var("O"),
                asp::Term::var("P"),
                asp::Term::var("T"),
            );
            let only_the_speaker = asp::Rule {
                head: asp::Head::None,
                body: vec![
                    asp::BodyLit::Pos(asp::Atom::new(ask, vec![o, p.clone(), t])),
                    asp::BodyLit::Cmp(asp::CompareOp::Ne, p, asp::Term::sym(speaker)),
                ],
            };
            let rename = |n: &str| self.roles.rename(n);
            let rule = Goal::rule_from(&only_the_speaker, &self.description, &rename)
                .map_err(ExecError::Goal)?;
            goal.rules.push(rule);
            goal.text = format!("{}\n{only_the_speaker}", goal.text);
        }
        new_deliveries(&mut goal, &self.description, &self.roles);
        self.ensure_instances(&goal);
        Ok(Order {
            id,
            speaker: speaker.to_string(),
            text: text.to_string(),
            asked_for,
            goal_text: goal.text.clone(),
            goal,
            replans: 0,
            reasons: Vec::new(),
            stopped: None,
            slipped: false,
            relooked: BTreeSet::new(),
            looked_again: 0,
            last_failure: None,
            failures: Vec::new(),
            resumed: false,
        })
    }

    /// Makes sure every kind the goal asks for has a thing that was not handed over
    /// already: if each was, a new one, not seen yet, which the robot can ask about or
    /// search for.
    pub(crate) fn ensure_instances(&mut self, goal: &Goal) {
        let mut kinds = Vec::new();
        // A person described, not named: some guest not seen yet may be them.
        let guest = self.description.sort(steward_reasoner::focus::GUEST);
        // One guest for each person the goal describes ("tell the pose of the person at
        // the couch to the person at the exit" describes two).
        let guests_wanted = guest.map_or(0, |g| described_people(goal, &self.description, g));
        for s in sort_per_variable(goal) {
            if guest.is_some_and(|g| self.description.is_subsort(g, s)) {
                continue;
            }
            let name = self.description.sorts[s].name.clone();
            if self.home.kind(&name).is_some() {
                kinds.push(name);
            } else {
                kinds.extend(
                    self.home
                        .kinds
                        .iter()
                        .filter(|k| k.category == name)
                        .map(|k| k.id.clone()),
                );
            }
        }
        let mut made = false;
        while self.people.unseen().count() < guests_wanted {
            self.people.fresh();
            made = true;
        }
        // As many things of a kind as the goal has variables of it: "two cokes" plans
        // with two, the second a hypothetical one if the robot knows of one only.
        let mut wanted: Vec<(String, usize)> = Vec::new();
        for kind in kinds {
            match wanted.iter_mut().find(|(k, _)| *k == kind) {
                Some((_, n)) => *n += 1,
                None => wanted.push((kind, 1)),
            }
        }
        for (kind, n) in wanted {
            let given = |t: &str| {
                self.state.values().any(|(c, v)| {
                    self.roles.plays(c, FluentRole::Located)
                        && c.args().first().is_some_and(|a| a.to_string() == t)
                        && self.home.person(&v.to_string()).is_some()
                })
            };
            let mut left = self
                .symbols
                .of_kind(&kind)
                .filter(|t| !given(&t.symbol))
                .count();
            while left < n {
                self.symbols.fresh(&kind);
                left += 1;
                made = true;
            }
        }
        if made {
            self.remake_domain();
        }
    }

    /// Takes what a person told the robot, as the parser gives it (typed facts in the
    /// roles' own words). When the robot waits for this person's answer, this is the
    /// answer; otherwise it is news.
    pub fn tell(&mut self, facts: &[asp::Fact], speaker: &str) -> Result<(), ExecError> {
        let rename = |n: &str| self.roles.rename(n);
        let facts = facts_from(facts, &self.description, &rename).map_err(ExecError::Facts)?;
        self.take_facts(&facts, speaker)
    }

    /// Takes facts written as ASP text (by hand, or in a test).
    pub fn tell_text(&mut self, facts_asp: &str, speaker: &str) -> Result<(), ExecError> {
        let rename = |n: &str| self.roles.rename(n);
        let facts =
            parse_facts_named(facts_asp, &self.description, &rename).map_err(ExecError::Facts)?;
        self.take_facts(&facts, speaker)
    }

    fn take_facts(
        &mut self,
        facts: &[steward_reasoner::goal::Fact],
        speaker: &str,
    ) -> Result<(), ExecError> {
        let mut told = State::new();
        for f in facts {
            told.apply(&self.description, f);
        }
        let waiting = self
            .current
            .as_mut()
            .and_then(|c| c.running.as_mut())
            .filter(|r| r.answer.is_none() && r.asked.as_ref().is_some_and(|(p, _)| p == speaker));
        match waiting {
            Some(r) => {
                r.answer = Some(told);
                if r.report.is_some() {
                    self.complete_step();
                }
            }
            None => match self.fits(&told, &BTreeSet::new()) {
                Ok(false) => self.set_aside(speaker, &told),
                _ => {
                    let learned = told.values().map(|(c, v)| show(c, v)).collect();
                    self.learn(&told, learned);
                }
            },
        }
        self.advance();
        Ok(())
    }
}

/// The sort of each variable the goal's sort atoms name, once a variable: `coke(O),
/// coke(O1)` is coke twice.
fn sort_per_variable(goal: &Goal) -> Vec<usize> {
    use steward_reasoner::goal::GoalLit;
    let mut seen: Vec<(usize, &steward_reasoner::asp::Term)> = Vec::new();
    for r in &goal.rules {
        for l in &r.body {
            if let GoalLit::Sort {
                sort,
                term,
                negated: false,
            } = l
                && !seen.contains(&(*sort, term))
            {
                seen.push((*sort, term));
            }
        }
    }
    seen.into_iter().map(|(s, _)| s).collect()
}

/// An order for a drink wants a new one: what the person obtained before does not count.
/// Every `obtained(O,P)` the goal asks for at the end must not have held at the start.
fn new_deliveries(goal: &mut Goal, d: &Description, roles: &Roles) {
    let Some(obtained) = roles.fluent(FluentRole::Obtained) else {
        return;
    };
    use steward_reasoner::goal::{GoalLit, Step};
    for rule in goal.rules.iter_mut().filter(|r| r.head.is_some()) {
        let extra: Vec<GoalLit> = rule
            .body
            .iter()
            .filter_map(|l| match l {
                GoalLit::Fluent {
                    holds,
                    step: Step::End,
                    negated: false,
                } if d.constants[holds.constant].name == obtained && holds.equal => {
                    Some(GoalLit::Fluent {
                        holds: holds.clone(),
                        step: Step::At(0),
                        negated: true,
                    })
                }
                _ => None,
            })
            .collect();
        rule.body.extend(extra);
    }
}

/// How many people a goal describes without naming them: its variables of a sort that
/// holds the guests (`person(P), person(P1)`: two).
fn described_people(goal: &Goal, d: &steward_reasoner::bc::Description, guest: usize) -> usize {
    let mut vars = std::collections::BTreeSet::new();
    for r in &goal.rules {
        for l in &r.body {
            if let steward_reasoner::goal::GoalLit::Sort {
                sort,
                term,
                negated: false,
            } = l
                && d.is_subsort(guest, *sort)
            {
                vars.insert(term.to_string());
            }
        }
    }
    vars.len()
}
