//! The judge on people: gone up to, met, told (the value reported against the truth),
//! questioned, followed and guided.

use super::{Judge, Judged, Who};
use crate::sim::world::Told;
use steward_core::world::{PersonTruth, look_term};

impl Judge<'_> {
    pub(super) fn faced(&self, who: &Who) -> Judged {
        let whom = self.who(who);
        Judged::when(
            self.end.record.faced.iter().any(|f| whom.contains(f)),
            || format!("the robot never went up to {}", Self::shown(who)),
        )
    }

    pub(super) fn met(&self, who: &Who) -> Judged {
        let whom = self.who(who);
        Judged::when(
            self.end.record.met.iter().any(|m| whom.contains(&m.person)),
            || format!("the robot never met {}", Self::shown(who)),
        )
    }

    /// Whether someone `who` may be was told by `action`, and the telling passes `check`.
    pub(super) fn told(
        &self,
        who: &Who,
        action: &str,
        check: impl Fn(&Told) -> Result<(), String>,
    ) -> Judged {
        let whom = self.who(who);
        let to_them: Vec<&Told> = self
            .end
            .record
            .told
            .iter()
            .filter(|t| t.action == action && whom.contains(&t.person))
            .collect();
        if to_them.is_empty() {
            let elsewhere = self.end.record.told.iter().find(|t| t.action == action);
            return Judged::no(match elsewhere {
                Some(t) => format!(
                    "{action} was told to {}, not {}",
                    t.person,
                    Self::shown(who)
                ),
                None => format!("nobody was told anything by {action}"),
            });
        }
        let errors: Vec<String> = to_them.iter().filter_map(|t| check(t).err()).collect();
        if errors.len() < to_them.len() {
            return Judged::yes();
        }
        // The telling about the thing asked says more than one about something else.
        let why = errors
            .iter()
            .find(|e| !e.starts_with("told of"))
            .or(errors.first())
            .cloned()
            .unwrap_or_default();
        Judged::no(why)
    }

    /// A telling about `about` (its arguments after the person told, as the laws'
    /// words) whose reported value is one of `right`.
    pub(super) fn reported(
        &self,
        to: &Who,
        action: &str,
        about: &[&str],
        right: &[String],
        truth: &str,
    ) -> Judged {
        self.told(to, action, |t| {
            let asked: Vec<String> = about.iter().map(|a| look_term(a)).collect();
            let said_of: Vec<String> = t
                .args
                .iter()
                .skip(1)
                .take(about.len())
                .map(|a| look_term(a))
                .collect();
            if asked != said_of {
                return Err(format!(
                    "told of {} instead of {}",
                    said_of.join(" "),
                    asked.join(" ")
                ));
            }
            let said = t.report.as_deref().map(look_term);
            if said
                .as_ref()
                .is_some_and(|s| right.iter().any(|r| look_term(r) == *s))
            {
                Ok(())
            } else {
                Err(format!(
                    "reported {} but the truth is {truth}",
                    t.report.as_deref().unwrap_or("nothing")
                ))
            }
        })
    }

    pub(super) fn tell_info(&self, info: &str, about: &Who, to: &Who) -> Judged {
        let values: Vec<String> = self
            .who(about)
            .iter()
            .filter_map(|id| self.before.people.iter().find(|p| p.id == *id))
            .flat_map(|p| self.info(info, p))
            .collect();
        if values.is_empty() {
            return Judged::no(format!("{} has no {info} to tell", Self::shown(about)));
        }
        self.reported(to, "tellinfo", &[info], &values, &values.join(" or "))
    }

    /// The true values of a person's name, pose or gesture.
    pub(super) fn info(&self, info: &str, p: &PersonTruth) -> Vec<String> {
        match info {
            "name" => {
                let mut names: Vec<String> = p.name.iter().cloned().collect();
                if let Some(k) = self.home.person(&p.id) {
                    names.extend(k.names.iter().cloned());
                    names.push(k.id.clone());
                }
                names
            }
            "pose" => p.posture.iter().cloned().collect(),
            _ => p.gesture.iter().cloned().collect(),
        }
    }

    pub(super) fn answered(&self, who: &Who) -> Judged {
        let whom = self.who(who);
        let asked: Vec<_> = self
            .end
            .record
            .questions
            .iter()
            .filter(|q| whom.contains(&q.person))
            .collect();
        if asked.iter().any(|q| q.right) {
            return Judged::yes();
        }
        Judged::no(match asked.first() {
            Some(q) => format!(
                "{} asked \"{}\" and was answered {}",
                Self::shown(who),
                q.question,
                q.answer
                    .as_deref()
                    .map_or("nothing".into(), |a| format!("\"{a}\""))
            ),
            None => format!("{} asked no question", Self::shown(who)),
        })
    }

    pub(super) fn walked(&self, who: &Who, guide: bool, to: Option<&str>) -> Judged {
        let whom = self.who(who);
        let verb = if guide { "guided" } else { "followed" };
        let walks: Vec<_> = self
            .end
            .record
            .walks
            .iter()
            .filter(|w| w.guide == guide && whom.contains(&w.person))
            .collect();
        if walks.is_empty() {
            return Judged::no(format!("{} was not {verb}", Self::shown(who)));
        }
        let arrived = walks.iter().any(|w| match to {
            None => w.to.is_none(),
            Some(site) => self
                .end
                .person(&w.person)
                .is_some_and(|p| self.at_pose(&p.pose, site)),
        });
        Judged::when(arrived, || match to {
            Some(site) => format!("{} did not end at {site}", Self::shown(who)),
            None => format!("{} was not {verb} until they stopped", Self::shown(who)),
        })
    }
}
