//! Towline models (models.md §6): the elastic catenary solver, the towing winch, the lumped-mass
//! dynamic line, and the coupling that projects the line's end forces on both vessels.

pub mod catenary;
pub mod lumped;
pub mod winch;
