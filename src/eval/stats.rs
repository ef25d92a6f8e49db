//! The figures of the experiment, as the paper gives them and more: orders served per
//! trial (its Figure 4), the success rate, questions asked by order index, replans.

use super::driver::OrderRecord;

#[derive(Debug, Clone, serde::Serialize)]
pub struct Summary {
    pub trials: usize,
    pub orders: usize,
    pub served: usize,
    pub success_rate: f64,
    /// Orders served in each trial.
    pub served_per_trial: Vec<usize>,
    pub mean_served_per_trial: f64,
    /// How many trials served 0, 1, 2, ... orders.
    pub histogram: Vec<usize>,
    /// The mean number of questions the robot asked at the 1st, 2nd, ... order of a trial.
    pub questions_by_order_index: Vec<f64>,
    pub mean_replans_per_order: f64,
    pub sim_seconds: f64,
    pub wall_seconds: f64,
    pub orders_per_wall_second: f64,
    /// Why orders were not served, and how often.
    pub failures: Vec<(String, usize)>,
}

pub fn summarise(trials: &[Vec<OrderRecord>], wall_seconds: f64) -> Summary {
    let orders: usize = trials.iter().map(Vec::len).sum();
    let served_per_trial: Vec<usize> = trials
        .iter()
        .map(|t| t.iter().filter(|o| o.served).count())
        .collect();
    let served: usize = served_per_trial.iter().sum();
    let max = served_per_trial.iter().copied().max().unwrap_or(0);
    let mut histogram = vec![0; max + 1];
    for &s in &served_per_trial {
        histogram[s] += 1;
    }
    let longest = trials.iter().map(Vec::len).max().unwrap_or(0);
    let questions_by_order_index = (0..longest)
        .map(|i| {
            let at: Vec<usize> = trials
                .iter()
                .filter_map(|t| t.get(i))
                .map(|o| o.questions)
                .collect();
            at.iter().sum::<usize>() as f64 / at.len().max(1) as f64
        })
        .collect();
    let replans: usize = trials.iter().flatten().map(|o| o.replans).sum();
    let sim_seconds = trials.iter().flatten().map(|o| o.sim_seconds).sum();
    let mut failures: Vec<(String, usize)> = Vec::new();
    for o in trials.iter().flatten().filter(|o| !o.served) {
        let why = match (&o.gave_up, &o.delivered) {
            (Some(w), _) => w.clone(),
            (None, Some((person, kind))) if *person == o.speaker => {
                format!("a {kind} instead of a {}", o.wants)
            }
            (None, Some((person, _))) => format!("handed to {person}, not {}", o.speaker),
            (None, None) => "nothing was handed over".into(),
        };
        match failures.iter_mut().find(|(w, _)| *w == why) {
            Some((_, n)) => *n += 1,
            None => failures.push((why, 1)),
        }
    }
    failures.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    Summary {
        trials: trials.len(),
        orders,
        served,
        success_rate: served as f64 / orders.max(1) as f64,
        mean_served_per_trial: served as f64 / trials.len().max(1) as f64,
        served_per_trial,
        histogram,
        questions_by_order_index,
        mean_replans_per_order: replans as f64 / orders.max(1) as f64,
        sim_seconds,
        wall_seconds,
        orders_per_wall_second: orders as f64 / wall_seconds.max(1e-9),
        failures,
    }
}

impl Summary {
    /// The summary as text, for people.
    pub fn text(&self) -> String {
        let mut s = String::new();
        s += &format!("trials                     {}\n", self.trials);
        s += &format!("orders                     {}\n", self.orders);
        s += &format!(
            "orders served              {} ({:.0}%)\n",
            self.served,
            100.0 * self.success_rate
        );
        s += &format!(
            "served per trial           mean {:.2}\n",
            self.mean_served_per_trial
        );
        for (n, count) in self.histogram.iter().enumerate() {
            s += &format!(
                "  {n:>2} served  {count:>4} trial(s)  {}\n",
                "#".repeat(*count)
            );
        }
        s += "questions by order index   ";
        s += &self
            .questions_by_order_index
            .iter()
            .enumerate()
            .map(|(i, q)| format!("{}:{q:.2}", i + 1))
            .collect::<Vec<_>>()
            .join(" ");
        s += "\n";
        s += &format!(
            "replans per order          {:.2}\n",
            self.mean_replans_per_order
        );
        s += &format!(
            "simulated time             {:.0} s ({:.1} h)\n",
            self.sim_seconds,
            self.sim_seconds / 3600.0
        );
        s += &format!(
            "wall time                  {:.1} s ({:.1} orders a second)\n",
            self.wall_seconds, self.orders_per_wall_second
        );
        if !self.failures.is_empty() {
            s += "why orders were not served:\n";
            for (why, n) in &self.failures {
                s += &format!("  {n:>4}  {why}\n");
            }
        }
        s
    }
}

/// The ablation's table, in Markdown: a row a variant, the paper's figures first.
pub fn ablation_table(rows: &[(String, Summary)]) -> String {
    let mut out = String::from(
        "| variant | served a trial | served / orders | replans an order | questions an order | simulated s an order |\n|---|---:|---:|---:|---:|---:|\n",
    );
    out.push_str(
        "| the paper (Kejia, a real robot, 45 trials) | about 3 | about 157 orders | | | |\n",
    );
    for (name, s) in rows {
        let questions: f64 = s.questions_by_order_index.iter().sum::<f64>()
            / s.questions_by_order_index.len().max(1) as f64;
        out.push_str(&format!(
            "| {name} | {:.2} | {} / {} ({:.0}%) | {:.2} | {:.2} | {:.0} |\n",
            s.mean_served_per_trial,
            s.served,
            s.orders,
            100.0 * s.success_rate,
            s.mean_replans_per_order,
            questions,
            s.sim_seconds / s.orders.max(1) as f64,
        ));
    }
    out
}
