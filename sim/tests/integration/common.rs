//! Shared helpers: asset paths and loading vessels outside a scenario.

use std::path::PathBuf;

use tugsim_sim::scenario::read_vessel_file;
use tugsim_sim::tanker::Tanker;
use tugsim_sim::vessel::VesselModel;

pub fn asset(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../assets").join(rel)
}

pub fn load_tanker(rel: &str) -> Tanker {
    match read_vessel_file(&asset(rel)).expect("vessel file") {
        VesselModel::Tanker(t) => *t,
        VesselModel::Tug(_) => panic!("{rel} is a tug"),
    }
}
