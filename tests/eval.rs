//! `steward eval`: the paper's seven scenarios replayed as a fault schedule, and its
//! experiment. The scripted faults must happen as the paper tells them, and each outcome
//! must be at least as good as the paper's: it served 5 of the 7 orders, failing
//! scenario 2 (the pepsi slipped out of the basket) and 7 (the gripper hit the can).

use std::process::Command;

fn steward(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_steward"))
        .args(args)
        .output()
        .expect("steward runs");
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(
        out.status.success(),
        "steward {args:?} failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    stdout
}

/// The transcript of each scenario, by number.
fn scenarios(text: &str) -> Vec<String> {
    text.split("== scenario ")
        .skip(1)
        .map(str::to_string)
        .collect()
}

#[test]
fn the_seven_scenarios_go_as_the_paper_tells_and_end_at_least_as_well() {
    let out = steward(&["eval", "--scenario", "7"]);
    let s = scenarios(&out);
    assert_eq!(s.len(), 7, "{out}");
    let served = |k: usize| s[k - 1].contains("\n-> served:");
    // 1: Alice is vague; on the end table vision takes the pepsi for a second water.
    assert!(
        s[0].contains("robot: Alice, where is the water?")
            && s[0].contains("alice (heard): in the dining room"),
        "{}",
        s[0]
    );
    assert!(s[0].contains("seen: water2 on the end table"), "{}", s[0]);
    assert!(served(1), "{}", s[0]);
    // 2: Bob's answer, made wrong when Alice moves the pepsi, is abandoned; the pepsi
    // slips out of the basket. The robot recovers, or says exactly what failed.
    assert!(
        s[1].contains("robot: Bob, where is the pepsi?")
            && s[1].contains("bob (heard): on the end table"),
        "{}",
        s[1]
    );
    assert!(s[1].contains("seen: no pepsi on the end table"), "{}", s[1]);
    assert!(s[1].contains("slipped out of my basket"), "{}", s[1]);
    assert!(
        served(2) || s[1].contains("robot: The pepsi slipped out of my basket"),
        "{}",
        s[1]
    );
    // 3: Alice says the dining table, where the vitamin drink is too far to see; the
    // robot searches and finds one.
    assert!(
        s[2].contains("alice (heard): on the dining table"),
        "{}",
        s[2]
    );
    assert!(
        s[2].contains("checkdistance(vitamin1): failed: no vitamin drink in view"),
        "{}",
        s[2]
    );
    assert!(served(3), "{}", s[2]);
    // 4 and 5: straight to what it saw before.
    assert!(served(4) && served(5), "{}\n{}", s[3], s[4]);
    // 6: out of reach, round to the other side, a grasp that fails, caught at once.
    assert!(
        s[5].contains("adjustgotopose(vitamin")
            && s[5].contains("failed: the gripper closed on nothing"),
        "{}",
        s[5]
    );
    assert!(served(6), "{}", s[5]);
    // 7: the gripper hits the can; served, or the person is told exactly that.
    assert!(s[6].contains("the gripper hit the can"), "{}", s[6]);
    assert!(
        served(7)
            || s[6].contains("robot: I could not bring you the pepsi: the gripper hit the can"),
        "{}",
        s[6]
    );
    // After the third order the robot asks no more questions.
    for (k, text) in s.iter().enumerate().skip(3) {
        assert!(
            text.contains("(0 question(s)"),
            "scenario {} asked:\n{text}",
            k + 1
        );
    }
    let n: usize = (1..=7).filter(|&k| served(k)).count();
    assert!(
        n >= 5,
        "the paper served 5 of 7; steward served {n}:\n{out}"
    );
}

#[test]
fn a_scenario_replays_the_trial_up_to_it() {
    let out = steward(&["eval", "--scenario", "1"]);
    assert_eq!(scenarios(&out).len(), 1, "{out}");
    assert!(out.contains("1 of 1 orders served."), "{out}");
}

/// The experiment: a few trials under a fixed seed, their figures as JSON, the
/// histogram as SVG, and the same seed giving the same trials.
#[test]
fn the_experiment_reports_its_figures_and_draws_the_histogram() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("hist.svg");
    let run = || {
        let out = steward(&[
            "eval",
            "--trials",
            "2",
            "--seed",
            "7",
            "--json",
            "--histogram",
            svg.to_str().unwrap(),
        ]);
        serde_json::from_str::<serde_json::Value>(&out).unwrap_or_else(|e| panic!("{e}:\n{out}"))
    };
    let v = run();
    let s = &v["summary"];
    assert_eq!(s["trials"], 2);
    let orders = s["orders"].as_u64().unwrap();
    let served = s["served"].as_u64().unwrap();
    assert!(orders >= 2 && served <= orders, "{s}");
    let per_trial: Vec<u64> = s["served_per_trial"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_u64().unwrap())
        .collect();
    assert_eq!(per_trial.iter().sum::<u64>(), served);
    assert_eq!(
        s["histogram"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap())
            .sum::<u64>(),
        2
    );
    assert!(
        s["questions_by_order_index"]
            .as_array()
            .is_some_and(|q| !q.is_empty()),
        "{s}"
    );
    assert!(
        s["wall_seconds"].as_f64().unwrap() > 0.0 && s["sim_seconds"].as_f64().unwrap() > 0.0,
        "{s}"
    );
    // Each trial ends with its first order not served, unless it reached the cap.
    for t in v["trials"].as_array().unwrap() {
        let t = t.as_array().unwrap();
        assert!(
            t[..t.len() - 1].iter().all(|o| o["served"] == true),
            "{t:?}"
        );
    }
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.starts_with("<svg") && text.contains("orders served"),
        "{text}"
    );
    // The same seed, the same trials.
    assert_eq!(run()["summary"]["served_per_trial"], s["served_per_trial"]);
}

#[test]
fn a_bad_profile_is_refused_with_its_position() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("p.json");
    std::fs::write(&p, "{ \"version\": 1, \"max_orders\": 5,\n  \"faults\": { \"version\": 1, \"grasp_fail\": \"often\" } }").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_steward"))
        .args(["eval", "--trials", "1", "--profile", p.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("p.json:2:"),
        "the line of the wrong rate:\n{err}"
    );
}

/// Guards the orders of a trial: they are drawn from the home's people and kinds, and
/// a home without people (or without kinds) once panicked with "cannot sample empty
/// range". It is refused with the reason now.
#[test]
fn a_home_without_people_or_kinds_is_refused_for_the_experiment() {
    let dir = tempfile::tempdir().unwrap();
    let home: serde_json::Value =
        serde_json::from_str(include_str!("../scenarios/experiment_home.json")).unwrap();
    let mut no_people = home.clone();
    no_people["people"] = serde_json::json!([]);
    no_people["robot"]["start"] = home["furniture"][0]["id"].clone();
    let mut no_kinds = home.clone();
    no_kinds["kinds"] = serde_json::json!([]);
    no_kinds["objects"] = serde_json::json!([]);
    for (name, h, what) in [
        ("p.json", no_people, "0 people"),
        ("k.json", no_kinds, "0 kinds"),
    ] {
        let p = dir.path().join(name);
        std::fs::write(&p, serde_json::to_string(&h).unwrap()).unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_steward"))
            .args(["eval", "--trials", "1", "--home", p.to_str().unwrap()])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!err.contains("panicked"), "{name}: {err}");
        assert_eq!(out.status.code(), Some(2), "{name}: {err}");
        assert!(err.contains(what), "{name}: {err}");
    }
}

/// `steward eval --gpsr`: GPSR commands, each in a world set up for it, carried out
/// against the simulated robot across the bridge and judged from the simulator's truth;
/// `--json` prints one document with the tallies and every command's record; `--plot`
/// draws the done rate of each category.
#[test]
fn gpsr_commands_are_carried_out_and_judged() {
    let dir = std::env::temp_dir().join(format!("steward-gpsr-plot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    let plot = dir.join("done.svg");
    let out = steward(&[
        "eval",
        "--plot",
        plot.to_str().expect("a UTF-8 path"),
        "--gpsr",
        "tests/corpus/gpsr/eindhoven.tsv",
        "--home",
        "scenarios/arenas/eindhoven2024.json",
        "--commands",
        "2",
        "--seed",
        "1",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON document");
    assert_eq!(v["all"]["total"], 2, "{v}");
    assert_eq!(v["all"]["understood"], 2, "{v}");
    let commands = v["commands"].as_array().expect("the commands");
    assert_eq!(commands.len(), 2);
    for c in commands {
        assert_eq!(c["category"], "goToLoc");
        // Done, or not done with the reason recorded.
        assert!(
            c["done"] == true || c["failure"].is_string(),
            "a failure without its reason: {c}"
        );
        assert!(c["actions"].as_u64().unwrap_or(0) >= 1, "{c}");
    }
    assert!(v["all"]["done"].as_u64().unwrap_or(0) >= 1, "{v}");
    let svg = std::fs::read_to_string(&plot).expect("the plot was written");
    assert!(svg.starts_with("<svg"), "{svg}");
    for label in ["goToLoc", "all", "commands done (%)"] {
        assert!(svg.contains(label), "the plot names {label}: {svg}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--per-category N` samples the first N commands of each category of the file, in the
/// file's order (and `--commands` then takes the first of those).
#[test]
fn gpsr_per_category_takes_the_first_commands_of_each_kind() {
    let file = "tests/corpus/gpsr/eindhoven.tsv";
    let out = steward(&[
        "eval",
        "--gpsr",
        file,
        "--home",
        "scenarios/arenas/eindhoven2024.json",
        "--per-category",
        "1",
        "--commands",
        "2",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON document");
    let commands = v["commands"].as_array().expect("the commands");
    let text = std::fs::read_to_string(file).expect("the corpus");
    let mut firsts: Vec<(String, String)> = Vec::new();
    for line in text
        .lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
    {
        let (category, command) = line.split_once('\t').expect("category<TAB>command");
        if !firsts.iter().any(|(c, _)| c == category) {
            firsts.push((category.to_string(), command.to_string()));
        }
    }
    let got: Vec<(String, String)> = commands
        .iter()
        .map(|c| {
            (
                c["category"].as_str().unwrap_or_default().to_string(),
                c["text"].as_str().unwrap_or_default().to_string(),
            )
        })
        .collect();
    assert_eq!(got, firsts[..2].to_vec(), "{v}");
}

/// `--ablation` with `--gpsr` runs the same commands with every mechanism and without
/// each, on the same seeds: one variant a row, each judged.
#[test]
fn gpsr_ablation_runs_every_variant_on_the_same_commands() {
    let out = steward(&[
        "eval",
        "--gpsr",
        "tests/corpus/gpsr/recovery/arm_stuck.tsv",
        "--home",
        "scenarios/arenas/eindhoven2024.json",
        "--profile",
        "tests/data/profiles/first_grasp_sticks.json",
        "--ablation",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON document");
    let rows = v.as_array().expect("a row a variant");
    let names: Vec<&str> = rows.iter().filter_map(|r| r["variant"].as_str()).collect();
    assert_eq!(
        names,
        [
            "all",
            "without observation",
            "without validation",
            "without cautious",
            "without memory"
        ],
        "{v}"
    );
    for r in rows {
        let commands = r["commands"].as_array().expect("the commands");
        assert_eq!(commands.len(), 1, "{r}");
        assert_eq!(commands[0]["text"], "Bring me a cola from the dinner table");
        // The stuck arm happened in every variant: the same seed, the same fault.
        let setbacks = commands[0]["setbacks"].to_string();
        assert!(setbacks.contains("stuck in its trajectory"), "{r}");
    }
}
