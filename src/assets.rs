//! Finding the `assets/` folder: `$TUGSIM_ASSETS`, else `./assets`, else next to the executable
//! (`<exe>/../../assets` for a cargo build, `<exe>/../share/tugsim/assets` for an install).

use std::path::PathBuf;

/// The assets folder, if one can be found.
pub fn assets_dir() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("TUGSIM_ASSETS") {
        return Some(PathBuf::from(p));
    }
    let here = PathBuf::from("assets");
    if here.is_dir() {
        return Some(here);
    }
    let exe = std::env::current_exe().ok()?;
    let dir = exe.parent()?;
    [dir.join("../../assets"), dir.join("../share/tugsim/assets"), dir.join("assets")].into_iter().find(|p| p.is_dir())
}

/// Path of the default scenario the trainer opens.
pub fn default_scenario() -> Option<PathBuf> {
    assets_dir().map(|a| a.join("scenarios/escort_standby_10kn.toml"))
}
