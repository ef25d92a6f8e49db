//! The fault schedule at run time: counting the runs each trigger matches, firing its
//! effects, and what each effect does to the simulated world.

use super::engine::{Forced, Mid, Seeing, SeeingWhat, Sim};
use super::schedule::{AnswerStyle, At, Effect, Rule, Sort, signature};
use super::world::Whereabouts;
use rand::Rng;
use steward_core::home::{Home, Point2};
use steward_core::robot::{ActionRequest, Heard};

/// The rules and how often each trigger has matched.
pub(super) struct Script {
    rules: Vec<Rule>,
    counts: Vec<u32>,
    fired: Vec<bool>,
}

impl Script {
    pub fn new(rules: Vec<Rule>) -> Script {
        let n = rules.len();
        Script {
            rules,
            counts: vec![0; n],
            fired: vec![false; n],
        }
    }

    /// The effects of the rules that fire at this moment of this action, in file order.
    pub fn on_action(
        &mut self,
        at: At,
        request: &ActionRequest,
        handovers: u32,
        home: &Home,
    ) -> Vec<Effect> {
        let mut effects = Vec::new();
        for (i, rule) in self.rules.iter().enumerate() {
            let t = &rule.when;
            let Some(action) = &t.action else { continue };
            if t.at != at || *action != request.call.name || handovers < t.after_handovers {
                continue;
            }
            if !args_match(&t.args, request, home) {
                continue;
            }
            self.counts[i] += 1;
            let due = if t.repeat {
                self.counts[i] >= t.nth
            } else {
                self.counts[i] == t.nth && !self.fired[i]
            };
            if due {
                self.fired[i] = true;
                effects.extend(rule.then.iter().cloned());
            }
        }
        effects
    }

    /// The effects of the rules that fire right after the `count`th handover.
    pub fn on_handover(&mut self, count: u32) -> Vec<Effect> {
        let mut effects = Vec::new();
        for (i, rule) in self.rules.iter().enumerate() {
            if rule.when.handovers == Some(count) && !self.fired[i] {
                self.fired[i] = true;
                effects.extend(rule.then.iter().cloned());
            }
        }
        effects
    }
}

/// Whether each pattern matches its argument: the argument itself, `*`, or for a thing,
/// the kind of the request's target (or the kind its symbol is an instance of).
fn args_match(patterns: &[String], request: &ActionRequest, home: &Home) -> bool {
    let sorts = signature(&request.call.name).unwrap_or(&[]);
    patterns.iter().enumerate().all(|(i, pattern)| {
        let Some(arg) = request.call.args.get(i) else {
            return false;
        };
        pattern == "*"
            || pattern == arg
            || (sorts.get(i) == Some(&Sort::Thing)
                && thing_kind(request, arg, home).as_deref() == Some(pattern))
    })
}

/// The kind of the thing an action is about: its target's, or else the kind whose
/// instance symbol the argument is (`pepsi1` is a pepsi).
pub(super) fn thing_kind(request: &ActionRequest, arg: &str, home: &Home) -> Option<String> {
    if let Some(t) = &request.target {
        return Some(t.kind.clone());
    }
    let stem = arg.trim_end_matches(|c: char| c.is_ascii_digit());
    home.kind(stem).map(|k| k.id.clone())
}

impl Sim {
    /// Does what an effect says; `action` is the triggering action's name, if any.
    pub(super) fn apply(&mut self, effect: Effect, action: Option<&str>) {
        match effect {
            Effect::Misname {
                kind,
                as_kind,
                on,
                until,
            } => self.seeing.push(Seeing {
                kind,
                on,
                until,
                what: SeeingWhat::Misname(as_kind),
            }),
            Effect::Miss { kind, on, until } => self.seeing.push(Seeing {
                kind,
                on,
                until,
                what: SeeingWhat::Miss,
            }),
            Effect::Hide {
                kind,
                range,
                on,
                until,
            } => self.seeing.push(Seeing {
                kind,
                on,
                until,
                what: SeeingWhat::Hide(range),
            }),
            Effect::FailGrasp { report, reason } => self.armed.grasp = Some((report, reason)),
            Effect::Hit { reason, stuck } => self.armed.hit = Some((reason, stuck)),
            Effect::Slip { kind } => self.arm_slip(kind),
            Effect::Move {
                object,
                kind,
                from,
                to,
                offset,
                plane,
            } => self.scripted_move(object, kind, from, to, offset, plane),
            Effect::Answer {
                person,
                text,
                style,
                furniture,
            } => self.arm_answer(person, text, style, furniture),
            Effect::Stand { at, side, once } => self.armed.stand.push((at, side, once)),
            Effect::Fail {
                reason,
                action: named,
            } => match named.or(action.map(str::to_string)) {
                Some(a) => self.armed.fail.push((a, reason)),
                None => self.note(format!("fail: no action to fail ({reason})")),
            },
            Effect::Silent {
                action: named,
                ignore_cancel,
            } => match named.or(action.map(str::to_string)) {
                Some(a) => self.armed.silent.push((a, ignore_cancel)),
                None => self.note("silent: no action to keep silent".into()),
            },
            Effect::Say { person, text } => self.out.push(super::engine::Output::Heard(Heard {
                speaker: Some(person),
                text,
            })),
            Effect::Unstick {} => self.world.robot.arm_stuck = false,
            Effect::MovePerson { person, pose } => {
                if let Some(p) = self.world.people.iter_mut().find(|p| p.id == person) {
                    p.pose = pose;
                }
            }
        }
    }

    /// A slip armed while already driving (with something in the basket) happens on
    /// this drive; otherwise on the next.
    fn arm_slip(&mut self, kind: Option<String>) {
        let driving = self
            .running
            .as_ref()
            .is_some_and(|r| r.request.call.name == "moveto");
        if driving && !self.world.robot.basket.is_empty() {
            if let Some(r) = &mut self.running {
                r.events.push((r.duration * 0.5, Mid::Slip(kind)));
                r.events.sort_by(|a, b| a.0.total_cmp(&b.0));
            }
        } else {
            self.armed.slip = Some(kind);
        }
    }

    /// A forced answer, its text or its style, waits for the next person asked where a
    /// thing is (`person` alone, if given); one with neither is no answer.
    fn arm_answer(
        &mut self,
        person: Option<String>,
        text: Option<String>,
        style: Option<AnswerStyle>,
        furniture: Option<String>,
    ) {
        let forced = match (text, style) {
            (Some(t), _) => Forced::Text(t),
            (None, Some(s)) => Forced::Style(s, furniture),
            (None, None) => return,
        };
        self.armed.answers.push((person, forced));
    }

    /// A scheduled `move`: the first thing that fits (the object, or one of the kind, on
    /// `from` if given, else on any furniture or the floor) goes to `to`; none, a note.
    fn scripted_move(
        &mut self,
        object: Option<String>,
        kind: Option<String>,
        from: Option<String>,
        to: String,
        offset: Option<Point2>,
        plane: Option<usize>,
    ) {
        let found = self.world.objects.iter().position(|o| {
            let on_from = match (&o.location, &from) {
                (Whereabouts::On { furniture, .. }, Some(f)) => furniture == f,
                (Whereabouts::On { .. } | Whereabouts::Floor { .. }, None) => true,
                _ => false,
            };
            on_from
                && (object.as_deref() == Some(o.id.as_str())
                    || kind.as_deref() == Some(o.kind.as_str()))
        });
        match found {
            Some(i) => self.place_object(i, &to, offset, plane),
            None => self.note(format!(
                "move: no {} {}to move to {to}",
                object.or(kind).unwrap_or_default(),
                from.map(|f| format!("on {f} ")).unwrap_or_default()
            )),
        }
    }

    /// Puts thing `i` on furniture `to`: at `offset` if given, else at the first free
    /// spot near its middle; on `plane`, else the highest.
    pub(super) fn place_object(
        &mut self,
        i: usize,
        to: &str,
        offset: Option<Point2>,
        plane: Option<usize>,
    ) {
        let Some(f) = self.home.furniture(to).cloned() else {
            return;
        };
        let plane = plane.unwrap_or(f.planes.len().saturating_sub(1));
        let offset = offset.unwrap_or_else(|| self.free_spot(&f.id, &f.size));
        self.world.objects[i].location = Whereabouts::On {
            furniture: f.id.clone(),
            plane,
            offset,
        };
    }

    fn free_spot(&self, furniture: &str, size: &Point2) -> Point2 {
        let taken: Vec<Point2> = self
            .world
            .objects
            .iter()
            .filter_map(|o| match &o.location {
                Whereabouts::On {
                    furniture: f,
                    offset,
                    ..
                } if f == furniture => Some(*offset),
                _ => None,
            })
            .collect();
        let (hx, hy) = (size.x / 2.0 - 0.06, size.y / 2.0 - 0.06);
        let candidates = [
            (0.0, 0.0),
            (0.15, 0.0),
            (-0.15, 0.0),
            (0.0, 0.12),
            (0.0, -0.12),
            (0.15, 0.12),
            (-0.15, -0.12),
        ];
        candidates
            .iter()
            .map(|(x, y)| Point2 {
                x: f64::clamp(*x, -hx.max(0.0), hx.max(0.0)),
                y: f64::clamp(*y, -hy.max(0.0), hy.max(0.0)),
            })
            .find(|c| {
                taken
                    .iter()
                    .all(|t| ((t.x - c.x).powi(2) + (t.y - c.y).powi(2)).sqrt() > 0.1)
            })
            .unwrap_or(Point2 { x: 0.0, y: 0.0 })
    }

    /// A person moves some thing on furniture to another piece of furniture, at random.
    pub(super) fn move_random(&mut self) {
        let on: Vec<usize> = (0..self.world.objects.len())
            .filter(|&i| matches!(self.world.objects[i].location, Whereabouts::On { .. }))
            .collect();
        if on.is_empty() || self.home.placements().count() < 2 {
            return;
        }
        let i = on[self.rng_faults.random_range(0..on.len())];
        let Whereabouts::On {
            furniture: from, ..
        } = self.world.objects[i].location.clone()
        else {
            return;
        };
        let others: Vec<String> = self
            .home
            .placements()
            .filter(|f| f.id != from)
            .map(|f| f.id.clone())
            .collect();
        let to = others[self.rng_faults.random_range(0..others.len())].clone();
        let Some(f) = self.home.furniture(&to).cloned() else {
            return;
        };
        let margin = 0.08;
        let (hx, hy) = (
            (f.size.x / 2.0 - margin).max(0.0),
            (f.size.y / 2.0 - margin).max(0.0),
        );
        let offset = Point2 {
            x: self.rng_faults.random_range(-hx..=hx),
            y: self.rng_faults.random_range(-hy..=hy),
        };
        let id = self.world.objects[i].id.clone();
        self.note(format!("a person moved {id} from {from} to {to}"));
        self.place_object(i, &to, Some(offset), None);
    }

    /// The last thing in the basket (of `kind`, if given) falls out onto the floor.
    pub(super) fn slip(&mut self, kind: Option<&str>) {
        let basket = &self.world.robot.basket;
        let Some(pos) = basket.iter().rposition(|id| {
            kind.is_none_or(|k| {
                self.world
                    .objects
                    .iter()
                    .any(|o| &o.id == id && o.kind == k)
            })
        }) else {
            return;
        };
        let id = self.world.robot.basket.remove(pos);
        let base = self.base();
        let behind = base * nalgebra::Point2::new(-0.3, 0.0);
        if let Some(i) = self.object_index(&id) {
            self.world.objects[i].location = Whereabouts::Floor {
                x: behind.x,
                y: behind.y,
            };
        }
        self.world.robot.fallen.push(id.clone());
        self.note(format!("{id} slipped out of the basket"));
    }
}
