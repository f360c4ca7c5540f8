//! Shared helpers: asset paths and loading vessels outside a scenario.

use std::path::PathBuf;

use tugsim_sim::config::{Diagnostics, Document, Table};
use tugsim_sim::tanker::{Tanker, read_tanker};

pub fn asset(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../assets").join(rel)
}

pub fn load_tanker(rel: &str) -> Tanker {
    let doc = Document::read(&asset(rel)).expect("vessel file");
    let tree = doc.parse().expect("toml");
    let diag = Diagnostics::new();
    let root = Table::root(&doc, &diag, &tree);
    let t = read_tanker(&root);
    root.finish();
    diag.finish(t).expect("no problems").expect("tanker")
}
