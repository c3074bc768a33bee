//! What acts on the vehicle by command: the thrusters and their schedule (`thrusters`), stuck
//! valves (`failures`) and the valves' opening and closing ramps (`ramps`).

pub mod failures;
pub mod ramps;
pub mod thrusters;
