//! Parameter sweeps: one sweep file (`assets/sweeps/*.toml`) names a base scenario or escort
//! polar, the parameters to vary (lists or ranges) and the summary keys to collect; its cases are
//! the Cartesian product of the parameters' values (the last listed varies fastest), each run in
//! this process into `DIR/cases/NNNN/` and recorded as a [`CaseRow`] (`row.json`, written last,
//! atomically: a case is done when its `row.json` exists). The table `sweep.csv` has one row per
//! case whichever way the cases ran: all in parallel here ([`runner::run_sweep`]), one at a time
//! by a batch system (`--case I`, then [`runner::collect`]), or on a Dask cluster by the Python
//! package (through [`Sweep::run_case`] and the rows as JSON).
//!
//! * [`file`]: the sweep file read and checked (every problem `file:line:column: field: …`);
//! * [`cases`]: the parameters' values and the case grid;
//! * [`overrides`]: a case's values written into the base file's text;
//! * [`case_run`]: one case run (a scenario headless, or a polar) and its row;
//! * [`table`]: the row and the CSV table;
//! * [`runner`]: the parallel, resumable run with its progress bar, one case, and the collection.

pub mod case_run;
pub mod cases;
pub mod file;
pub mod overrides;
pub mod runner;
pub mod table;

pub use file::{Kind, Sweep};
pub use table::{CaseRow, table_csv};
