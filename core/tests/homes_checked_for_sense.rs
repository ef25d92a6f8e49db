//! A home is checked for sense before anything uses it: its poses and sizes finite and
//! inside the arena, rooms there at all, no field given twice, and bytes that are text.
//! Each test is named after what an attack on steward found accepted (issue 17): a
//! furniture pose at 1.797e308 or sizes of 1e300 were read, and `moveto` never ended;
//! a home without rooms was blamed on the laws ("the laws contradict themselves").

use steward_core::DataError;
use steward_core::home::{ARENA_MARGIN, DEFAULT_HOME, Home};

/// The paper's home with `from` replaced once by `to`.
fn paper_with(from: &str, to: &str) -> String {
    assert!(DEFAULT_HOME.contains(from), "{from}");
    DEFAULT_HOME.replacen(from, to, 1)
}

/// The error of reading `text`, which must be an invalid value: its path and message.
fn invalid(text: &str) -> (String, String) {
    match Home::parse(text, "h.json") {
        Err(DataError::Invalid { at, message, .. }) => (at, message),
        other => panic!("not an invalid value: {other:?}"),
    }
}

/// The first piece of furniture of the paper's home, as its file writes it.
const TABLE_POSE: &str =
    r#""pose": { "x": 6.5, "y": 2.0, "theta": 0.0 }, "size": { "x": 1.6, "y": 0.9 }"#;

#[test]
fn a_furniture_pose_at_1_797e308_is_refused_naming_the_field_and_the_bound() {
    let text = paper_with(
        TABLE_POSE,
        r#""pose": { "x": 1.797e308, "y": 2.0, "theta": 0.0 }, "size": { "x": 1.6, "y": 0.9 }"#,
    );
    let (at, message) = invalid(&text);
    assert_eq!(at, "furniture[0].pose.x");
    assert_eq!(
        message,
        format!(
            "1.797e308 is outside the arena, whose x runs from -3 to 12 m (its rooms, and {ARENA_MARGIN} m about them)"
        )
    );
}

#[test]
fn a_pose_a_little_outside_the_rooms_is_inside_the_arena_and_further_out_is_not() {
    let near = paper_with(
        TABLE_POSE,
        r#""pose": { "x": 6.5, "y": -2.5, "theta": 0.0 }, "size": { "x": 1.6, "y": 0.9 }"#,
    );
    Home::parse(&near, "h.json").unwrap_or_else(|e| panic!("{e}"));
    let far = paper_with(
        TABLE_POSE,
        r#""pose": { "x": 6.5, "y": -3.5, "theta": 0.0 }, "size": { "x": 1.6, "y": 0.9 }"#,
    );
    assert_eq!(invalid(&far).0, "furniture[0].pose.y");
}

#[test]
fn sizes_of_1e300_are_refused_naming_the_field_and_the_bound() {
    let text = paper_with(
        TABLE_POSE,
        r#""pose": { "x": 6.5, "y": 2.0, "theta": 0.0 }, "size": { "x": 1.6, "y": 1e300 }"#,
    );
    let (at, message) = invalid(&text);
    assert_eq!(at, "furniture[0].size.y");
    assert_eq!(
        message,
        "1e300 is no footprint here: a size is in metres, from 0 to the arena's 15 m across"
    );
    let negative = paper_with(
        TABLE_POSE,
        r#""pose": { "x": 6.5, "y": 2.0, "theta": 0.0 }, "size": { "x": -1.6, "y": 0.9 }"#,
    );
    assert_eq!(invalid(&negative).0, "furniture[0].size.x");
}

#[test]
fn a_heading_of_1e300_is_refused() {
    let text = paper_with(
        TABLE_POSE,
        r#""pose": { "x": 6.5, "y": 2.0, "theta": 1e300 }, "size": { "x": 1.6, "y": 0.9 }"#,
    );
    let (at, message) = invalid(&text);
    assert_eq!(at, "furniture[0].pose.theta");
    assert!(message.contains("between -4π and 4π"), "{message}");
}

#[test]
fn a_room_at_1e300_is_refused_rather_than_stretching_the_arena() {
    let text = paper_with(
        r#""max": { "x": 4.0, "y": 4.0 }"#,
        r#""max": { "x": 1e300, "y": 4.0 }"#,
    );
    let (at, message) = invalid(&text);
    assert_eq!(at, "rooms[0].max.x");
    assert!(
        message.contains("more than 1000 m from the map's origin"),
        "{message}"
    );
}

#[test]
fn the_robots_start_and_a_persons_pose_lie_inside_the_arena() {
    let robot = paper_with(r#""x": 3.6, "y": 6.5"#, r#""x": 3.6, "y": 650"#);
    assert_eq!(invalid(&robot).0, "robot.pose.y");
    let home = Home::paper();
    let person = &home.people[0].id;
    let text = DEFAULT_HOME.to_string();
    let at = text
        .find(&format!("\"id\": \"{person}\""))
        .expect("the person");
    let pose = at + text[at..].find("\"x\": ").expect("a pose");
    let text = format!("{}\"x\": -99{}", &text[..pose], {
        let rest = &text[pose + 5..];
        &rest[rest.find(',').expect("a comma")..]
    });
    assert_eq!(invalid(&text).0, "people[0].pose.x");
}

#[test]
fn a_home_without_rooms_is_refused_as_having_no_rooms() {
    let v2 = Home::paper().to_json();
    let mut doc: serde_json::Value = serde_json::from_str(&v2).expect("JSON");
    doc["rooms"] = serde_json::json!([]);
    doc["locations"] = serde_json::json!([]);
    doc["categories"][0]["placement"] = serde_json::Value::Null;
    let (at, message) = invalid(&doc.to_string());
    assert_eq!(at, "rooms");
    assert!(message.starts_with("the home has no rooms"), "{message}");
}

#[test]
fn a_field_given_twice_or_unknown_is_refused_at_its_place() {
    let twice = paper_with("\"version\": 1,", "\"version\": 1, \"name\": \"x\",");
    let e = Home::parse(&twice, "h.json").unwrap_err();
    assert!(
        matches!(&e, DataError::Syntax { line: 3, .. })
            && e.to_string().contains("duplicate field `name`"),
        "{e}"
    );
    let unknown = paper_with("\"version\": 1,", "\"version\": 1, \"colour\": \"blue\",");
    let e = Home::parse(&unknown, "h.json").unwrap_err();
    assert!(e.to_string().contains("unknown field `colour`"), "{e}");
    // A property given twice: a map, which serde would read with the last value.
    let small = Home::paper().to_json();
    let mut doc: serde_json::Value = serde_json::from_str(&small).expect("JSON");
    doc["kinds"][0]["properties"] = serde_json::json!({ "weight": 0.3 });
    let text = doc
        .to_string()
        .replace("\"weight\":0.3", "\"weight\":0.3,\"weight\":0.5");
    let e = Home::parse(&text, "h.json").unwrap_err();
    assert!(e.to_string().contains("weight"), "{e}");
    assert!(e.to_string().contains("twice"), "{e}");
}

#[test]
fn invalid_utf8_in_a_home_is_refused_at_its_line_column_and_byte() {
    let dir = tempfile::tempdir().expect("a directory");
    let path = dir.path().join("home.json");
    let text = paper_with("\"names\": [\"kitchen\"]", "\"names\": [\"kit\u{1}chen\"]");
    let bytes = text.replace('\u{1}', "\u{0}").into_bytes();
    let byte = bytes.iter().position(|b| *b == 0).expect("the marked byte");
    let mut bytes = bytes;
    bytes[byte] = 0xff;
    std::fs::write(&path, &bytes).expect("written");
    let e = Home::load(&path).unwrap_err();
    let before = &text[..byte];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    assert_eq!(
        e,
        DataError::Encoding {
            file: path.display().to_string(),
            line,
            column,
            byte,
            value: 0xff,
        },
        "{e}"
    );
    assert!(
        e.to_string()
            .contains(&format!(":{line}:{column}: not UTF-8 text: byte {byte} ")),
        "{e}"
    );
}
