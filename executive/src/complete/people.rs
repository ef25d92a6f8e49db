//! What an action's result says of people: whom a look showed where, who answered to
//! a name, who was lost on a walk; and, when every site is ruled out for someone, that
//! people move.

use crate::Executive;
use crate::roles::{ActionRole, FluentRole};
use steward_core::robot::{ActionCall, Outcome as ActOutcome, Percept};
use steward_reasoner::asp::Term;
use steward_reasoner::state::State;

/// A state in which the people that `facts` say something of may be anywhere again:
/// what ruled out their sites (where they are, `personat`) forgotten, and every site not
/// yet looked at. The people, by symbol; none when the facts are of nobody.
pub(crate) fn people_move(
    before: &State,
    facts: &State,
    roles: &crate::roles::Roles,
) -> (State, Vec<String>) {
    let of_person = |c: &Term| {
        (roles.plays(c, FluentRole::PersonAt) || roles.plays(c, FluentRole::BelievedPersonAt))
            .then(|| c.args().first().map(Term::to_string))
            .flatten()
    };
    let mut who: Vec<String> = facts
        .values()
        .map(|(c, _)| c)
        .chain(facts.exclusions().map(|(c, _)| c))
        .filter_map(of_person)
        .collect();
    who.sort();
    who.dedup();
    let moved = |c: &Term| {
        roles.plays(c, FluentRole::PersonAt)
            && c.args()
                .first()
                .is_some_and(|p| who.contains(&p.to_string()))
    };
    let mut open = State::new();
    for (c, v) in before.values() {
        if moved(c) {
            continue;
        }
        if roles.plays(c, FluentRole::LookedAt) && !who.is_empty() {
            open.set(c.clone(), Term::sym("false"));
        } else {
            open.set(c.clone(), v.clone());
        }
    }
    for (c, v) in before.exclusions().filter(|(c, _)| !moved(c)) {
        open.exclude(c.clone(), v.clone());
    }
    (open, who)
}

impl Executive {
    /// What an action's result says of people: whom a look at a site showed, who
    /// answered to a name; and, for a search by name that found nobody, that the person
    /// is not there.
    pub(super) fn people_in(
        &mut self,
        call: &ActionCall,
        report: &steward_core::robot::ActionReport,
        from: Option<&str>,
        obs: &mut crate::observe::Observed,
    ) {
        use crate::observe_people::met;
        let role = self.roles.role_of(&call.name);
        let arg = call.args.first().map(String::as_str).unwrap_or_default();
        let facts = match (role, &report.percept, &report.met) {
            (Some(ActionRole::LookForPeople), Some(p), _) => {
                self.looked_for_people(p, arg, &mut obs.seen)
            }
            (Some(ActionRole::Meet | ActionRole::AskName), _, Some(m)) => met(
                m,
                arg,
                from,
                report.percept.as_ref(),
                &self.state,
                &self.home,
                &self.roles,
                &mut self.people,
            ),
            (Some(ActionRole::Meet), _, None) if report.outcome != ActOutcome::Succeeded => {
                self.not_answered(arg, from)
            }
            (Some(ActionRole::Follow | ActionRole::Guide), _, _)
                if report.outcome != ActOutcome::Succeeded =>
            {
                self.lost(arg)
            }
            _ => return,
        };
        for (c, v) in facts.values() {
            obs.facts.set(c.clone(), v.clone());
        }
        for (c, v) in facts.exclusions() {
            obs.facts.exclude(c.clone(), v.clone());
        }
        self.remake_domain();
    }

    /// What a deliberate look for people at `site` showed of them; lines for people to
    /// read go to `seen`.
    fn looked_for_people(&mut self, p: &Percept, site: &str, seen: &mut Vec<String>) -> State {
        use crate::observe_people::{looked, saw_nobody, unsure};
        // A look unsure of someone it saw, or that saw nobody at all, is made
        // again, once a site an order: what it read of people may be wrong (a
        // miscount, a wrong pose), and a person may have been missed. Nothing
        // of what it showed of people is taken then: the second look says it.
        let doubt = if unsure(p) {
            Some("unsure of someone")
        } else if saw_nobody(p) {
            Some("I saw nobody")
        } else {
            None
        };
        let again = doubt.is_some()
            && self
                .current
                .as_mut()
                .is_some_and(|c| c.order.relooked.insert(site.to_string()));
        let all_looks = self
            .roles
            .fluent(FluentRole::BelievedLooks)
            .and_then(|n| self.description.constant(n, 2))
            .map(|c| self.description.objects(c.args[1]))
            .unwrap_or_default();
        let f = looked(
            p,
            site,
            &self.state,
            &self.home,
            &self.roles,
            &mut self.people,
            &all_looks,
            seen,
        );
        match (again, doubt, self.roles.term(FluentRole::LookedAt, &[site])) {
            (true, Some(why), Some(c)) => {
                seen.push(format!("{why} at {site}: I look again"));
                self.to_look_again(&f, c)
            }
            _ => f,
        }
    }

    /// Of what a doubtful look `f` showed, only that it did not see people: no belief
    /// of them from it (where the laws would say it saw someone, it did not), and
    /// nothing ruled out of where they are; and the site, `looked_at`, not looked at.
    fn to_look_again(&self, f: &State, looked_at: Term) -> State {
        let mut f: State = f
            .values()
            .filter(|(c, v)| {
                v.name() == Some("false")
                    && (self.roles.plays(c, FluentRole::BelievedPersonAt)
                        || self.roles.plays(c, FluentRole::Observed))
            })
            .fold(State::new(), |mut s, (c, v)| {
                s.set(c.clone(), v.clone());
                s
            });
        f.set(looked_at, Term::sym("false"));
        f
    }

    /// Asked around and the person did not answer: not there.
    /// (Called in a room, nobody answered from any of its places either.)
    fn not_answered(&self, who: &str, from: Option<&str>) -> State {
        let mut f = State::new();
        let spots = |s: &str| {
            let within = self.home.locations.iter().filter(|l| l.room == s);
            std::iter::once(s.to_string())
                .chain(within.map(|l| l.id.clone()))
                .collect::<Vec<_>>()
        };
        for s in from.map(spots).unwrap_or_default() {
            if let Some(c) = self.roles.term(FluentRole::BelievedPersonAt, &[who, &s]) {
                f.set(c, Term::sym("false"));
            }
            if let Some(c) = self.roles.term(FluentRole::PersonAt, &[who]) {
                f.exclude(c, Term::sym(s));
            }
        }
        f
    }

    /// A person the robot walked with and lost (it lost sight of them, or they stopped
    /// following): they are not where the robot believed them, and the looks before
    /// are out of date, so that a plan looks for them again, anywhere (`forget_where`
    /// then leaves where they are open).
    fn lost(&self, who: &str) -> State {
        let mut f = State::new();
        for (c, v) in self.state.values() {
            let believed = self.roles.plays(c, FluentRole::BelievedPersonAt)
                && v.name() == Some("true")
                && c.args().first().is_some_and(|p| p.to_string() == who);
            let looked = self.roles.plays(c, FluentRole::LookedAt) && v.name() == Some("true");
            if believed || looked {
                f.set(c.clone(), Term::sym("false"));
            }
        }
        f
    }

    /// After a walk with a person failed: where they are is open again.
    pub(super) fn forget_where(&mut self, call: &ActionCall) {
        let walked = matches!(
            self.roles.role_of(&call.name),
            Some(ActionRole::Follow | ActionRole::Guide)
        );
        if let (true, Some(who)) = (walked, call.args.first())
            && let Some(c) = self.roles.term(FluentRole::PersonAt, &[who])
        {
            self.state.forget(&c);
        }
    }
}
