//! The arena model's tests: the paper's home as version 1, a small arena as version 2,
//! the one written as the other, and the errors of each with where they are.

use super::*;

/// A small arena of version 2 with one of everything: a room of two locations (a
/// placement, and a door that is a beacon), a category under another with a usual
/// placement, a kind counted twice with properties, a kind with named instances.
pub(crate) const SMALL: &str = r#"{
  "version": 2,
  "name": "a test flat",
  "about": ["made up for the tests"],
  "rooms": [
    { "id": "hall1", "names": ["hall"], "min": { "x": 0, "y": 0 }, "max": { "x": 4, "y": 3 } }
  ],
  "locations": [
    { "id": "shelf1", "names": ["shelf"], "room": "hall1", "placement": true,
      "pose": { "x": 1, "y": 2.5, "theta": 0 }, "size": { "x": 1.2, "y": 0.4 }, "planes": [0.4, 0.9] },
    { "id": "door1", "names": ["door", "front door"], "room": "hall1", "placement": false,
      "pose": { "x": 3.5, "y": 2.9, "theta": 0 }, "size": { "x": 0.9, "y": 0.1 }, "beacon": true }
  ],
  "categories": [
    { "id": "food", "names": ["food"], "plural": ["food"], "placement": "shelf1" },
    { "id": "fruit", "names": ["fruit"], "parent": "food" }
  ],
  "kinds": [
    { "id": "plum", "category": "fruit", "names": ["plum"], "instances": 2,
      "properties": { "weight": 0.05, "colour": "purple" } },
    { "id": "loaf", "category": "food", "names": ["loaf of bread"], "plural": ["loaves of bread"],
      "instances": ["loaf_white", "loaf_brown"] }
  ],
  "people": { "known": [ { "id": "ann", "names": ["Ann"] } ], "guests": true },
  "robot": { "start": "door1" }
}"#;

fn small() -> Home {
    Home::parse(SMALL, "small.json").unwrap_or_else(|e| panic!("{e}"))
}

fn err(text: &str) -> String {
    Home::parse(text, "h.json").unwrap_err().to_string()
}

#[test]
fn the_paper_home_loads_as_version_1_with_its_truth() {
    let (home, world) = Home::read(DEFAULT_HOME, "home.json").unwrap();
    assert_eq!(home.rooms.len(), 3);
    assert_eq!(home.placements().count(), 5);
    assert_eq!(home.waypoints().count(), 0);
    assert_eq!(home.kinds.len(), 5);
    assert_eq!(home.people.len(), 2);
    assert_eq!(home.planes().count(), 6);
    assert_eq!(
        home.kind("pepsi").map(Kind::instance).as_deref(),
        Some("pepsi1")
    );
    let world = world.expect("a version 1 home carries its truth");
    assert_eq!(world.objects.len(), 5);
    assert_eq!(world.people.len(), 2);
    assert_eq!(world, crate::world::World::paper());
}

#[test]
fn a_version_2_arena_loads_into_the_model() {
    let home = small();
    assert_eq!(home.furniture("shelf1").map(|l| l.planes.len()), Some(2));
    assert!(home.furniture("door1").is_none(), "a door is no placement");
    assert!(home.location("door1").is_some_and(|l| l.beacon));
    assert!(home.is_place("door1"));
    let lineage: Vec<&str> = home
        .lineage("fruit")
        .iter()
        .map(|c| c.id.as_str())
        .collect();
    assert_eq!(lineage, ["fruit", "food"]);
    assert_eq!(
        home.default_placement("plum").map(|l| l.id.as_str()),
        Some("shelf1")
    );
    let instances: Vec<&str> = home.instances().map(|(s, _)| s).collect();
    assert_eq!(instances, ["plum1", "plum2", "loaf_white", "loaf_brown"]);
    assert_eq!(
        home.kind_of("loaf_brown").map(|k| k.id.as_str()),
        Some("loaf")
    );
    assert_eq!(
        home.kind("plum").and_then(|k| k.properties.get("weight")),
        Some(&Property::Number(0.05))
    );
    assert!(home.guests);
    // No pose given: in front of the door, facing it.
    let p = home.robot.pose;
    assert!(
        (p.x - 3.5).abs() < 1e-9 && (p.y - (2.9 - 0.65)).abs() < 1e-9,
        "{p}"
    );
    assert!((p.theta - std::f64::consts::FRAC_PI_2).abs() < 1e-9, "{p}");
}

#[test]
fn an_arena_written_as_version_2_reads_back_the_same() {
    for home in [Home::paper(), small()] {
        let text = home.to_json();
        let back = Home::parse(&text, "written.json").unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(back, home);
    }
}

/// Guards the property test of arenas written back (`tests/robust_arena.rs`), which
/// found that serde_json reads a float it wrote to within its last digit, not always to
/// the bit: what `to_json` writes reads, and each number comes back that close.
#[test]
fn a_number_at_the_edge_of_a_float_reads_back_within_its_last_digit() {
    // A property, since a room's corners are metres near the map's origin.
    let mut home = small();
    let edge = Property::Number(-4.152839150989349e18);
    home.kinds[0].properties.insert("weight".into(), edge);
    let back = Home::parse(&home.to_json(), "written.json").unwrap();
    let weight = |h: &Home| match h.kinds[0].properties.get("weight") {
        Some(Property::Number(x)) => *x,
        other => panic!("{other:?}"),
    };
    let (a, b) = (weight(&home), weight(&back));
    assert!((a - b).abs() <= 1e-12 * a.abs(), "{a} {b}");
}

#[test]
fn a_dangling_room_is_named_with_its_path() {
    let text = DEFAULT_HOME.replace("\"room\": \"kitchen1\"", "\"room\": \"kitchn1\"");
    assert_eq!(
        err(&text),
        "h.json: furniture[3].room: unknown room 'kitchn1'"
    );
    let text = SMALL.replace(
        "\"room\": \"hall1\", \"placement\": false",
        "\"room\": \"hal1\", \"placement\": false",
    );
    assert_eq!(err(&text), "h.json: locations[1].room: unknown room 'hal1'");
}

#[test]
fn bad_json_names_line_and_column() {
    let e = Home::parse("{\n  \"version\": 1,\n  \"name\": }", "h.json").unwrap_err();
    assert!(matches!(e, DataError::Syntax { line: 3, .. }), "{e}");
    let e = Home::parse("{\n  \"version\": 2,\n  \"name\": }", "h.json").unwrap_err();
    assert!(matches!(e, DataError::Syntax { line: 3, .. }), "{e}");
}

/// Guards the column of a syntax error: serde_json counts bytes, so an error after
/// a non-ASCII name was shown columns too far.
#[test]
fn a_syntax_error_counts_its_column_in_characters() {
    let text = "{\n  \"name\": \"tablé\u{800}\u{1}\"}";
    let e = Home::parse(text, "h.json").unwrap_err();
    assert!(
        matches!(
            e,
            DataError::Syntax {
                line: 2,
                column: 18,
                ..
            }
        ),
        "{e}"
    );
    assert!(!e.to_string().contains(" at line "), "{e}");
}

#[test]
fn another_version_is_refused_as_such() {
    let text = DEFAULT_HOME.replacen("\"version\": 1", "\"version\": 7", 1);
    assert_eq!(
        err(&text),
        "h.json: arena file version 7, but this steward reads versions 1 and 2"
    );
    let text = SMALL.replacen("\"version\": 2", "\"version\": \"2\"", 1);
    assert!(err(&text).contains("version \"2\""), "{}", err(&text));
}

#[test]
fn an_id_used_twice_is_refused() {
    let text = DEFAULT_HOME.replace("\"id\": \"bob\"", "\"id\": \"alice\"");
    assert!(
        err(&text).contains("'alice' is used twice"),
        "{}",
        err(&text)
    );
    let text = SMALL.replace("\"loaf_brown\"", "\"plum2\"");
    assert_eq!(
        err(&text),
        "h.json: kinds[1].instances: 'plum2' is used twice"
    );
}

#[test]
fn a_place_to_go_has_no_planes_and_a_placement_has_some() {
    let text = SMALL.replace("\"beacon\": true", "\"beacon\": true, \"planes\": [0.5]");
    assert_eq!(
        err(&text),
        "h.json: locations[1].planes: only a placement has planes: things are not put here"
    );
    let text = SMALL.replace(", \"planes\": [0.4, 0.9]", "");
    assert_eq!(
        err(&text),
        "h.json: locations[0]: a placement needs at least one plane"
    );
}

#[test]
fn a_category_tree_has_no_circle_and_keeps_things_on_placements() {
    let text = SMALL.replace(
        "\"plural\": [\"food\"], \"placement\": \"shelf1\"",
        "\"plural\": [\"food\"], \"parent\": \"fruit\"",
    );
    assert_eq!(
        err(&text),
        "h.json: categories[0].parent: 'food' is among its own parents"
    );
    let text = SMALL.replace("\"placement\": \"shelf1\"", "\"placement\": \"door1\"");
    assert_eq!(
        err(&text),
        "h.json: categories[0].placement: 'door1' is not a placement of the arena"
    );
}

#[test]
fn instances_are_counted_from_one_to_a_hundred() {
    for n in ["0", "101"] {
        let text = SMALL.replace("\"instances\": 2", &format!("\"instances\": {n}"));
        assert!(
            err(&text).starts_with("h.json: kinds[0].instances: "),
            "{}",
            err(&text)
        );
    }
    let text = SMALL.replace("[\"loaf_white\", \"loaf_brown\"]", "[]");
    assert_eq!(
        err(&text),
        "h.json: kinds[1].instances: a kind needs at least one instance"
    );
}

#[test]
fn a_version_2_robot_starts_at_a_place_with_a_pose_or_one_made() {
    let text = SMALL.replace("\"start\": \"door1\"", "\"start\": \"ann\"");
    assert_eq!(
        err(&text),
        "h.json: robot: a robot that starts at a person needs its \"pose\""
    );
    let text = SMALL.replace("\"start\": \"door1\"", "\"start\": \"anne\"");
    assert_eq!(err(&text), "h.json: robot.start: unknown place 'anne'");
    let text = SMALL.replace("\"start\": \"door1\"", "\"start\": \"hall1\"");
    let home = Home::parse(&text, "h.json").unwrap();
    assert_eq!((home.robot.pose.x, home.robot.pose.y), (2.0, 1.5));
}

#[test]
fn a_property_is_a_number_or_a_word() {
    let text = SMALL.replace("\"colour\": \"purple\"", "\"colour\": \" \"");
    assert_eq!(
        err(&text),
        "h.json: kinds[0].properties.colour: a property is a number or a word"
    );
    let text = SMALL.replace("\"colour\": \"purple\"", "\"colour\": [1]");
    assert!(matches!(
        Home::parse(&text, "h.json").unwrap_err(),
        DataError::Syntax { .. }
    ));
}
