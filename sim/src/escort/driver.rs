//! The escort controller a tug carries in a run: the baseline controller of the seed paper's
//! manoeuvre (`controller.rs`) or the model-based one that carries out pilot orders
//! (`model_based.rs`), behind one interface for the world.

use super::controller::{EscortController, EscortInputs, EscortOutputs};
use super::model_based::ModelBasedController;
use super::order::TugOrder;

/// One tug's escort controller.
#[derive(Clone, Debug)]
pub enum EscortDriver {
    /// The supervisory controller of the seed paper's manoeuvre.
    Baseline(Box<EscortController>),
    /// The model-based controller (capability table, pilot orders).
    ModelBased(Box<ModelBasedController>),
}

impl EscortDriver {
    /// Whether it is driving the tug.
    pub fn enabled(&self) -> bool {
        match self {
            Self::Baseline(c) => c.enabled,
            Self::ModelBased(c) => c.enabled,
        }
    }

    /// Switches it on or off; on, it takes over from the tug's present lever and azimuth.
    pub fn set_enabled(&mut self, enabled: bool, lever: f64, azimuth_rad: f64) {
        if enabled && !self.enabled() {
            match self {
                Self::Baseline(c) => c.take_over(lever),
                Self::ModelBased(c) => c.take_over(lever, azimuth_rad),
            }
        }
        match self {
            Self::Baseline(c) => c.enabled = enabled,
            Self::ModelBased(c) => c.enabled = enabled,
        }
    }

    /// One update.
    pub fn update(&mut self, i: &EscortInputs, dt: f64) -> EscortOutputs {
        match self {
            Self::Baseline(c) => c.update(i, dt),
            Self::ModelBased(c) => c.update(i, dt),
        }
    }

    /// A pilot's order; `Err` with the reason when this controller takes none.
    pub fn order(&mut self, order: TugOrder) -> Result<(), String> {
        match self {
            Self::Baseline(_) => {
                Err("its escort controller is the baseline one, which takes no orders (use controller = \"model_based\")".into())
            }
            Self::ModelBased(c) => {
                c.set_order(order);
                Ok(())
            }
        }
    }

    /// The order being carried out (model-based only).
    pub fn current_order(&self) -> Option<&TugOrder> {
        match self {
            Self::Baseline(_) => None,
            Self::ModelBased(c) => Some(c.order()),
        }
    }

    /// Messages for the event log since the last call.
    pub fn take_events(&mut self) -> Vec<String> {
        match self {
            Self::Baseline(_) => Vec::new(),
            Self::ModelBased(c) => c.take_events(),
        }
    }
}
