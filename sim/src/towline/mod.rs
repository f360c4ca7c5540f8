//! Towline models (models.md §6): the elastic catenary solver, the towing winch, the lumped-mass
//! dynamic line, the line properties, and the coupling that projects the end forces on both vessels.

pub mod catenary;
pub mod coupling;
pub mod lumped;
pub mod properties;
pub mod random_cases;
pub mod winch;
