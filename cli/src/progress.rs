//! The progress of a build on stderr (`--progress`): an indicatif bar on a terminal, plain
//! lines elsewhere, fed by `Diagram::build_with_progress`. stdout is never touched.

use std::io::{self, IsTerminal, Write};
use std::time::Instant;

use evd::{Ball, Diagram, Error, Flow, Options, Progress, Stage};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// `--progress`, `--no-progress`, or neither (a bar only when stderr is a terminal).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ProgressChoice {
    #[default]
    Auto,
    On,
    Off,
}

/// Steps of the bar: the build's fraction in thousandths.
const STEPS: u64 = 1000;

/// Builds the diagram, with its progress on stderr if `choice` asks for it.
pub fn build(balls: &[Ball], options: &Options, choice: ProgressChoice) -> Result<Diagram, Error> {
    let terminal = io::stderr().is_terminal();
    let show = match choice {
        ProgressChoice::On => true,
        ProgressChoice::Off => false,
        ProgressChoice::Auto => terminal,
    };
    if !show {
        Diagram::build(balls, options)
    } else if terminal {
        build_with_bar(balls, options)
    } else {
        build_with_log_lines(balls, options)
    }
}

/// A bar redrawn in place (indicatif limits the redraws to 20 a second), gone once done.
fn build_with_bar(balls: &[Ball], options: &Options) -> Result<Diagram, Error> {
    let style = ProgressStyle::with_template("[{elapsed_precise}] {bar:25} {percent:>3}% {wide_msg}")
        .expect("the template is valid")
        .progress_chars("=> ");
    let bar = ProgressBar::with_draw_target(Some(STEPS), ProgressDrawTarget::stderr()).with_style(style);
    let result = Diagram::build_with_progress(balls, options, &mut |p| {
        bar.set_position(thousandths(&p));
        bar.set_message(describe(&p));
        Flow::Continue
    });
    bar.finish_and_clear();
    result
}

/// For a file or a pipe, where a redrawn bar would leave cursor movements: a plain line at each
/// stage and at most one a second within a stage.
fn build_with_log_lines(balls: &[Ball], options: &Options) -> Result<Diagram, Error> {
    let start = Instant::now();
    let mut last: Option<(Stage, Instant)> = None;
    Diagram::build_with_progress(balls, options, &mut |p| {
        let now = Instant::now();
        let due = match last {
            None => true,
            Some((stage, at)) => stage != p.stage || now.duration_since(at).as_secs_f64() >= 1.0,
        };
        if due {
            last = Some((p.stage, now));
            let seconds = now.duration_since(start).as_secs_f64();
            // A failed write to stderr must not stop the build; the line is only informative.
            let _ = writeln!(io::stderr().lock(), "evd: {:>3}% {} ({seconds:.1} s)", thousandths(&p) / 10, describe(&p));
        }
        Flow::Continue
    })
}

fn thousandths(p: &Progress) -> u64 {
    (p.fraction * STEPS as f64).floor() as u64
}

fn describe(p: &Progress) -> String {
    let stage = match p.stage {
        Stage::Preparing => "preparing",
        Stage::Tracing => "tracing",
        Stage::Completing => "completing",
        Stage::Assembling => "assembling",
        Stage::Done => "done",
    };
    format!("{stage}: {} vertices, {} edges", p.vertices, p.edges)
}
