//! Towline models (models.md §6).
