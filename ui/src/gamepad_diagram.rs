//! A labelled gamepad diagram of a mapping, painted with the [`egui::Painter`]: the pad's outline
//! with sticks, triggers, bumpers, d-pad and buttons, and leader lines to what each one does.
//! The README shows it (rendered by the UI tests to `ui/tests/snapshots/gamepad_mapping.png`).

use egui::{Align2, Pos2, Rect, Sense, Shape, Stroke, StrokeKind, Ui, Vec2, pos2, vec2};

use crate::input::bindings::stick_action;
use crate::input::{Mapping, PadButton, PadMode};
use crate::instruments::common::{LABEL, label_font};
use crate::palette::{Palette, mix};

/// Where a control sits on the pad, relative to the pad's centre [points at scale 1].
fn button_pos(b: PadButton) -> Vec2 {
    match b {
        PadButton::North => vec2(100.0, -58.0),
        PadButton::South => vec2(100.0, -6.0),
        PadButton::West => vec2(74.0, -32.0),
        PadButton::East => vec2(126.0, -32.0),
        PadButton::C => vec2(126.0, -58.0),
        PadButton::Z => vec2(126.0, -6.0),
        PadButton::LeftTrigger => vec2(-110.0, -96.0),
        PadButton::RightTrigger => vec2(110.0, -96.0),
        PadButton::LeftTrigger2 => vec2(-110.0, -116.0),
        PadButton::RightTrigger2 => vec2(110.0, -116.0),
        PadButton::Select => vec2(-30.0, -44.0),
        PadButton::Start => vec2(30.0, -44.0),
        PadButton::Mode => vec2(0.0, -16.0),
        PadButton::LeftThumb => vec2(-100.0, -32.0),
        PadButton::RightThumb => vec2(48.0, 30.0),
        PadButton::DPadUp => vec2(-48.0, 12.0),
        PadButton::DPadDown => vec2(-48.0, 48.0),
        PadButton::DPadLeft => vec2(-66.0, 30.0),
        PadButton::DPadRight => vec2(-30.0, 30.0),
    }
}

/// Distance from a control's centre to its outline along a leader line [points at scale 1].
fn control_radius(b: PadButton) -> f32 {
    match b {
        PadButton::LeftThumb | PadButton::RightThumb => 25.0,
        PadButton::LeftTrigger2 | PadButton::RightTrigger2 => 12.0,
        PadButton::LeftTrigger | PadButton::RightTrigger => 9.0,
        PadButton::North | PadButton::South | PadButton::West | PadButton::East | PadButton::C | PadButton::Z => 12.0,
        PadButton::Select | PadButton::Start | PadButton::Mode => 10.0,
        PadButton::DPadUp | PadButton::DPadDown | PadButton::DPadLeft | PadButton::DPadRight => 10.0,
    }
}

/// A filled arrow head on a d-pad arm, pointing away from the pad's centre.
fn common_triangle(painter: &egui::Painter, centre: Pos2, arm: Pos2, pal: &Palette) {
    let dir = (arm - centre).normalized();
    let tip = arm + dir * 5.0;
    let n = vec2(-dir.y, dir.x);
    let base = tip - dir * 9.0;
    painter.add(Shape::convex_polygon(vec![tip, base + n * 5.0, base - n * 5.0], pal.enhanced, Stroke::NONE));
}

/// Paints the diagram into the available space (about 960 × 500 points is a good size).
pub fn gamepad_diagram_ui(ui: &mut Ui, mapping: &Mapping, pal: &Palette) -> egui::Response {
    let size = ui.available_size().max(vec2(760.0, 420.0));
    let (rect, response) = ui.allocate_exact_size(size, Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 0.0, pal.background);
    painter.text(
        rect.center_top() + vec2(0.0, 14.0),
        Align2::CENTER_TOP,
        "tugsim — default gamepad mapping (assets/input/gamepad.toml)",
        label_font(17.0),
        pal.regular,
    );
    painter.text(
        rect.center_top() + vec2(0.0, 38.0),
        Align2::CENTER_TOP,
        format!("{} mode · left hand = PORT drive, right hand = STARBOARD drive", mapping.pad.mode.label().to_lowercase()),
        label_font(13.0),
        pal.dim,
    );

    let c = pos2(rect.center().x, rect.center().y + 24.0);
    let k = 1.15;
    let at = |v: Vec2| c + v * k;
    let body = Rect::from_center_size(at(vec2(0.0, -26.0)), vec2(300.0, 128.0) * k);

    // What is assigned, and where.
    let mut labels: Vec<(PadButton, String)> = vec![
        (PadButton::LeftTrigger2, format!("LT / L2: winch heave in, up to {:.1} m/s", mapping.pad.triggers.heave_in_max_m_s)),
        (PadButton::RightTrigger2, format!("RT / R2: winch pay out, up to {:.1} m/s", mapping.pad.triggers.pay_out_max_m_s)),
        (PadButton::LeftThumb, format!("Left stick: {}", stick_action(mapping.pad.mode, "PORT", mapping))),
        (PadButton::RightThumb, format!("Right stick: {}", stick_action(mapping.pad.mode, "STBD", mapping))),
    ];
    for (action, button) in mapping.pad.buttons.entries() {
        if let Some(b) = button {
            labels.push((b, format!("{}: {}", b.common_label(), action.description())));
        }
    }
    let assigned: Vec<PadButton> = labels.iter().map(|(b, _)| *b).collect();

    // Body: union of a rounded top and two grips, outlined by painting expanded shapes first.
    let grips = [at(vec2(-112.0, 34.0)), at(vec2(112.0, 34.0))];
    let grip_r = 58.0 * k;
    let outline = mix(pal.background, pal.regular, 0.7);
    let fill = mix(pal.background, pal.regular, 0.08);
    let part = mix(pal.background, pal.regular, 0.15);
    for (grow, color) in [(2.0, outline), (0.0, fill)] {
        painter.rect_filled(body.expand(grow), 62.0 * k, color);
        for g in grips {
            painter.circle_filled(g, grip_r + grow, color);
        }
    }
    let stroke_of = |b: PadButton| {
        if assigned.contains(&b) { Stroke::new(2.5, pal.enhanced) } else { Stroke::new(1.5, outline) }
    };
    // Triggers and bumpers above the body.
    for (b, w, h) in [
        (PadButton::LeftTrigger2, 56.0, 18.0),
        (PadButton::RightTrigger2, 56.0, 18.0),
        (PadButton::LeftTrigger, 72.0, 12.0),
        (PadButton::RightTrigger, 72.0, 12.0),
    ] {
        let r = Rect::from_center_size(at(button_pos(b)), vec2(w, h) * k);
        painter.rect(r, 5.0, fill, stroke_of(b), StrokeKind::Outside);
    }
    // Sticks.
    for b in [PadButton::LeftThumb, PadButton::RightThumb] {
        painter.circle(at(button_pos(b)), 24.0 * k, part, stroke_of(b));
        painter.circle_stroke(at(button_pos(b)), 13.0 * k, Stroke::new(1.0, outline));
    }
    // D-pad, its assigned arms marked.
    let dc = at(vec2(-48.0, 30.0));
    for r in [Rect::from_center_size(dc, vec2(54.0, 18.0) * k), Rect::from_center_size(dc, vec2(18.0, 54.0) * k)] {
        painter.rect(r, 3.0, part, Stroke::new(1.5, outline), StrokeKind::Inside);
    }
    for b in [PadButton::DPadUp, PadButton::DPadDown, PadButton::DPadLeft, PadButton::DPadRight] {
        if assigned.contains(&b) {
            common_triangle(&painter, dc, at(button_pos(b)), pal);
        }
    }
    // Face buttons and menu buttons.
    for (b, text) in [(PadButton::North, "Y"), (PadButton::South, "A"), (PadButton::West, "X"), (PadButton::East, "B")] {
        painter.circle(at(button_pos(b)), 11.0 * k, part, stroke_of(b));
        painter.text(at(button_pos(b)), Align2::CENTER_CENTER, text, label_font(12.0), pal.regular);
    }
    for b in [PadButton::Select, PadButton::Start] {
        painter.rect(Rect::from_center_size(at(button_pos(b)), vec2(20.0, 10.0) * k), 5.0, fill, stroke_of(b), StrokeKind::Outside);
    }
    painter.circle(at(button_pos(PadButton::Mode)), 9.0 * k, fill, stroke_of(PadButton::Mode));

    // Labels, with leader lines that end at the edge of their control.
    let (mut left, mut right): (Vec<_>, Vec<_>) = labels.into_iter().partition(|(b, _)| button_pos(*b).x < 0.0);
    let top = rect.top() + 74.0;
    let bottom = rect.bottom() - 56.0;
    for (side, list) in [(-1.0f32, &mut left), (1.0, &mut right)] {
        list.sort_by(|a, b| button_pos(a.0).y.total_cmp(&button_pos(b.0).y));
        let n = list.len().max(1) as f32;
        let x = if side < 0.0 { rect.left() + 24.0 } else { rect.right() - 24.0 };
        let edge = if side < 0.0 { body.left() - 60.0 * k } else { body.right() + 60.0 * k };
        for (i, (button, text)) in list.iter().enumerate() {
            let anchor = at(button_pos(*button));
            let y = top + (bottom - top) * (i as f32 + 0.5) / n;
            let align = if side < 0.0 { Align2::LEFT_CENTER } else { Align2::RIGHT_CENTER };
            let g = painter.layout(text.clone(), label_font(LABEL + 2.0), pal.regular, (edge - x).abs() - 24.0);
            let r = align.anchor_size(pos2(x, y), g.size());
            painter.galley(r.min, g, pal.regular);
            let start = pos2(if side < 0.0 { r.right() + 6.0 } else { r.left() - 6.0 }, y);
            let knee = pos2(edge, y);
            let end = anchor + (knee - anchor).normalized() * control_radius(*button) * k;
            painter.add(Shape::line(vec![start, knee, end], Stroke::new(1.0, pal.enhanced)));
        }
    }

    let other = mapping.pad.mode.toggled();
    let footer = match other {
        PadMode::Lever => format!(
            "Lever mode (switch with {}): stick Y = throttle lever, stick X = slew azimuth up to {:.0} °/s",
            mapping.pad.buttons.switch_mode.map_or("the mode button", |b| b.common_label()),
            mapping.pad.max_slew_deg_s
        ),
        PadMode::ThrustVector => "Thrust-vector mode: stick direction = azimuth, deflection = throttle".to_string(),
    };
    painter.text(rect.center_bottom() - vec2(0.0, 34.0), Align2::CENTER_BOTTOM, footer, label_font(13.0), pal.dim);
    painter.text(
        rect.center_bottom() - vec2(0.0, 14.0),
        Align2::CENTER_BOTTOM,
        format!(
            "Dead-zone {:.0} % (inside it the azimuth holds and the throttle goes to idle), expo {:.2}. Keyboard fallback: F1 lists all keys.",
            mapping.pad.dead_zone * 100.0,
            mapping.pad.expo
        ),
        label_font(13.0),
        pal.dim,
    );
    response
}
