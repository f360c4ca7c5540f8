//! A live Rerun viewer behind a bounded queue: the run never waits for the viewer.
//!
//! Rerun's gRPC sink applies backpressure: its `send` blocks once its channel is full, so a
//! viewer that accepts the connection but never reads (a hung viewer, or any program on the
//! viewer's port) stops the run in its logging call — it cannot even see an interrupt — and the
//! final flush waits on it. [`ViewerSink`] puts a queue of at most [`QUEUE_MESSAGES`] messages
//! in front of it, drained by a thread of its own: a message that finds the queue full is
//! dropped and counted ([`ViewerSink::dropped`]), so memory stays bounded and the run goes on at
//! its own pace; a flush waits at most [`FLUSH_LIMIT`], whatever it is asked. When the sink is
//! dropped the queue closes; the thread sends what is left and ends, or, stuck on a viewer that
//! never reads, ends with the process.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

use crossbeam_channel::{Receiver, Sender, TrySendError};
use rerun::log::{ChunkBatcherConfig, LogMsg};
use rerun::sink::{GrpcSink, LogSink, SinkFlushError};

/// Messages queued for the viewer at most.
pub const QUEUE_MESSAGES: usize = 256;
/// Longest a flush waits for the viewer.
pub const FLUSH_LIMIT: Duration = Duration::from_secs(3);

enum Work {
    Log(LogMsg),
    Flush(Duration, Sender<Result<(), SinkFlushError>>),
}

/// The viewer's gRPC sink behind a bounded queue.
pub struct ViewerSink {
    tx: Sender<Work>,
    dropped: Arc<AtomicU64>,
}

impl std::fmt::Debug for ViewerSink {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ViewerSink").field("dropped", &self.dropped.load(Ordering::Relaxed)).finish_non_exhaustive()
    }
}

fn drain(rx: &Receiver<Work>, inner: &GrpcSink) {
    for work in rx {
        match work {
            Work::Log(msg) => inner.send(msg),
            Work::Flush(timeout, reply) => {
                let _ = reply.send(inner.flush_blocking(timeout));
            }
        }
    }
}

impl ViewerSink {
    /// Wraps the gRPC sink; `dropped` counts the messages the viewer did not take in time.
    pub fn new(inner: GrpcSink, dropped: Arc<AtomicU64>) -> std::io::Result<Self> {
        let (tx, rx) = crossbeam_channel::bounded(QUEUE_MESSAGES);
        // Detached on purpose: a viewer that never reads may hold it until the process ends.
        std::thread::Builder::new().name("tugsim-rerun-viewer".into()).spawn(move || drain(&rx, &inner))?;
        Ok(Self { tx, dropped })
    }

    /// Messages dropped so far because the viewer did not keep up.
    pub fn dropped(&self) -> u64 {
        self.dropped.load(Ordering::Relaxed)
    }
}

impl LogSink for ViewerSink {
    fn send(&self, msg: LogMsg) {
        match self.tx.try_send(Work::Log(msg)) {
            Ok(()) => {}
            Err(TrySendError::Full(_) | TrySendError::Disconnected(_)) => {
                self.dropped.fetch_add(1, Ordering::Relaxed);
            }
        }
    }

    fn flush_blocking(&self, timeout: Duration) -> Result<(), SinkFlushError> {
        let limit = timeout.min(FLUSH_LIMIT);
        let start = Instant::now();
        let (reply_tx, reply_rx) = crossbeam_channel::bounded(1);
        self.tx.send_timeout(Work::Flush(limit, reply_tx), limit).map_err(|_| SinkFlushError::Timeout)?;
        let left = limit.saturating_sub(start.elapsed());
        reply_rx.recv_timeout(left).map_err(|_| SinkFlushError::Timeout)?
    }

    fn default_batcher_config(&self) -> ChunkBatcherConfig {
        // A live stream, as the gRPC sink's own.
        ChunkBatcherConfig::LOW_LATENCY
    }
}
