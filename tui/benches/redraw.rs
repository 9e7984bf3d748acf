//! Redraw benchmark: one full frame of each screen at 120×40 into ratatui's TestBackend,
//! and the recompute that an applied edit triggers (the core's whole analysis plus the
//! road summary, its PSD estimate and the 20-speed sweep); and the Study screen's 25 × 25
//! map: redrawn after a cursor move, and computed (625 designs) and drawn after a change
//! of its ranges.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use halfcar::ui::{App, Options, Results, Screen};
use halfcar_core::Parameters;
use ratatui::Terminal;
use ratatui::backend::TestBackend;

fn redraw(c: &mut Criterion) {
    let options = Options {
        color: true,
        ascii: false,
        mouse: false,
    };
    let mut app = App::new(Parameters::default(), None, options);
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).expect("test backend");
    for &screen in Screen::ALL {
        app.screen = screen;
        c.bench_function(&format!("redraw {} 120x40", screen.slug()), |b| {
            b.iter(|| {
                terminal
                    .draw(|frame| black_box(&app).render(frame))
                    .expect("draw");
            });
        });
    }
    let params = Parameters::default();
    c.bench_function("core analysis alone", |b| {
        b.iter(|| {
            halfcar_core::Analysis::run(
                black_box(&params),
                None,
                &halfcar_core::AnalysisOptions::default(),
            )
            .expect("analysable")
        });
    });
    c.bench_function("recompute (analysis, road, sweep)", |b| {
        b.iter(|| Results::compute(black_box(&params), None).expect("analysable"));
    });
    // With a controller the passive car is analysed too, for the Ride comparison.
    let mut skyhook = params.clone();
    skyhook.control.law = halfcar_core::ControlLaw::Skyhook;
    c.bench_function("recompute with skyhook (controlled and passive)", |b| {
        b.iter(|| Results::compute(black_box(&skyhook), None).expect("analysable"));
    });
    let mut semi = skyhook.clone();
    semi.control.semi_active = true;
    c.bench_function("recompute with semi-active skyhook", |b| {
        b.iter(|| Results::compute(black_box(&semi), None).expect("analysable"));
    });
}

/// The Study screen's default study (front × rear damping, 25 values each), the whole UI
/// at 120×40 as the event loop draws it.
fn study(c: &mut Criterion) {
    let options = Options {
        color: true,
        ascii: false,
        mouse: false,
    };
    let mut app = App::new(Parameters::default(), None, options);
    app.screen = Screen::named("study").expect("the Study screen");
    let params = app.params.clone();
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).expect("test backend");
    app.study
        .start(&params)
        .expect("the default study runs")
        .spawn();
    app.study.wait();
    assert_eq!(app.study.results().len(), 625);
    c.bench_function("study 25x25 map redraw 120x40", |b| {
        b.iter(|| {
            terminal
                .draw(|frame| black_box(&app).render(frame))
                .expect("draw");
        });
    });
    let mut group = c.benchmark_group("study");
    group.sample_size(10);
    group.bench_function("25x25 map computed and drawn 120x40", |b| {
        b.iter(|| {
            if let Some(run) = app.study.start(black_box(&params)) {
                run.spawn();
            }
            app.study.wait();
            terminal.draw(|frame| app.render(frame)).expect("draw");
        });
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = redraw, study
}
criterion_main!(benches);
