//! The only part of the UI that touches the outside world: the terminal event loop and
//! the file operations that [`Effect`]s ask for.

use std::fs;
use std::io;
use std::time::Duration;

use ratatui::Terminal;
use ratatui::crossterm::event::{self, DisableMouseCapture, EnableMouseCapture, Event};
use ratatui::crossterm::execute;
use ratatui::crossterm::terminal::{EnterAlternateScreen, enable_raw_mode};

use super::{Ansi16Backend, App, Effect, Msg};
use crate::load;

/// Time between animation frames.
const FRAME: Duration = Duration::from_millis(80);

/// Carries out `effect` and returns the message that reports it (None for Quit/Animate,
/// which the event loop handles itself).
pub fn perform(effect: Effect) -> Option<Msg> {
    match effect {
        Effect::Quit | Effect::Animate(_) => None,
        Effect::Open(path) => {
            let result = load::parameters_from_file(&path).and_then(|params| {
                let profile = load::profile(&params)?;
                Ok(Box::new((params, profile)))
            });
            Some(Msg::Opened { path, result })
        }
        Effect::LoadProfile(params) => {
            let result = load::profile(&params);
            Some(Msg::ProfileLoaded { params, result })
        }
        Effect::Write { what, files } => {
            let mut written = Vec::new();
            for (path, contents) in files {
                if let Err(e) = fs::write(&path, contents) {
                    return Some(Msg::Written {
                        what,
                        result: Err(format!("cannot write {}: {e}", path.display())),
                    });
                }
                written.push(path);
            }
            Some(Msg::Written {
                what,
                result: Ok(written),
            })
        }
    }
}

type Screen = Terminal<Ansi16Backend<io::Stdout>>;

/// Raw mode, the alternate screen, and a panic hook that gives the terminal back before
/// the panic message is printed (as `ratatui::init` does, with the 16-colour backend).
fn init() -> io::Result<Screen> {
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        ratatui::restore();
        hook(info);
    }));
    enable_raw_mode()?;
    execute!(io::stdout(), EnterAlternateScreen)?;
    Terminal::new(Ansi16Backend::new(io::stdout()))
}

/// Runs the UI in the terminal until the user quits. The terminal is restored on return,
/// on an error and, through the panic hook, on a panic.
pub fn run(app: &mut App) -> io::Result<()> {
    let mut terminal = match init() {
        Ok(terminal) => terminal,
        Err(e) => {
            ratatui::restore();
            return Err(e);
        }
    };
    let mouse = app.options.mouse;
    if mouse {
        execute!(io::stdout(), EnableMouseCapture)?;
    }
    let result = event_loop(app, &mut terminal);
    if mouse {
        let _ = execute!(io::stdout(), DisableMouseCapture);
    }
    ratatui::restore();
    result
}

fn event_loop(app: &mut App, terminal: &mut Screen) -> io::Result<()> {
    let mut animating = false;
    loop {
        terminal.draw(|frame| app.render(frame))?;
        // Block on the next event; only an animation wakes up on a timer.
        let msg = if animating && !event::poll(FRAME)? {
            Msg::Tick
        } else {
            match event::read()? {
                Event::Key(key) => Msg::Key(key),
                Event::Mouse(mouse) => Msg::Mouse(mouse),
                Event::Resize(..) => Msg::Resize,
                _ => continue,
            }
        };
        let mut next = app.update(msg);
        while let Some(effect) = next.take() {
            match effect {
                Effect::Quit => return Ok(()),
                Effect::Animate(on) => animating = on,
                other => {
                    if let Some(reply) = perform(other) {
                        next = app.update(reply);
                    }
                }
            }
        }
    }
}
