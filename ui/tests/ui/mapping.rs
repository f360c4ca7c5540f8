//! The mapping file: the shipped file equals the default, and bad files name line and field.

use tugsim_ui::input::{Mapping, MappingError, PadButton, PadMode};

const SHIPPED: &str = include_str!("../../../assets/input/gamepad.toml");

fn invalid(text: &str) -> (usize, usize, String, String) {
    match Mapping::from_toml_str(text) {
        Err(MappingError::Invalid { line, column, field, message, .. }) => (line, column, field, message),
        other => panic!("expected an invalid-file error for {text:?}, got {other:?}"),
    }
}

#[test]
fn shipped_file_parses_and_equals_the_default() {
    let parsed = Mapping::from_toml_str(SHIPPED).unwrap_or_else(|e| panic!("shipped mapping: {e}"));
    assert_eq!(parsed, Mapping::default());
    assert_eq!(parsed.pad.mode, PadMode::ThrustVector);
    assert_eq!(parsed.pad.buttons.winch_brake, Some(PadButton::South));
}

#[test]
fn missing_fields_take_the_defaults() {
    let m = Mapping::from_toml_str("[pad]\nmode = \"lever\"\n").unwrap();
    assert_eq!(m.pad.mode, PadMode::Lever);
    assert_eq!(m.pad.dead_zone, Mapping::default().pad.dead_zone);
    assert_eq!(m.keyboard, Mapping::default().keyboard);
    assert_eq!(Mapping::from_toml_str("").unwrap(), Mapping::default());
}

#[test]
fn out_of_range_value_names_line_and_field() {
    let (line, column, field, message) = invalid("# comment\n[pad]\nmode = \"lever\"\ndead_zone = 1.5\n");
    assert_eq!((line, column), (4, 13));
    assert_eq!(field, "pad.dead_zone");
    assert!(message.contains("0.9") && message.contains("1.5"), "{message}");
}

#[test]
fn wrong_type_names_line_and_field() {
    let (line, _, field, message) = invalid("[keyboard]\nslew_deg_s = \"fast\"\n");
    assert_eq!(line, 2);
    assert_eq!(field, "keyboard.slew_deg_s");
    assert!(message.contains("number"), "{message}");
}

#[test]
fn unknown_field_names_line_and_field() {
    let (line, _, field, message) = invalid("[pad]\ndeadzone = 0.1\n");
    assert_eq!(line, 2);
    assert_eq!(field, "pad.deadzone");
    assert!(message.contains("unknown field"), "{message}");
}

#[test]
fn bad_button_name_names_line_and_field() {
    let (line, _, field, message) = invalid("[pad.buttons]\nwinch_brake = \"South\"\npause = \"Strat\"\n");
    assert_eq!(line, 3);
    assert_eq!(field, "pad.buttons.pause");
    assert!(message.contains("Strat") && message.contains("Start"), "{message}");
}

#[test]
fn inline_table_fields_are_named() {
    let (line, _, field, message) = invalid("[pad.axes]\nleft_x = { invert = false, scale = 9.0 }\n");
    assert_eq!(line, 2);
    assert_eq!(field, "pad.axes.left_x.scale");
    assert!(message.contains("4"), "{message}");
}

#[test]
fn bad_mode_names_line_and_field() {
    let (line, _, field, _) = invalid("[pad]\nmode = \"joystick\"\n");
    assert_eq!(line, 2);
    assert_eq!(field, "pad.mode");
}

#[test]
fn errors_from_a_file_carry_its_path() {
    let dir = std::env::temp_dir().join(format!("tugsim-ui-mapping-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("pad.toml");
    std::fs::write(&path, "[pad]\nexpo = 3\n").unwrap();
    let err = Mapping::load(&path).unwrap_err();
    let text = err.to_string();
    assert!(text.starts_with(&format!("{}:2:8: pad.expo:", path.display())), "{text}");
    let missing = Mapping::load(&dir.join("absent.toml")).unwrap_err();
    assert!(matches!(missing, MappingError::Io { .. }));
    std::fs::remove_dir_all(&dir).ok();
}
