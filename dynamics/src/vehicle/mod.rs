//! Vehicle presets: the paper's BlueROV2 Heavy on SE(3) ([`bluerov2`]; its eight thrusters,
//! [`bluerov2::thrusters`]) and the CyberShip II model
//! ship on SE(2) ([`cybership2`]); thruster sets in general ([`thrusters`](mod@thrusters)).

pub mod bluerov2;
pub mod cybership2;
pub mod thrusters;
