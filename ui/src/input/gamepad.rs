//! The gilrs gamepad source: fills a [`PadState`] once per frame, in the UI thread.
//!
//! gilrs's own filters (dead-zone, jitter) are off: the mapping applies one calibrated dead-zone
//! and expo curve to pad and scripted input alike. No gamepad, no udev, no `/dev/input`, or a
//! failing `Gilrs::new` all mean "no pad": [`GilrsSource::poll`] then returns a disconnected
//! state and the keyboard carries on.

use gilrs::{Axis, Button, GamepadId, Gilrs, GilrsBuilder};

use super::pad::{ButtonSet, PadButton, PadState};

/// A gamepad read through gilrs.
pub struct GilrsSource {
    gilrs: Option<Gilrs>,
    active: Option<GamepadId>,
    name: String,
    error: Option<String>,
}

impl std::fmt::Debug for GilrsSource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GilrsSource")
            .field("available", &self.gilrs.is_some())
            .field("name", &self.name)
            .field("error", &self.error)
            .finish()
    }
}

impl Default for GilrsSource {
    fn default() -> Self {
        Self::new()
    }
}

impl GilrsSource {
    /// Opens gilrs; any failure leaves a source that never reports a pad.
    pub fn new() -> Self {
        // gilrs's platform layer may panic where it cannot start; that is "no pad" as well.
        let built = std::panic::catch_unwind(|| match GilrsBuilder::new().with_default_filters(false).build() {
            Ok(g) => Ok(g),
            Err(gilrs::Error::NotImplemented(_)) => Err("gamepads are not supported on this platform".to_string()),
            Err(e) => Err(format!("gamepad input unavailable: {e}")),
        });
        let (gilrs, error) = match built {
            Ok(Ok(g)) => (Some(g), None),
            Ok(Err(e)) => (None, Some(e)),
            Err(_) => (None, Some("gamepad input unavailable: gilrs failed to start".to_string())),
        };
        Self { gilrs, active: None, name: String::new(), error }
    }

    /// A source that never reports a pad (keyboard only).
    pub fn disabled() -> Self {
        Self { gilrs: None, active: None, name: String::new(), error: None }
    }

    /// Why there is no gamepad input at all, if so.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// Name of the pad in use, empty when none.
    pub fn pad_name(&self) -> &str {
        &self.name
    }

    /// Drains gilrs's events and reads the state of the pad in use (the first connected one,
    /// kept while it stays connected).
    pub fn poll(&mut self) -> PadState {
        let Some(gilrs) = self.gilrs.as_mut() else { return PadState::default() };
        while gilrs.next_event().is_some() {}
        let still = self.active.and_then(|id| gilrs.connected_gamepad(id)).map(|g| g.id());
        self.active = still.or_else(|| gilrs.gamepads().next().map(|(id, _)| id));
        let Some(pad) = self.active.and_then(|id| gilrs.connected_gamepad(id)) else {
            self.name.clear();
            return PadState::default();
        };
        if self.name != pad.name() {
            self.name = pad.name().to_string();
        }
        let trigger = |button: Button, axis: Axis| {
            let b = pad.button_data(button).map_or(0.0, |d| d.value());
            let a = pad.axis_data(axis).map_or(0.0, |d| d.value());
            b.max(a).clamp(0.0, 1.0)
        };
        let buttons: ButtonSet = PadButton::ALL.into_iter().filter(|b| pad.is_pressed(to_gilrs(*b))).collect();
        PadState {
            connected: true,
            left_stick: [pad.value(Axis::LeftStickX), pad.value(Axis::LeftStickY)],
            right_stick: [pad.value(Axis::RightStickX), pad.value(Axis::RightStickY)],
            left_trigger: trigger(Button::LeftTrigger2, Axis::LeftZ),
            right_trigger: trigger(Button::RightTrigger2, Axis::RightZ),
            buttons,
        }
    }
}

/// The gilrs button of a mapping-file button.
pub fn to_gilrs(b: PadButton) -> Button {
    match b {
        PadButton::South => Button::South,
        PadButton::East => Button::East,
        PadButton::North => Button::North,
        PadButton::West => Button::West,
        PadButton::C => Button::C,
        PadButton::Z => Button::Z,
        PadButton::LeftTrigger => Button::LeftTrigger,
        PadButton::LeftTrigger2 => Button::LeftTrigger2,
        PadButton::RightTrigger => Button::RightTrigger,
        PadButton::RightTrigger2 => Button::RightTrigger2,
        PadButton::Select => Button::Select,
        PadButton::Start => Button::Start,
        PadButton::Mode => Button::Mode,
        PadButton::LeftThumb => Button::LeftThumb,
        PadButton::RightThumb => Button::RightThumb,
        PadButton::DPadUp => Button::DPadUp,
        PadButton::DPadDown => Button::DPadDown,
        PadButton::DPadLeft => Button::DPadLeft,
        PadButton::DPadRight => Button::DPadRight,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_match_gilrs() {
        for b in PadButton::ALL {
            assert_eq!(format!("{:?}", to_gilrs(b)), b.name());
        }
    }

    #[test]
    fn no_pad_is_not_an_error_for_poll() {
        let mut s = GilrsSource::new();
        // Wherever this runs, poll must not panic; without a pad it reports disconnected.
        let state = s.poll();
        if !state.connected {
            assert_eq!(state, PadState::default());
        }
        assert!(!GilrsSource::disabled().poll().connected);
    }
}
