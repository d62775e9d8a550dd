//! The main loop, generic over the backend, and the real terminal around it.
//!
//! Each frame: take the live run's events for a few milliseconds at most,
//! advance playback by the wall time since the last frame (many crossings per
//! frame at high speed), draw, then wait briefly for keys. The algorithm runs
//! on its own thread, so neither a fast nor a slow run holds the screen.

use super::action;
use super::app::App;
use super::signals::{Catch, Interrupted, SIGINT};
use ratatui::Terminal;
use ratatui::backend::Backend;
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{
    self, Event, KeyCode, KeyEvent, KeyEventKind, KeyModifiers, MouseEvent,
};
use ratatui::layout::Rect;
use ratatui::widgets::Widget;
use std::time::{Duration, Instant};

/// What the main loop drives: the stepper, or the side-by-side compare.
pub trait Screen {
    /// Takes live runs' events for at most `budget`.
    fn drain(&mut self, budget: Duration);
    /// Advances playback by `dt` of wall time.
    fn tick(&mut self, dt: Duration);
    /// Whether something moves on its own (playing, or a run still going).
    fn busy(&self) -> bool;
    fn quitting(&self) -> bool;
    fn key(&mut self, key: KeyEvent);
    /// A mouse event; the screen is the size `resize` last gave.
    fn mouse(&mut self, _ev: MouseEvent) {}
    /// The size the next frame is drawn at.
    fn resize(&mut self, _area: Rect) {}
    fn draw(&self, area: Rect, buf: &mut Buffer);
}

impl Screen for App {
    fn drain(&mut self, budget: Duration) {
        App::drain(self, budget)
    }

    fn tick(&mut self, dt: Duration) {
        App::tick(self, dt)
    }

    fn busy(&self) -> bool {
        self.playing() || self.running()
    }

    fn quitting(&self) -> bool {
        App::quitting(self)
    }

    fn key(&mut self, key: KeyEvent) {
        if let Some(a) = action::for_key(key, self.mode(), self.help_shown()) {
            self.update(a);
        }
    }

    fn mouse(&mut self, ev: MouseEvent) {
        App::mouse(self, ev)
    }

    fn resize(&mut self, area: Rect) {
        App::resize(self, area)
    }

    fn draw(&self, area: Rect, buf: &mut Buffer) {
        self.render(area, buf)
    }
}

/// Time per frame spent taking events from a live run.
const DRAIN_BUDGET: Duration = Duration::from_millis(4);
/// The wait for input while something moves (about 60 frames a second).
const BUSY_WAIT: Duration = Duration::from_millis(16);
/// The wait for input while nothing moves.
const IDLE_WAIT: Duration = Duration::from_millis(250);

pub type LoopError = Box<dyn std::error::Error>;

/// Runs the stepper until the user quits. `poll` waits up to the given time
/// for one terminal event.
pub fn run_loop<B: Backend, S: Screen>(
    terminal: &mut Terminal<B>,
    app: &mut S,
    mut poll: impl FnMut(Duration) -> std::io::Result<Option<Event>>,
) -> Result<(), LoopError>
where
    B::Error: 'static,
{
    let mut last = Instant::now();
    while !app.quitting() {
        app.drain(DRAIN_BUDGET);
        let now = Instant::now();
        app.tick(now - last);
        last = now;
        let size = terminal.size()?;
        app.resize(Rect::new(0, 0, size.width, size.height));
        terminal.draw(|frame| {
            let area = frame.area();
            app.draw(area, frame.buffer_mut())
        })?;
        let mut wait = if app.busy() { BUSY_WAIT } else { IDLE_WAIT };
        // Take every key already typed (a held key repeats), then draw again.
        while let Some(ev) = poll(wait)? {
            wait = Duration::ZERO;
            match ev {
                Event::Key(key) => app.key(key),
                Event::Mouse(m) => app.mouse(m),
                _ => {}
            }
            if app.quitting() {
                break;
            }
        }
    }
    Ok(())
}

/// Restores the terminal when dropped: on quit, on error, on a signal and
/// while unwinding. Errors are ignored: after SIGHUP there may be no terminal
/// left to restore.
struct Restore;

impl Drop for Restore {
    fn drop(&mut self) {
        let _ = ratatui::crossterm::execute!(std::io::stdout(), event::DisableMouseCapture);
        let _ = ratatui::try_restore();
    }
}

/// Takes over the terminal (raw mode, alternate screen, a panic hook that
/// gives it back), runs the stepper, and restores the terminal however the
/// loop ends. SIGTERM, SIGHUP, SIGINT and Ctrl-C end it with an
/// [`Interrupted`] error (see [`interrupted`]).
pub fn run_in_terminal(app: &mut impl Screen) -> Result<(), LoopError> {
    // Caught before the terminal changes, so no moment leaves it broken.
    let signals = Catch::new()?;
    let mut terminal = ratatui::try_init()?;
    exit_when_hung_up();
    let _restore = Restore;
    // The wheel, clicks and drags; every one of them has a key as well.
    ratatui::crossterm::execute!(std::io::stdout(), event::EnableMouseCapture)?;
    let stop = |i: Interrupted| std::io::Error::other(i);
    run_loop(&mut terminal, app, |timeout| {
        // A signal may also cut the wait short (EINTR): look again after it.
        let ready = event::poll(timeout);
        if let Some(i) = signals.received() {
            return Err(stop(i));
        }
        match ready {
            Ok(true) => {}
            Ok(false) => return Ok(None),
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => return Ok(None),
            Err(e) => return Err(e),
        }
        match event::read()? {
            Event::Key(k)
                if k.kind == KeyEventKind::Press
                    && k.modifiers.contains(KeyModifiers::CONTROL)
                    && k.code == KeyCode::Char('c') =>
            {
                Err(stop(Interrupted { signal: SIGINT }))
            }
            ev => Ok(Some(ev)),
        }
    })
}

/// The signal that ended [`run_in_terminal`], if that is why it failed.
pub fn interrupted(e: &LoopError) -> Option<Interrupted> {
    e.downcast_ref::<std::io::Error>()?
        .get_ref()?
        .downcast_ref::<Interrupted>()
        .copied()
}

/// Ends the process (exit 129, as a hang-up would) once the terminal on
/// standard input is gone: a closed terminal reads as endless end-of-file,
/// on which crossterm's event reading spins for ever and the main loop never
/// gets to see the SIGHUP. There is no terminal left to restore then.
fn exit_when_hung_up() {
    std::thread::spawn(|| {
        loop {
            // No events asked for: poll reports only a hang-up or an error.
            let mut fd = libc::pollfd {
                fd: 0,
                events: 0,
                revents: 0,
            };
            // SAFETY: one valid pollfd; poll only writes its `revents`.
            let n = unsafe { libc::poll(&mut fd, 1, 500) };
            if n > 0 && fd.revents & (libc::POLLHUP | libc::POLLERR | libc::POLLNVAL) != 0 {
                std::process::exit(129);
            }
        }
    });
}
