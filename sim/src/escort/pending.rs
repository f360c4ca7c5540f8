//! A capability table being computed off the caller's thread: the world is built at once (and
//! `tugsim check` stays fast), and a controller that needs the table before it is ready waits for
//! it. The table does not depend on when it is ready, so a run does not either.

use std::sync::{Arc, Condvar, Mutex, OnceLock};

use super::capability::CapabilityTable;

/// A table that is, or will be, ready.
#[derive(Debug, Default)]
pub struct PendingTable {
    table: OnceLock<CapabilityTable>,
    ready: Mutex<bool>,
    signal: Condvar,
}

impl PendingTable {
    /// A table already computed.
    pub fn ready(table: CapabilityTable) -> Arc<Self> {
        let p = Self::default();
        let _ = p.table.set(table);
        if let Ok(mut r) = p.ready.lock() {
            *r = true;
        }
        Arc::new(p)
    }

    /// Starts `compute` on a thread of its own; a panic there leaves an empty table (no usable
    /// set-point: the controller stands by).
    pub fn spawn(compute: impl FnOnce() -> CapabilityTable + Send + 'static) -> Arc<Self> {
        let p = Arc::new(Self::default());
        let q = p.clone();
        let started = std::thread::Builder::new().name("escort-capability".into()).spawn(move || {
            let table = std::panic::catch_unwind(std::panic::AssertUnwindSafe(compute)).unwrap_or_else(|_| CapabilityTable::empty());
            q.finish(table);
        });
        if started.is_err() {
            // No thread to be had: an empty table rather than a wait that never ends.
            p.finish(CapabilityTable::empty());
        }
        p
    }

    fn finish(&self, table: CapabilityTable) {
        let _ = self.table.set(table);
        if let Ok(mut r) = self.ready.lock() {
            *r = true;
        }
        self.signal.notify_all();
    }

    /// The table, waiting for it if it is still being computed.
    pub fn get(&self) -> &CapabilityTable {
        if let Some(t) = self.table.get() {
            return t;
        }
        if let Ok(mut r) = self.ready.lock() {
            while !*r {
                match self.signal.wait(r) {
                    Ok(g) => r = g,
                    Err(_) => break,
                }
            }
        }
        self.table.get().unwrap_or_else(|| empty())
    }

    /// True once the table is computed.
    pub fn is_ready(&self) -> bool {
        self.table.get().is_some()
    }
}

fn empty() -> &'static CapabilityTable {
    static EMPTY: OnceLock<CapabilityTable> = OnceLock::new();
    EMPTY.get_or_init(CapabilityTable::empty)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pending_table_is_waited_for_and_a_panicking_one_is_empty() {
        let p = PendingTable::spawn(|| {
            std::thread::sleep(std::time::Duration::from_millis(50));
            CapabilityTable::merge(vec![])
        });
        assert!(p.get().speeds_kn().is_empty());
        assert!(p.is_ready());
        let bad = PendingTable::spawn(|| panic!("no capability"));
        assert!(bad.get().speeds_kn().is_empty());
    }
}
