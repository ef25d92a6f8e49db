//! The simulated people's answers to "where is X?": precise ("on the end table"),
//! vague ("in the dining room"), wrong (another piece of furniture) or "I don't know",
//! by the configured odds, or as the schedule forces; or, as a schedule may force,
//! nothing at all.

use super::engine::{Forced, Sim};
use super::locate::first;
use super::schedule::AnswerStyle;
use super::world::Whereabouts;
use rand::Rng;

pub(super) fn answer(sim: &mut Sim, kind: &str, forced: Option<Forced>) -> Option<String> {
    let style = match forced {
        Some(Forced::Text(text)) => return Some(text),
        Some(Forced::Style(AnswerStyle::Silent, _)) => return None,
        Some(Forced::Style(style, furniture)) => (style, furniture),
        None => (random_style(sim), None),
    };
    Some(said(sim, kind, style))
}

/// The answer of a style (and, for `wrong`, the furniture to name).
fn said(sim: &mut Sim, kind: &str, style: (AnswerStyle, Option<String>)) -> String {
    let truth = sim.world.objects.iter().find_map(|o| match &o.location {
        Whereabouts::On { furniture, .. } if o.kind == kind => Some(furniture.clone()),
        _ => None,
    });
    let name = |id: &str| {
        sim.home
            .furniture(id)
            .map_or(id.to_string(), |f| first(&f.names, &f.id))
    };
    match (style, truth) {
        ((AnswerStyle::Unknown, _), _) => "I don't know".into(),
        ((AnswerStyle::Precise, _), Some(f)) => format!("on the {}", name(&f)),
        ((AnswerStyle::Vague, _), Some(f)) => {
            let room = sim
                .home
                .furniture(&f)
                .and_then(|f| sim.home.room(&f.room))
                .map_or(f.clone(), |r| first(&r.names, &r.id));
            format!("in the {room}")
        }
        ((AnswerStyle::Wrong, Some(named)), _) => format!("on the {}", name(&named)),
        ((AnswerStyle::Wrong, None), truth) => {
            let others: Vec<String> = sim
                .home
                .placements()
                .filter(|f| truth.as_deref() != Some(f.id.as_str()))
                .map(|f| f.id.clone())
                .collect();
            if others.is_empty() {
                return "I don't know".into();
            }
            let pick = others[sim.rng_people.random_range(0..others.len())].clone();
            format!("on the {}", name(&pick))
        }
        // Nobody can say where a thing is that is on no furniture.
        ((AnswerStyle::Precise | AnswerStyle::Vague, _), None) => "I don't know".into(),
        // (Taken before: a silent person says nothing.)
        ((AnswerStyle::Silent, _), _) => String::new(),
    }
}

fn random_style(sim: &mut Sim) -> AnswerStyle {
    let a = &sim.rates.answers;
    let total = a.precise + a.vague + a.wrong + a.unknown;
    let roll = sim.rng_people.random::<f64>() * total;
    if roll < a.precise {
        AnswerStyle::Precise
    } else if roll < a.precise + a.vague {
        AnswerStyle::Vague
    } else if roll < a.precise + a.vague + a.wrong {
        AnswerStyle::Wrong
    } else {
        AnswerStyle::Unknown
    }
}
