//! Keeps the physics thread's clock steady while a software rasteriser draws and background
//! tables are computed.
//!
//! Without a GPU the rasteriser's worker threads (Mesa's llvmpipe/lavapipe: `llvmpipe-N`, one
//! per core) take every core for most of each frame, and the physics thread, which sleeps to its
//! next step, waits for one of them to be descheduled: measured at 1280×720 on a 2-core machine,
//! half of its wake-ups were more than 3 ms late and the 99th percentile 12 ms. Raising its own
//! priority needs privileges a trainee's account does not have; lowering others' never does. So
//! the rasteriser's workers, Mesa's shader-cache threads and the escort-capability tables'
//! background computation get a nice value of [`BACKGROUND_NICE`]: they keep the cores while
//! nothing else wants them, and yield at once when the physics thread (nice 0) wakes. The frame
//! rate is unchanged (they still get all the idle time); the lateness after start-up fell to a
//! p99 of 3–5 ms.
//!
//! Linux only (threads are found by name under `/proc/self/task`); elsewhere nothing is done.

/// Nice value given to the background threads (0 normal, 19 lowest).
pub const BACKGROUND_NICE: i32 = 19;

/// Thread names (their first 15 bytes, as the kernel keeps them) of the background threads:
/// a prefix, or with a leading `:` a part of the name.
const BACKGROUND_THREADS: [&str; 3] = ["llvmpipe-", ":disk$", "escort-capabil"];

/// True when `name` (a thread's `comm`) is one of the background threads.
pub fn is_background_thread(name: &str) -> bool {
    let name = name.trim_end();
    BACKGROUND_THREADS.iter().any(|p| match p.strip_prefix(':') {
        Some(part) => name.contains(&format!(":{part}")),
        None => name.starts_with(p),
    })
}

/// Gives every background thread of this process that does not have it yet the nice value
/// [`BACKGROUND_NICE`]; returns how many were changed. Cheap (a listing of the process's
/// threads), so it is called again as the renderer and the capability tables start new ones.
#[cfg(target_os = "linux")]
pub fn lower_background_threads() -> usize {
    use rustix::process::{Pid, getpriority_process, setpriority_process};
    let Ok(tasks) = std::fs::read_dir("/proc/self/task") else { return 0 };
    let mut changed = 0;
    for task in tasks.flatten() {
        let Some(tid) = task.file_name().to_str().and_then(|s| s.parse::<i32>().ok()).and_then(Pid::from_raw) else { continue };
        let Ok(name) = std::fs::read_to_string(task.path().join("comm")) else { continue };
        if !is_background_thread(&name) {
            continue;
        }
        // On Linux PRIO_PROCESS with a thread id sets that thread alone. A thread that has
        // exited in the meantime makes the calls fail, which is ignored.
        let below = getpriority_process(Some(tid)).is_ok_and(|p| p < BACKGROUND_NICE);
        if below && setpriority_process(Some(tid), BACKGROUND_NICE).is_ok() {
            changed += 1;
        }
    }
    changed
}

/// Not Linux: nothing to do.
#[cfg(not(target_os = "linux"))]
pub fn lower_background_threads() -> usize {
    0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn background_threads_are_known_by_name() {
        assert!(is_background_thread("llvmpipe-0\n"));
        assert!(is_background_thread("llvmpipe-12"));
        assert!(is_background_thread("tugsim:disk$0\n"));
        assert!(is_background_thread("escort-capabili\n"));
        for other in ["tugsim", "tugsim-physics", "gilrs", "llvmpipe", "disk$0"] {
            assert!(!is_background_thread(other), "{other}");
        }
    }

    #[cfg(target_os = "linux")]
    #[test]
    fn a_thread_named_like_a_worker_is_lowered_and_others_are_not() {
        use rustix::process::getpriority_process;
        let (ready_tx, ready_rx) = std::sync::mpsc::channel();
        let (done_tx, done_rx) = std::sync::mpsc::channel::<()>();
        let worker = std::thread::Builder::new()
            .name("llvmpipe-7".into())
            .spawn(move || {
                ready_tx.send(()).unwrap();
                done_rx.recv().ok();
                getpriority_process(Some(rustix::thread::gettid())).unwrap()
            })
            .unwrap();
        ready_rx.recv().unwrap();
        assert!(lower_background_threads() >= 1);
        done_tx.send(()).unwrap();
        assert_eq!(worker.join().unwrap(), BACKGROUND_NICE);
        let own = getpriority_process(Some(rustix::thread::gettid())).unwrap();
        assert!(own < BACKGROUND_NICE, "the calling thread keeps its priority ({own})");
    }
}
