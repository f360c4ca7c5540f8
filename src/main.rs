//! `tugsim`: the escort-tug trainer and fast-time escort simulator.
//!
//! With no arguments it opens the trainer on the default escort scenario (or, with no display,
//! says so and runs it headless). Subcommands run scenarios headless, check files, and run the
//! engineering tools (trials, towline calculator, escort polars, benchmarks) and keep the trainee
//! records. See `tugsim --help`.

use std::process::ExitCode;

use clap::Parser as _;

fn is_broken_pipe(e: &(dyn std::error::Error + 'static)) -> bool {
    let pipe = |io: &std::io::Error| io.kind() == std::io::ErrorKind::BrokenPipe;
    e.downcast_ref::<std::io::Error>().is_some_and(pipe)
        || e.downcast_ref::<csv::Error>().is_some_and(|c| matches!(c.kind(), csv::ErrorKind::Io(io) if pipe(io)))
}

/// A `println!` to a reader that went away panics in the standard library: end quietly instead,
/// as the error path below does.
fn quiet_on_broken_pipe() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let payload = info.payload();
        let text = payload.downcast_ref::<String>().map(String::as_str).or_else(|| payload.downcast_ref::<&str>().copied()).unwrap_or("");
        if text.starts_with("failed printing to stdout") && text.contains("Broken pipe") {
            std::process::exit(0);
        }
        default(info);
    }));
}

fn main() -> ExitCode {
    quiet_on_broken_pipe();
    let cli = tugsim::cli::Cli::parse();
    match tugsim::cli::dispatch(cli) {
        Ok(code) => code,
        // The reader of our output went away (`tugsim … | head`): not an error of ours.
        Err(e) if e.chain().any(is_broken_pipe) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(1)
        }
    }
}
