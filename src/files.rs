//! Safe file handling for every output and input of the program:
//!
//! * outputs are written to a temporary file beside the target and renamed over it when complete
//!   ([`AtomicFile`], [`write_atomic`]): a reader never sees half a file, an interrupted tool leaves
//!   the old file or none;
//! * an output that is one of the inputs (the same path, or the same file under another name:
//!   same device and inode) is refused before anything is written ([`refuse_overwriting_input`]);
//! * inputs are read only from regular files and only up to a size cap ([`read_input`]), so
//!   `/dev/zero` or a FIFO is refused instead of eating memory or blocking;
//! * Ctrl-C and SIGTERM set one flag ([`interrupt_flag`]) that runs and tools poll, so they stop
//!   with complete files (exit 130).

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::sync::{Arc, OnceLock};

use anyhow::{Context, Result, bail};

/// Largest input file read [bytes]: far above any scenario, vessel or cases file (64 MiB).
pub const MAX_INPUT_BYTES: u64 = 64 << 20;

/// Reads a text input: a regular file no larger than [`MAX_INPUT_BYTES`].
pub fn read_input(path: &Path) -> Result<String> {
    check_regular(path)?;
    let meta = std::fs::metadata(path).with_context(|| format!("cannot read {}", path.display()))?;
    if meta.len() > MAX_INPUT_BYTES {
        bail!("{}: the file is {} bytes, more than the {} bytes an input may have", path.display(), meta.len(), MAX_INPUT_BYTES);
    }
    std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))
}

/// Fails unless `path` is a regular file (a device, a FIFO, a socket or a folder is refused).
pub fn check_regular(path: &Path) -> Result<()> {
    let meta = std::fs::metadata(path).with_context(|| format!("cannot read {}", path.display()))?;
    if !meta.is_file() {
        bail!("{}: not a regular file (a device, pipe, socket or folder cannot be an input)", path.display());
    }
    Ok(())
}

/// True when `a` and `b` name the same existing file (same path, or same device and inode).
pub fn same_file(a: &Path, b: &Path) -> bool {
    if let (Ok(ca), Ok(cb)) = (std::fs::canonicalize(a), std::fs::canonicalize(b))
        && ca == cb
    {
        return true;
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if let (Ok(ma), Ok(mb)) = (std::fs::metadata(a), std::fs::metadata(b)) {
            return ma.dev() == mb.dev() && ma.ino() == mb.ino();
        }
    }
    false
}

/// Refuses an output path that is one of the inputs.
pub fn refuse_overwriting_input(output: &Path, inputs: &[&Path]) -> Result<()> {
    for i in inputs {
        if same_file(output, i) {
            bail!("{}: the output is the input file {}; give another output path", output.display(), i.display());
        }
    }
    Ok(())
}

/// A file being written under a temporary name, renamed over the target by [`AtomicFile::commit`].
/// Dropped without a commit, it removes the temporary file (the target is untouched).
pub struct AtomicFile {
    target: PathBuf,
    temp: PathBuf,
    out: Option<BufWriter<File>>,
}

impl AtomicFile {
    /// Starts writing `target`.
    pub fn create(target: &Path) -> Result<Self> {
        let name = target.file_name().map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
        let temp = target.with_file_name(format!(".{name}.tmp-{}", std::process::id()));
        let file = File::create(&temp).with_context(|| format!("cannot create {}", temp.display()))?;
        Ok(Self { target: target.to_path_buf(), temp, out: Some(BufWriter::new(file)) })
    }

    /// The target path.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Flushes, syncs and renames the file into place.
    pub fn commit(mut self) -> Result<()> {
        let Some(out) = self.out.take() else { return Ok(()) };
        let file = out.into_inner().map_err(|e| anyhow::anyhow!("cannot write {}: {}", self.target.display(), e.error()))?;
        file.sync_all().with_context(|| format!("cannot write {}", self.target.display()))?;
        std::fs::rename(&self.temp, &self.target).with_context(|| format!("cannot write {}", self.target.display()))
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match &mut self.out {
            Some(o) => o.write(buf),
            None => Err(std::io::Error::other("file already committed")),
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.out.as_mut().map_or(Ok(()), BufWriter::flush)
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.out.take().is_some() {
            let _ = std::fs::remove_file(&self.temp);
        }
    }
}

/// Writes a whole file through a temporary file and a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut f = AtomicFile::create(path)?;
    f.write_all(bytes).with_context(|| format!("cannot write {}", path.display()))?;
    f.commit()
}

/// The process's interrupt flag, once made.
static FLAG: OnceLock<Arc<AtomicBool>> = OnceLock::new();

/// The process's interrupt flag, set by Ctrl-C or SIGTERM (installed once, on first use).
pub fn interrupt_flag() -> Arc<AtomicBool> {
    FLAG.get_or_init(|| {
        let flag = Arc::new(AtomicBool::new(false));
        let f = flag.clone();
        // Without a handler (one was installed elsewhere) Ctrl-C ends the process as usual.
        let _ = ctrlc::set_handler(move || f.store(true, std::sync::atomic::Ordering::SeqCst));
        flag
    })
    .clone()
}

/// For a host that keeps the process's signals to itself (the Python interpreter that imports
/// the Python package): the interrupt flag made without a signal handler, for the host to set
/// (and clear) itself. Called before any [`interrupt_flag`], it keeps Ctrl-C and SIGTERM the
/// host's; afterwards it returns the flag already made.
pub fn interrupt_flag_for_host() -> Arc<AtomicBool> {
    FLAG.get_or_init(|| Arc::new(AtomicBool::new(false))).clone()
}

/// True once Ctrl-C or SIGTERM was received.
pub fn interrupted() -> bool {
    interrupt_flag().load(std::sync::atomic::Ordering::Relaxed)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]
    use super::*;

    #[test]
    fn atomic_file_appears_only_on_commit_and_same_file_sees_through_links() {
        let dir = std::env::temp_dir().join(format!("tugsim-files-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("a.csv");
        {
            let mut f = AtomicFile::create(&p).unwrap();
            f.write_all(b"x").unwrap();
            assert!(!p.exists());
        }
        assert!(!p.exists(), "dropped without commit: nothing");
        write_atomic(&p, b"hello").unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "hello");
        let link = dir.join("b.csv");
        let _ = std::fs::remove_file(&link);
        std::fs::hard_link(&p, &link).unwrap();
        assert!(same_file(&p, &link));
        assert!(refuse_overwriting_input(&link, &[&p]).is_err());
        assert!(read_input(Path::new("/dev/zero")).is_err());
        assert!(read_input(&dir).is_err());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
