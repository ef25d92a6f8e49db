//! Domains written as Cplus2ASP's BC mode writes them (`tests/data/cplus2asp/`), each
//! with the construct it is about, planned on a real clingo: the plan's length, and that
//! its steps and states are those of a valid plan.

use std::path::Path;
use steward_reasoner::asp::Term;
use steward_reasoner::bc::{self, Description};
use steward_reasoner::goal::query_part;
use steward_reasoner::planner::{Limits, Outcome, Plan, Planner};
use steward_reasoner::state::State;
use steward_reasoner::translate::translate;

fn load(name: &str) -> Description {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/cplus2asp")
        .join(name);
    bc::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// A shortest plan for a query, searched up to its maxstep (or 20 steps).
fn plan(d: &Description, label: &str) -> Plan {
    let q = d.query(label).unwrap_or_else(|| panic!("no query {label}"));
    let limits = Limits {
        min_steps: q.min_step,
        max_steps: q.max_step.unwrap_or(20),
        ..Limits::default()
    };
    let (mut p, g) = Planner::for_target(d, &translate(d), q.clone()).unwrap();
    match p.plan(g, &State::initial(d), &limits).unwrap() {
        Outcome::Plan(p) => p,
        other => panic!("{label}: expected a plan, got: {}", other.sentence()),
    }
}

fn actions(p: &Plan) -> Vec<String> {
    p.steps().map(|(_, a)| a.to_string()).collect()
}

/// The value of a fluent in each state of a plan.
fn values(p: &Plan, fluent: &Term) -> Vec<Term> {
    p.states
        .iter()
        .map(|s| {
            s.get(fluent)
                .cloned()
                .unwrap_or_else(|| panic!("{fluent} unknown"))
        })
        .collect()
}

fn int(t: &Term) -> i64 {
    match t {
        Term::Int(n) => *n,
        other => panic!("{other} is not an integer"),
    }
}

/// Guards the translation of `abs`: `nonexecutable jump if n = K where abs(K - 2) > 1`
/// was once written to clingo as the function term `abs((K-2))`, which clingo orders
/// above every integer, so the condition held of every stone and no jump was ever
/// allowed. Now it is clingo's `|K-2|`.
#[test]
fn abs_in_a_where_is_clingo_arithmetic_not_a_function_term() {
    let d = load("frog.bc");
    let text = translate(&d).text();
    let rules: Vec<&str> = text.lines().filter(|l| !l.starts_with('%')).collect();
    assert!(rules.iter().any(|r| r.contains("|(K-2)|>1")), "{text}");
    assert!(!rules.iter().any(|r| r.contains("abs(")), "{text}");
    let p = plan(&d, "across");
    assert_eq!(p.len(), 4, "{:?}", actions(&p));
    // Every move is one the laws allow: a hop one stone on, a jump three, and a jump
    // only from stone 1, 2 or 3.
    let stones: Vec<i64> = values(&p, &Term::sym("stone")).iter().map(int).collect();
    assert_eq!((stones[0], stones[4]), (0, 6));
    for (i, a) in actions(&p).iter().enumerate() {
        match a.as_str() {
            "hop" => assert_eq!(stones[i + 1], stones[i] + 1),
            "jump" => {
                assert!((1..=3).contains(&stones[i]), "{stones:?}");
                assert_eq!(stones[i + 1], stones[i] + 3);
            }
            other => panic!("{other}"),
        }
    }
}

/// The reader computes the integers of declarations (ranges, maxstep, macros) itself;
/// they must be the integers clingo computes from the same arithmetic in a law, or a
/// range would hold other values than the laws that test them. Cplus2ASP hands its
/// arithmetic to clingo, so clingo's is the meaning: `/` (and Cplus2ASP's `//`)
/// rounds towards zero, `mod` is clingo's `\`, `abs` is `|X|`.
#[test]
fn the_reader_computes_arithmetic_as_clingo_does() {
    let cases = [
        ("7 / 2", "7/2"),
        ("-7 / 2", "-7/2"),
        ("7 // -2", "7/(-2)"),
        ("-7 // -2", "(-7)/(-2)"),
        ("7 mod 3", "7\\3"),
        ("-7 mod 3", "(-7)\\3"),
        ("7 mod -3", "7\\(-3)"),
        ("-7 mod -3", "(-7)\\(-3)"),
        ("abs(-4)", "|-4|"),
        ("abs 3 - 5", "|3|-5"),
        ("2 * abs(1 - 4) mod 4", "(2*|1-4|)\\4"),
    ];
    for (bc_text, asp) in cases {
        let text = format!(":- variables I :: ({bc_text})..({bc_text}).");
        let d = bc::parse_str(&text, "int.bc").unwrap_or_else(|e| panic!("{bc_text}: {e}"));
        let (sort, _) = d.variables["I"];
        let Some(bc::Builtin::Range(ours, _)) = d.sorts[sort].builtin.clone() else {
            panic!("{bc_text}: not a range");
        };
        // clingo makes symbols one thread at a time (`planner::clingo_lock`).
        let _lock = steward_reasoner::planner::clingo_lock();
        let mut ctl = clingo::control(vec![]).unwrap();
        ctl.add("base", &[], &format!("v({asp}).")).unwrap();
        ctl.ground(&[clingo::Part::new("base", vec![]).unwrap()])
            .unwrap();
        let sig = clingo::Signature::new("v", 1, true).unwrap();
        let atoms = ctl.symbolic_atoms().unwrap();
        let theirs: Vec<i64> = atoms
            .iter_with_signature(sig)
            .unwrap()
            .map(|a| {
                i64::from(
                    a.symbol().unwrap().arguments().unwrap()[0]
                        .number()
                        .unwrap(),
                )
            })
            .collect();
        assert_eq!(theirs, [ours], "{bc_text} (clingo: {asp})");
    }
}

fn up(p: &Plan, step: usize, switch: &str) -> bool {
    p.states[step].get(&Term::app("up", vec![Term::sym(switch)])) == Some(&Term::sym("true"))
}

/// `caused`, `-`, `++` in a law's `if`, `->>` in a constraint, quantifiers in a query,
/// queries numbered from 0, and `maxstep :: 0..infinity`.
#[test]
fn connectives_mean_what_cplus2asp_means() {
    let d = load("switches.bc");
    let q = d.query("0").expect("the first query without a label is 0");
    assert_eq!((q.min_step, q.max_step), (0, None));
    let p = plan(&d, "0");
    assert_eq!(actions(&p), ["flip(s1)", "flip(s3)"]);
    // The constraint held in every state, and the lamp was lit when s1 or s2 was up.
    for k in 0..p.states.len() {
        assert!(!up(&p, k, "s3") || up(&p, k, "s1"), "{k}");
        let lit = p.states[k].get(&Term::sym("lit")) == Some(&Term::sym("true"));
        assert_eq!(lit, up(&p, k, "s1") || up(&p, k, "s2"), "{k}");
    }
    // The fluents the checker makes for a query's connectives are no plan's business.
    assert!(!d.shows(&Term::sym("_f3"), &Term::sym("true")));
    // Query 1: some switch up, and s3 up if s1 or s2 is; then s1 down, or s2 up. s2 up
    // alone satisfies it.
    let p = plan(&d, "1");
    assert_eq!(actions(&p), ["flip(s2)"]);
}

/// `:- show` and `:- hide`: what a plan shows, the last rule that names an atom
/// deciding, and nothing unnamed once a `:- show` names constants.
#[test]
fn show_and_hide_say_what_a_plan_shows() {
    let d = load("show.bc");
    let p = plan(&d, "tidy");
    assert_eq!(p.len(), 4, "{:?}", actions(&p));
    let yes = Term::sym("true");
    let toy = |t: &str| vec![Term::sym(t)];
    assert!(d.shows(&Term::app("pick", toy("car")), &yes));
    assert!(
        !d.shows(&Term::app("pick", toy("ball")), &yes),
        "hidden after"
    );
    assert!(!d.shows(&Term::app("drop", toy("car")), &yes), "not named");
    assert!(d.shows(&Term::app("at", toy("ball")), &Term::sym("box")));
    assert!(!d.shows(&Term::app("at", toy("ball")), &Term::sym("hand")));
    // Without a show rule, everything is shown.
    let d = load("frog.bc");
    assert!(d.shows(&Term::sym("hop"), &yes));
}

/// `++` and `->>` where they are read classically: after `causes ... if`, after
/// `nonexecutable ... if`, after `ifcons`; each plan does only what the laws allow.
#[test]
fn disjunction_and_implication_in_laws() {
    let d = load("doors.bc");
    let p = plan(&d, "open");
    assert_eq!(actions(&p), ["insert(front)", "push(front)"]);
    let p = plan(&d, "unlocked");
    assert_eq!(actions(&p), ["insert(front)", "unlock(front)"]);
    let p = plan(&d, "ring");
    assert_eq!(p.len(), 2, "{:?}", actions(&p));
    let last = p.states.last().unwrap();
    assert_eq!(last.get(&Term::sym("alarm")), Some(&Term::sym("true")));
}

/// Integer objects of a sort of one's own (`0..n :: level`), objects over a range
/// (`blk(1..n)`), object terms with a variable (`on(blk(I)) = tbl(I)` in a query) and
/// arithmetic in a head (`height(B) = H + 1`).
#[test]
fn integer_objects_and_object_terms_with_variables() {
    let d = load("towers.bc");
    let level = d.sort("level").unwrap();
    assert_eq!(d.objects(level), (0..=3).map(Term::Int).collect::<Vec<_>>());
    let p = plan(&d, "tower");
    assert_eq!(p.len(), 2, "{:?}", actions(&p));
    let blk = |i: i64| Term::app("blk", vec![Term::Int(i)]);
    let tbl = |i: i64| Term::app("tbl", vec![Term::Int(i)]);
    for i in 1..=3 {
        assert_eq!(
            p.states[0].get(&Term::app("on", vec![blk(i)])),
            Some(&tbl(i))
        );
    }
    let last = p.states.last().unwrap();
    assert_eq!(
        last.get(&Term::app("height", vec![blk(1)])),
        Some(&Term::Int(3))
    );
    // Every height is one more than what the block stands on.
    for s in &p.states {
        for i in 1..=3 {
            let below = s.get(&Term::app("on", vec![blk(i)])).unwrap().clone();
            let h = int(s.get(&Term::app("height", vec![blk(i)])).unwrap());
            let hb = int(s.get(&Term::app("height", vec![below])).unwrap());
            assert_eq!(h, hb + 1);
        }
    }
}

/// `==`, `=<` and `>` as Cplus2ASP compares, with arithmetic in heads: the jugs
/// riddle in its six steps, never more water in a jug than it holds.
#[test]
fn comparisons_and_arithmetic_solve_the_jugs() {
    let d = load("jugs.bc");
    let p = plan(&d, "two");
    assert_eq!(p.len(), 6, "{:?}", actions(&p));
    let water = |s: &State, j: &str| int(s.get(&Term::app("water", vec![Term::sym(j)])).unwrap());
    for s in &p.states {
        assert!((0..=4).contains(&water(s, "big")) && (0..=3).contains(&water(s, "small")));
    }
    assert_eq!(water(p.states.last().unwrap(), "big"), 2);
    // Pouring keeps the water.
    for (i, a) in actions(&p).iter().enumerate() {
        if a.starts_with("pour") {
            let sum = |s: &State| water(s, "big") + water(s, "small");
            assert_eq!(sum(&p.states[i]), sum(&p.states[i + 1]), "{a}");
        }
    }
}

/// `inertial c if G` keeps a value only where G holds; `exogenous c after G` leaves it
/// free only after G.
#[test]
fn inertia_and_exogeny_under_conditions() {
    let d = load("room.bc");
    let text = translate(&d).text();
    assert!(
        text.contains(
            "{ h(warm,V_value,t) } :- boolean(V_value), h(closed,true,t), h(warm,V_value,(t-1))."
        ) && text.contains("{ h(draught,V_value,t) } :- boolean(V_value), h(closed,false,(t-1))."),
        "{text}"
    );
    // With the window open, the warmth is not kept by doing nothing.
    let p = plan(&d, "keep");
    let a = actions(&p);
    assert!(a == ["heat"] || a == ["shut"], "{a:?}");
}

/// Every path of arithmetic is clingo's arithmetic: a value after `after`, `abs` in a
/// `where`, macros with and without parameters, `abs` in a query.
#[test]
fn arithmetic_is_clingo_arithmetic_on_every_path() {
    let d = load("battery.bc");
    let mut text = translate(&d).text();
    let q = d.query("low").unwrap();
    steward_reasoner::translate::render_part(
        &mut text,
        "#program check(t).",
        &query_part(&d, q, ""),
    );
    let rules: Vec<&str> = text.lines().filter(|l| !l.starts_with('%')).collect();
    for want in [
        "h(charge,C,t) :- range_0_5(C), occ(use,true,(t-1)), h(charge,(C+1),(t-1)).",
        "|(C-5)|<2",
        "not h(charge,|((0-1)-1)|,t)",
        "h(charge,5,t) :- occ(plug,true,(t-1)).",
    ] {
        assert!(rules.iter().any(|r| r.contains(want)), "{want} in\n{text}");
    }
    let p = plan(&d, "low");
    assert_eq!(actions(&p), ["use", "use", "use"]);
}
