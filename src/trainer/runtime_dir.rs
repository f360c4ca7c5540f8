//! A usable `XDG_RUNTIME_DIR` for the windowing stack.
//!
//! Wayland and Mesa look for their sockets and shared memory in `XDG_RUNTIME_DIR` and print
//! "error: XDG_RUNTIME_DIR is invalid" every time they probe when it is unset, relative, not a
//! folder, not ours or open to others. Before the window opens, [`ensure`] checks it; when it
//! is not usable it points it at a private folder (`<temp>/tugsim-runtime-<uid>`, mode 0700)
//! and restarts the program in place with that environment (the process keeps its id; the
//! environment cannot be changed safely once threads may run), saying so in one line.

use std::os::unix::fs::{DirBuilderExt as _, MetadataExt as _, PermissionsExt as _};
use std::os::unix::process::CommandExt as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};

/// Set in the restarted process so that it never restarts twice.
const RESTARTED: &str = "TUGSIM_RUNTIME_DIR_SET";

/// Our user id (the owner of `/proc/self`).
fn uid() -> Option<u32> {
    std::fs::metadata("/proc/self").ok().map(|m| m.uid())
}

/// Whether `dir` is usable as `XDG_RUNTIME_DIR`: absolute, a folder, ours, closed to others.
pub fn usable(dir: &Path, uid: u32) -> bool {
    dir.is_absolute() && std::fs::metadata(dir).is_ok_and(|m| m.is_dir() && m.uid() == uid && m.permissions().mode() & 0o077 == 0)
}

/// Creates (or reuses) the private folder `<temp>/tugsim-runtime-<uid>` with mode 0700.
pub fn private_dir(uid: u32) -> Result<PathBuf> {
    let dir = std::env::temp_dir().join(format!("tugsim-runtime-{uid}"));
    if !dir.exists() {
        std::fs::DirBuilder::new().mode(0o700).create(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    if !usable(&dir, uid) {
        std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o700))
            .with_context(|| format!("{} is not a private folder of ours", dir.display()))?;
    }
    Ok(dir)
}

/// Makes sure the windowing stack finds a usable `XDG_RUNTIME_DIR` (see the module docs).
/// Returns when it is usable already, or when the program cannot be restarted (then with one
/// warning line); otherwise does not return.
pub fn ensure() -> Result<()> {
    let Some(uid) = uid() else { return Ok(()) };
    let current = std::env::var_os("XDG_RUNTIME_DIR").map(PathBuf::from);
    if current.as_deref().is_some_and(|d| usable(d, uid)) || std::env::var_os(RESTARTED).is_some() {
        return Ok(());
    }
    let dir = private_dir(uid)?;
    let why = current.map_or_else(|| "is not set".to_string(), |d| format!("({}) is not usable", d.display()));
    println!("XDG_RUNTIME_DIR {why}: using {}", dir.display());
    let exe = std::env::current_exe().context("cannot find this program to restart it")?;
    let mut args = std::env::args_os();
    let arg0 = args.next().unwrap_or_else(|| exe.clone().into_os_string());
    let err = std::process::Command::new(&exe).arg0(arg0).args(args).env("XDG_RUNTIME_DIR", &dir).env(RESTARTED, "1").exec();
    eprintln!("warning: cannot restart with XDG_RUNTIME_DIR={}: {err}", dir.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn private_dir_is_usable_and_others_are_not() {
        let Some(uid) = uid() else { return };
        let dir = private_dir(uid).unwrap();
        assert!(usable(&dir, uid), "{}", dir.display());
        assert!(!usable(Path::new("relative/dir"), uid));
        assert!(!usable(Path::new("/nonexistent-tugsim-dir"), uid));
        let open = std::env::temp_dir().join(format!("tugsim-open-{}", std::process::id()));
        std::fs::DirBuilder::new().mode(0o755).create(&open).unwrap();
        std::fs::set_permissions(&open, std::fs::Permissions::from_mode(0o755)).unwrap();
        assert!(!usable(&open, uid), "a folder others can read is not private");
        std::fs::remove_dir(&open).unwrap();
    }
}
