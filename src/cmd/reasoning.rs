//! The reasoning flags of the commands that plan: the time budget of one plan search,
//! and the laws to reason with.

use std::time::Duration;
use steward_reasoner::domain::Laws;

/// The budget of one plan search when none is given.
pub const DEFAULT_BUDGET_MS: u64 = 10_000;

/// The longest budget taken: an hour. A person waits for a sentence after each order,
/// so a longer one is a mistake (a budget given in microseconds, say), not a wish.
pub const MAX_BUDGET_MS: u64 = 3_600_000;

/// `--budget-ms` and `--laws`, for the commands that serve orders (`chat`, `eval`).
#[derive(clap::Args)]
pub struct Reasoning {
    /// The time budget of one plan search, grounding and solving, in milliseconds (1 to
    /// 3600000). A search that runs past it ends the order with a sentence that says so.
    #[arg(long, value_name = "MS", default_value_t = DEFAULT_BUDGET_MS, value_parser = budget_ms)]
    pub budget_ms: u64,
    /// The laws (BC) to reason with: `serve-drink` (the built-in laws of the paper's
    /// domain, reasoner/domains/serve_drink.bc, the default), `gpsr` (those with the
    /// built-in GPSR laws beside them, reasoner/domains/gpsr.bc), or a file of one's own;
    /// the home's rooms, locations, people and kinds are declared beside them. Laws that
    /// contradict themselves are refused at start.
    #[arg(long, value_name = "FILE.bc", value_parser = laws_arg)]
    pub laws: Option<Laws>,
    /// Reason without one of the paper's mechanisms (repeatable), to measure what it is
    /// worth: continuous observation (only each action's own result is looked at),
    /// validation (no background check of the rest of the plan), cautious reasoning
    /// (the state is what was observed, not closed under the laws nor progressed by
    /// the effects that hold in every world), memory (nothing learned is carried from
    /// one order to the next).
    #[arg(long = "without", value_name = "MECHANISM", value_enum)]
    pub without: Vec<Mechanism>,
    /// How long the robot may be silent at an action before it counts as no answer,
    /// as a multiple (0.01 to 100) of its kind's deadline (a look 20 s, the arm 60 s, a
    /// drive 30 s and 4 s a metre of the arena's diagonal; docs/protocol.md): more for
    /// a slow robot. A robot may also extend one action's by sending progress.
    #[arg(long, value_name = "X", default_value_t = 1.0, value_parser = deadline_scale)]
    pub deadline_scale: f64,
}

/// `--deadline-scale`: a finite multiple from 0.01 to 100.
fn deadline_scale(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(x) if (0.01..=100.0).contains(&x) => Ok(x),
        Ok(x) => Err(format!("{x} is not between 0.01 and 100")),
        Err(e) => Err(e.to_string()),
    }
}

/// A mechanism of the paper's framework that `--without` switches off.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Mechanism {
    Observation,
    Validation,
    Cautious,
    Memory,
}

impl Mechanism {
    pub const ALL: [Mechanism; 4] = [
        Mechanism::Observation,
        Mechanism::Validation,
        Mechanism::Cautious,
        Mechanism::Memory,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Mechanism::Observation => "observation",
            Mechanism::Validation => "validation",
            Mechanism::Cautious => "cautious",
            Mechanism::Memory => "memory",
        }
    }

    /// The executive's settings without it.
    pub fn switch_off(self, config: &mut steward_executive::ExecConfig) {
        match self {
            Mechanism::Observation => config.observe = false,
            Mechanism::Validation => config.validate = false,
            Mechanism::Cautious => config.cautious = false,
            Mechanism::Memory => config.remember = false,
        }
    }
}

impl Default for Reasoning {
    fn default() -> Reasoning {
        Reasoning {
            budget_ms: DEFAULT_BUDGET_MS,
            laws: None,
            without: Vec::new(),
            deadline_scale: 1.0,
        }
    }
}

/// `--laws`: the built-in laws by name, or a file.
fn laws_arg(text: &str) -> Result<Laws, String> {
    Ok(Laws::from_arg(text))
}

impl Reasoning {
    /// The laws to reason with: those of `--laws`, or the built-in serve-drink laws.
    pub fn laws(&self) -> Laws {
        self.laws.clone().unwrap_or_default()
    }

    pub fn budget(&self) -> Duration {
        Duration::from_millis(self.budget_ms)
    }

    /// The executive's reasoning for the experiment's commands (`eval`, `soak`).
    pub fn reasoner(&self) -> crate::eval::Reasoner {
        let mut r = crate::eval::Reasoner {
            laws: self.laws(),
            ..crate::eval::Reasoner::default()
        };
        r.config.limits.budget = self.budget();
        for m in &self.without {
            m.switch_off(&mut r.config);
        }
        r
    }
}

/// Reads a budget in milliseconds: a whole number from 1 to [`MAX_BUDGET_MS`].
pub fn budget_ms(text: &str) -> Result<u64, String> {
    let digits = text.trim();
    let too_long = || format!("{digits} ms is more than an hour; give at most {MAX_BUDGET_MS}");
    let ms: u64 = match digits.parse() {
        Ok(ms) => ms,
        Err(_) if !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()) => {
            return Err(too_long());
        }
        Err(_) => return Err(format!("'{text}' is not a whole number of milliseconds")),
    };
    if ms == 0 {
        return Err("a budget of 0 ms leaves no time to plan; give at least 1".into());
    }
    if ms > MAX_BUDGET_MS {
        return Err(too_long());
    }
    Ok(ms)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_budget_is_a_whole_number_of_milliseconds_up_to_an_hour() {
        assert_eq!(budget_ms("1"), Ok(1));
        assert_eq!(budget_ms("10000"), Ok(10_000));
        assert_eq!(budget_ms("3600000"), Ok(MAX_BUDGET_MS));
        assert!(budget_ms("0").unwrap_err().contains("no time to plan"));
        assert!(
            budget_ms("3600001")
                .unwrap_err()
                .contains("more than an hour")
        );
        assert!(budget_ms("1.5").unwrap_err().contains("not a whole number"));
        assert!(budget_ms("-3").unwrap_err().contains("not a whole number"));
        assert!(
            budget_ms("99999999999999999999")
                .unwrap_err()
                .contains("more than an hour")
        );
    }
}
