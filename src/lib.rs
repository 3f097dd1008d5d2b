//! Himmetoglu et al. 2007 head–neck model for rear impact, as an FMI 2.0 Co-Simulation FMU.
//!
//! - [`model`]: the physics, usable on its own;
//! - [`variables`]: the one table that names every interface variable and connects the two;
//! - [`fmi2`]: the FMI layer (C types, exports, state machine, logging, saved state).

pub mod model;
