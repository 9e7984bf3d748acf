//! The only part of the UI that touches the outside world: the terminal event loop and
//! the file operations that [`Effect`]s ask for.

use std::fs;
use std::io;
use std::time::Duration;

use ratatui::crossterm::event::{self, DisableMouseCapture, EnableMouseCapture, Event};
use ratatui::crossterm::execute;

use super::{App, Effect, Msg};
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

/// Runs the UI in the terminal until the user quits. The terminal is restored on return
/// and, through ratatui's panic hook, on a panic.
pub fn run(app: &mut App) -> io::Result<()> {
    let mut terminal = ratatui::try_init()?;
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

fn event_loop(app: &mut App, terminal: &mut ratatui::DefaultTerminal) -> io::Result<()> {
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
