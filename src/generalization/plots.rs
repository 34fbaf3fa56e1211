//! One PNG per event, in the layout of the maneuvers' plots (path, speed,
//! accelerations, steering wheel, hub forces, hub torques).

use super::Event;
use crate::maneuvers::plots::{plot as plot_maneuver, PlotError};
use crate::maneuvers::{Maneuver, Record};
use std::path::Path;

/// Draw the overview of `e` into `png`.
pub fn plot(e: &Event, png: &Path) -> Result<(), PlotError> {
    let record = Record {
        time: e.time.clone(),
        hub_fl: e.hub.clone(),
        s_rack: e.s_rack.clone(),
        x: e.x.clone(),
        y: e.y.clone(),
        psi: e.psi.clone(),
        speed: e.speed.clone(),
        a_x: e.a_x.clone(),
        a_y: e.a_y.clone(),
        steering_wheel: e.wheel.clone(),
        ..Record::default()
    };
    let m = Maneuver {
        name: e.name.clone(),
        seed: e.seed,
        record,
    };
    plot_maneuver(&m, png)
}
