//! Progress of long work on stderr, drawn only when stderr is a terminal (indicatif), so that
//! pipes, files and tests see nothing.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::Duration;

/// A bar on stderr when it is a terminal, a hidden one otherwise.
fn bar(len: Option<u64>) -> ProgressBar {
    let target = if std::io::stderr().is_terminal() {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    };
    ProgressBar::with_draw_target(len, target)
}

/// Cleared when dropped, also while unwinding from a panic in the work it reports on.
pub struct Progress(ProgressBar);

impl Drop for Progress {
    fn drop(&mut self) {
        self.0.finish_and_clear();
    }
}

impl Progress {
    /// A bar over the orders `lo..=hi` of a normal form: "H10 of H24", with an estimate.
    pub fn orders(what: &str, lo: u32, hi: u32) -> Progress {
        let b = bar(Some(u64::from(hi.saturating_sub(lo)) + 1));
        b.set_style(
            ProgressStyle::with_template(&format!(
                "{what} {{bar:30}} {{msg}} of H{}  {{elapsed}} (eta {{eta}})",
                2 * hi
            ))
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        b.set_message(format!("H{}", 2 * lo));
        b.enable_steady_tick(Duration::from_millis(250));
        Progress(b)
    }

    /// A spinner with a message, for work whose steps cannot be seen.
    pub fn spinner(what: &str) -> Progress {
        let b = bar(None);
        b.set_style(
            ProgressStyle::with_template("{spinner} {msg}  {elapsed}")
                .unwrap_or_else(|_| ProgressStyle::default_spinner()),
        );
        b.set_message(what.to_string());
        b.enable_steady_tick(Duration::from_millis(250));
        Progress(b)
    }

    /// Order `k` (of `lo..=hi`) is being computed.
    pub fn at_order(&self, lo: u32, k: u32) {
        self.0.set_position(u64::from(k.saturating_sub(lo)));
        self.0.set_message(format!("H{}", 2 * k));
    }

    /// Step `j` of `n` of a second phase (e.g. the eps values of `kamnf periods`).
    pub fn step(&self, what: &str, j: usize, n: usize) {
        self.0.set_length(n as u64);
        self.0.set_position(j as u64);
        self.0.set_message(format!("{what} {}/{n}", j + 1));
    }
}

/// Runs `f` while a bar shows `counter` out of `total` steps (read every 100 ms); the bar's
/// thread ends when `f` returns or panics.
pub fn with_counter<T>(what: &str, total: u64, counter: &AtomicU64, f: impl FnOnce() -> T) -> T {
    with_counter_on(bar(Some(total)), what, counter, f)
}

fn with_counter_on<T>(b: ProgressBar, what: &str, counter: &AtomicU64, f: impl FnOnce() -> T) -> T {
    b.set_style(
        ProgressStyle::with_template(&format!(
            "{what} {{bar:30}} {{percent:>3}}%  {{per_sec}}  {{elapsed}} (eta {{eta}})"
        ))
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    if b.is_hidden() {
        return f();
    }
    /// Sets `done` on every way out of `f`, unwinding included.
    struct Done<'a>(&'a AtomicBool);
    impl Drop for Done<'_> {
        fn drop(&mut self) {
            self.0.store(true, Ordering::Relaxed);
        }
    }
    let done = AtomicBool::new(false);
    let _clear = Progress(b.clone());
    std::thread::scope(|s| {
        s.spawn(|| {
            while !done.load(Ordering::Relaxed) {
                b.set_position(counter.load(Ordering::Relaxed));
                std::thread::sleep(Duration::from_millis(100));
            }
        });
        let _done = Done(&done);
        f()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The old hand-written bar waited for ever when the work panicked.
    #[test]
    fn a_panic_in_the_work_ends_the_bar() {
        let counter = AtomicU64::new(0);
        // a visible bar (drawn nowhere), so that its thread runs
        let b =
            ProgressBar::with_draw_target(Some(10), ProgressDrawTarget::term_like(Box::new(Sink)));
        assert!(!b.is_hidden());
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            with_counter_on(b, "work", &counter, || -> u32 { panic!("the work fails") })
        }));
        assert!(r.is_err());
        let b =
            ProgressBar::with_draw_target(Some(10), ProgressDrawTarget::term_like(Box::new(Sink)));
        let seen = b.clone();
        let v = with_counter_on(b, "work", &counter, || {
            counter.store(7, Ordering::Relaxed);
            std::thread::sleep(Duration::from_millis(350));
            seen.position()
        });
        // the bar's thread read the counter while the work ran
        assert_eq!(v, 7);
        assert!(seen.is_finished());
    }

    #[derive(Debug)]
    struct Sink;
    impl indicatif::TermLike for Sink {
        fn width(&self) -> u16 {
            80
        }
        fn move_cursor_up(&self, _: usize) -> std::io::Result<()> {
            Ok(())
        }
        fn move_cursor_down(&self, _: usize) -> std::io::Result<()> {
            Ok(())
        }
        fn move_cursor_right(&self, _: usize) -> std::io::Result<()> {
            Ok(())
        }
        fn move_cursor_left(&self, _: usize) -> std::io::Result<()> {
            Ok(())
        }
        fn write_line(&self, _: &str) -> std::io::Result<()> {
            Ok(())
        }
        fn write_str(&self, _: &str) -> std::io::Result<()> {
            Ok(())
        }
        fn clear_line(&self) -> std::io::Result<()> {
            Ok(())
        }
        fn flush(&self) -> std::io::Result<()> {
            Ok(())
        }
    }
}
