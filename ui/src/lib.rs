//! tugsim trainer instruments and input mapping. Filled in by the trainer work.
